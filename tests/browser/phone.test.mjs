// @ts-check
// Browser tests (headless Chromium, playwright-core) of the phone layout and the readouts (issue
// 12): at 390×844 the figure in use is docked at the top and stays in view while a slider moves
// (and redraws); its plot text is at least 11 CSS px as the core draws it; a tap reads a point
// out with the core's numbers and marks it; the readout follows a redraw under a still pointer;
// an off-screen figure's text alternative follows a change; presentation mode undocks; docked,
// every figure's vertical axis label lies inside its canvas (either model).
//   node --test tests/browser/phone.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PHONE, SETTLE_WAIT_MS, canvasStats, docScreenshot, hashParams, setup, openReady } from './helpers.mjs';

setup();

const MIN_TEXT_CSS_PX = 11; // www/figures.js MIN_TEXT_CSS_PX
const MOBILE = { deviceScaleFactor: 2, isMobile: true, hasTouch: true };

/** Records the font of every text the core draws on a figure's canvas (plotters' canvas backend). */
function recordFonts() {
  const w = /** @type {any} */ (window);
  w.__fonts = {};
  const fill = CanvasRenderingContext2D.prototype.fillText;
  CanvasRenderingContext2D.prototype.fillText = function (...args) {
    const id = this.canvas.dataset?.figure;
    const px = Number(/([0-9.]+)px/.exec(this.font)?.[1]);
    if (id && px) (w.__fonts[id] ??= []).push(px / (this.canvas.width / this.canvas.clientWidth));
    return fill.apply(this, /** @type {any} */ (args));
  };
}

/**
 * Records what the core draws on each figure's canvas, from its latest draw (a fill of the
 * whole canvas starts one), in device px through the context's transform: the box of its
 * rotated text (the vertical axis label) with the canvas's size in `__rotated`; in `__drawn`
 * the box and colour of every other text, the legend's box (the white 85 % opaque rectangle) and every
 * dot (a filled arc: the markers, the legend's and the curves' symbols); in `__painted`, for a
 * canvas in the dock, the rotated text of each task that drew one as the task left it (what is
 * painted: a draw undone at once by a redraw in the same task is not shown).
 */
function recordLayout() {
  const w = /** @type {any} */ (window);
  w.__rotated = {};
  w.__drawn = {};
  w.__painted = {};
  /** @type {Map<string, unknown> | null} the dock's labels of the current task */
  let task = null;
  const P = CanvasRenderingContext2D.prototype;
  const { fillText, fillRect, arc } = P;
  /** @param {DOMMatrix} m @param {number[][]} pts */
  const boxOf = (m, pts) => {
    const t = pts.map(([a, b]) => [m.a * a + m.c * b + m.e, m.b * a + m.d * b + m.f]);
    const xs = t.map((p) => p[0]);
    const ys = t.map((p) => p[1]);
    return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
  };
  /** @param {CanvasRenderingContext2D} ctx */
  const drawn = (ctx) => (w.__drawn[ctx.canvas.dataset?.figure] ??= { texts: [], legend: null, dots: [], size: [0, 0] });
  P.fillText = function (text, x, y, ...rest) {
    const id = this.canvas.dataset?.figure;
    if (id) {
      const m = this.getTransform();
      const t = this.measureText(text);
      const x0 = x - (this.textAlign === 'center' ? t.width / 2 : this.textAlign === 'right' || this.textAlign === 'end' ? t.width : 0);
      const box = boxOf(m, [[x0, y - t.actualBoundingBoxAscent], [x0 + t.width, y + t.actualBoundingBoxDescent], [x0, y + t.actualBoundingBoxDescent], [x0 + t.width, y - t.actualBoundingBoxAscent]]);
      if (Math.abs(m.b) > 0.5) {
        w.__rotated[id] = { text, box, size: [this.canvas.width, this.canvas.height] };
        if (this.canvas.closest('#dock')) {
          if (!task) {
            const drawn = (task = new Map());
            // A new task, after this one's microtasks (the page's mutation observers) have run.
            setTimeout(() => {
              for (const [k, v] of drawn) (w.__painted[k] ??= []).push(v);
              task = null;
            });
          }
          task.set(id, w.__rotated[id]);
        }
      } else drawn(this).texts.push({ text, box, colour: String(this.fillStyle) });
    }
    return fillText.call(this, text, x, y, ...rest);
  };
  P.fillRect = function (x, y, rw, rh) {
    const id = this.canvas.dataset?.figure;
    if (id && x <= 0 && y <= 0 && rw >= this.canvas.width - 1 && rh >= this.canvas.height - 1) {
      w.__drawn[id] = { texts: [], legend: null, dots: [], size: [this.canvas.width, this.canvas.height] };
    } else if (id && String(this.fillStyle).replace(/\s/g, '') === 'rgba(255,255,255,0.85)') {
      drawn(this).legend = boxOf(this.getTransform(), [[x, y], [x + rw, y + rh]]);
    }
    return fillRect.call(this, x, y, rw, rh);
  };
  P.arc = function (x, y, r, ...rest) {
    if (this.canvas.dataset?.figure) drawn(this).dots.push(boxOf(this.getTransform(), [[x - r, y - r], [x + r, y + r]]));
    return arc.call(this, x, y, r, ...rest);
  };
}

