// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: compare (issue 12):
// pinned designs kept in the link (ghost curves after pinning and after reopening the link), a
// pin's name shown only as text, fixed axes, the criteria side by side against the core's own
// metrics, exports carrying the parameters (SVG, CSV; PNG, the model's diagram's too, in an
// iTXt chunk), PNG at a chosen resolution, the report; ghosts and fixed axes on the extended
// car's filters and mode shapes.
//   node --test tests/browser/compare.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { crc32 } from 'node:zlib';
import { SETTLE_WAIT_MS, axeViolations, base, csvBody, hashParams, openPage, setup, waitReady, openReady } from './helpers.mjs';

setup();

const EVIL = '<img src=x onerror="window.__xss=1"> "q" \'s\'';

/** A figure's description. @param {import('playwright-core').Page} page @param {string} id */
const desc = (page, id) => page.evaluate((id) => document.querySelector(`#fig-${id} .desc`)?.textContent ?? '', id);

/** A figure's frame as the page last drew it (the figures module's map). @param {import('playwright-core').Page} page @param {string} id */
const frameOf = (page, id) => page.evaluate(async (id) => (await import('/www/figures.js')).figures.get(id)?.frame ?? null, id);

/** Draws every figure of the list in full now (as a scroll would). @param {import('playwright-core').Page} page */
const drawAllFull = (page) => page.evaluate(async () => {
  const m = await import('/www/figures.js');
  for (const [id, f] of m.figures) if (!f.element.hidden && id !== 'front') m.drawFigure(id, false);
});

/**
 * A PNG's chunks (type, data), each CRC checked against node's zlib.crc32 (a second CRC).
 * @param {Buffer} png
 */
function pngChunks(png) {
  assert.deepEqual([...png.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const out = [];
  for (let at = 8; at < png.length;) {
    const n = png.readUInt32BE(at);
    const typed = png.subarray(at + 4, at + 8 + n);
    assert.equal(png.readUInt32BE(at + 8 + n), crc32(typed), `CRC of ${typed.subarray(0, 4)}`);
    out.push({ type: typed.subarray(0, 4).toString('latin1'), data: typed.subarray(4) });
    at += 12 + n;
  }
  return out;
}

/**
 * The text of the iTXt chunk with `keyword` (uncompressed, no language tag), as UTF-8.
 * @param {{ type: string, data: Buffer }[]} chunks @param {string} keyword
 */
function itxt(chunks, keyword) {
  const head = Buffer.from(`${keyword}\0\0\0\0\0`, 'latin1');
  const c = chunks.find((x) => x.type === 'iTXt' && x.data.subarray(0, head.length).equals(head));
  assert.ok(c, `an iTXt chunk "${keyword}"`);
  return c.data.subarray(head.length).toString('utf8');
}

/** Pins the current design and renames it `name`. @param {import('playwright-core').Page} page @param {string} name */
async function pinNamed(page, name) {
  await page.click('#pin-design');
  await page.waitForFunction(() => document.querySelector('.pins li input') !== null);
  await page.fill('.pins li input', name);
  await page.press('.pins li input', 'Enter');
  await page.waitForTimeout(SETTLE_WAIT_MS);
}

/** @param {import('playwright-core').Page} page @param {string} selector */
async function download(page, selector) {
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.click(selector)]);
  return { name: d.suggestedFilename(), body: readFileSync(/** @type {string} */ (await d.path())) };
}

