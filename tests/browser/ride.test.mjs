// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: the ride in the time
// domain (issue 13). A ride run in the worker reports its progress, draws its three figures and
// fills the comfort table with the binding's own numbers; a long ride cancelled leaves the page
// responsive, says so and keeps the previous result; a link with the ride's keys reopens the
// panel and runs the same ride (the same numbers); a defect ride has no spectrum to compare
// with and a bad value is refused next to its field; axe-core finds nothing with it open; a
// shown ride is marked out of date when the car or the track changes; a ride over the imported
// measured profile; the figures' readout and the CSV/SVG exports carrying the parameters; the
// standalone file runs a ride.
//   node --test tests/browser/ride.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { DIST, SETTLE_WAIT_MS, axeViolations, base, csvBody, openPage, waitReady, hashParams, profileCsv, setup } from './helpers.mjs';

setup();

const TRACK = 'input=random&track=fra4';
const RIDE_CANVASES = ['history', 'rms', 'psd'];

/** @param {import('playwright-core').Page} page @param {string[]} states @param {number} [timeout] */
const waitRide = (page, states = ['done', 'refused', 'cancelled'], timeout = 60000) =>
  page.waitForFunction((s) => s.includes(document.body.dataset.ride ?? ''), states, { timeout });

/** Ink (non-white pixels) of each ride canvas. @param {import('playwright-core').Page} page */
const rideInk = (page) => page.evaluate((kinds) => Object.fromEntries(kinds.map((k) => {
  const c = /** @type {HTMLCanvasElement | null} */ (document.querySelector(`#ride-${k}-canvas`));
  if (!c || c.hidden || c.width === 0) return [k, 0];
  const px = new Uint32Array(c.getContext('2d').getImageData(0, 0, c.width, c.height).data.buffer);
  let ink = 0;
  for (const v of px) if ((v & 255) < 235 || ((v >>> 8) & 255) < 235 || ((v >>> 16) & 255) < 235) ink++;
  return [k, ink / px.length];
})), RIDE_CANVASES);

/** The comfort table: per row its location and each cell's exact value. @param {import('playwright-core').Page} page */
const tableValues = (page) => page.evaluate(() => [...document.querySelectorAll('#ride-table tbody tr')].map((r) => ({
  point: r.getAttribute('data-point'),
  values: [...r.querySelectorAll('td')].map((td) => td.getAttribute('data-value')),
})));

/**
 * The binding's own ride for a state patch (the defaults plus `patch`), run on the page's thread
 * with the module the page loaded. @param {import('playwright-core').Page} page @param {Record<string, any>} patch @param {any} ride
 */
const bindingRide = (page, patch, ride) => page.evaluate(async ({ patch, ride }) => {
  // The page's module and the on-demand one, the instances the page loaded.
  const [page_, extra_] = ['/railcar.js', '/railcar_extra.js'];
  const rc = await import(page_);
  const extra = await import(extra_);
  const s = Object.assign(rc.state_defaults(), patch);
  const r = extra.simulate_ride(s, ride, 500);
  return r.points.map((/** @type {any} */ p) => ({ point: p.name, values: [p.comfort.a_w_m_s2, p.comfort.mtvv_m_s2, p.comfort.vdv_m_s1_75, p.comfort.crest_factor, p.comfort.cc_z_p95_m_s2, p.comfort.n_mv_z, p.comfort.rms_g, p.frequency_rms_g] }));
}, { patch, ride });