/**
 * What is wrong with a figure's latest draw (recordLayout), as messages: a text (or the vertical
 * label) not inside the canvas, a legend's text not inside the legend's box or the box not
 * inside the canvas, and (`dots`) a dot under the legend's box that is not the legend's own
 * symbol (the modes' transformer and bogies).
 * @param {import('playwright-core').Page} page @param {string} id @param {{ dots?: boolean }} [options]
 */
const layoutFaults = (page, id, { dots = false } = {}) => page.evaluate(({ id, dots }) => {
  const w = /** @type {any} */ (window);
  const d = w.__drawn[id];
  if (!d) return [`Fig. ${id}: nothing recorded`];
  const [cw, ch] = d.size;
  const inside = (/** @type {number[]} */ [x0, y0, x1, y1], /** @type {number[]} */ [l, t, r, b], slack = 0.5) => x0 >= l - slack && y0 >= t - slack && x1 <= r + slack && y1 <= b + slack;
  const f = (/** @type {number[]} */ b) => b.map((v) => v.toFixed(1)).join(',');
  const faults = [];
  const r = w.__rotated[id];
  if (r && !inside(r.box, [0, 0, ...r.size])) faults.push(`the label “${r.text}” at ${f(r.box)} outside the ${r.size.join('×')} canvas`);
  for (const t of d.texts) if (!inside(t.box, [0, 0, cw, ch])) faults.push(`“${t.text}” at ${f(t.box)} outside the ${cw}×${ch} canvas`);
  const L = d.legend;
  if (L) {
    if (!inside(L, [0, 0, cw, ch])) faults.push(`the legend at ${f(L)} outside the canvas`);
    // The legend's texts: the black ones that start inside its box (a boundary's name on its
    // line is in the line's colour).
    const own = (/** @type {any} */ t) => t.colour === '#000000' && t.box[0] >= L[0] && t.box[0] <= L[2] && t.box[1] >= L[1] && t.box[1] <= L[3];
    for (const t of d.texts.filter(own)) {
      if (!inside(t.box, L)) faults.push(`the legend's “${t.text}” at ${f(t.box)} outside its box ${f(L)}`);
    }
    if (dots) {
      for (const b of d.dots) {
        const over = b[0] < L[2] && b[2] > L[0] && b[1] < L[3] && b[3] > L[1];
        if (over && !inside(b, L, 0)) faults.push(`a dot at ${f(b)} under the legend ${f(L)}`);
      }
    }
  }
  return faults.map((m) => `Fig. ${id}: ${m}`);
}, { id, dots });

/** @param {import('playwright-core').Page} page */
const waitDock = (page) => page.waitForFunction(() => document.body.dataset.dock === 'on' && !!document.querySelector('#dock .figure canvas'));

/** A canvas's box in the viewport. @param {import('playwright-core').Page} page @param {string} sel */
const box = (page, sel) => page.evaluate((sel) => /** @type {HTMLElement} */ (document.querySelector(sel)).getBoundingClientRect().toJSON(), sel);

/**
 * The client position of point i of a figure's first thick series, and what the page's
 * describePoint says of it, from the figure as the core laid it out and drew it.
 * @param {import('playwright-core').Page} page @param {string} id @param {number} fraction where along the series
 */
