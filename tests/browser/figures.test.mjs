// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: honest axes (issue 12):
// a curve cut at a figure's top is said to be off scale, with its true maximum, in the figure's
// text and in the readout.
//   node --test tests/browser/figures.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { csvBody, setup, PHONE, SETTLE_WAIT_MS, openReady } from './helpers.mjs';

setup();

/** The settled description of a figure, once it is drawn in full. */
async function settledText(page, id) {
  await page.locator(`#fig-${id}`).scrollIntoViewIfNeeded();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  await page.waitForFunction((id) => /Off scale/.test(document.querySelector(`#fig-${id} .desc`)?.textContent ?? ''), id, { timeout: 10000 });
  return page.locator(`#fig-${id} .desc`).textContent();
}

/** The highest value of a CSV column whose header starts with `name`. @param {string} csv @param {string} name */
function csvMax(csv, name) {
  const [head, ...rows] = csvBody(csv).body.split('\n\n')[0].trim().split(/\r?\n/);
  const col = head.split('","').findIndex((h) => h.replace(/^"/, '').startsWith(name));
  assert.ok(col > 0, `no column ${name} in ${head}`);
  const cells = rows.map((r) => r.split(',')[col]).filter((c) => c !== undefined && c !== '');
  return Math.max(...cells.map(Number).filter(Number.isFinite));
}

test('figures 1. Figs. 4 and 9: off-scale curves stated with their CSV maximum, and read out', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=4', { context: { acceptDownloads: true } });
  /** @type {[string, string, number][]} */
  const cases = [['4', 'car end maximum function', 50], ['9', 'transformer maximum function', 1e7]];
  for (const [id, name, atLeast] of cases) {
    const text = await settledText(page, id);
    const m = text.match(new RegExp(`${name} rises to ([0-9.e+-]+)`));
    assert.ok(m, `Fig. ${id}: no maximum of the ${name} in: ${text}`);
    const [dl] = await Promise.all([
      page.waitForEvent('download', { timeout: 10000 }),
      page.click(`button[data-export=csv][data-figure-id="${id}"]`),
    ]);
    const truth = csvMax(readFileSync(await dl.path(), 'utf8'), name);
    assert.ok(truth > atLeast, `Fig. ${id}: CSV maximum ${truth}`);
    assert.ok(Math.abs(Number(m[1]) / truth - 1) < 5e-4, `Fig. ${id}: stated ${m[1]}, CSV ${truth}`);
    assert.match(text, /cut at the axis top, [0-9.]+/);
    assert.equal(await page.locator(`#fig-${id} canvas`).getAttribute('aria-label').then((l) => l?.includes(m[0])), true);
  }
  // The keyboard readout walks Fig. 4's first thick curve (the car end's maximum function):
  // somewhere along it the point is above the axis top and the readout says so, with the
  // curve's highest value.
  const canvas = page.locator('#fig-4 canvas');
  await canvas.focus();
  await page.keyboard.press('Home');
  let said = '';
  for (let i = 0; i < 110 && !/off scale/.test(said); i++) {
    await page.keyboard.press('ArrowRight');
    said = (await page.locator('#fig-4 .readout').textContent()) ?? '';
  }
  const r = said.match(/▲ off scale \(axis top ([0-9.]+); highest ([0-9.]+) at ([0-9.]+)\)/);
  assert.ok(r, `no off-scale readout along the car end: last ${said}`);
  const stated = (await page.locator('#fig-4 .desc').textContent())?.match(/car end maximum function rises to ([0-9.]+)/);
  assert.ok(stated && Math.abs(Number(r[2]) / Number(stated[1]) - 1) < 1e-3, `readout ${r[2]} against ${stated?.[1]}`);
  assert.ok(Number(r[1]) < Number(r[2]));
  assert.deepEqual(errors, []);
  await context.close();
});

test('figures 2. plot text at least 11 CSS px on a phone; larger in presentation mode', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=4', { viewport: PHONE, context: { deviceScaleFactor: 3 } });
  await page.locator('#fig-4').scrollIntoViewIfNeeded();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const at = () => page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('#fig-4 canvas'));
    return { css: c.clientWidth, scale: Number(c.dataset.textScale) };
  });
  const phone = await at();
  // The smallest plot text, 10 px of a 640-pixel-wide figure, times the text scale.
  const smallest = (10 * phone.css / 640) * phone.scale / 100;
  assert.ok(smallest >= 10.9, `smallest plot text ${smallest.toFixed(1)} CSS px (width ${phone.css}, scale ${phone.scale} %)`);
  await page.evaluate(() => { document.body.dataset.presentation = 'true'; window.dispatchEvent(new Event('resize')); });
  await page.setViewportSize({ width: PHONE.width + 1, height: PHONE.height });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const presenting = await at();
  assert.ok(presenting.scale > phone.scale, `presentation ${presenting.scale} % against ${phone.scale} %`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('figures 3. pinned designs and the paper’s car drawn as ghosts', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=10a');
  await page.locator('#fig-10a').scrollIntoViewIfNeeded();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const desc = () => page.locator('#fig-10a .desc').textContent();
  assert.doesNotMatch(await desc() ?? '', /Thin grey/);
  // The bar is above the figures: a figure out of view is redrawn when it comes back.
  const back = () => page.locator('#fig-10a').scrollIntoViewIfNeeded();
  await page.click('#pin-design');
  await back();
  await page.waitForFunction(() => /Thin grey: the same curves for design A/.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 10000 });
  // The pin keeps the design it was made from: change n_s, and the ghost stays the old car's.
  await page.fill('input[name="ns"]', '0.15');
  await page.press('input[name="ns"]', 'Enter');
  await back();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.match(await desc() ?? '', /design A \(f_g 4\.65, n_g 0\.18, n_s 0\.085\)/);
  await page.check('#ghost-paper');
  await back();
  await page.waitForFunction(() => /Thin grey: the same curves for design A .*, paper’s car\./.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 10000 });
  assert.equal(await page.locator('.pins li').count(), 1);
  await page.click('.pins li button');
  await page.uncheck('#ghost-paper');
  await back();
  await page.waitForFunction(() => !/Thin grey/.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 10000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('figures 4. the comfort figures are the on-demand module\'s: the page\'s module refuses exactly the schema\'s on_demand_figures, and the page draws them', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('');
  const r = await page.evaluate(async () => {
    // The page's own module, as the page loaded it (the same module instance, initialised).
    const rc = await import(new URL('railcar.js', document.baseURI).href);
    const schema = rc.state_schema();
    const params = rc.paper_parameters();
    const canvas = document.createElement('canvas');
    canvas.width = 640;
    canvas.height = 400;
    /** @type {Record<string, string>} */
    const refused = {};
    for (const id of schema.figures) {
      try {
        rc.draw_figure(canvas, id, params, { points: 21, draft: true });
      } catch (e) {
        refused[id] = String(/** @type {any} */ (e)?.message ?? e);
      }
    }
    const drawn = Object.fromEntries(schema.on_demand_figures.map((/** @type {string} */ id) => {
      const c = /** @type {HTMLCanvasElement} */ (document.querySelector(`canvas[data-figure="${id}"]`));
      return [id, c.getAttribute('aria-label') ?? ''];
    }));
    return { onDemand: schema.on_demand_figures, refused, drawn };
  });
  assert.deepEqual(r.onDemand, ['12', '13a', '13b', '14']);
  assert.deepEqual(Object.keys(r.refused).sort(), [...r.onDemand].sort(), JSON.stringify(r.refused));
  for (const [id, message] of Object.entries(r.refused)) assert.match(message, new RegExp(`figure ${id} is drawn by the on-demand module`), message);
  // The page drew them all the same (with the on-demand module), each with its description.
  assert.match(r.drawn['12'], /^Fig\. 12 .*rms acceleration/, r.drawn['12']);
  assert.match(r.drawn['13a'], /^Fig\. 13a .*a_w: car end [\d.]+ m\/s²/, r.drawn['13a']);
  assert.match(r.drawn['13b'], /^Fig\. 13b .*W_z/, r.drawn['13b']);
  assert.match(r.drawn['14'], /^Fig\. 14 /, r.drawn['14']);
  assert.deepEqual(errors, []);
  await context.close();
});
