// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: "The model" (issue 12),
// the car of the paper's Fig. 2 drawn by the core (railcar_extra's draw_model) above the figures.
// It is drawn once the page is ready; its marks follow a slider (x_t) and a field (x_g of the
// extended car); every symbol of each model is a label whose button focuses its control; the
// labels are one toolbar (arrow keys); axe-core finds no violation with it drawn; a screenshot
// at 1280×800 is saved as diagram.png (tests/output/, or docs/ with RAILCAR_DOC_SCREENSHOTS=1).
//   node --test tests/browser/model.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { axeViolations, PHONE, ROOT, SETTLE_WAIT_MS, base, docScreenshot, openPage, waitReady, near, setup } from './helpers.mjs';

setup();

const PAPER_SYMBOLS = ['W', 'L', 'x_t', 'f_s', 'n_s', 'f_B', 'W_g', 'f_g', 'n_g', 'x_g'];
const EXTENDED_ONLY = ['r', 'W_t', '2a', 'f_p', 'n_p', 'n_B'];

/** @param {import('playwright-core').Page} page */
async function waitModel(page) {
  await page.waitForFunction(() => document.querySelector('#model-figure')?.getAttribute('data-drawn') === 'true', null, { timeout: 20000 });
}

/** What the model module drew last: its marks and labels, and the buttons over the canvas. @param {import('playwright-core').Page} page */
async function drawn(page) {
  return page.evaluate(async () => {
    const m = await import('/www/model.js');
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('#model-figure canvas'));
    const d = /** @type {any} */ (m.drawn);
    return {
      extended: d.diagram.extended,
      marks: d.diagram.marks,
      marksPx: d.frame.marks_px,
      symbols: d.frame.labels.map((/** @type {any} */ l) => l.symbol),
      texts: d.frame.labels.map((/** @type {any} */ l) => l.text),
      buttons: [...document.querySelectorAll('#model-figure .model-label')].map((b) => ({
        symbol: /** @type {HTMLElement} */ (b).dataset.symbol,
        key: /** @type {HTMLElement} */ (b).dataset.key,
        name: b.getAttribute('aria-label'),
        tab: /** @type {HTMLElement} */ (b).tabIndex,
        w: b.getBoundingClientRect().width,
      })),
      inked: (() => {
        const px = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d')).getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < px.length; i += 4) if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) n++;
        return n;
      })(),
      size: [c.width, c.height],
    };
  });
}

test('m1. the model is drawn, follows the x_t slider, and a label focuses its field', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(base);
  await waitReady(page);
  await waitModel(page);
  let d = await drawn(page);
  assert.equal(d.extended, false);
  assert.ok(d.inked > 2000, `the canvas is nearly blank (${d.inked} inked pixels)`);
  assert.deepEqual([...d.symbols].sort(), [...PAPER_SYMBOLS].sort());
  assert.deepEqual(d.buttons.map((b) => b.symbol), d.symbols, 'a button for every label');
  assert.ok(d.buttons.every((b) => b.w > 10), 'every button has a size');
  assert.deepEqual(d.buttons.map((b) => b.tab).filter((t) => t === 0).length, 1, 'one Tab stop');
  assert.ok(d.texts.includes('x_t = 12.5 ft') && d.texts.includes('n_s = 0.085'), d.texts.join('; '));
  assert.deepEqual(d.marks.trucks, [12.5, 72.5]);
  near(d.marks.transformer, 42.5, 1e-9, 'x_g = L/2');
  const [b0, b1] = d.marksPx.body;
  near((d.marksPx.trucks[0] - b0) / (b1 - b0), 12.5 / 85, 1e-9, 'truck in pixels');

  // The x_t slider moves the trucks.
  await page.locator('input[type=range][data-key=truck_ft]').fill('20');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  d = await drawn(page);
  assert.deepEqual(d.marks.trucks, [20, 65], 'the trucks follow the slider');
  assert.ok(d.texts.includes('x_t = 20 ft'), d.texts.join('; '));
  near((d.marksPx.trucks[0] - b0) / (b1 - b0), 20 / 85, 1e-9, 'moved truck in pixels');

  // Activating a label focuses its field: by click, and by keyboard (Enter on the toolbar).
  await page.click('#model-figure .model-label[data-symbol="n_s"]');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'field-ns');
  await page.locator('#model-figure .model-label[data-symbol="n_s"]').focus();
  await page.keyboard.press('ArrowRight');
  const next = await page.evaluate(() => /** @type {HTMLElement} */ (document.activeElement)?.dataset.symbol);
  const i = d.symbols.indexOf('n_s');
  assert.equal(next, d.symbols[(i + 1) % d.symbols.length], 'the arrow key moves to the next label');
  await page.keyboard.press('Enter');
  const key = d.buttons[(i + 1) % d.buttons.length].key;
  assert.equal(await page.evaluate(() => document.activeElement?.id), key === 'model' ? 'model' : `field-${key}`);
  await page.click('#model-figure .model-label[data-symbol="f_g"]');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'field-fg');

  // SI: the labels in metres, the drawing the same.
  await page.selectOption('#units', 'si');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  d = await drawn(page);
  assert.ok(d.texts.includes('L = 25.9 m') && d.texts.includes('W = 69670 kg'), d.texts.join('; '));
  assert.deepEqual(errors, []);
  await context.close();
});

