// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: accessibility. axe-core
// (a dev dependency, injected here, never loaded by the page) finds no violation on the default
// page nor after the main interactions; the skip link, the focus ring's contrast, the keyboard
// on the Pareto front.
//   node --test tests/browser/a11y.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { axeViolations, base, openPage, waitReady, waitDesign, fieldValue, near, setup } from './helpers.mjs';

setup();

/** @param {import('playwright-core').Page} page @param {string} when */
async function assertNoViolations(page, when) {
  const v = await axeViolations(page, { detail: true });
  assert.deepEqual(v, [], `axe-core violations ${when}:\n${JSON.stringify(v, null, 1)}`);
}

/** WCAG's contrast ratio of two CSS colours "rgb(r, g, b)". @param {string} a @param {string} b */
function contrast(a, b) {
  const lum = (/** @type {string} */ c) => {
    const [r, g, bl] = (c.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number).map((x) => {
      const s = x / 255;
      return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

test('a1. axe-core: no violations on the default page, in SI units, with the extended model, the glossary open', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(base);
  await waitReady(page);
  await assertNoViolations(page, 'on the default page');
  await page.selectOption('#units', 'si');
  await page.waitForTimeout(400);
  await assertNoViolations(page, 'in SI units');
  await page.selectOption('#model', 'extended');
  await page.waitForFunction(() => document.body.dataset.extended === 'ready', null, { timeout: 20000 });
  await page.waitForTimeout(400);
  await assertNoViolations(page, 'with the extended model');
  await page.click('#show-glossary');
  await page.locator('#glossary dl').waitFor({ timeout: 5000 });
  await assertNoViolations(page, 'with the glossary open');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a2. axe-core: no violations with the design search\'s results open (joint optimum, Pareto front)', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#vary=ns`);
  await waitReady(page);
  await page.click('#run-joint');
  assert.equal(await waitDesign(page), 'done');
  // The tables' scrolling wrappers take the focus (axe scrollable-region-focusable).
  const wraps = await page.$$eval('.table-wrap', (ws) => ws.filter((w) => /** @type {HTMLElement} */ (w).offsetParent !== null)
    .map((w) => w.getAttribute('tabindex')));
  assert.ok(wraps.length >= 3, `${wraps.length} table wrappers shown`);
  assert.ok(wraps.every((t) => t === '0'), JSON.stringify(wraps));
  await assertNoViolations(page, 'with the joint optimum open');
  await page.click('#run-front');
  assert.equal(await waitDesign(page), 'done');
  await page.locator('#fig-front').scrollIntoViewIfNeeded();
  await assertNoViolations(page, 'with the Pareto front open');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a3. the skip link: past the model and the compare bar the next Tab stop is the first figure; the focus ring has 3:1 contrast', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(base);
  await waitReady(page);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'skip-link');
  assert.equal(await page.locator('#skip-link').isVisible(), true, 'the focused skip link is shown');
  const hashBefore = await page.evaluate(() => location.hash);
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'figures');
  assert.equal(await page.evaluate(() => location.hash), hashBefore, 'the skip link changed the hash (the state)');
  // The figures' area starts with the model (its labels one toolbar: one Tab stop; its two
  // exports), then the compare bar (pin, the paper's car, fixed axes, the PNG size, the report),
  // then Fig. 3.
  await page.waitForFunction(() => document.querySelector('#model-figure')?.getAttribute('data-drawn') === 'true');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.className), 'model-label', 'Tab after the skip link');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-model-export')), 'svg', 'one Tab stop for the model’s labels');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'pin-design', 'Tab after the model');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'ghost-paper');
  for (const id of ['fix-axes', 'png-scale', 'make-report']) {
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement?.id), id);
  }
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-figure')), '3', 'the first figure after the compare bar');

  // The focus ring against the page's white and the panel's grey: at least 3:1 (WCAG 1.4.11).
  const ring = await page.evaluate(() => {
    const b = /** @type {HTMLElement} */ (document.querySelector('#reset-all'));
    b.focus(); // after the keyboard was used, so :focus-visible applies
    const s = getComputedStyle(b);
    const panel = getComputedStyle(/** @type {HTMLElement} */ (document.querySelector('#controls'))).backgroundColor;
    return { colour: s.outlineColor, style: s.outlineStyle, width: s.outlineWidth, panel, page: getComputedStyle(document.body).backgroundColor };
  });
  assert.equal(ring.style, 'solid', JSON.stringify(ring));
  assert.ok(parseFloat(ring.width) >= 2, JSON.stringify(ring));
  const white = ring.page === 'rgba(0, 0, 0, 0)' ? 'rgb(255, 255, 255)' : ring.page;
  for (const [what, bg] of [['the page', white], ['the panel', ring.panel]]) {
    const c = contrast(ring.colour, bg);
    assert.ok(c >= 3, `focus ring ${ring.colour} against ${what} (${bg}): ${c.toFixed(2)}:1`);
  }
  // The ring it replaces failed: #f2a900 on white is 2.0:1 (the check can fail).
  assert.ok(contrast('rgb(242, 169, 0)', 'rgb(255, 255, 255)') < 2.1);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a4. the Pareto front by keyboard: the arrow keys walk its designs, Enter applies one', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#vary=ns`);
  await waitReady(page);
  await page.click('#run-front');
  assert.equal(await waitDesign(page), 'done');
  const canvas = page.locator('canvas[data-figure="front"]');
  await canvas.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  const readout = await page.locator('#fig-front .readout').textContent();
  assert.match(readout, /^Pareto front: /, readout);
  // The fifth design from the centre's end, as the worker computed it.
  const want = await page.evaluate(async () => {
    const { figures } = await import('/www/figures.js');
    return { cursor: figures.get('front')?.cursor };
  });
  assert.equal(want.cursor, 5);
  await page.keyboard.press('Enter');
  await page.waitForTimeout(600);
  const result = await page.locator('#optimise-result').textContent();
  assert.match(result, /^Applied the design picked on the front: f_g = 4\.65 Hz, n_g = 0\.18, n_s = ([\d.]+)/, result);
  const ns = Number(/n_s = ([\d.]*\d)/.exec(result)[1]);
  // n_s of the front's designs runs from the centre's 0.114 to the end's 0.057: the fifth of 21 in between.
  assert.ok(ns < 0.114 && ns > 0.057, `n_s = ${ns}`);
  near(await fieldValue(page, 'ns'), ns, 1e-9, 'n_s applied');
  assert.equal((await page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('ns'))), String(ns));
  // The front stays open to choose another.
  assert.equal(await page.locator('#fig-front').isHidden(), false);
  assert.deepEqual(errors, []);
  await context.close();
});
