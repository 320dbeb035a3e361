// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: The page loads and draws every figure; the standalone file from file://; offline after one visit.
//   node --test tests/browser/load.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { DIST, OUT, PHONE, FIGURE_IDS, PAPER, SETTLE_WAIT_MS, base, serve, stop, openPage, waitReady, canvasStats, assertDrawn, fieldValue, alertsText, near, profileCsv, setup } from './helpers.mjs';

setup();

test('1. loads with no console error, no banner, every figure drawn (desktop and phone)', { timeout: 40000 }, async () => {
  const { context, page, errors, dialogs } = await openPage();
  await page.goto(base);
  await waitReady(page);
  const canvases = await page.$$eval('canvas[data-figure]', (cs) => cs.map((c) => c.dataset.figure));
  // The Pareto front's canvas waits, hidden, for a front to be computed; the extended car's own
  // figures (the geometric filters, the modes, after Fig. 3) wait, hidden, for that model.
  assert.deepEqual(canvases, [FIGURE_IDS[0], 'filters', 'modes', ...FIGURE_IDS.slice(1), 'front']);
  assert.equal(await page.locator('#fig-front').isHidden(), true);
  assert.equal(await page.locator('#fig-filters').isHidden(), true);
  assert.equal(await page.locator('#fig-modes').isHidden(), true);
  assertDrawn(await canvasStats(page));
  const a = await alertsText(page);
  assert.equal(a.bannerHidden, true, `banner shown: ${a.banner}`);
  assert.equal(a.messages, '');
  assert.deepEqual(a.fieldErrors, []);
  // Every control shows the paper's value (US units).
  for (const [k, v] of Object.entries(PAPER)) near(await fieldValue(page, k), v, 1e-9, k);
  await page.screenshot({ path: join(OUT, 'desktop-1280x800.png'), fullPage: true });
  // Nothing to put in the hash at the paper's values.
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => location.hash), '');
  assert.deepEqual(errors, []);
  assert.deepEqual(dialogs, []);
  await context.close();

  const phone = await openPage({ viewport: PHONE, context: { isMobile: true, hasTouch: true } });
  await phone.page.goto(base);
  await waitReady(phone.page);
  assertDrawn(await canvasStats(phone.page));
  const overflow = await phone.page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  await phone.page.screenshot({ path: join(OUT, 'phone-390.png'), fullPage: true });
  assert.ok(overflow <= 1, `page is ${overflow}px wider than the 390-px phone viewport (horizontal scroll)`);
  assert.deepEqual(phone.errors, []);
  await phone.context.close();
});

test('6. the standalone dist/railcar.html works from file://', { timeout: 40000 }, async () => {
  const { context, page, errors } = await openPage({ context: { acceptDownloads: true } });
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(pathToFileURL(join(DIST, 'railcar.html')).href);
  await waitReady(page);
  assertDrawn(await canvasStats(page));
  assert.equal((await alertsText(page)).bannerHidden, true);
  // Self-contained: nothing fetched but the page itself (and data: URLs).
  const others = requests.filter((u) => !u.endsWith('/railcar.html') && !u.startsWith('data:'));
  assert.deepEqual(others, []);
  // And it still responds to a control.
  const before3 = (await canvasStats(page, ['3']))['3'].hash;
  await page.fill('input[name=ns]', '0.2');
  await page.waitForTimeout(SETTLE_WAIT_MS);
  assert.notEqual((await canvasStats(page, ['3']))['3'].hash, before3);
  await page.screenshot({ path: join(OUT, 'standalone-file.png') });
  // A profile import works there too: the worker starts from a blob: URL under the page's
  // hash-only CSP and is sent the inlined on-demand module; the SVG export uses it as well.
  await page.selectOption('#profile-distance-unit', 'm');
  await page.selectOption('#profile-elevation-unit', 'mm');
  await page.setInputFiles('#profile-file', { name: 'measured.csv', mimeType: 'text/csv', buffer: Buffer.from(profileCsv()) });
  await page.waitForFunction(() => /points over|Not imported/.test(document.querySelector('#profile-status').textContent), null, { timeout: 20000 });
  assert.match(await page.locator('#profile-status').textContent(), /measured\.csv: 4096 points over/);
  assert.equal(await page.locator('#track').inputValue(), 'measured');
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 10000 }),
    page.locator('button[data-export=svg][data-figure-id="7"]').click(),
  ]);
  assert.match(download.suggestedFilename(), /railcar-fig7\.svg/);
  const blobs = requests.filter((u) => !u.endsWith('/railcar.html') && !u.startsWith('data:') && !u.startsWith('blob:'));
  assert.deepEqual(blobs, [], 'the import fetched something');
  assert.deepEqual(errors, []);
  await context.close();
});