const pointOf = (page, id, fraction) => page.evaluate(async ({ id, fraction }) => {
  const m = await import('/www/figures.js');
  const f = /** @type {any} */ (m.figures.get(id));
  const s = f.plot.series.find((/** @type {any} */ x) => !x.faint);
  const i = Math.round(fraction * (s.x.length - 1));
  const { area_px: [l, t, r, b], x_range: [x0, x1], y_range: [y0, y1], log_axes: log } = f.frame;
  const tx = (/** @type {number} */ v) => (log ? Math.log(v) : v);
  const dpr = f.canvas.width / f.canvas.clientWidth;
  const rect = f.canvas.getBoundingClientRect();
  const px = l + ((tx(s.x[i]) - tx(x0)) / (tx(x1) - tx(x0))) * (r - l);
  const py = b - ((tx(Math.min(s.y[i], y1)) - tx(y0)) / (tx(y1) - tx(y0))) * (b - t);
  return { x: rect.left + px / dpr, y: rect.top + py / dpr, text: m.describePoint(f.plot, s, i, f.frame), value: s.y[i], name: s.name };
}, { id, fraction });

/** The marker's centre and whether it is shown. @param {import('playwright-core').Page} page @param {string} id */
const markerOf = (page, id) => page.evaluate((id) => {
  const m = /** @type {HTMLElement} */ (document.querySelector(`#fig-${id} .marker`));
  const r = m.getBoundingClientRect();
  return { shown: !m.hidden && r.width > 0, x: r.left + r.width / 2, y: r.top + r.height / 2 };
}, id);

test('p1. at 390×844 the figure in use is docked: a slider moved keeps it in view and redraws it; the picker and presentation mode', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openReady('view=4', { viewport: PHONE, context: MOBILE });
  await waitDock(page);
  assert.equal(await page.evaluate(() => document.querySelector('#dock .figure')?.id), 'fig-4', 'the link’s view is docked');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  // Scroll to the car damping's slider (below the first screen) and move it with the keyboard.
  const slider = page.locator('input[type=range][data-key="ns"]');
  await slider.scrollIntoViewIfNeeded();
  await slider.focus();
  const before = (await canvasStats(page, ['4']))['4'];
  for (let k = 0; k < 5; k++) {
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(60);
    const c = await box(page, '#fig-4 canvas');
    assert.ok(c.bottom > 0 && c.top < PHONE.height && c.height > 100, `the docked figure out of view while the slider moves: ${JSON.stringify(c)}`);
  }
  const s = await box(page, 'input[type=range][data-key="ns"]');
  const dock = await box(page, '#dock');
  assert.ok(s.top >= dock.bottom - 1 && s.bottom <= PHONE.height, `the slider hidden under the dock: slider ${JSON.stringify(s)}, dock ${JSON.stringify(dock)}`);
  assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-key')), 'ns');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const after = (await canvasStats(page, ['4']))['4'];
  assert.notEqual(after.hash, before.hash, 'the docked figure redrew for the new n_s');
  assert.ok(after.ink > after.pixels * 0.01, 'and is drawn');
  await page.screenshot({ path: docScreenshot('phone.png') });
  // The picker docks another figure, and the link's view follows.
  await page.selectOption('#dock-pick', '6');
  await page.waitForFunction(() => document.querySelector('#dock .figure')?.id === 'fig-6');
  assert.equal(await page.locator('#figure-list .dock-slot[data-for="6"]').count(), 1, 'its place in the list says where it went');
  assert.equal(await page.locator('#figure-list #fig-4').count(), 1, 'Fig. 4 back in the list');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal((await hashParams(page)).view, '6');
  // Presentation mode shows one figure per screen: nothing docked.
  await page.click('#toggle-present');
  await page.waitForFunction(() => document.body.dataset.dock === 'off' && document.querySelector('#figure-list #fig-6') !== null);
  assert.equal(await page.locator('#dock').isHidden(), true);
  await page.click('#present-leave');
  await waitDock(page);
  assert.deepEqual(errors, []);
  await context.close();
});

