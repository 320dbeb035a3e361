// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: The reproduction of the paper and the design searches: cyclic, joint, the Pareto front, superseded runs.
//   node --test tests/browser/design.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { OUT, SETTLE_WAIT_MS, base, csvBody, openPage, waitReady, canvasStats, assertDrawn, hashParams, fieldValue, near, waitDesign, recordProgress, setup } from './helpers.mjs';

setup();

test('9. reproduce the paper and optimise', { timeout: 40000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(base);
  await waitReady(page);
  await page.click('#run-reproduce');
  await page.locator('#reproduce-status').filter({ hasText: /published values computed/ }).waitFor({ timeout: 20000 });
  const tables = await page.$$eval('#reproduce-tables table', (ts) => /** @type {HTMLTableElement[]} */ (ts).map((t) => ({
    caption: t.caption?.textContent ?? '',
    rows: t.tBodies[0].rows.length,
    cols: t.tHead.rows[0].cells.length,
  })));
  assert.equal(tables.length, 3, JSON.stringify(tables));
  assert.match(tables[0].caption, /^Table I\b/);
  assert.match(tables[1].caption, /^Table II\b/);
  assert.deepEqual([tables[0].rows, tables[0].cols, tables[1].rows, tables[1].cols], [3, 4, 3, 5]);
  assert.ok(tables[2].rows > 0);
  const status = await page.locator('#reproduce-status').textContent();
  assert.match(status, /all agree/, status);
  assert.doesNotMatch(await page.locator('#reproduce-tables').textContent(), /—|NaN|undefined/);
  await page.locator('#reproduce').screenshot({ path: join(OUT, 'reproduce.png') });

  await page.selectOption('#criterion', 'peak');
  await page.selectOption('#location', 'end');
  assert.equal(await page.locator('#apply-optimum').isDisabled(), true);
  await page.click('#run-optimise');
  await page.locator('#optimise-result').filter({ hasText: /^Cyclic optimum/ }).waitFor({ timeout: 20000 });
  const result = await page.locator('#optimise-result').textContent();
  assert.match(result, /n_s = /, result);
  assert.equal(await page.locator('#optimise-history').isHidden(), false);
  assert.ok((await page.locator('#optimise-history tbody tr').count()) > 0);
  const nsBefore = await fieldValue(page, 'ns');
  assert.equal(await page.locator('#apply-optimum').isDisabled(), false);
  await page.click('#apply-optimum');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  const nsAfter = await fieldValue(page, 'ns');
  assert.notEqual(nsAfter, nsBefore);
  const shown = Number(/n_s = ([\d.]+)/.exec(result)[1]);
  near(nsAfter, shown, 1e-3, 'n_s applied vs the result text');
  assert.ok('ns' in (await hashParams(page)), 'the applied optimum is not in the hash');
  assert.deepEqual(errors, []);
  await context.close();
});