test('r1. a ride runs in the worker with progress, draws its figures and its table holds the binding’s numbers', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#${TRACK}`);
  await waitReady(page);
  // The module is fetched on first use.
  const before = await page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/www/ride.js')));
  assert.equal(before, false, 'ride.js is not part of the first load');
  await page.locator('#open-ride').click();
  await page.locator('#ride-panel').waitFor({ state: 'visible' });
  await page.locator('#field-ride_s').fill('40');
  await page.locator('#field-ride_s').dispatchEvent('change');
  await page.locator('#field-ride_seed').fill('3');
  await page.locator('#field-ride_seed').dispatchEvent('change');
  // Every value the progress bar takes while the ride runs.
  await page.evaluate(() => {
    const w = /** @type {any} */ (window);
    w.__rideProgress = [];
    new MutationObserver(() => w.__rideProgress.push(Number(document.body.dataset.rideProgress))).observe(document.body, { attributes: true, attributeFilter: ['data-ride-progress'] });
  });
  await page.locator('#run-ride').click();
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done', await page.locator('#ride-status').textContent() ?? '');
  const progress = /** @type {number[]} */ (await page.evaluate(() => /** @type {any} */ (window).__rideProgress));
  assert.ok(progress.length >= 3, `progress reported: ${progress}`);
  assert.ok(progress.every((v, i) => i === 0 || v >= progress[i - 1]), `progress rises: ${progress}`);
  assert.equal(progress.at(-1), 1);
  // Three figures drawn, each with ink (axes, curves, text).
  const ink = await rideInk(page);
  for (const k of RIDE_CANVASES) assert.ok(ink[k] > 0.01, `ride ${k}: ink ${ink[k]}`);
  for (const k of RIDE_CANVASES) {
    const d = (await page.locator(`#ride-${k}-desc`).textContent()) ?? '';
    assert.ok(d.startsWith('What to look for:'), `${k}: ${d}`);
  }
  assert.match(await page.locator('#ride-rms-desc').textContent() ?? '', /a_ZP95 = [0-9.]+ m\/s²/);
  assert.match(await page.locator('#ride-note').textContent() ?? '', /lateral and longitudinal terms need a model/);
  // The table's numbers are the binding's, exactly.
  const want = await bindingRide(page, { input: 'random', track: 'fra4' }, { source: 'track', seed: 3, duration_s: 40 });
  const got = await tableValues(page);
  assert.equal(got.length, 4);
  for (const [i, row] of got.entries()) {
    assert.equal(row.point, want[i].point);
    assert.deepEqual(row.values.map((v) => (v === null ? null : Number(v))), want[i].values, row.point ?? '');
  }
  // The link carries the ride's keys.
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const h = await hashParams(page);
  assert.equal(h.ride, 'track');
  assert.equal(h.ride_s, '40');
  assert.equal(h.ride_seed, '3');
  // Another location's figures.
  const before2 = await page.evaluate(() => /** @type {HTMLCanvasElement} */ (document.querySelector('#ride-history-canvas')).toDataURL());
  await page.locator('#ride-location').selectOption('3');
  await page.waitForFunction((b) => /** @type {HTMLCanvasElement} */ (document.querySelector('#ride-history-canvas')).toDataURL() !== b, before2);
  assert.match(await page.locator('#ride-history-desc').textContent() ?? '', /transformer/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('r2. a long ride cancelled: the page stays responsive, says cancelled and keeps the previous result', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#${TRACK}&ride=track&ride_s=20`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done');
  const previous = await tableValues(page);
  // An hour at a 2-ms step: 1.8 million samples.
  await page.locator('#field-ride_s').fill('3600');
  await page.locator('#field-ride_s').dispatchEvent('change');
  await page.locator('#field-ride_dt').fill('0.002');
  await page.locator('#field-ride_dt').dispatchEvent('change');
  await page.evaluate(() => { delete document.body.dataset.rideProgress; });
  await page.locator('#run-ride').click();
  await page.waitForFunction(() => Number(document.body.dataset.rideProgress) > 0, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'running');
  // The page answers while the worker runs: a control responds at once.
  const t0 = Date.now();
  await page.locator('#units').selectOption('si');
  await page.waitForFunction(() => document.querySelector('label[for="field-defect_ft"]')?.textContent?.includes('(m)'));
  assert.ok(Date.now() - t0 < 5000, `the page answered in ${Date.now() - t0} ms`);
  await page.locator('#cancel-ride').click();
  await waitRide(page, ['cancelled']);
  assert.match(await page.locator('#ride-status').textContent() ?? '', /cancelled; the previous result is kept/);
  // The previous ride's indices (the rms columns are now in SI units).
  const kept = await tableValues(page);
  assert.deepEqual(kept.map((r) => r.values.slice(0, 6)), previous.map((r) => r.values.slice(0, 6)));
  assert.equal(await page.locator('#cancel-ride').isHidden(), true);
  assert.equal(await page.locator('#run-ride').isDisabled(), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('r3. a link with the ride’s keys reopens the panel and runs the same ride', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  const link = `${TRACK}&ride=track&ride_seed=7&ride_s=25`;
  await page.goto(`${base}#${link}`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done');
  assert.equal(await page.locator('#ride-panel').isVisible(), true);
  assert.equal(await page.locator('#field-ride_seed').inputValue(), '7');
  assert.equal(await page.locator('#field-ride_s').inputValue(), '25');
  const first = await tableValues(page);
  const want = await bindingRide(page, { input: 'random', track: 'fra4' }, { source: 'track', seed: 7, duration_s: 25 });
  assert.deepEqual(first.map((r) => r.values.map((v) => (v === null ? null : Number(v)))), want.map((w) => w.values));
  // A second visit of the same link: the same numbers.
  const again = await context.newPage();
  await again.goto(`${base}#${link}`);
  await waitReady(again);
  await waitRide(again);
  assert.deepEqual(await tableValues(again), first);
  assert.deepEqual(errors, []);
  await context.close();
});

test('r4. a defect ride: no spectrum to compare with; a bad value refused next to its field; axe finds nothing', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#ride=defect&defect=dip&defect_ft=20&defect_in=0.5&speed=80`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done', await page.locator('#ride-status').textContent() ?? '');
  assert.match(await page.locator('#ride-psd-desc').textContent() ?? '', /no spectrum to compare with/);
  assert.equal(await page.locator('#ride-psd-canvas').isHidden(), true);
  const ink = await rideInk(page);
  assert.ok(ink.history > 0.01 && ink.rms > 0.01, JSON.stringify(ink));
  // The frequency-domain rms column is empty (—) for a defect.
  const rows = await tableValues(page);
  assert.ok(rows.every((r) => r.values.at(-1) === null), JSON.stringify(rows));
  // The defect's depth in the page's units; 30 in is refused with the core's range.
  await page.locator('#field-defect_in').fill('30');
  await page.locator('#field-defect_in').dispatchEvent('change');
  assert.match(await page.locator('.field[data-key="defect_in"] .field-error').textContent() ?? '',
    /defect_in: defect depth \(in; negative: a bump\) must be a number with -24 ≤ value ≤ 24, got 30/);
  await page.waitForTimeout(SETTLE_WAIT_MS);
  // The refused value changed nothing: the depth is still the default 0.5 in (not in the link).
  const h = await hashParams(page);
  assert.equal(h.ride, 'defect');
  assert.equal(h.defect_in, undefined);
  assert.equal(await page.locator('#field-defect_in').inputValue(), '30');
  const v = await axeViolations(page, { detail: true });
  assert.deepEqual(v, [], JSON.stringify(v, null, 1));
  assert.deepEqual(errors, []);
  await context.close();
});

test('r5. a shown ride is marked out of date when the car or the track changes, until it is run again', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#${TRACK}&ride=track&ride_s=10`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done');
  assert.equal(await page.locator('#ride-stale').isHidden(), true);
  assert.equal(await page.evaluate(() => document.querySelector('#ride-panel')?.getAttribute('data-stale')), 'false');
  // The units and the figures' band do not change the ride: not stale.
  await page.locator('#units').selectOption('si');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal(await page.locator('#ride-stale').isHidden(), true);
  // The car changes (n_s): stale, visibly and in words.
  await page.fill('input[name=ns]', '0.2');
  await page.waitForFunction(() => document.querySelector('#ride-panel')?.getAttribute('data-stale') === 'true');
  const why = (await page.locator('#ride-stale').textContent()) ?? '';
  assert.match(why, /^Out of date: .*changed since this ride ran/);
  const faded = await page.evaluate(() => Number(getComputedStyle(/** @type {HTMLElement} */ (document.querySelector('#ride-history-canvas'))).opacity));
  assert.ok(faded < 1, `faded: ${faded}`);
  // Back to the ride's car: no longer stale; the track changes: stale again.
  await page.fill('input[name=ns]', '0.085');
  await page.waitForFunction(() => document.querySelector('#ride-panel')?.getAttribute('data-stale') === 'false');
  await page.locator('#track').selectOption('fra5');
  await page.waitForFunction(() => document.querySelector('#ride-panel')?.getAttribute('data-stale') === 'true');
  assert.match((await page.locator('#ride-stale').textContent()) ?? '', /track/i);
  // Run again: current.
  await page.locator('#run-ride').click();
  await page.waitForFunction(() => document.body.dataset.ride === 'running' || document.querySelector('#ride-panel')?.getAttribute('data-stale') === 'false');
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.querySelector('#ride-panel')?.getAttribute('data-stale')), 'false');
  assert.equal(await page.locator('#ride-stale').isHidden(), true);
  assert.equal(await page.evaluate(() => getComputedStyle(/** @type {HTMLElement} */ (document.querySelector('#ride-history-canvas'))).opacity), '1');
  assert.deepEqual(errors, []);
  await context.close();
});