test('p2. plot text at least 11 CSS px on the phone, as the core draws it', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=4', { viewport: PHONE, context: MOBILE, init: recordFonts });
  await waitDock(page);
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const fonts = /** @type {Record<string, number[]>} */ (await page.evaluate(() => /** @type {any} */ (window).__fonts));
  for (const id of ['3', '4', '5']) {
    const min = Math.min(...(fonts[id] ?? [Infinity]));
    assert.ok(Number.isFinite(min), `no text recorded on Fig. ${id}`);
    // Device pixels rounded by the core: within half a device pixel of the CSS size asked for.
    assert.ok(min >= MIN_TEXT_CSS_PX - 0.25, `Fig. ${id}: smallest plot text ${min.toFixed(2)} CSS px`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('p3. a tap reads the nearest point out with the core’s numbers and marks it', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=3', { viewport: PHONE, context: MOBILE });
  await waitDock(page);
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const p = await pointOf(page, '3', 0.3);
  await page.touchscreen.tap(p.x, p.y);
  await page.waitForFunction((t) => document.querySelector('#fig-3 .readout')?.textContent === t, p.text);
  assert.match(p.text, new RegExp(`^${p.name}: `));
  const m = await markerOf(page, '3');
  assert.ok(m.shown && Math.hypot(m.x - p.x, m.y - p.y) < 2, `marker at ${m.x},${m.y}, point at ${p.x},${p.y}`);
  // It stays after the finger lifts (no hover on a touch screen).
  await page.waitForTimeout(300);
  assert.equal(await page.locator('#fig-3 .readout').textContent(), p.text);
  assert.deepEqual(errors, []);
  await context.close();
});

test('p4. the readout follows a redraw under a still pointer, and clears when no point is near', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=3');
  await page.locator('#fig-3 canvas').scrollIntoViewIfNeeded();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const p = await pointOf(page, '3', 0.3);
  /** What the page reads out at the pointer now, and what the core's figure says is nearest there. */
  const readAt = () => page.evaluate(async ({ x, y }) => {
    const m = await import('/www/figures.js');
    const f = /** @type {any} */ (m.figures.get('3'));
    const rect = f.canvas.getBoundingClientRect();
    const dpr = f.canvas.width / f.canvas.clientWidth;
    const hit = m.nearestPoint(f, (x - rect.left) * dpr, (y - rect.top) * dpr);
    return { readout: document.querySelector('#fig-3 .readout')?.textContent, want: hit && hit.d < 40 * dpr ? m.describePoint(f.plot, hit.s, hit.i, f.frame) : ' ' };
  }, p);
  await page.mouse.move(p.x, p.y);
  await page.waitForFunction(() => (document.querySelector('#fig-3 .readout')?.textContent ?? ' ') !== ' ');
  const first = await readAt();
  assert.equal(first.readout, first.want);
  assert.notEqual(first.readout, ' ');
  // A control changed while the pointer rests: the readout is the new curves' at the pointer.
  await page.fill('#field-fs', '1.3');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const now = await readAt();
  assert.notEqual(now.readout, first.readout, 'the readout went stale');
  assert.equal(now.readout, now.want);
  // Keyboard: the arrow keys move a marked point along the first curve.
  await page.locator('#fig-3 canvas').focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  const k = await markerOf(page, '3');
  const c = await box(page, '#fig-3 canvas');
  assert.ok(k.shown && k.x >= c.left && k.x <= c.right && k.y >= c.top && k.y <= c.bottom, `keyboard marker ${JSON.stringify(k)} in ${JSON.stringify(c)}`);
  // The pointer off the canvas: cleared.
  await page.mouse.move(2, 2);
  await page.waitForFunction(() => document.querySelector('#fig-3 .readout')?.textContent === ' ');
  assert.equal((await markerOf(page, '3')).shown, false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('p5. an off-screen figure’s text alternative follows a change without being scrolled into view', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=3');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const label = () => page.locator('#fig-14 canvas').getAttribute('aria-label');
  const offScreen = await page.evaluate(() => document.querySelector('#fig-14')?.getBoundingClientRect().top ?? 0);
  assert.ok(offScreen > 800 * 2, `Fig. 14 is not off screen (${offScreen})`);
  const before = await label();
  await page.fill('#field-ns', '0.2');
  // The settle redraw, then the idle refresh of the figures out of view.
  await page.waitForFunction((b) => document.querySelector('#fig-14 canvas')?.getAttribute('aria-label') !== b, before, { timeout: 10000 });
  const changed = await label();
  assert.equal(await page.evaluate(() => window.scrollY), 0, 'the page did not scroll');
  // What it says is what the figure says once in view (drawn in full there).
  await page.locator('#fig-14').scrollIntoViewIfNeeded();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal(await label(), changed);
  assert.deepEqual(errors, []);
  await context.close();
});

test('p6. docked on the phone, each figure’s vertical axis label lies inside its canvas (Fig. 4’s was cut at the top)', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openReady('view=4', { viewport: PHONE, context: MOBILE, init: recordLayout });
  await waitDock(page);
  for (const id of ['4', '3', '5', '6', '7', '8', '9', '10a', '10b', '11', '12', '13a', '13b', '14']) {
    if (id !== '4') await page.selectOption('#dock-pick', id);
    await page.waitForFunction((id) => document.querySelector('#dock .figure')?.id === `fig-${id}`, id);
    // Drawn in full at the dock's size.
    await page.evaluate(async (id) => (await import('/www/figures.js')).drawFigure(id, false), id);
    const r = await page.evaluate((id) => /** @type {any} */ (window).__rotated[id], id);
    assert.ok(r, `Fig. ${id}: no vertical label drawn`);
    const [x0, y0, x1, y1] = r.box;
    const [w, h] = r.size;
    assert.ok(x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h, `Fig. ${id}: “${r.text}” at ${r.box.map((v) => v.toFixed(1))} outside the ${w}×${h} canvas`);
  }
  // Back in the list, the canvas has the list's shape again.
  await page.selectOption('#dock-pick', '');
  await page.waitForFunction(() => document.body.dataset.dock === 'off');
  const aspect = await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('#fig-14 canvas'));
    return { data: c.dataset.aspect ?? null, ratio: c.height / c.width };
  });
  assert.equal(aspect.data, null);
  assert.ok(Math.abs(aspect.ratio - 0.62) < 0.01, String(aspect.ratio));
  assert.deepEqual(errors, []);
  await context.close();
});