test('c1. pins: ghosts after pinning and after reopening the link; a markup name shown as text', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openReady('view=10a', { context: { acceptDownloads: true } });
  await page.click('#pin-design');
  // The bar is above the figures: a figure out of view is redrawn when it comes back.
  await page.locator('#fig-10a').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /Thin grey: the same curves for design A/.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 15000 });
  // The pin is in the link.
  await page.waitForTimeout(SETTLE_WAIT_MS);
  let h = await hashParams(page);
  assert.match(h.pins ?? '', /^design A \(f_g 4\.65, n_g 0\.18, n_s 0\.085\)~153600~13000~85~12\.5~1~5~4\.65~0\.18~0\.085$/, h.pins);
  // Rename it with markup and quotes: the core keeps it as text, the page shows it as text.
  const imgs = await page.locator('img').count();
  await page.fill('.pins li input', EVIL);
  await page.press('.pins li input', 'Enter');
  await page.locator('#fig-10a').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /Thin grey: the same curves for <img/.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 15000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const expected = EVIL.slice(0, 40);
  assert.equal(await page.locator('.pins li input').inputValue(), expected);
  assert.equal(await page.locator('img').count(), imgs, 'an element was made from the name');
  assert.equal(await page.evaluate(() => /** @type {any} */ (window).__xss), undefined);
  assert.match(await desc(page, '10a'), /the same curves for <img src=x onerror="window\.__xss=1"> "q"\.$/);
  // The criteria table names it as text too.
  assert.equal(await page.locator('#criteria th', { hasText: '<img' }).count(), 1);
  h = await hashParams(page);
  assert.ok(h.pins.startsWith(`${expected}~`), h.pins);
  const link = await page.evaluate(() => location.href);

  // The link reopened in a fresh page: the ghosts and the name, still text only.
  const again = await openPage();
  await again.page.goto(link);
  await waitReady(again.page);
  await again.page.waitForFunction(() => /Thin grey: the same curves for <img/.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 15000 });
  assert.equal(await again.page.locator('.pins li input').inputValue(), expected);
  assert.equal(await again.page.locator('img').count(), imgs);
  assert.equal(await again.page.evaluate(() => /** @type {any} */ (window).__xss), undefined);
  // Every figure of the paper's model has the ghost (each drawn in full here).
  await drawAllFull(again.page);
  for (const id of ['3', '4', '5', '6', '9', '10a', '10b', '11', '12', '13a', '13b', '14']) {
    assert.match(await desc(again.page, id), /Thin grey: the same curves for <img/, `Fig. ${id}`);
  }
  // A hostile pins value in a link is refused by name, the rest applied.
  await again.page.goto(`${base}#ns=0.1&pins=${encodeURIComponent('x~1~2')}`);
  await again.page.reload();
  await waitReady(again.page);
  // (The page's module checks only its length; the on-demand module reads it and refuses it.)
  await again.page.locator('#messages', { hasText: 'pins=x~1~2 ignored' }).waitFor({ timeout: 15000 });
  assert.match(await again.page.locator('#messages').textContent() ?? '', /pins=x~1~2 ignored: pins: design 1 \(“x”\): a name and the car’s 9 parameters expected/);
  await again.page.waitForTimeout(SETTLE_WAIT_MS);
  assert.deepEqual(await hashParams(again.page), { ns: '0.1' });
  assert.deepEqual(again.errors, []);
  await again.context.close();

  // axe-core: no violations with the compare open (the pins, the criteria table).
  assert.deepEqual(await axeViolations(page), []);
  // Unpinned: no ghost, nothing in the link.
  await page.click('.pins li button');
  await page.locator('#fig-10a').scrollIntoViewIfNeeded();
  await page.waitForTimeout(100);
  await page.waitForFunction(() => !/Thin grey/.test(document.querySelector('#fig-10a .desc')?.textContent ?? ''), null, { timeout: 10000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal((await hashParams(page)).pins, undefined);
  assert.deepEqual(errors, []);
  await context.close();
});