test('m2. the extended car: bogies, axles at ± a, x_g follows its field, every label focuses its control; axe-core clean', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(base);
  await waitReady(page);
  await waitModel(page);
  await page.selectOption('#model', 'extended');
  await page.selectOption('#preset', 'manchester1');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  let d = await drawn(page);
  assert.equal(d.extended, true);
  assert.deepEqual([...d.symbols].sort(), [...PAPER_SYMBOLS, ...EXTENDED_ONLY].sort());
  const value = async (/** @type {string} */ key) => Number(await page.inputValue(`#field-${key}`));
  const state = {
    axle_spacing_ft: await value('axle_spacing_ft'),
    truck_ft: await value('truck_ft'),
    length_ft: await value('length_ft'),
    transformer_x_ft: await value('transformer_x_ft'),
  };
  const a = state.axle_spacing_ft / 2;
  assert.ok(a > 0, 'the preset has a wheelbase');
  const centres = [state.truck_ft, state.length_ft - state.truck_ft];
  const want = centres.flatMap((c) => [c - a, c + a]);
  d.marks.axles.forEach((/** @type {number} */ x, /** @type {number} */ k) => near(x, want[k], 1e-9, `axle ${k}`));
  near(d.marks.transformer, state.transformer_x_ft, 1e-9, 'x_g');
  // x_g follows its field.
  const xg = Math.round(state.length_ft * 0.3);
  await page.fill('#field-transformer_x_ft', String(xg));
  await page.waitForTimeout(SETTLE_WAIT_MS);
  d = await drawn(page);
  near(d.marks.transformer, xg, 1e-9, 'moved x_g');
  const [b0, b1] = d.marksPx.body;
  near((d.marksPx.transformer - b0) / (b1 - b0), xg / state.length_ft, 1e-9, 'moved x_g in pixels');
  // Every label leads to its control.
  for (const b of d.buttons) {
    await page.click(`#model-figure .model-label[data-symbol="${b.symbol}"]`);
    const id = await page.evaluate(() => document.activeElement?.id);
    assert.equal(id, `field-${b.key}`, `${b.symbol} focuses its field`);
  }
  // axe-core with the diagram drawn (extended), then the paper's.
  const run = () => axeViolations(page);
  assert.deepEqual(await run(), [], 'axe-core with the extended car drawn');
  await page.selectOption('#model', 'paper');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.deepEqual(await run(), [], 'axe-core with the paper’s model drawn');
  assert.deepEqual(errors, []);
  await context.close();
});

test('m3. a screenshot of the page with the model at 1280×800 (docs/diagram.png); on a phone the labels stay apart', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(base);
  await waitReady(page);
  await waitModel(page);
  await page.waitForTimeout(500);
  await page.screenshot({ path: docScreenshot('diagram.png') });
  await page.selectOption('#model', 'extended');
  await page.selectOption('#preset', 'manchester1');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  await page.locator('#model-figure').screenshot({ path: join(ROOT, 'tests', 'output', 'model-extended.png') });
  assert.deepEqual(errors, []);
  await context.close();
  // A phone: larger text, a taller drawing, the labels still apart (the core's layout).
  const phone = await openPage({ viewport: PHONE, context: { deviceScaleFactor: 2 } });
  await phone.page.goto(base);
  await waitReady(phone.page);
  await waitModel(phone.page);
  await phone.page.locator('#model-figure').screenshot({ path: join(ROOT, 'tests', 'output', 'model-phone.png') });
  const boxes = await phone.page.evaluate(() => [...document.querySelectorAll('#model-figure .model-label')].map((b) => {
    const r = b.getBoundingClientRect();
    return [r.left, r.top, r.right, r.bottom];
  }));
  for (const [i, a] of boxes.entries()) {
    for (const b of boxes.slice(i + 1)) assert.ok(a[2] <= b[0] + 0.5 || b[2] <= a[0] + 0.5 || a[3] <= b[1] + 0.5 || b[3] <= a[1] + 0.5, `labels overlap on a phone: ${a} ${b}`);
  }
  assert.deepEqual(phone.errors, []);
  await phone.context.close();
});