test('p7. the walkthrough’s drawer beside a docked figure: they do not overlap, and a focused control shows between them', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openReady('view=6&walk=3', { viewport: PHONE, context: MOBILE });
  await waitDock(page);
  await page.waitForFunction(() => document.body.dataset.walk === 'open');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const dock = await box(page, '#dock');
  const drawer = await box(page, '.walk-panel');
  assert.ok(dock.bottom <= drawer.top, `the drawer over the docked figure: dock ${dock.bottom}, drawer ${drawer.top}`);
  // Room left for the controls between them: at least a fifth of the screen.
  assert.ok(drawer.top - dock.bottom >= PHONE.height / 5, `${drawer.top - dock.bottom} px between the dock and the drawer`);
  // A control focused from the keyboard is scrolled to between them, not under either.
  for (const key of ['ns', 'fs', 'car_lb']) {
    await page.locator(`input[type=range][data-key="${key}"]`).focus();
    await page.waitForTimeout(400);
    const c = await box(page, `input[type=range][data-key="${key}"]`);
    assert.ok(c.top >= dock.bottom - 1 && c.bottom <= drawer.top + 1, `${key}'s slider at ${c.top}–${c.bottom}, between ${dock.bottom} and ${drawer.top}?`);
  }
  await page.screenshot({ path: docScreenshot('phone-walkthrough.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

/**
 * Waits until figure `id`, docked or in the list (`where`), is drawn in full at its shape as the
 * page itself draws it (no draw pending: its plot there, not dirty, the canvas's height over
 * width its data-aspect), and returns its recorded vertical label (recordLayout). The wait's
 * predicate is synchronous: Playwright's waitForFunction takes the promise an async one returns
 * as true and did not wait (p8 then read the label drawn in the list, 724×449 px, whenever the
 * dock's redraw came a frame late: under load).
 * @param {import('playwright-core').Page} page @param {string} id @param {string} [where] the dock or the list
 */
async function settledLabel(page, id, where = '#dock') {
  await page.evaluate(async () => {
    /** @type {any} */ (window).__figures = (await import('/www/figures.js')).figures;
  });
  await page.waitForFunction(({ id, where }) => {
    const w = /** @type {any} */ (window);
    const f = w.__figures.get(id);
    const c = /** @type {HTMLCanvasElement | null} */ (document.querySelector(`${where} #fig-${id} canvas`));
    const r = w.__rotated[id];
    return !!(f?.plot && !f.dirty && c && r && Math.abs(c.height / c.width - (+(c.dataset.aspect ?? 0) || 0.62)) < 0.01 && r.size[0] === c.width && r.size[1] === c.height);
  }, { id, where });
  return page.evaluate((id) => /** @type {any} */ (window).__rotated[id], id);
}

/** @param {{ box: number[], size: number[] }} r */
const labelInside = ({ box: [x0, y0, x1, y1], size: [w, h] }) => x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h;

test('p8. docked on the phone, each extended figure’s vertical axis label lies inside its canvas (the modes’, drawn after docking, was cut at both ends)', { timeout: 180000 }, async () => {
  const { context, page, errors } = await openReady('model=extended&view=modes', { viewport: PHONE, context: MOBILE, init: recordLayout });
  await waitDock(page);
  await page.waitForFunction(() => document.querySelector('#dock .figure')?.id === 'fig-modes');
  // The picker offers every figure shown: the extended car's.
  const ids = await page.evaluate(() => [...document.querySelectorAll('#dock-pick option')].map((o) => /** @type {HTMLOptionElement} */ (o).value).filter(Boolean));
  assert.ok(ids.includes('modes') && ids.includes('filters') && ids.includes('13b'), String(ids));
  for (const id of ['modes', ...ids.filter((/** @type {string} */ i) => i !== 'modes')]) {
    if (id !== 'modes') {
      await page.selectOption('#dock-pick', id);
      await page.waitForFunction((id) => document.querySelector('#dock .figure')?.id === `fig-${id}`, id);
    }
    // The modes as the page drew them on its own: the extended car's figures arrive with the
    // on-demand module, after the dock took the figure (the dock's shape then follows).
    const r = await settledLabel(page, id);
    assert.ok(labelInside(r), `Fig. ${id}: “${r.text}” at ${r.box.map((/** @type {number} */ v) => v.toFixed(1))} outside the ${r.size.join('×')} canvas`);
    if (id === 'modes') assert.match(r.text, /^normalised deflection, each mode 2\.5 above the last$/);
  }
  // Every draw in the dock as its task left it (the modes' first, before its label was known,
  // was drawn at 0.62 and refitted only in the next frame).
  const painted = await page.evaluate(() => /** @type {any} */ (window).__painted);
  assert.ok(painted.modes?.length, 'the modes drawn in the dock');
  for (const [id, list] of Object.entries(painted)) {
    for (const r of list) assert.ok(labelInside(r), `Fig. ${id}: a draw in the dock left “${r.text}” at ${r.box.map((/** @type {number} */ v) => v.toFixed(1))} outside the ${r.size.join('×')} canvas`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

/**
 * Each shown figure below the dock, scrolled into view and drawn as the page draws it: the
 * faults of its latest draw (layoutFaults), its vertical label's among them.
 * @param {import('playwright-core').Page} page @param {string[]} ids
 */
async function listFaults(page, ids) {
  const faults = [];
  for (const id of ids) {
    await page.locator(`#figure-list #fig-${id} canvas`).scrollIntoViewIfNeeded();
    const r = await settledLabel(page, id, '#figure-list');
    assert.ok(r, `Fig. ${id}: no vertical label drawn`);
    faults.push(...(await layoutFaults(page, id, { dots: id === 'modes' })));
  }
  return faults;
}

/** The figures shown in the list (not docked, not hidden), in order. @param {import('playwright-core').Page} page */
const shownInList = (page) => page.evaluate(() => [...document.querySelectorAll('#figure-list figure:not([hidden]) canvas')].map((c) => /** @type {HTMLElement} */ (c).dataset.figure ?? '').filter((id) => id && id !== 'front'));

test('p9. in the list below the dock at 390 px, each figure’s vertical axis label lies inside its canvas (Fig. 4’s was cut at the top), either model', { timeout: 240000 }, async () => {
  for (const hash of ['view=3', 'model=extended&view=3']) {
    const { context, page, errors } = await openReady(hash, { viewport: PHONE, context: MOBILE, init: recordLayout });
    await waitDock(page);
    if (hash.includes('extended')) await page.waitForFunction(() => document.body.dataset.extended === 'ready');
    const ids = await shownInList(page);
    assert.ok(ids.includes('4') && ids.includes('14') && !ids.includes('3'), `${hash}: ${ids}`);
    if (hash.includes('extended')) assert.ok(ids.includes('modes') && ids.includes('filters'), String(ids));
    assert.deepEqual(await listFaults(page, ids), [], hash);
    // Fig. 4's canvas is taller than the list's shape for its label.
    const aspect = await page.evaluate(() => Number(/** @type {HTMLElement} */ (document.querySelector('#fig-4 canvas')).dataset.aspect));
    assert.ok(aspect > 0.62, `${hash}: Fig. 4's shape ${aspect}`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('p9b. a PNG export on the phone has the shape of the figure on the page (Fig. 4 fitted to its label, not the list\'s 0.62)', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openReady('view=3', { viewport: PHONE, context: { ...MOBILE, acceptDownloads: true } });
  await waitDock(page);
  const aspect = await page.evaluate(() => Number(/** @type {HTMLElement} */ (document.querySelector('#fig-4 canvas')).dataset.aspect));
  assert.ok(aspect > 0.62, `Fig. 4's shape ${aspect}`);
  await page.locator('#fig-4').scrollIntoViewIfNeeded();
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.click('button[data-export=png][data-figure-id="4"]')]);
  const png = readFileSync(/** @type {string} */ (await d.path()));
  const [w, h] = [png.readUInt32BE(16), png.readUInt32BE(20)];
  assert.ok(Math.abs(h - w * aspect) <= 1, `${w} × ${h} against the page's shape ${aspect}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('p10. the dock picker names each figure by its title once drawn (it was filled before the plots came)', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openReady('model=extended&view=modes', { viewport: PHONE, context: MOBILE });
  await waitDock(page);
  await page.waitForFunction(() => document.body.dataset.extended === 'ready');
  await page.waitForFunction(() => [...document.querySelectorAll('#dock-pick option')].every((o) => !/** @type {HTMLOptionElement} */ (o).value || /: /.test(o.textContent ?? '')));
  const names = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#dock-pick option')].map((o) => [/** @type {HTMLOptionElement} */ (o).value, o.textContent])));
  assert.equal(names.modes, 'Fig. modes: Modes of the car');
  assert.equal(names['4'], 'Fig. 4: Peaks vs transformer frequency (sine input)');
  assert.equal(await page.inputValue('#dock-pick'), 'modes');
  assert.deepEqual(errors, []);
  await context.close();
});

test('p11. the legends fit their canvas and the modes’ covers no mode: docked and in the list at 390 px, at 1280×800 and in presentation mode', { timeout: 300000 }, async () => {
  // Docked on the phone: the modes (its first entry ran past the canvas, its box over mode
  // 4's transformer), then every figure of the list.
  const phone = await openReady('model=extended&view=modes', { viewport: PHONE, context: MOBILE, init: recordLayout });
  await waitDock(phone.page);
  await settledLabel(phone.page, 'modes');
  assert.deepEqual(await layoutFaults(phone.page, 'modes', { dots: true }), []);
  assert.deepEqual(await listFaults(phone.page, await shownInList(phone.page)), []);
  assert.deepEqual(phone.errors, []);
  await phone.context.close();
  for (const hash of ['model=extended&view=modes', 'model=extended&view=modes&present=on']) {
    const { context, page, errors } = await openReady(hash, { init: recordLayout });
    await page.waitForFunction(() => document.body.dataset.extended === 'ready');
    const faults = [];
    for (const id of await shownInList(page)) {
      await page.locator(`#fig-${id} canvas`).scrollIntoViewIfNeeded();
      await settledLabel(page, id, '#figure-list');
      faults.push(...(await layoutFaults(page, id, { dots: id === 'modes' })));
    }
    assert.deepEqual(faults, [], hash);
    assert.deepEqual(errors, []);
    await context.close();
  }
});