test('r6. a ride over the imported measured profile: run to its end, no spectrum to compare with; marked stale on a new import', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}`);
  await waitReady(page);
  await page.selectOption('#profile-distance-unit', 'm');
  await page.selectOption('#profile-elevation-unit', 'mm');
  await page.setInputFiles('#profile-file', { name: 'measured.csv', mimeType: 'text/csv', buffer: Buffer.from(profileCsv()) });
  await page.waitForFunction(() => /measured\.csv: 4096 points/.test(document.querySelector('#profile-status')?.textContent ?? ''), null, { timeout: 60000 });
  assert.equal(await page.locator('#track').inputValue(), 'measured');
  await page.locator('#open-ride').click();
  await page.locator('#ride-panel').waitFor({ state: 'visible' });
  assert.match(await page.locator('#field-ride option[value="track"]').textContent() ?? '', /imported measured profile itself \(measured\.csv\)/);
  assert.equal(await page.locator('#field-ride_seed').isHidden(), true);
  await page.locator('#run-ride').click();
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done', await page.locator('#ride-status').textContent() ?? '');
  const status = (await page.locator('#ride-status').textContent()) ?? '';
  const seconds = Number(/\(([0-9.]+) s of ride\)/.exec(status)?.[1]);
  assert.match(await page.locator('#ride-psd-desc').textContent() ?? '', /no spectrum to compare with/);
  const rows = await tableValues(page);
  assert.ok(rows.length === 4 && rows.every((r) => r.values.at(-1) === null && Number(r.values[0]) > 0), JSON.stringify(rows));
  // The binding's own ride over the same file: the same numbers.
  const want = await page.evaluate(async (csv) => {
    const [page_, extra_] = ['/railcar.js', '/railcar_extra.js'];
    const rc = await import(page_);
    const extra = await import(extra_);
    const s = Object.assign(rc.state_defaults(), { track: 'measured', input: 'random' });
    const r = extra.simulate_ride(s, { source: 'measured' }, 500, undefined, new TextEncoder().encode(csv), { import: { distance_unit: 'm', elevation_unit: 'mm' } });
    return { aw: r.points.map((/** @type {any} */ p) => p.comfort.a_w_m_s2), duration: r.duration_s };
  }, profileCsv());
  assert.deepEqual(rows.map((r) => Number(r.values[0])), want.aw);
  // The whole profile: 4096 samples every 0.25 m = 1023.75 m at 110 mph (49.17 m/s) is 20.8 s,
  // less the time the car's axle span takes to get onto it.
  assert.ok(Math.abs(seconds - want.duration) < 1e-3 * want.duration && seconds > 19 && seconds <= 20.85, `${status} vs ${want.duration}`);
  // Another profile imported: the shown ride is out of date.
  await page.setInputFiles('#profile-file', { name: 'other.csv', mimeType: 'text/csv', buffer: Buffer.from(profileCsv({ seed: 9 })) });
  await page.waitForFunction(() => /other\.csv: 4096 points/.test(document.querySelector('#profile-status')?.textContent ?? ''), null, { timeout: 60000 });
  await page.waitForFunction(() => document.querySelector('#ride-panel')?.getAttribute('data-stale') === 'true');
  assert.match((await page.locator('#ride-stale').textContent()) ?? '', /measured profile/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('r7. the ride figures read out the point under the pointer and by keyboard; CSV and SVG carry the parameters', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage({ context: { acceptDownloads: true } });
  await page.goto(`${base}#${TRACK}&ride=track&ride_s=12&ride_seed=5&ns=0.15`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done');
  // A pointer over the PSD's plot area: the nearest point in words, marked.
  await page.locator('#ride-psd-canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#ride-psd-canvas').boundingBox();
  assert.ok(box);
  // Down a vertical line at 40 % of the width until the pointer comes near a curve.
  let text = '';
  for (let y = 0.1; y < 0.95 && text === ''; y += 0.02) {
    await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * y);
    text = ((await page.locator('#ride-psd-readout').textContent()) ?? '').trim();
  }
  assert.match(text, /^.+: .*Hz.* [-−0-9.e]+, [-−0-9.e]+ \(/, text);
  assert.equal(await page.locator('#ride-psd .marker').isHidden(), false);
  // The keyboard: Home reads out the first point of the history.
  await page.locator('#ride-history-canvas').focus();
  await page.keyboard.press('Home');
  const first = (await page.locator('#ride-history-readout').textContent()) ?? '';
  assert.match(first, /^.+: .+ [-−0-9.e]+, [-−0-9.e]+ \(/, first);
  // CSV: the state's parameters and the ride's line as `#` lines, then the series.
  const get = async (/** @type {string} */ kind, /** @type {string} */ label) => {
    const [dl] = await Promise.all([
      page.waitForEvent('download', { timeout: 10000 }),
      page.locator(`#ride-${kind} button`, { hasText: label }).click(),
    ]);
    return { name: dl.suggestedFilename(), body: readFileSync(await dl.path(), 'utf8') };
  };
  const csv = await get('psd', 'CSV data');
  assert.equal(csv.name, 'railcar-ride-psd.csv');
  const { notes, body } = csvBody(csv.body);
  assert.ok(notes.some((l) => /^# Car: .*n_s = 0\.15$/.test(l)), notes.join('\n'));
  assert.ok(notes.some((l) => /^# Ride over a synthetic profile of the track fra4 \(seed 5\) at 110 mph: \d+ samples every 0\.005 s \(12 s\)/.test(l)), notes.join('\n'));
  const lines = body.trim().split(/\r?\n/);
  assert.match(lines[0], /^"frequency/i);
  assert.ok(lines.length > 20, `${lines.length} lines`);
  const svg = await get('history', 'SVG');
  assert.match(svg.body, /Ride over a synthetic profile of the track fra4 \(seed 5\)/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('r8. the standalone dist/railcar.html runs a ride from file://', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  const requests = /** @type {string[]} */ ([]);
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(`${pathToFileURL(join(DIST, 'railcar.html')).href}#${TRACK}&ride=track&ride_s=8`);
  await waitReady(page);
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done', await page.locator('#ride-status').textContent() ?? '');
  const ink = await rideInk(page);
  for (const k of RIDE_CANVASES) assert.ok(ink[k] > 0.01, `ride ${k}: ink ${ink[k]}`);
  assert.equal((await tableValues(page)).length, 4);
  const others = requests.filter((u) => !u.endsWith('/railcar.html') && !u.startsWith('data:') && !u.startsWith('blob:'));
  assert.deepEqual(others, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('r9. a link’s ride value out of range: refused next to its field by the on-demand module, the default used, nothing run until asked', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  // The page's module reads the ride's numbers without their ranges (its first load); the
  // ride's module checks them in full when the panel opens.
  await page.goto(`${base}#ride=defect&defect=dip&defect_ft=-3&defect_in=0.25&speed=80`);
  await waitReady(page);
  await page.waitForFunction(() => /refused/.test(document.querySelector('#ride-status')?.textContent ?? ''), null, { timeout: 30000 });
  assert.match(await page.locator('.field[data-key="defect_ft"] .field-error').textContent() ?? '',
    /defect_ft: defect length \(ft\) must be a number with 0 < value ≤ 1000, got -3 \(the link's value; the default is used\)/);
  assert.notEqual(await page.evaluate(() => document.body.dataset.ride), 'done');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const h = await hashParams(page);
  // The refused length is gone from the link (the default 20 ft); the rest kept.
  assert.equal(h.defect_ft, undefined);
  assert.equal(h.defect_in, '0.25');
  assert.equal(await page.locator('#field-defect_ft').inputValue(), '20');
  await page.locator('#run-ride').click();
  await waitRide(page);
  assert.equal(await page.evaluate(() => document.body.dataset.ride), 'done', await page.locator('#ride-status').textContent() ?? '');
  assert.deepEqual(errors, []);
  await context.close();
});