test('c1b. a pin is the design at the click, though a control changes the car while the compare module loads', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('');
  // The click and the change (an input event, as typing gives) in one task: the first pin's module (compare.js and the on-demand
  // wasm) cannot have arrived in between.
  await page.evaluate(() => {
    /** @type {HTMLButtonElement} */ (document.querySelector('#pin-design')).click();
    const fg = /** @type {HTMLInputElement} */ (document.querySelector('input[name="fg"]'));
    fg.value = '5';
    fg.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForFunction(() => document.querySelector('.pins li input') !== null, null, { timeout: 20000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const h = await hashParams(page);
  assert.equal(h.fg, '5', 'the change took');
  assert.match(h.pins ?? '', /^design A \(f_g 4\.65, n_g 0\.18, n_s 0\.085\)~153600~13000~85~12\.5~1~5~4\.65~0\.18~0\.085$/, h.pins);
  assert.deepEqual(errors, []);
  await context.close();
});

test('c1c. a pin\'s name being typed survives a render that follows (the state changed and settled)', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('');
  await page.click('#pin-design');
  await page.waitForFunction(() => document.querySelector('.pins li input') !== null, null, { timeout: 20000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  // A name typed, and before it is committed the state changes under it (a control, a link): the
  // compare renders again once the state settles (300 ms), with the same pins, and keeps the
  // input typed into, with what was typed in it.
  await page.fill('.pins li input', 'softer car');
  const typedInto = await page.evaluateHandle(() => document.querySelector('.pins li input'));
  await page.evaluate(() => {
    const fg = /** @type {HTMLInputElement} */ (document.querySelector('input[name="fg"]'));
    fg.value = '5';
    fg.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.equal(await page.evaluate((i) => /** @type {HTMLInputElement} */ (i).isConnected && /** @type {HTMLInputElement} */ (i).value, typedInto), 'softer car', 'the input typed into is still in the list, with its text');
  await page.press('.pins li input', 'Enter');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const h = await hashParams(page);
  assert.equal(h.fg, '5', 'the change took');
  assert.match(h.pins ?? '', /^softer car~153600~13000~85~12\.5~1~5~4\.65~0\.18~0\.085$/, h.pins);
  assert.deepEqual(errors, []);
  await context.close();
});

test('c2. fixed axes keep the range after a change, and mark what leaves it', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('view=4');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const before = await frameOf(page, '4');
  assert.ok(before);
  await page.check('#fix-axes');
  await page.locator('#fig-4').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /Axes fixed/.test(document.querySelector('#fig-4 .desc')?.textContent ?? ''), null, { timeout: 15000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const h = await hashParams(page);
  assert.match(h.yaxes ?? '', /(^|,)4:0:[\d.]+(,|$)/, h.yaxes);
  // Less car damping: the car end's peaks rise; the axis stays.
  await page.fill('input[name="ns"]', '0.03');
  await page.press('input[name="ns"]', 'Enter');
  await page.locator('#fig-4').scrollIntoViewIfNeeded();
  await page.waitForTimeout(2 * SETTLE_WAIT_MS);
  const after = await frameOf(page, '4');
  // The link keeps the range to 10 significant digits, as it writes every number.
  const frozen = before.y_range.map((/** @type {number} */ v) => Number(v.toPrecision(10)));
  assert.deepEqual(after.y_range, frozen, 'the fixed axis moved');
  const d = await desc(page, '4');
  assert.match(d, /Axes fixed: vertical axis from 0 to /, d);
  // The curves above it are cut and said, with their true maxima (higher than the axis top).
  const m = d.match(/car end maximum function rises to ([\d.e]+)/);
  assert.ok(m, d);
  assert.ok(Number(m[1]) > before.y_range[1], `${m[1]} vs top ${before.y_range[1]}`);
  // The readout at a point above the top says it is off scale.
  const readout = await page.evaluate(async () => {
    const f = (await import('/www/figures.js')).figures.get('4');
    const s = f.plot.series.find((x) => x.name === 'car end maximum function');
    let i = 0;
    for (let j = 0; j < s.y.length; j++) if ((s.y[j] ?? -1) > (s.y[i] ?? -1)) i = j;
    return (await import('/www/figures.js')).describePoint(f.plot, s, i, f.frame);
  });
  assert.match(readout, /▲ off scale/, readout);
  // The link reopens with the same axes.
  const link = await page.evaluate(() => location.href);
  const again = await openPage();
  await again.page.goto(link);
  await waitReady(again.page);
  await again.page.locator('#fig-4').scrollIntoViewIfNeeded();
  await again.page.waitForFunction(() => /Axes fixed/.test(document.querySelector('#fig-4 .desc')?.textContent ?? ''), null, { timeout: 15000 });
  assert.deepEqual((await frameOf(again.page, '4')).y_range, frozen);
  assert.equal(await again.page.locator('#fix-axes').isChecked(), true);
  await again.context.close();
  // Off again: the axis follows the data.
  await page.uncheck('#fix-axes');
  await page.locator('#fig-4').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => !/Axes fixed/.test(document.querySelector('#fig-4 .desc')?.textContent ?? ''), null, { timeout: 15000 });
  assert.notDeepEqual((await frameOf(page, '4')).y_range, frozen);
  assert.deepEqual(errors, []);
  await context.close();
});

test('c3. the criteria table: the core’s metrics for the current design, a pin and the paper’s car', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('ns=0.12&input=random');
  await page.click('#pin-design');
  await page.fill('input[name="fg"]', '5');
  await page.press('input[name="fg"]', 'Enter');
  await page.waitForTimeout(2 * SETTLE_WAIT_MS);
  const cells = await page.evaluate(() => [...document.querySelectorAll('#criteria tbody tr')].map((tr) => ({
    head: [tr.children[0].textContent, tr.children[1].textContent],
    values: [...tr.querySelectorAll('td[data-value]')].map((td) => Number(td.getAttribute('data-value'))),
  })));
  assert.equal(await page.locator('#criteria thead th').count(), 3 + 3, 'current, the pin, the paper’s car');
  // A second path to the same numbers: the page module's Car.metrics (the summary line's).
  const truth = await page.evaluate(async () => {
    const glue = '/railcar.js'; // the page's module, as the page loaded it
    const rc = /** @type {any} */ (await import(glue));
    const s = Object.fromEntries(new URLSearchParams(location.hash.slice(1)));
    const cars = [
      { ...rc.paper_parameters(), ns: 0.12, fg_hz: Number(s.fg) },
      { ...rc.paper_parameters(), ns: 0.12 },
      rc.paper_parameters(),
    ];
    return cars.map((p) => {
      const car = new rc.Car(p);
      const sine = car.metrics({ kind: 'sine' }, { lo_hz: 0, hi_hz: 15 }).peaks.map((/** @type {any[]} */ l) => Math.max(...l.map((x) => x.value)));
      const rms = car.metrics({ kind: 'random', k: 1, n: 2.07 }, { lo_hz: 0, hi_hz: 10 }).rms.map((/** @type {any} */ r) => r.rms_g);
      car.free();
      return { sine, rms };
    });
  });
  const names = ['car end', 'car centre', 'transformer'];
  for (const [j, where] of names.entries()) {
    const peak = cells.find((c) => c.head[0] === 'largest peak, sine input' && c.head[1] === where);
    const rms = cells.find((c) => c.head[0]?.startsWith('rms') && c.head[1] === where);
    assert.ok(peak && rms, where);
    for (let k = 0; k < 3; k++) {
      assert.ok(Math.abs(peak.values[k] - truth[k].sine[j]) <= 1e-9 * truth[k].sine[j], `${where} peak ${k}: ${peak.values[k]} vs ${truth[k].sine[j]}`);
      assert.ok(Math.abs(rms.values[k] - truth[k].rms[j]) <= 1e-9 * truth[k].rms[j], `${where} rms ${k}: ${rms.values[k]} vs ${truth[k].rms[j]}`);
    }
  }
  // The differences are to the current design, in brackets.
  const text = await page.locator('#criteria tbody tr').first().locator('td').nth(3).textContent();
  assert.match(text ?? '', /\([+−-][\d.]+, [+−-][\d.]+ %\)/, text ?? '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('c4. exports carry the parameters: SVG and CSV; PNG at 2× is twice the size', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('ns=0.1&fg=4.4', { context: { acceptDownloads: true } });
  const svg = (await download(page, 'button[data-export=svg][data-figure-id="4"]')).body.toString('utf8');
  assert.match(svg, /^<svg[\s\S]*<\/svg>\s*$/);
  assert.match(svg, /<desc>railcar \(Mixson &amp; Steiner 1969\), model: the paper’s 3-DOF car/);
  assert.match(svg, /<desc>[^<]*Car: W = 153600 lb, W_g = 13000 lb, L = 85 ft, x_t = 12\.5 ft, f_s = 1 Hz, f_B = 5 Hz, f_g = 4\.4 Hz, n_g = 0\.18, n_s = 0\.1/);
  assert.match(svg, /<metadata>/);
  // And visibly, as the footer's text.
  assert.match(svg, />\s*Input: sine \(Figs\. 4–6 sine; 7–12 random: the paper’s K·f\^−n per unit K, n = 2\.07\)/);
  assert.match(svg, />\s*Share link: #fg=4\.4&amp;ns=0\.1(&amp;view=4)?\s*</);
  // The model's diagram as SVG carries them too, for programs (its desc and metadata).
  await page.waitForFunction(() => /** @type {HTMLElement | null} */ (document.querySelector('#model-figure'))?.dataset.drawn === 'true', null, { timeout: 20000 });
  const modelSvg = (await download(page, 'button[data-model-export=svg]')).body.toString('utf8');
  assert.match(modelSvg, /^<svg[\s\S]*<\/svg>\s*$/);
  assert.match(modelSvg, /<desc>[^<]*Car: W = 153600 lb, W_g = 13000 lb, L = 85 ft, x_t = 12\.5 ft, f_s = 1 Hz, f_B = 5 Hz, f_g = 4\.4 Hz, n_g = 0\.18, n_s = 0\.1/);
  assert.match(modelSvg, /<metadata><railcar xmlns="urn:x-railcar:parameters">[^<]*Share link: #fg=4\.4&amp;ns=0\.1/);
  const csv = (await download(page, 'button[data-export=csv][data-figure-id="4"]')).body.toString('utf8');
  const { notes, body } = csvBody(csv);
  assert.ok(notes.length >= 4, notes.join('\n'));
  assert.ok(notes.every((n) => n.startsWith('# ')));
  assert.ok(notes.some((n) => /^# Car: .*f_g = 4\.4 Hz, n_g = 0\.18, n_s = 0\.1$/.test(n)), notes.join('\n'));
  const [head, ...rows] = body.split('\n\n')[0].trim().split('\n');
  assert.match(head, /^"transformer frequency f_g \(Hz\)",".*maximum function/);
  assert.ok(rows.length > 50 && rows.every((r) => r.split(',').length === head.split('","').length), `${rows.length} rows`);
  assert.ok(rows.every((r) => Number.isFinite(Number(r.split(',')[0]))));
  // PNG: 1× and 2× (drawn again at that size, not scaled up).
  /** @param {Buffer} b */
  const size = (b) => ({ w: b.readUInt32BE(16), h: b.readUInt32BE(20) });
  const one = await download(page, 'button[data-export=png][data-figure-id="4"]');
  await page.selectOption('#png-scale', '2');
  const two = await download(page, 'button[data-export=png][data-figure-id="4"]');
  assert.equal(two.name, 'railcar-fig4@2x.png');
  const [a, b] = [size(one.body), size(two.body)];
  const css = await page.evaluate(() => document.querySelector('canvas[data-figure="4"]')?.clientWidth);
  assert.equal(a.w, css);
  assert.equal(b.w, 2 * a.w, `${b.w} vs ${a.w}`);
  assert.ok(Math.abs(b.h - 2 * a.h) <= 1, `${b.h} vs ${a.h}`);
  assert.ok(two.body.length > 1.5 * one.body.length, 'the 2× PNG has more detail');
  // The model's diagram: its own PNG at the chosen scale too (2×, drawn again at that size).
  await page.waitForFunction(() => /** @type {HTMLElement | null} */ (document.querySelector('#model-figure'))?.dataset.drawn === 'true', null, { timeout: 20000 });
  const model = await download(page, 'button[data-model-export=png]');
  assert.equal(model.name, 'railcar-model@2x.png');
  const drawing = await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('#model-figure canvas'));
    return { css: c.clientWidth, percent: Number(c.dataset.textScale) };
  });
  const m = size(model.body);
  assert.equal(m.w, 2 * drawing.css);
  // Its height at the page's drawing's aspect (www/model.js: 0.375, taller above 120 % text).
  assert.ok(Math.abs(m.h - m.w * 0.375 * Math.max(1, drawing.percent / 120)) <= 1, `${m.w} × ${m.h} at ${drawing.percent} %`);
  // All three carry the SVG's notes in an iTXt chunk before IEND, its CRC node's zlib.crc32.
  for (const png of [one.body, two.body, model.body]) {
    const c = pngChunks(png);
    assert.deepEqual(c.map((x) => x.type).slice(-2), ['iTXt', 'IEND']);
    const text = itxt(c, 'Description');
    assert.match(text, /^railcar \(Mixson & Steiner 1969\), model: the paper’s 3-DOF car/);
    assert.match(text, /\nCar: W = 153600 lb, W_g = 13000 lb, L = 85 ft, x_t = 12\.5 ft, f_s = 1 Hz, f_B = 5 Hz, f_g = 4\.4 Hz, n_g = 0\.18, n_s = 0\.1\n/);
    assert.match(text, /\nShare link: #fg=4\.4&ns=0\.1(&view=4)?$/);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('c4b. a PNG export with a markup-bearing pin name: the name is inert text in its chunk, the image still an image', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openReady('ns=0.1', { context: { acceptDownloads: true } });
  await pinNamed(page, EVIL);
  const png = (await download(page, 'button[data-export=png][data-figure-id="4"]')).body;
  const text = itxt(pngChunks(png), 'Description');
  // The name as the core sanitised it (40 characters), as plain text: nothing escaped or run.
  assert.ok(text.includes(`Pinned designs: ${EVIL.slice(0, 40)} (f_g = 4.65 Hz`), text);
  // Shown as an image, the PNG draws and runs nothing.
  const view = await context.newPage();
  await view.setContent(`<img id="i" src="data:image/png;base64,${png.toString('base64')}">`);
  const w = await view.evaluate(async () => {
    const i = /** @type {HTMLImageElement} */ (document.querySelector('#i'));
    await i.decode();
    return i.naturalWidth;
  });
  assert.equal(w, png.readUInt32BE(16));
  assert.equal(await view.evaluate(() => /** @type {any} */ (window).__xss), undefined);
  assert.equal(await page.evaluate(() => /** @type {any} */ (window).__xss), undefined);
  assert.deepEqual(errors, []);
  await context.close();
});

test('c5. the report: every figure as SVG with its caption, the parameters, the criteria, the pins; escaped', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openReady('ns=0.1&truck_ft=15', { context: { acceptDownloads: true } });
  await pinNamed(page, EVIL);
  const r = await download(page, '#make-report');
  assert.equal(r.name, 'railcar-report.html');
  const html = r.body.toString('utf8');
  const shown = await page.evaluate(() => [...document.querySelectorAll('#figure-list > figure.figure')].filter((f) => !(/** @type {HTMLElement} */ (f)).hidden).map((f) => f.id.replace('fig-', '')));
  assert.equal(shown.length, 14);
  const svgs = html.match(/<svg[\s>]/g) ?? [];
  assert.equal(svgs.length, shown.length + 1, 'one SVG per figure on the page, and the model');
  // The model's diagram, drawn by the core for this car: its labels give the truck positions.
  const model = /<figure data-figure="model">(<svg[\s\S]*?<\/svg>)<figcaption>([^<]*)<\/figcaption>/.exec(html);
  assert.ok(model, 'the model as inline SVG with its caption');
  assert.match(model[1], />\s*x_t = 15 ft\s*</);
  assert.match(model[1], />\s*L = 85 ft\s*</);
  assert.doesNotMatch(model[1], /<script|<foreignObject/i);
  assert.match(html, /<section id="model"><h2>The model<\/h2><figure data-figure="model"><svg/);
  for (const id of shown) assert.match(html, new RegExp(`<figure data-figure="${id}"><svg`), `Fig. ${id}`);
  assert.equal((html.match(/<figcaption>/g) ?? []).length, shown.length + 1);
  assert.match(html, /<figcaption>Fig\. 4 {2}Peaks vs transformer frequency \(sine input\)\. What to look for:/);
  // The parameters, the input, the results and the comparisons.
  assert.match(html, /<li>Car: W = 153600 lb, W_g = 13000 lb, L = 85 ft, x_t = 15 ft, f_s = 1 Hz, f_B = 5 Hz, f_g = 4\.65 Hz, n_g = 0\.18, n_s = 0\.1<\/li>/);
  for (const s of ['parameters', 'model', 'input', 'results', 'comfort', 'comparisons', 'figures']) assert.match(html, new RegExp(`<section id="${s}">`), s);
  assert.match(html, /<table class="criteria-table">/);
  // Escaped everywhere; no script, nothing fetched.
  assert.doesNotMatch(html, /<img|<script/i);
  assert.match(html, /&lt;img src=x onerror="window\.__xss=1"&gt; "q"/);
  assert.doesNotMatch(html, /(src|href)="(https?:)?\/\//);
  // It opens as a page of its own, offline, with every figure drawn.
  const view = await context.newPage();
  await view.setContent(html);
  assert.equal(await view.locator('figure svg').count(), shown.length + 1);
  assert.equal(await view.locator('img').count(), 0);
  assert.equal(await view.evaluate(() => /** @type {any} */ (window).__xss), undefined);
  // Printable: print media keeps each figure in one block.
  await view.emulateMedia({ media: 'print' });
  assert.equal(await view.evaluate(() => getComputedStyle(/** @type {Element} */ (document.querySelector('figure'))).breakInside), 'avoid');
  // The page's own print stylesheet: the compare bar's controls and the buttons hidden, the figures in blocks.
  await page.emulateMedia({ media: 'print' });
  const print = await page.evaluate(() => ({
    report: getComputedStyle(/** @type {Element} */ (document.querySelector('#make-report'))).display,
    fix: getComputedStyle(/** @type {Element} */ (document.querySelector('label[for="fix-axes"]'))).display,
    figure: getComputedStyle(/** @type {Element} */ (document.querySelector('#fig-4'))).breakInside,
    table: getComputedStyle(/** @type {Element} */ (document.querySelector('#criteria'))).overflow,
  }));
  assert.deepEqual(print, { report: 'none', fix: 'none', figure: 'avoid', table: 'visible' });
  assert.deepEqual(errors, []);
  await context.close();
});

test('c6. the extended car: a pinned extended design and the paper’s car as ghosts on its figures, the criteria at its four places', { timeout: 120000 }, async () => {
  const { context, page, errors } = await openReady('model=extended&delay=on&input=random&track=fra4&speed=110&view=3');
  await page.waitForFunction(() => document.body.dataset.extended === 'ready');
  await page.click('#pin-design');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  // The pin keeps the model: the extended car's ten fields after the paper's nine, the delay on.
  const h = await hashParams(page);
  const fields = (h.pins ?? '').split('~');
  assert.equal(fields.length, 20, h.pins);
  assert.equal(fields[0], 'design A (f_g 4.65, n_g 0.18, n_s 0.085)');
  assert.deepEqual(fields.slice(1, 10), ['153600', '13000', '85', '12.5', '1', '5', '4.65', '0.18', '0.085']);
  assert.deepEqual(fields.slice(18), ['on', '0']);
  // A change: the pin is now another design, drawn grey under the current car's Fig. 3 at its
  // front end, centre, rear end and transformer.
  await page.fill('#field-ns', '0.2');
  await page.press('#field-ns', 'Enter');
  await page.locator('#fig-3').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /Thin grey: the same curves for design A \(/.test(document.querySelector('#fig-3 .desc')?.textContent ?? ''), null, { timeout: 20000 });
  const ghostNames = (/** @type {string} */ id) => page.evaluate(async (id) => (await import('/www/figures.js')).figures.get(id)?.plot?.series.filter((/** @type {any} */ s) => s.ghost).map((/** @type {any} */ s) => s.name) ?? [], id);
  const names = await ghostNames('3');
  for (const where of ['front end', 'rear end', 'transformer']) assert.ok(names.some((n) => n.startsWith('design A (') && n.includes(where)), `${where}: ${names}`);
  // The ghost is the pinned car, not the current one: its curve differs.
  const differs = await page.evaluate(async () => {
    const f = (await import('/www/figures.js')).figures.get('3');
    const own = f.plot.series.find((/** @type {any} */ s) => !s.ghost && !s.faint && s.name.includes('front end'));
    const ghost = f.plot.series.find((/** @type {any} */ s) => s.ghost && s.name.includes('front end'));
    return own.y.some((/** @type {number} */ v, /** @type {number} */ i) => Math.abs(v - ghost.y[i]) > 1e-6 * Math.abs(v));
  });
  assert.ok(differs, 'the ghost is the pinned design');
  // The paper's car too, in its own model (a car end: its ends are one).
  await page.check('#ghost-paper');
  await page.waitForFunction(() => /paper’s car/.test(document.querySelector('#fig-3 .desc')?.textContent ?? ''), null, { timeout: 20000 });
  assert.ok((await ghostNames('3')).some((n) => n === 'paper’s car: car end'), String(await ghostNames('3')));
  // On every figure, the filters and the mode shapes included.
  await drawAllFull(page);
  for (const id of ['4', '5', '6', '9', '10a', '10b', '11', '12', '13a', '13b', '14', 'filters', 'modes']) {
    assert.match(await desc(page, id), /Thin grey: the same curves for design A \(/, `Fig. ${id}`);
  }
  // The filters: the pin's own (its delay on, at the page's speed); the paper's car, without a
  // delay, not drawn, and the description says why in words.
  const filters = await ghostNames('filters');
  for (const f of ['bounce', 'pitch']) assert.ok(filters.some((n) => n.startsWith('design A (') && n.includes(f)), `${f}: ${filters}`);
  assert.ok(!filters.some((n) => n.startsWith('paper’s car')), String(filters));
  assert.match(await desc(page, 'filters'), /Paper’s car is not drawn: without a delay between its trucks .* its filters are flat, all of the track's profile reaching the bounce \(1 at every frequency\) and none of it the pitch \(0\)\./);
  // The modes: each design's modes on the rows of the current car's, their frequencies in the
  // readout's names and the description.
  const modes = await ghostNames('modes');
  for (const who of ['design A (', 'paper’s car']) {
    assert.ok(modes.some((n) => n.startsWith(who) && /: mode 1: [\d.]+ Hz, ζ = [\d.]+ \(body bounce\)$/.test(n)), `${who}: ${modes}`);
  }
  assert.match(await desc(page, 'modes'), /Each other design’s mode is drawn thin grey on the row of the current car’s mode led by the same coordinate/);
  assert.match(await desc(page, 'modes'), /design A \([^)]*\): mode 1: [\d.]+ Hz, ζ = [\d.]+ \(body bounce\); mode 2: /);
  // The pin (n_s 0.085) is not the current car (n_s 0.2): its bounce mode's shape differs.
  const bounce = await page.evaluate(async () => {
    const f = (await import('/www/figures.js')).figures.get('modes');
    const own = f.plot.series.find((/** @type {any} */ s) => !s.ghost && !s.faint && s.name.startsWith('mode 1:'));
    const ghost = f.plot.series.find((/** @type {any} */ s) => s.ghost && s.name.startsWith('design A (') && s.name.includes(': mode 1:'));
    return { own: own.name, ghost: ghost.name, differs: own.y.some((/** @type {number} */ v, /** @type {number} */ i) => Math.abs(v - ghost.y[i]) > 1e-9) };
  });
  assert.notEqual(bounce.ghost.slice(bounce.ghost.indexOf(': mode 1:') + 2), bounce.own, 'the ghost has its own frequency and damping');
  assert.ok(bounce.differs, JSON.stringify(bounce));
  // Fixed axes on the extended figures: Fig. 3's range is kept after another change.
  await page.check('#fix-axes');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const fixed = (await hashParams(page)).yaxes ?? '';
  const m3 = /(?:^|,)3:([^:,]+):([^:,]+)/.exec(fixed);
  assert.ok(m3, fixed);
  // The extended car's own figures too.
  assert.match(fixed, /(?:^|,)filters:[^:,]+:[^:,]+(,|$)/);
  assert.match(fixed, /(?:^|,)modes:[^:,]+:[^:,]+(,|$)/);
  await page.fill('#field-ns', '0.05');
  await page.press('#field-ns', 'Enter');
  await page.locator('#fig-3').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => /Axes fixed/.test(document.querySelector('#fig-3 .desc')?.textContent ?? ''), null, { timeout: 20000 });
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const y = (await frameOf(page, '3'))?.y_range;
  assert.ok(y && Math.abs(y[0] - Number(m3[1])) <= 1e-9 * Math.max(1, Math.abs(y[0])) && Math.abs(y[1] - Number(m3[2])) <= 1e-9 * y[1], `${y} vs ${m3}`);
  // And the mode shapes' range (the modes' stack) is kept too.
  const mm = /(?:^|,)modes:([^:,]+):([^:,]+)/.exec(fixed);
  await drawAllFull(page);
  const ym = (await frameOf(page, 'modes'))?.y_range;
  assert.ok(mm && ym && Math.abs(ym[0] - Number(mm[1])) <= 1e-9 * Math.max(1, Math.abs(ym[0])) && Math.abs(ym[1] - Number(mm[2])) <= 1e-9 * Math.max(1, Math.abs(ym[1])), `${ym} vs ${mm}`);
  assert.match(await desc(page, 'modes'), /Axes fixed/);
  // The criteria side by side at the extended car's four places, with differences.
  const rows = await page.evaluate(() => [...document.querySelectorAll('#criteria tbody tr')].map((tr) => ({
    head: [tr.children[0].textContent, tr.children[1].textContent],
    values: [...tr.querySelectorAll('td[data-value]')].map((td) => Number(td.getAttribute('data-value'))),
    texts: [...tr.querySelectorAll('td[data-value]')].map((td) => td.textContent ?? ''),
  })));
  assert.equal(await page.locator('#criteria thead th').count(), 3 + 3, 'current, the pin, the paper’s car');
  const at = (/** @type {string} */ crit, /** @type {string} */ where) => rows.find((r) => r.head[0]?.startsWith(crit) && r.head[1] === where);
  for (const where of ['front end', 'car centre', 'rear end', 'transformer']) {
    assert.ok(at('largest peak', where) && at('rms', where), `${where}: ${rows.map((r) => r.head.join(' at ')).join('; ')}`);
  }
  for (const where of ['front end', 'car centre', 'rear end']) assert.ok(at('a_w', where) && at('W_z', where), where);
  assert.equal(at('a_w', 'transformer'), undefined);
  // The pitch and the delay: the current car's rear end is not its front end; the paper's car
  // (its own model, symmetric) has one value at both ends.
  const front = /** @type {any} */ (at('rms', 'front end'));
  const rear = /** @type {any} */ (at('rms', 'rear end'));
  assert.ok(Math.abs(front.values[0] - rear.values[0]) > 1e-3 * front.values[0], `${front.values[0]} vs ${rear.values[0]}`);
  assert.ok(Math.abs(front.values[2] - rear.values[2]) <= 1e-12 * front.values[2], `${front.values[2]} vs ${rear.values[2]}`);
  // The pin (n_s 0.085) against the current car (n_s 0.05): a difference in brackets.
  assert.match(front.texts[1], /\([+−-][\d.]+, [+−-][\d.]+ %\)/, front.texts[1]);
  assert.ok(front.values[1] !== front.values[0]);
  // A second path to the current car's rms: the summary line (extended_summary), in g to 3 digits.
  const summary = await page.locator('#summary').textContent() ?? '';
  for (const [where, row] of [['front end', front], ['rear end', rear]]) {
    const m = new RegExp(`${where}[^;]*?rms ([\\d.]+) g`).exec(summary);
    assert.ok(m, `${where} in ${summary}`);
    assert.ok(Math.abs(Number(m[1]) - row.values[0]) <= 0.006 * row.values[0], `${where}: ${m[1]} vs ${row.values[0]}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});