test('13. joint optimisation in the worker: progress, cancel, apply, and its share link re-runs it', { timeout: 90000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#input=random`);
  await waitReady(page);
  await page.selectOption('#criterion', 'rms');
  await page.selectOption('#location', 'centre');
  // A bad bound is named and changes nothing.
  await page.fill('#field-ns_lo', '2');
  const fieldErr = await page.locator('.field[data-key="ns_lo"] .field-error').textContent();
  assert.match(fieldErr, /^ns: .*low < high/, fieldErr);
  await page.fill('#field-ns_lo', '0');

  // The front takes long enough to be cancelled half way.
  await recordProgress(page);
  await page.click('#run-front');
  await page.waitForFunction(() => /** @type {HTMLProgressElement} */ (document.querySelector('#design-progress')).value > 0.1, null, { timeout: 20000 });
  assert.equal(await page.locator('#design-busy').isVisible(), true);
  await page.click('#cancel-design');
  assert.equal(await waitDesign(page, ['cancelled']), 'cancelled');
  assert.match(await page.locator('#optimise-result').textContent(), /Cancelled/);
  assert.equal(await page.locator('#design-busy').isHidden(), true);
  assert.equal(await page.locator('#fig-front').isHidden(), true);
  assert.ok(!('run' in (await hashParams(page))), 'a cancelled run is not in the link');

  // The joint search to its end; the page stays responsive meanwhile.
  await recordProgress(page);
  await page.click('#run-joint');
  const frameGaps = await page.evaluate(() => new Promise((resolve) => {
    let last = performance.now();
    let worst = 0;
    const tick = (t) => {
      worst = Math.max(worst, t - last);
      last = t;
      if (document.body.dataset.design === 'running') requestAnimationFrame(tick);
      else resolve(worst);
    };
    requestAnimationFrame(tick);
  }));
  assert.equal(await waitDesign(page), 'done');
  assert.ok(frameGaps < 250, `the page froze for ${frameGaps} ms during the search`);
  const progress = await page.evaluate(() => window.__progress);
  assert.ok(progress.length > 0 && progress.every((v, i) => i === 0 || v >= progress[i - 1]), JSON.stringify(progress));
  const result = await page.locator('#optimise-result').textContent();
  assert.match(result, /^Joint optimum: f_g = [\d.]+ Hz, n_g = [\d.]+, n_s = [\d.]+; rms = [\d.]+ /, result);
  assert.match(result, /(lower than|the same as) the cyclic procedure/, result);
  const rows = await page.$$eval('#joint-table tbody tr', (trs) => trs.map((tr) => [.../** @type {HTMLTableRowElement} */ (tr).cells].map((c) => c.textContent)));
  assert.deepEqual(rows.map((r) => r[0].split(' ')[0]), ['cyclic', 'joint', 'Den']);
  // The joint value is never above the cyclic one; the paper's rms-centre n_s is 0.175.
  assert.ok(Number(rows[1][4]) <= Number(rows[0][4]), JSON.stringify(rows));
  near(rows[1][3], 0.175, 0.01, 'joint n_s at the centre (high estimate, rms)');
  assert.equal(await page.locator('#sensitivity-table tbody tr').count(), 6);
  assert.match(await page.locator('#fig-14 .desc').textContent(), /optimised car/);
  const link = await hashParams(page);
  assert.equal(link.run, 'joint');
  assert.equal(link.crit, 'rms');
  assert.equal(link.loc, 'centre');
  assert.equal(link.run_from, '4.65,0.18,0.085');

  // Apply: the car takes the joint optimum, and the link keeps the run.
  await page.click('#apply-optimum');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  near(await fieldValue(page, 'fg'), Number(rows[1][1]), 2e-3, 'f_g applied');
  near(await fieldValue(page, 'ns'), Number(rows[1][3]), 2e-4, 'n_s applied');
  const applied = page.url();
  assert.ok('ns' in (await hashParams(page)) && (await hashParams(page)).run === 'joint', applied);

  // The link reopens the same result on a fresh page.
  const again = await openPage();
  await again.page.goto(applied);
  await waitReady(again.page);
  assert.equal(await waitDesign(again.page), 'done');
  assert.equal(await again.page.locator('#optimise-result').textContent().then((t) => t.replace(/, [\d.]+ ms\./, '')), result.replace(/, [\d.]+ ms\./, ''));
  assert.equal(await again.page.locator('#criterion').inputValue(), 'rms');
  assert.equal(await again.page.locator('#location').inputValue(), 'centre');
  near(await fieldValue(again.page, 'ns'), Number(rows[1][3]), 2e-4, 'n_s from the link');
  await again.page.locator('#optimise').screenshot({ path: join(OUT, 'design.png') }).catch(() => {});
  assert.deepEqual(again.errors, []);
  await again.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test('14. the Pareto front: drawn with the paper\'s choices, a design picked on it, exports', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  // Sine peak-min over n_s alone at f_g 4.65, n_g 0.18: the paper's own compromise.
  await page.goto(`${base}#vary=ns`);
  await waitReady(page);
  await page.click('#run-front');
  assert.equal(await waitDesign(page), 'done');
  const text = await page.locator('#optimise-result').textContent();
  const ns = [...text.matchAll(/n_s = ([\d.]+)/g)].map((m) => Number(m[1]));
  near(ns[0], 0.114, 0.003, 'the centre end of the front (paper: 0.114)');
  near(ns[1], 0.057, 0.003, 'the car end of the front (paper: 0.057)');
  await page.locator('#fig-front').scrollIntoViewIfNeeded();
  await page.waitForTimeout(300);
  assertDrawn(await canvasStats(page, ['front']), ['front']);
  await page.locator('#fig-front').screenshot({ path: join(OUT, 'front.png') });
  assert.equal((await hashParams(page)).run, 'front');
  // Clicking on the front picks that design.
  const box = await page.locator('canvas[data-figure="front"]').boundingBox();
  const point = await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas[data-figure="front"]'));
    return { w: c.width / c.clientWidth };
  });
  assert.ok(point.w > 0);
  let picked = '';
  for (let fx = 0.2; fx <= 0.8 && !picked.startsWith('Picked'); fx += 0.05) {
    for (let fy = 0.1; fy <= 0.9 && !picked.startsWith('Picked'); fy += 0.05) {
      await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
      picked = await page.locator('#optimise-result').textContent();
    }
  }
  assert.match(picked, /^Picked on the front: f_g = 4\.65 Hz, n_g = 0\.18, n_s = [\d.]+/, picked);
  assert.equal(await page.locator('#apply-optimum').isDisabled(), false);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#fig-front button[data-export="csv"]')]);
  const csv = readFileSync(await download.path(), 'utf8');
  assert.match(csvBody(csv).body.split('\n')[0], /car centre/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('15. a new search supersedes a running one; a link to another car drops the result', { timeout: 60000 }, async () => {
  const { context, page, errors } = await openPage();
  await page.goto(`${base}#crit=peak&loc=seats&seats=0.3%3A1%2C0.5%3A2%2C0.7%3A1`);
  await waitReady(page);
  assert.equal(await page.locator('#seats-field').isVisible(), true);
  await page.click('#run-front');
  await page.waitForFunction(() => /** @type {HTMLProgressElement} */ (document.querySelector('#design-progress')).value > 0.05, null, { timeout: 20000 });
  await page.click('#run-joint');
  assert.equal(await waitDesign(page), 'done');
  const result = await page.locator('#optimise-result').textContent();
  assert.match(result, /^Joint optimum: .*largest peak = /, result);
  assert.equal(await page.locator('#design-busy').isHidden(), true);
  assert.equal(await page.locator('#fig-front').isHidden(), true);
  assert.equal((await hashParams(page)).run, 'joint');
  assert.equal((await hashParams(page)).loc, 'seats');
  // A link to another car, with no result: the old result goes.
  await page.evaluate(() => { location.hash = 'ns=0.3'; });
  await page.waitForFunction(() => /** @type {HTMLElement} */ (document.querySelector('#joint-table')).hidden, null, { timeout: 5000 });
  assert.equal(await page.locator('#apply-optimum').isDisabled(), true);
  assert.equal(await page.locator('#optimise-result').textContent(), '');
  near(await fieldValue(page, 'ns'), 0.3, 1e-9, 'n_s from the new link');
  assert.deepEqual(errors, []);
  await context.close();
});
