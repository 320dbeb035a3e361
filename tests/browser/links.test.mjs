// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: Share links: restored, view=, values that depend on each other, a hostile link.
//   node --test tests/browser/links.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { OUT, KG_PER_LB, M_PER_FT, PAPER, SETTLE_WAIT_MS, base, openPage, waitReady, canvasStats, assertDrawn, hashParams, fieldValue, alertsText, near, setup, openReady } from './helpers.mjs';

setup();

test('3. a share link restores every control, with no alert', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openReady('fg=4.3&ng=0.25&ns=0.12&input=random&n=2.64&fmax=12&units=si&car_lb=160000');
  // SI fields in the digits of the link's values, at least 3 (www/units.js convertedValue).
  near(await fieldValue(page, 'car_lb'), 160000 * KG_PER_LB, 50, 'car weight (kg)'); // 72574.779, shown 72600
  near(await fieldValue(page, 'tr_lb'), PAPER.tr_lb * KG_PER_LB, 5, 'transformer weight (kg)'); // 5896.7, shown 5900
  near(await fieldValue(page, 'length_ft'), PAPER.length_ft * M_PER_FT, 0.05, 'length (m)'); // 25.908, shown 25.9
  near(await fieldValue(page, 'truck_ft'), PAPER.truck_ft * M_PER_FT, 0.005, 'suspension point (m)'); // 3.81
  near(await fieldValue(page, 'fs'), 1, 1e-12, 'f_s');
  near(await fieldValue(page, 'fb'), 5, 1e-12, 'f_B');
  near(await fieldValue(page, 'fg'), 4.3, 1e-12, 'f_g');
  near(await fieldValue(page, 'ng'), 0.25, 1e-12, 'n_g');
  near(await fieldValue(page, 'ns'), 0.12, 1e-12, 'n_s');
  near(await page.locator('input[type=range][data-key=fg]').inputValue(), 4.3, 1e-9, 'f_g slider');
  assert.equal(await page.locator('select[name=input]').inputValue(), 'random');
  near(await fieldValue(page, 'n'), 2.64, 1e-12, 'n');
  near(await fieldValue(page, 'fmin'), 0, 0, 'fmin');
  near(await fieldValue(page, 'fmax'), 12, 0, 'fmax');
  near(await fieldValue(page, 'rms_fmin'), 0, 0, 'rms_fmin');
  near(await fieldValue(page, 'rms_fmax'), 10, 0, 'rms_fmax');
  assert.equal(await page.locator('select[name=units]').inputValue(), 'si');
  const a = await alertsText(page);
  assert.equal(a.messages, '', `#messages: ${a.messages}`);
  assert.deepEqual(a.fieldErrors, []);
  assert.equal(a.bannerHidden, true);
  assertDrawn(await canvasStats(page));
  // Random input: the summary speaks of the output PSD with this slope.
  assert.match(await page.locator('#summary').textContent(), /Random input n = 2\.64/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('3b. view= in a link brings that figure into view', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openReady('view=6');
  await page.waitForTimeout(300);
  const r = await page.evaluate(() => {
    const b = document.querySelector('#fig-6').getBoundingClientRect();
    return { top: b.top, bottom: b.bottom, h: innerHeight, y: scrollY };
  });
  assert.ok(r.y > 0, 'page did not scroll');
  assert.ok(r.top < r.h && r.bottom > 0, `Fig. 6 not in view: ${JSON.stringify(r)}`);
  assert.equal((await alertsText(page)).messages, '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('3c. link values that depend on each other, and the reproduce button, keep the state', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openPage();
  // fmin=20 is only valid once fmax=30 is read, length 20 ft only once x_t = 5 ft is.
  const hash = 'fmin=20&fmax=30&truck_ft=5&length_ft=20&car_lb=200000';
  await page.goto(`${base}#${hash}`);
  await waitReady(page);
  const values = () => page.evaluate(() => ['fmin', 'fmax', 'truck_ft', 'length_ft', 'car_lb'].map((k) => Number(/** @type {HTMLInputElement} */ (document.querySelector(`[name="${k}"]`)).value)));
  assert.deepEqual(await values(), [20, 30, 5, 20, 200000]);
  assert.equal((await alertsText(page)).messages, '');
  await page.click('#goto-reproduce');
  await page.waitForTimeout(600);
  assert.deepEqual(await values(), [20, 30, 5, 20, 200000], 'the reproduce button reset the state');
  assert.equal(await page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('view')), 'reproduce');
  assert.equal((await alertsText(page)).messages, '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('4. a hostile link is listed as text, the good value applied, nothing injected', { timeout: 30000 }, async () => {
  const { context, page, errors, dialogs } = await openReady('fg=<img src=x onerror=alert(1)>&ng=-1&points=100000000&bogus=1&ns=0.1');
  await page.waitForTimeout(300);
  const items = await page.$$eval('#messages li', (lis) => lis.map((li) => li.textContent));
  const listed = (re) => items.some((t) => re.test(t));
  assert.ok(listed(/^fg=/), `fg not listed: ${JSON.stringify(items)}`);
  assert.ok(listed(/^ng=-1\b/), `ng not listed: ${JSON.stringify(items)}`);
  assert.ok(listed(/^points=100000000\b/), `points not listed: ${JSON.stringify(items)}`);
  assert.ok(listed(/bogus/), `bogus not listed: ${JSON.stringify(items)}`);
  assert.equal(items.length, 4, `expected exactly the 4 bad keys: ${JSON.stringify(items)}`);
  assert.ok(!listed(/^ns=/), 'ns=0.1 listed as bad');
  // The markup is shown as text, not parsed.
  assert.ok(items.some((t) => t.includes('<img src=x onerror=alert(1)>')), 'the fg value is not shown verbatim');
  assert.equal(await page.evaluate(() => document.querySelectorAll('img, [onerror]').length), 0, 'an element was injected');
  assert.equal(await page.getAttribute('#messages', 'role'), 'alert');
  // ns applied, the rejected ones kept at the paper's values.
  near(await fieldValue(page, 'ns'), 0.1, 1e-12, 'n_s');
  near(await fieldValue(page, 'fg'), PAPER.fg, 1e-12, 'f_g');
  near(await fieldValue(page, 'ng'), PAPER.ng, 1e-12, 'n_g');
  assert.equal((await alertsText(page)).bannerHidden, true);
  assertDrawn(await canvasStats(page));
  await page.screenshot({ path: join(OUT, 'hostile-link.png') });
  // Still working: a control moves the hash.
  await page.fill('input[name=ns]', '0.15');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const h = await hashParams(page);
  assert.equal(h.ns, '0.15', `hash: ${JSON.stringify(h)}`);
  assert.ok(!('bogus' in h) && !('points' in h) && !('fg' in h), `bad keys kept in the hash: ${JSON.stringify(h)}`);
  await page.waitForTimeout(200); // any late onerror would have fired by now
  assert.deepEqual(dialogs, [], 'a dialog was opened');
  assert.deepEqual(errors, []);
  await context.close();
});
