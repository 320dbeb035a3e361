// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: the extended car (issue 11):
// the model choice, its figures drawn by the on-demand module, the presets, share links and the
// vehicle files.
//   node --test tests/browser/extended.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { SETTLE_WAIT_MS, base, csvBody, openPage, waitReady, canvasStats, assertDrawn, hashParams, fieldValue, alertsText, near, setup, waitDesign } from './helpers.mjs';

setup();

/** The figures the page built (from the Rust schema's lists), the front left out. @param {import('playwright-core').Page} page */
async function figureLists(page) {
  return page.evaluate(() => [...document.querySelectorAll('canvas[data-figure]')]
    .map((c) => /** @type {HTMLElement} */ (c).dataset.figure ?? '')
    .filter((id) => id !== 'front'));
}

/**
 * Until the on-demand module is there and the figures are drawn again after a change: those in
 * view settled, those out of view redrawn as drafts when idle (body[data-offscreen], which the
 * figures' refresh sets to "drawing" while it runs).
 * @param {import('playwright-core').Page} page
 */
async function waitExtended(page) {
  await page.waitForFunction(() => document.body.dataset.extended === 'ready', null, { timeout: 30000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  await page.waitForFunction(() => document.body.dataset.offscreen === 'done', null, { timeout: 30000 });
}

test('E1. choosing the extended model draws every extended figure, the filters and modes only for it', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openPage({ context: { acceptDownloads: true } });
  await page.goto(base);
  await waitReady(page);
  const ids = await figureLists(page);
  for (const id of ['3', 'filters', 'modes', '12', '13a', '13b', '14']) assert.ok(ids.includes(id), `no canvas for ${id}`);
  assert.equal(await page.locator('#fig-filters').isHidden(), true, 'filters shown for the paper model');
  assert.equal(await page.locator('#fig-modes').isHidden(), true, 'modes shown for the paper model');
  assert.equal(await page.locator('#extended-group').isHidden(), true);
  await page.selectOption('#model', 'extended');
  await waitExtended(page);
  assert.equal(await page.locator('#extended-group').isVisible(), true);
  assert.equal(await page.locator('#fig-filters').isVisible(), true);
  assertDrawn(await canvasStats(page, ids), ids);
  const h = await hashParams(page);
  assert.equal(h.model, 'extended');
  // Fig. 3 of the extended car names its four points; the modes their frequencies.
  const desc = await page.evaluate(() => ({
    fig3: document.querySelector('canvas[data-figure="3"]')?.getAttribute('aria-label') ?? '',
    modes: document.querySelector('canvas[data-figure="modes"]')?.getAttribute('aria-label') ?? '',
  }));
  assert.match(desc.fig3, /front end/i, desc.fig3);
  assert.match(desc.modes, /Hz/, desc.modes);
  assert.match(await page.locator('#summary').textContent() ?? '', /Extended car/);
  // Its exports are the extended car's too (the on-demand module's SVG and CSV).
  /** @param {string} id @param {string} kind */
  const exported = async (id, kind) => {
    const [d] = await Promise.all([page.waitForEvent('download'), page.click(`button[data-export="${kind}"][data-figure-id="${id}"]`)]);
    return { name: d.suggestedFilename(), text: await readFile(await d.path(), 'utf8') };
  };
  const csv = await exported('modes', 'csv');
  assert.equal(csv.name, 'railcar-figmodes.csv');
  assert.match(csvBody(csv.text).body.split('\n')[0], /mode 1/, csv.text.slice(0, 200));
  const svg = await exported('filters', 'svg');
  assert.match(svg.text, /<svg[\s\S]*Geometric filters/, svg.text.slice(0, 200));
  // The delay off: the filters are not defined, and say so.
  await page.selectOption('#delay', 'off');
  await page.locator('#fig-filters').scrollIntoViewIfNeeded();
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const note = await page.evaluate(() => /** @type {HTMLElement} */ (document.querySelector('#fig-filters')).dataset.note ?? '');
  assert.match(note, /Not drawn for this car/, note);
  // Back to the paper model: its figures, without the extended ones.
  await page.selectOption('#model', 'paper');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal(await page.locator('#fig-filters').isHidden(), true);
  assert.equal((await hashParams(page)).model, undefined);
  const a = await alertsText(page);
  assert.equal(a.messages, '');
  assert.deepEqual(a.fieldErrors, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('E2. a preset sets the car and changes the figures; its link restores it', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#model=extended`);
  await waitReady(page);
  await waitExtended(page);
  const before = (await canvasStats(page, ['3']))['3'];
  await page.selectOption('#preset', 'manchester1');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  near(await fieldValue(page, 'bogie_lb'), 2615 / 0.45359237, 1e-3, 'bogie weight (lb) of the Manchester coach');
  assert.equal((await hashParams(page)).bogie_lb, String(Number((2615 / 0.45359237).toPrecision(10))));
  near(await fieldValue(page, 'tr_lb'), 0, 0, 'no transformer');
  near(await fieldValue(page, 'nb'), 0.015, 1e-12, 'n_B');
  const after = (await canvasStats(page, ['3']))['3'];
  assert.notEqual(after.hash, before.hash, 'Fig. 3 did not change with the preset');
  assertDrawn({ 3: after }, ['3']);
  assert.match(await page.locator('#vehicle-status').textContent() ?? '', /Preset: Manchester/);
  const h = await hashParams(page);
  assert.equal(h.model, 'extended');
  assert.equal(h.tr_lb, '0');
  // The link in a new page restores the same state (and link).
  const link = await page.evaluate(() => location.hash);
  const p2 = await context.newPage();
  await p2.goto(`${base}${link}`);
  await waitReady(p2);
  await waitExtended(p2);
  assert.equal(await p2.evaluate(() => location.hash), link);
  assert.equal(await p2.locator('#model').inputValue(), 'extended');
  near(await fieldValue(p2, 'bogie_lb'), Number(h.bogie_lb), 1e-3, 'bogie weight restored (shown to 8 digits)');
  assert.equal((await alertsText(p2)).messages, '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('E3. a share link with model=extended and parameters restores exactly; bad values are named', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#model=extended&nb=0.02&axle_spacing_ft=8.5&bogie_lb=6000&delay=on&speed=160`);
  await waitReady(page);
  await waitExtended(page);
  assert.equal(await page.locator('#model').inputValue(), 'extended');
  near(await fieldValue(page, 'nb'), 0.02, 0, 'n_B');
  near(await fieldValue(page, 'axle_spacing_ft'), 8.5, 0, 'axle spacing');
  near(await fieldValue(page, 'bogie_lb'), 6000, 0, 'bogie weight');
  assert.equal((await alertsText(page)).messages, '');
  assert.deepEqual(await hashParams(page), { model: 'extended', nb: '0.02', axle_spacing_ft: '8.5', bogie_lb: '6000', delay: 'on', speed: '160' });
  // Once the page writes it: the same values, in the page's order, the default delay left out.
  await page.fill('[name="nb"]', '0.02');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal(await page.evaluate(() => location.hash), '#speed=160&model=extended&nb=0.02&bogie_lb=6000&axle_spacing_ft=8.5');
  assertDrawn(await canvasStats(page, ['3', 'filters', 'modes']), ['3', 'filters', 'modes']);
  // A bad value in a field: refused with the key and the range.
  await page.fill('[name="np"]', '20');
  await page.waitForTimeout(100);
  const a = await alertsText(page);
  assert.ok(a.fieldErrors.some((e) => /^np: .*0 ≤ value ≤ 10/.test(e)), JSON.stringify(a.fieldErrors));
  // A bad value in a link: listed, the rest applied.
  await page.goto(`${base}#model=extended&nb=11&fp=7`);
  await page.reload();
  await waitReady(page);
  const m = (await alertsText(page)).messages;
  assert.match(m, /nb=11 ignored: nb: .*0 ≤ value ≤ 10/, m);
  near(await fieldValue(page, 'fp'), 7, 0, 'f_p');
  assert.deepEqual(errors, []);
  await context.close();
});

test('E4. vehicle export then import round-trips; a bad vehicle file shows its key and range', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage({ context: { acceptDownloads: true } });
  await page.goto(`${base}#units=si&model=extended&nb=0.02&bogie_lb=6000&axle_spacing_ft=8.5`);
  await waitReady(page);
  await waitExtended(page);
  const link = await page.evaluate(() => location.hash);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#vehicle-export')]);
  const path = await download.path();
  const text = await readFile(path, 'utf8');
  const file = JSON.parse(text);
  assert.equal(file.units, 'si');
  near(file.bogie_mass_kg, 6000 * 0.45359237, 1e-9, 'bogie mass in the file');
  near(file.nb, 0.02, 0, 'n_B in the file');
  near(file.speed_km_h, 110 * 1.609344, 1e-9, 'speed in the file');
  // Change the car, then import the file: the state (and its link) come back.
  await page.fill('[name="nb"]', '0.05');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.notEqual(await page.evaluate(() => location.hash), link);
  await page.setInputFiles('#vehicle-file', { name: 'coach.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForFunction(() => /Imported/.test(document.querySelector('#vehicle-status')?.textContent ?? ''), null, { timeout: 10000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal(await page.evaluate(() => location.hash), link);
  near(await fieldValue(page, 'nb'), 0.02, 0, 'n_B after the import');
  // A bad file: its key and range, in the file's units; the state unchanged.
  const bad = { ...file, pitch_radius_m: 40 };
  await page.setInputFiles('#vehicle-file', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(bad)) });
  await page.waitForFunction(() => /refused/.test(document.querySelector('#vehicle-status')?.textContent ?? ''), null, { timeout: 10000 });
  const s = await page.locator('#vehicle-status').textContent() ?? '';
  assert.match(s, /pitch_radius_m: must be a number with 0 < value ≤ 25\.9/, s);
  const unknown = { ...file, wheel_m: 1 };
  await page.setInputFiles('#vehicle-file', { name: 'bad2.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(unknown)) });
  await page.waitForFunction(() => /wheel_m: unknown key/.test(document.querySelector('#vehicle-status')?.textContent ?? ''), null, { timeout: 10000 });
  await page.setInputFiles('#vehicle-file', { name: 'bad3.json', mimeType: 'application/json', buffer: Buffer.from('{units: si') });
  await page.waitForFunction(() => /vehicle: not JSON/.test(document.querySelector('#vehicle-status')?.textContent ?? ''), null, { timeout: 10000 });
  assert.equal(await page.evaluate(() => location.hash), link);
  assert.deepEqual(errors, []);
  await context.close();
});

/**
 * The summary line's rms (in g) of each location it names, in its order.
 * @param {string} text @returns {Record<string, number>}
 */
function summaryRms(text) {
  /** @type {Record<string, number>} */
  const out = {};
  for (const m of text.matchAll(/(front end|car end|car centre|rear end|transformer) [^;]*?, rms ([\d.e-]+) g/g)) out[m[1]] = Number(m[2]);
  return out;
}

/** The joint result's f_g, n_g, n_s and criterion value. @param {string} text */
function jointOf(text) {
  const m = text.match(/f_g = ([\d.]+) Hz, n_g = ([\d.]+), n_s = ([\d.]+); rms = ([\d.e-]+) g/);
  assert.ok(m, text);
  return m.slice(1).map(Number);
}

test('E5. with the extended model the summary line and the joint search are the extended car’s (the core’s numbers)', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openPage();
  const study = 'input=random&track=fra4&crit=rms&loc=centre';
  // The paper's model: its line (README: 0.140 g at the ends, 0.130 g at the centre) and its
  // joint optimum of the centre's rms (docs/results.md: 4.801 Hz, 0.130, 0.190).
  await page.goto(`${base}#${study}`);
  await waitReady(page);
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const paperLine = await page.locator('#summary').textContent() ?? '';
  const paperRms = summaryRms(paperLine);
  near(paperRms['car end'], 0.140, 0.0015, `paper model, end rms (${paperLine})`);
  near(paperRms['car centre'], 0.130, 0.0015, 'paper model, centre rms');
  await page.click('#run-joint');
  assert.equal(await waitDesign(page, ['done', 'failed'], 60000), 'done');
  const paperResult = await page.locator('#optimise-result').textContent() ?? '';
  const [pfg, png, pns] = jointOf(paperResult);
  near(pfg, 4.801, 0.002, 'paper model f_g');
  near(png, 0.130, 0.002, 'paper model n_g');
  near(pns, 0.190, 0.002, 'paper model n_s');

  // The extended car (the default extended keys: the preset paper_pitch at 110 mph): its line
  // at every location, as `railcar --model extended --preset paper_pitch metrics --input random
  // --track fra4 --speed 110` gives it (crate/tests/extended.rs holds 0.2027, 0.0640, 0.2310,
  // 0.0895 g), and its joint optimum as `… optimise … --criterion rms --location centre --joint`
  // (crate/tests/state.rs the_extended_models_design_search_is_the_clis: 5.045 Hz, 0.088,
  // 0.152, 0.0566 g).
  await page.goto(`${base}#${study}&model=extended`);
  await page.reload();
  await waitReady(page);
  await waitExtended(page);
  await page.waitForFunction(() => /rear end/.test(document.querySelector('#summary')?.textContent ?? ''), null, { timeout: 30000 });
  const extLine = await page.locator('#summary').textContent() ?? '';
  assert.match(extLine, /^Extended car \(the axles delayed at 110 mph\): /, extLine);
  const extRms = summaryRms(extLine);
  near(extRms['front end'], 0.2027, 0.00015, `extended, front end rms (${extLine})`);
  near(extRms['car centre'], 0.0640, 0.00015, 'extended, centre rms');
  near(extRms['rear end'], 0.2310, 0.00015, 'extended, rear end rms');
  near(extRms.transformer, 0.0895, 0.00015, 'extended, transformer rms');
  assert.notEqual(extLine, paperLine);
  await page.click('#run-joint');
  assert.equal(await waitDesign(page, ['done', 'failed'], 60000), 'done');
  const extResult = await page.locator('#optimise-result').textContent() ?? '';
  assert.match(extResult, /^Joint optimum \(extended car: “car end” is its front end, x = 0\): /, extResult);
  const [fg, ng, ns, v] = jointOf(extResult);
  near(fg, 5.045, 0.001, 'extended f_g');
  near(ng, 0.088, 0.001, 'extended n_g');
  near(ns, 0.152, 0.001, 'extended n_s');
  near(v, 0.0566, 0.0001, 'extended centre rms at its optimum');
  assert.ok(Math.abs(fg - pfg) > 0.1, `the extended optimum ${fg} Hz is the paper model's ${pfg} Hz`);
  // The transformer is not a seat of the extended car: the core's message, before any search.
  await page.selectOption('#location', 'transformer');
  await page.click('#run-joint');
  await page.waitForFunction(() => /not a seat of the extended car/.test(document.querySelector('#optimise-result')?.textContent ?? ''), null, { timeout: 10000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('E6. the measured free-free bending frequency: its link restores the field and moves the bending mode by the core’s value', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openPage({ context: { acceptDownloads: true } });
  // The modes of the default extended car (paper_pitch at 110 mph), and with a measured 6.5 Hz:
  // `railcar --model extended --preset paper_pitch [--fb-free-free 6.5] metrics --input random
  // --track fra4 --speed 110` gives the highest mode at 5.7218 Hz, and with it 6.7898 Hz.
  await page.goto(`${base}#model=extended`);
  await waitReady(page);
  await waitExtended(page);
  assert.equal(await fieldValue(page, 'fb_ff'), '', 'none by default: an empty field');
  const label = await page.locator('label[for="field-fb"]').textContent() ?? '';
  assert.match(label, /the paper’s parameter; free-free 1\.034 f_B = 5\.171 Hz/, label);
  // The unit once, where every label has it, and the note after it (not "… Hz) (Hz)").
  assert.match(label, /f_B \(Hz\): the paper’s parameter; free-free 1\.034 f_B = 5\.171 Hz$/, label);
  assert.equal(label.match(/\(Hz\)/g)?.length, 1, label);
  const before = await page.locator('#fig-modes .desc').textContent() ?? '';
  assert.match(before, /5\.722 Hz/, before);
  assert.doesNotMatch(before, /6\.790 Hz/, before);

  await page.goto(`${base}#model=extended&fb_ff=6.5`);
  await page.reload();
  await waitReady(page);
  await waitExtended(page);
  assert.equal(await fieldValue(page, 'fb_ff'), '6.5');
  assert.equal((await hashParams(page)).fb_ff, '6.5');
  assert.equal((await alertsText(page)).messages, '');
  const after = await page.locator('#fig-modes .desc').textContent() ?? '';
  assert.match(after, /6\.790 Hz/, after);
  assert.doesNotMatch(after, /5\.722 Hz/, after);
  assert.match(await page.locator('label[for="field-fb"]').textContent() ?? '', /replaced by the measured free-free frequency/);
  assert.match(await page.locator('#bending-note').textContent() ?? '', /measured 6\.5 Hz/);
  // The vehicle file carries it (the CLI's fb_free_free_hz), and reads back into the field.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#vehicle-export')]);
  const text = await readFile(await download.path(), 'utf8');
  assert.equal(JSON.parse(text).fb_free_free_hz, 6.5, text);
  await page.fill('[name="fb_ff"]', '7');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  await page.setInputFiles('#vehicle-file', { name: 'ff.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForFunction(() => /Imported/.test(document.querySelector('#vehicle-status')?.textContent ?? ''), null, { timeout: 10000 });
  assert.equal(await fieldValue(page, 'fb_ff'), '6.5');
  // Cleared: none again (not an error), and the key leaves the link.
  await page.fill('[name="fb_ff"]', '');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.deepEqual((await alertsText(page)).fieldErrors, []);
  assert.ok(!('fb_ff' in (await hashParams(page))), JSON.stringify(await hashParams(page)));
  // Figures are redrawn in view: bring the modes figure there.
  await page.locator('#fig-modes').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /5\.722 Hz/.test(document.querySelector('#fig-modes .desc')?.textContent ?? ''), null, { timeout: 15000 });
  // A bad value: refused with the key and its range.
  await page.fill('[name="fb_ff"]', '-3');
  await page.waitForTimeout(100);
  const a = await alertsText(page);
  assert.ok(a.fieldErrors.some((e) => /^fb_ff: .*0 < value ≤ 1000 Hz/.test(e)), JSON.stringify(a.fieldErrors));
  assert.deepEqual(errors, []);
  await context.close();
});
