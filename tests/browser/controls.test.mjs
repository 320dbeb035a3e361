// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: The controls: a moved control redraws and updates the hash; a bad value; units; the track library.
//   node --test tests/browser/controls.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { OUT, FIGURE_IDS, KG_PER_LB, M_PER_FT, PAPER, SETTLE_WAIT_MS, canvasStats, assertDrawn, hashParams, fieldValue, alertsText, near, setup, openReady } from './helpers.mjs';

setup();

test('2. moving a control redraws the figure and updates the hash without new history', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openReady();
  await page.waitForTimeout(300);
  const before3 = (await canvasStats(page, ['3']))['3'];
  const historyBefore = await page.evaluate(() => history.length);
  const logBefore = await page.evaluate(async () => (await import('/www/app.js')).metricsLog.length);

  await page.fill('input[name=ns]', '0.2'); // dispatches 'input'
  // The draft redraw comes in the next frame: the pixels change well before the settle. (Polled
  // here, not by waitForFunction: its predicate must be synchronous, and the log is reached
  // through an import.)
  const logged = () => page.evaluate(async () => (await import('/www/app.js')).metricsLog.length);
  for (const t0 = Date.now(); (await logged()) <= logBefore && Date.now() - t0 < 2000;) await page.waitForTimeout(20);
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const after3 = (await canvasStats(page, ['3']))['3'];
  assert.notEqual(after3.hash, before3.hash, 'Fig. 3 pixels did not change after n_s = 0.2');
  assertDrawn({ 3: after3 }, ['3']);
  const h = await hashParams(page);
  assert.equal(h.ns, '0.2', `hash is ${JSON.stringify(h)}`);
  assert.deepEqual(Object.keys(h), ['ns'], 'only the changed key is in the hash');
  assert.equal(await page.evaluate(() => history.length), historyBefore, 'history grew');
  // The slider followed the number field.
  near(await page.locator('input[type=range][data-key=ns]').inputValue(), 0.2, 1e-9, 'n_s slider');
  // The page logged the input → draft-redraw time for the benchmark.
  const log = await page.evaluate(async () => (await import('/www/app.js')).metricsLog);
  assert.ok(log.length > logBefore, 'metricsLog did not grow after an input event');
  assert.ok(log.every((x) => Number.isFinite(x) && x >= 0), `metricsLog: ${log}`);

  // The slider, too: f_g via the range input.
  const beforeSlider = (await canvasStats(page, ['3']))['3'].hash;
  await page.locator('input[type=range][data-key=fg]').fill('5.2');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.notEqual((await canvasStats(page, ['3']))['3'].hash, beforeSlider, 'Fig. 3 unchanged after the f_g slider moved');
  assert.equal(await fieldValue(page, 'fg'), '5.2');
  const h2 = await hashParams(page);
  assert.equal(h2.fg, '5.2');
  assert.equal(h2.ns, '0.2');
  assert.equal(await page.evaluate(() => history.length), historyBefore, 'history grew');
  assert.deepEqual(errors, []);
  await context.close();
});

test('5. a typed bad value shows a field error and changes nothing', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openReady('ns=0.1');
  await page.waitForTimeout(400);
  // The figures out of view are drawn in full once the page is idle (their text alternatives
  // follow the state): compared after that, so that only the bad value could change them.
  await page.waitForFunction(() => document.body.dataset.offscreen === 'done');
  const before = await canvasStats(page);
  const hashBefore = await page.evaluate(() => location.hash);
  await page.fill('input[name=fg]', '-3');
  const err = page.locator('.field[data-key=fg] .field-error[role=alert]');
  await err.filter({ hasText: /\S/ }).waitFor({ timeout: 2000 });
  const msg = (await err.textContent()).trim();
  // Names the field and its allowed range (the core says "0 < value ≤ 1000").
  assert.match(msg, /f_g|fg/, msg);
  assert.match(msg, /\d+(\.\d+)?\s*<\s*value\s*≤\s*\d+/, `no range in: ${msg}`);
  assert.equal(await page.getAttribute('input[name=fg]', 'aria-invalid'), 'true');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const afterStats = await canvasStats(page);
  for (const id of FIGURE_IDS) {
    if (before[id].width === afterStats[id].width) assert.equal(afterStats[id].hash, before[id].hash, `Fig. ${id} changed`);
  }
  assert.equal(await page.evaluate(() => location.hash), hashBefore, 'hash changed');
  // The slider stays at the last good value; other fields show no error.
  near(await page.locator('input[type=range][data-key=fg]').inputValue(), PAPER.fg, 1e-9, 'f_g slider');
  assert.deepEqual((await alertsText(page)).fieldErrors, [msg]);
  // A good value clears it.
  await page.fill('input[name=fg]', '4.5');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal((await err.textContent()).trim(), '');
  assert.equal(await page.getAttribute('input[name=fg]', 'aria-invalid'), 'false');
  assert.equal((await hashParams(page)).fg, '4.5');
  assert.deepEqual(errors, []);
  await context.close();
});

