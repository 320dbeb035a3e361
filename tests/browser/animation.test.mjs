// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: the car animated
// (issue 13). After a ride, the animation panel (www/animation.js, on demand) plays the ride's
// recorded frames at the display's frame rate: the time readout and the canvas change between
// two moments, pause stops both, the time slider (by keyboard and by value) moves the car; a mode
// of the car plays at its frequency; under prefers-reduced-motion nothing plays until asked;
// axe-core finds nothing with it open. The per-frame drawing cost (the core's frame and the
// canvas strokes, performance.now) is printed as a median, not asserted (the machine is shared).
//   node --test tests/browser/animation.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { OUT, axeViolations, base, openPage, waitReady, setup } from './helpers.mjs';
import { frameStats, playAndMeasure } from '../animation_frames.mjs';

setup();

const RIDE = 'input=random&track=fra4&ride=track&ride_s=20';

/** @param {import('playwright-core').Page} page */
const waitRide = (page) => page.waitForFunction(() => ['done', 'refused', 'cancelled'].includes(document.body.dataset.ride ?? ''), null, { timeout: 60000 });

/**
 * The animation panel mounted as ride.js mounts it with its panel (its one hook,
 * `import('./animation.js').then((m) => m.mountAnimation())`).
 * @param {import('playwright-core').Page} page
 */
const mount = (page) => page.evaluate(() => import('/www/animation.js').then((m) => m.mountAnimation()));

/** The module's state (t, playing, kind, duration_s, scale, speed). @param {import('playwright-core').Page} page */
const state = (page) => page.evaluate(() => import('/www/animation.js').then((m) => m.animationState()));

/** The canvas's pixels, as a data URL. @param {import('playwright-core').Page} page */
const pixels = (page) => page.evaluate(() => /** @type {HTMLCanvasElement} */ (document.querySelector('#animation-canvas')).toDataURL());

/** Ink (non-white pixels) of the canvas. @param {import('playwright-core').Page} page */
const ink = (page) => page.evaluate(() => {
  const c = /** @type {HTMLCanvasElement} */ (document.querySelector('#animation-canvas'));
  const px = new Uint32Array(/** @type {CanvasRenderingContext2D} */ (c.getContext('2d')).getImageData(0, 0, c.width, c.height).data.buffer);
  let n = 0;
  for (const v of px) if ((v & 255) < 235 || ((v >>> 8) & 255) < 235 || ((v >>> 16) & 255) < 235) n++;
  return n / px.length;
});