test('7. after one visit the app works offline (service worker)', { timeout: 45000 }, async () => {
  // A server of its own, stopped before the offline reload, so nothing can reach the network.
  const own = await serve();
  const { context, page, errors } = await openPage({ context: { serviceWorkers: 'allow' } });
  try {
    await page.goto(own.url);
    await waitReady(page);
    await page.evaluate(() => navigator.serviceWorker.ready.then(() => true));
    if (!(await page.evaluate(() => !!navigator.serviceWorker.controller))) {
      await page.reload();
      await waitReady(page);
    }
    await page.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: 10000 });
    stop(own.child);
    await context.setOffline(true);
    let docFromSW = null;
    page.on('response', (r) => {
      if (r.request().isNavigationRequest()) docFromSW = r.fromServiceWorker();
    });
    await page.reload();
    await waitReady(page);
    assert.equal(docFromSW, true, 'the page did not come from the service worker');
    assertDrawn(await canvasStats(page));
    assert.equal((await alertsText(page)).bannerHidden, true);
    await page.screenshot({ path: join(OUT, 'offline.png') });
    assert.deepEqual(errors, []);
    // The server is gone and the context offline: an uncached resource fails as a network
    // error (the cached page stands in for navigations only, never for a script or data).
    const miss = await page.evaluate(() => fetch('/nothing-here').then((r) => `status ${r.status}`, (e) => String(e)));
    assert.match(miss, /^TypeError/);
    assert.ok(errors.every((e) => e.includes('/nothing-here')), errors.join('\n'));
  } finally {
    stop(own.child);
    await context.close();
  }
});

test('8. ready is the first picture (the figures in view drawn), complete every figure after it', { timeout: 40000 }, async () => {
  const { context, page, errors } = await openPage();
  // At the moment body[data-ready] turns "true": which shown figures are in the viewport and
  // which have been drawn (a drawn figure has its description under it).
  await page.addInitScript(() => {
    new MutationObserver((_, obs) => {
      if (document.body?.dataset.ready !== 'true') return;
      obs.disconnect();
      /** @type {any} */ (window).__atReady = [...document.querySelectorAll('figure.figure')]
        .filter((f) => !(/** @type {HTMLElement} */ (f)).hidden)
        .map((f) => {
          const r = f.querySelector('canvas')?.getBoundingClientRect();
          return { id: f.id, inView: !!r && r.bottom > 0 && r.top < innerHeight, drawn: (f.querySelector('p.desc')?.textContent ?? '') !== '' };
        });
    }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  });
  await page.goto(base);
  await waitReady(page);
  const atReady = /** @type {{ id: string, inView: boolean, drawn: boolean }[]} */ (await page.evaluate(() => /** @type {any} */ (window).__atReady));
  const inView = atReady.filter((f) => f.inView);
  assert.ok(inView.length >= 1, `a figure in view at ready: ${JSON.stringify(atReady)}`);
  assert.deepEqual(inView.filter((f) => !f.drawn), [], 'every figure in view is drawn at ready');
  // What is out of view waits for after ready (drawn when the page is idle).
  assert.ok(atReady.some((f) => !f.inView && !f.drawn), `figures out of view wait: ${JSON.stringify(atReady)}`);
  // At complete, every shown figure is drawn, after ready.
  const undrawn = await page.$$eval('figure.figure:not([hidden])', (fs) => fs.filter((f) => (f.querySelector('p.desc')?.textContent ?? '') === '').map((f) => f.id));
  assert.deepEqual(undrawn, []);
  assertDrawn(await canvasStats(page));
  const [ready, complete] = await page.evaluate(() => ['railcar:ready', 'railcar:complete'].map((n) => performance.getEntriesByName(n)[0]?.startTime ?? NaN));
  assert.ok(ready < complete, `ready ${ready} ms before complete ${complete} ms`);
  assert.deepEqual(errors, []);
  await context.close();
});