test('8. switching units converts the fields, labels and figures, and back', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openReady();
  const units = () => page.$$eval('#parameter-fields .unit', (s) => s.map((x) => x.textContent));
  // The y unit of Fig. 3 as its keyboard readout tells it (Home on the focused canvas).
  const fig3Readout = async () => {
    await page.focus('canvas[data-figure="3"]');
    await page.keyboard.press('End');
    await page.keyboard.press('Home');
    return page.locator('#fig-3 .readout').textContent();
  };
  const usUnits = await units();
  assert.deepEqual(usUnits.slice(0, 4), ['(lb)', '(lb)', '(ft)', '(ft)']);
  const usReadout = await fig3Readout();
  assert.match(usReadout, /per ft/, usReadout);
  const us3 = (await canvasStats(page, ['3']))['3'].hash;
  assert.match(await page.locator('#summary').textContent(), /g per ft/);

  await page.selectOption('#units', 'si');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  // In the digits of the paper's values (at least 3), not the conversion's: 69671.788 kg is
  // shown 69670 (153600 has 4), 25.908 m 25.9 (85 has 2).
  assert.equal(await fieldValue(page, 'car_lb'), '69670', 'car weight (kg)');
  near(await fieldValue(page, 'car_lb'), PAPER.car_lb * KG_PER_LB, 2, 'car weight (kg)');
  assert.equal(await fieldValue(page, 'tr_lb'), '5900', 'transformer weight (kg)');
  assert.equal(await fieldValue(page, 'length_ft'), '25.9', 'length (m)');
  assert.equal(await fieldValue(page, 'truck_ft'), '3.81', 'suspension point (m)');
  near(await fieldValue(page, 'truck_ft'), PAPER.truck_ft * M_PER_FT, 0.005, 'suspension point (m)');
  near(await fieldValue(page, 'fg'), PAPER.fg, 1e-12, 'f_g (Hz either way)');
  assert.deepEqual((await units()).slice(0, 4), ['(kg)', '(kg)', '(m)', '(m)']);
  const siReadout = await fig3Readout();
  assert.match(siReadout, /per m\b/, siReadout);
  assert.notEqual(siReadout, usReadout);
  assert.match(await page.locator('#summary').textContent(), /g per m\b/);
  assert.notEqual((await canvasStats(page, ['3']))['3'].hash, us3, 'Fig. 3 was not redrawn in SI');
  assert.equal((await hashParams(page)).units, 'si');
  // The link keeps the paper's US values: change the SI car weight, read the hash in lb.
  await page.fill('input[name=car_lb]', '70000');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  near((await hashParams(page)).car_lb, 70000 / KG_PER_LB, 1e-3, 'car_lb in the link (lb)');
  await page.screenshot({ path: join(OUT, 'units-si.png') });

  await page.selectOption('#units', 'us');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  near(await fieldValue(page, 'car_lb'), 70000 / KG_PER_LB, 0.01, 'car weight back in lb'); // shown to 8 digits
  near(await fieldValue(page, 'length_ft'), PAPER.length_ft, 1e-9, 'length back in ft');
  assert.deepEqual(await units(), usUnits);
  assert.equal(await fig3Readout(), usReadout);
  const h = await hashParams(page);
  assert.ok(!('units' in h), `units still in the hash: ${JSON.stringify(h)}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('12. track library and speed: FRA class and speed change Fig. 12 and the rms, in mph and km/h', { timeout: 40000 }, async () => {
  const { context, page, errors } = await openReady('input=random&track=fra4&speed=110&view=12');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const rms = async () => Number(/car end [^;]*rms ([\d.]+) g/.exec(await page.locator('#summary').textContent())[1]);
  const at110 = await rms();
  // FRA class 4 at 110 mph on the paper's car: the CLI's value (railcar metrics --track fra4).
  near(at110, 0.1397, 0.0005, 'end rms, FRA 4 at 110 mph');
  const f12 = (await canvasStats(page, ['12']))['12'].hash;
  await page.fill('#field-speed', '160');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.notEqual(await rms(), at110, 'rms did not change with the speed');
  assert.notEqual((await canvasStats(page, ['12']))['12'].hash, f12, 'Fig. 12 did not mark the new speed');
  assert.equal((await hashParams(page)).speed, '160');
  await page.selectOption('#track', 'fra6');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.ok((await rms()) < at110, 'class 6 track is smoother than class 4');
  await page.selectOption('#units', 'si');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  // 257.49504 km/h in the two digits of 160 mph (at least 3).
  assert.equal(await page.locator('#field-speed').inputValue(), '257', 'speed in km/h');
  assert.match(await page.locator('label[for=field-speed]').textContent(), /km\/h/);
  await page.fill('#field-speed', '-3');
  assert.match((await alertsText(page)).fieldErrors.join(' '), /speed/);
  assert.deepEqual(errors, []);
  await context.close();
});