test('a1. a ride animated: it advances frames, pause stops it, the slider moves the car, its frame cost measured', { timeout: 180000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#${RIDE}`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done');
  const fetched = () => page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/www/animation.js')));
  // Fetched with the ride's panel (ride.js imports it there), not by the first load
  // (tests/unit/first-load.test.mjs counts what a visit loads).
  assert.equal(await fetched(), true, 'animation.js fetched with the ride panel');
  // The ride's result carries the recorded frames, compact.
  const frames = await page.evaluate(() => import('/www/ride.js').then((m) => {
    const a = m.lastRide()?.result.animation;
    return { type: a?.coordinates?.constructor.name, n: a?.dof_count, frames: a?.coordinates.length / a?.dof_count, frame_s: a?.frame_s };
  }));
  assert.equal(frames.type, 'Float32Array');
  assert.ok(frames.frame_s >= 1 / 60 - 1e-12, `at most 60 frames per simulated second: ${frames.frame_s}`);
  assert.ok(Math.abs(frames.frames - (Math.floor(20 / frames.frame_s + 1e-6) + 1)) <= 1, JSON.stringify(frames));
  await mount(page);
  await page.locator('#animation-canvas').waitFor({ state: 'visible' });
  let s = await state(page);
  assert.equal(s.kind, 'ride');
  assert.equal(s.playing, true, 'it plays (no reduced motion asked)');
  assert.ok(Math.abs(s.duration_s - 20) < 0.05, `${s.duration_s}`);
  assert.ok(await ink(page) > 0.03, 'the car is drawn');
  // Two moments apart: the readout and the pixels differ.
  const r1 = await page.locator('#animation-readout').textContent();
  const p1 = await pixels(page);
  await page.waitForTimeout(600);
  const r2 = await page.locator('#animation-readout').textContent();
  const p2 = await pixels(page);
  assert.notEqual(r1, r2, `the time readout advances: ${r1}`);
  assert.notEqual(p1, p2, 'the canvas changes');
  // Time-based: at 0.25× for ~1.5 s of wall time the ride's time moved about 0.37 s.
  const a = await state(page);
  const wall0 = Date.now();
  await page.waitForTimeout(1500);
  const b = await state(page);
  const advanced = b.t - a.t;
  const expected = 0.25 * (Date.now() - wall0) / 1000;
  assert.ok(advanced > 0.3 * expected && advanced < 1.5 * expected, `advanced ${advanced} s, expected about ${expected} s`);
  // Pause stops both.
  await page.locator('#animation-play').click();
  assert.equal(await page.locator('#animation-play').textContent(), 'Play');
  assert.equal(await page.locator('#animation-play').getAttribute('aria-pressed'), 'false');
  const r3 = await page.locator('#animation-readout').textContent();
  const p3 = await pixels(page);
  await page.waitForTimeout(500);
  assert.equal(await page.locator('#animation-readout').textContent(), r3);
  assert.equal(await pixels(page), p3);
  // The slider moves the car: by keyboard (End: the last frame) and by value.
  await page.locator('#animation-time').focus();
  await page.keyboard.press('End');
  s = await state(page);
  assert.ok(Math.abs(s.t - s.duration_s) < 1e-9, `End: ${s.t}`);
  const atEnd = await pixels(page);
  assert.notEqual(atEnd, p3, 'the car moved with the slider');
  assert.match(await page.locator('#animation-readout').textContent() ?? '', /^t = 20(\.0+)? s of 20/);
  await page.keyboard.press('Home');
  assert.equal((await state(page)).t, 0);
  await page.locator('#animation-time').fill('7.5');
  s = await state(page);
  assert.equal(s.t, 7.5);
  const at75 = await pixels(page);
  await page.locator('#animation-panel').screenshot({ path: join(OUT, 'animation-ride.png') });
  await page.locator('#animation-time').fill('7.5');
  assert.equal(await pixels(page), at75, 'the same time draws the same frame');
  // The text alternative says what is shown: time, speed and scale.
  const desc = await page.locator('#animation-desc').textContent() ?? '';
  assert.match(desc, /Time 7\.5 s of 20/);
  assert.match(desc, /0\.25× speed, paused/);
  assert.match(desc, new RegExp(`displacements × ${s.scale}`));
  // The exaggeration: another scale, another picture; a bad one refused, naming the range.
  await page.locator('#animation-scale').fill(String(2 * s.scale));
  await page.locator('#animation-scale').dispatchEvent('change');
  assert.notEqual(await pixels(page), at75);
  await page.locator('#animation-scale').fill('-3');
  await page.locator('#animation-scale').dispatchEvent('change');
  assert.match(await page.locator('#animation-panel .field-error').textContent() ?? '', /0 < value ≤ 10000, got -3/);
  assert.equal((await state(page)).scale, 2 * s.scale, 'the refused value changed nothing');
  // The per-frame cost while playing at 1× (measured as ./build.sh bench measures it).
  const costs = await playAndMeasure(page);
  assert.ok(costs.length >= 60, `frames drawn: ${costs.length}`);
  const f = frameStats(costs);
  console.log(`# animation frame (core frame + canvas): median ${f.median_ms.toFixed(3)} ms, p90 ${f.p90_ms.toFixed(3)} ms over ${f.frames} frames`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a2. a mode of the car plays at its frequency; reduced motion does not autoplay; a new ride replaces it; axe finds nothing', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage({ context: { reducedMotion: 'reduce' } });
  await page.goto(`${base}#input=random&track=fra4&model=extended&nb=0.02&axle_spacing_ft=8.5&bogie_lb=6000&delay=on&speed=110`);
  await waitReady(page);
  await page.locator('#open-ride').click();
  await page.locator('#ride-panel').waitFor({ state: 'visible' });
  await mount(page);
  await page.locator('#animation-canvas').waitFor({ state: 'visible' });
  // No ride yet: the modes, the first one shown, not playing (reduced motion).
  const options = await page.locator('#animation-source option').allTextContents();
  assert.ok(options.length >= 4 && options.every((o) => o.startsWith('mode ')), JSON.stringify(options));
  let s = await state(page);
  assert.equal(s.kind, 'mode');
  assert.equal(s.playing, false, 'reduced motion: no autoplay');
  const still = await pixels(page);
  await page.waitForTimeout(400);
  assert.equal(await pixels(page), still);
  // A bending mode: the text names it and its decay per cycle; played, it moves and loops.
  const bending = options.findIndex((o) => o.includes('bending'));
  assert.ok(bending >= 0, JSON.stringify(options));
  await page.locator('#animation-source').selectOption(`mode-${bending}`);
  s = await state(page);
  assert.equal(s.playing, false);
  await page.locator('#animation-panel').screenshot({ path: join(OUT, 'animation-mode.png') });
  assert.match(await page.locator('#animation-desc').textContent() ?? '', /body bending.*damped frequency [0-9.]+ Hz, drawn without its decay \(it loses [0-9.]+ % of its amplitude per cycle\)/);
  await page.locator('#animation-play').click();
  const p1 = await pixels(page);
  const t1 = (await state(page)).t;
  await page.waitForTimeout(300);
  assert.notEqual(await pixels(page), p1, 'the mode moves');
  s = await state(page);
  assert.ok(s.t !== t1 && s.t >= 0 && s.t <= s.duration_s, `within its loop: ${s.t} of ${s.duration_s}`);
  // The loop is one damped period of the mode picked (the core's list, as the page shows it).
  const entry = await page.evaluate(async (i) => {
    const [page_, extra_] = ['/railcar.js', '/railcar_extra.js'];
    const [rc, extra] = await Promise.all([import(page_), import(extra_)]);
    const st = Object.assign(rc.state_defaults(), { model: 'extended', nb: 0.02, axle_spacing_ft: 8.5, bogie_lb: 6000, delay: 'on', speed: 110 });
    return extra.animation_modes(st)[i];
  }, bending);
  assert.ok(Math.abs(s.duration_s - 1 / entry.damped_f_hz) < 1e-9, `${s.duration_s} vs ${1 / entry.damped_f_hz}`);
  assert.equal(options[bending], entry.label);
  await page.locator('#animation-play').click();
  // A ride of this car (the delays on): it replaces the mode shown, paused (reduced motion), each
  // wheel on the profile at its own position.
  await page.locator('#field-ride_s').fill('5');
  await page.locator('#field-ride_s').dispatchEvent('change');
  await page.locator('#run-ride').click();
  await waitRide(page);
  await page.waitForFunction(() => import('/www/animation.js').then((m) => m.animationState().kind === 'ride'));
  s = await state(page);
  assert.equal(s.playing, false);
  assert.ok(Math.abs(s.duration_s - 5) < 0.05, `${s.duration_s}`);
  await page.locator('#animation-time').fill('2.5');
  assert.match(await page.locator('#animation-desc').textContent() ?? '', /Each axle sits on the track profile at its own position/);
  await page.locator('#animation-panel').screenshot({ path: join(OUT, 'animation-extended-ride.png') });
  const v = await axeViolations(page);
  assert.deepEqual(v, [], JSON.stringify(v, null, 1));
  assert.deepEqual(errors, []);
  await context.close();
});
