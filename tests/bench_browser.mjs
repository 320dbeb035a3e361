// @ts-check
// Browser benchmark of the built page (dist/) in headless Chromium at 1280×800.
//   node tests/bench_browser.mjs [--ready-only]   (./build.sh bench builds dist/ first and runs it)
//   RAILCAR_DIST=DIR node tests/bench_browser.mjs  another build (e.g. an older checkout's dist/)
// --ready-only: the three start-up rows only (for before/after runs interleaved in one session).
// Prints ONE JSON line:
//   ready_ms               navigation start → body[data-ready=true], median of fresh loads
//                          (each in a new browser context of one running browser: cold HTTP
//                          cache, no service worker)
//   cold_ready_ms          the same, each load in a newly launched browser with a fresh user-data
//                          directory (nothing cached anywhere: HTTP cache, V8's code cache, the
//                          wasm cache), median of five
//   cold_ready_throttled_ms   cold_ready_ms with Chromium's CPU throttled 2× (CDP
//                          Emulation.setCPUThrottlingRate, rate 2, set on the blank page before
//                          the navigation starts): a conservative stand-in for issue 12's 2-core
//                          2.0 GHz Xeon (≤ 1 s), which is not at hand; median of five
//   cold_throttle_ratio    how much slower a fixed JS loop ran in those throttled pages than in
//                          the unthrottled cold ones after ready (medians): the throttle held
//   ready_marks, cold_ready_marks, cold_ready_throttled_marks   medians of the page's own marks
//                          for those loads (ms from navigation start): DOMContentLoaded,
//                          railcar:wasm-ready, railcar:ready (the first picture: the figures in
//                          view drawn, the controls live), railcar:complete (every figure drawn,
//                          those out of view as drafts when idle, and the kept profile read)
//   animation_frame_median_ms, animation_frame_p90_ms   issue 13's animation frame (≤ 4 ms):
//                          the car animated over a 20-s ride at 1× for 3 s, each frame's cost
//                          (the core's frame and the canvas strokes; tests/animation_frames.mjs,
//                          as tests/browser/animation.test.mjs measures it)
//   redraw_median_ms,      input event → the visible figures redrawn at draft resolution
//   redraw_p95_ms          (the page's own metricsLog), over a sweep of the f_g slider
//   full_redraw_median_ms  time spent drawing the visible figures at full resolution in the
//                          frame after the settle pause (one rAF callback, timed in the page)
//   settled_median_ms      input event → that full-resolution redraw finished (includes the
//                          page's 250 ms settle pause)
//   transfer_gzip_kb       the served app gzipped at level 9 (HTML, JS, CSS, wasm in dist/,
//                          without the standalone railcar.html), in KiB
// plus the sample counts and the figures that were in view.
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS as ARGS, startServer, stopServer, waitReady } from './serve.mjs';
import { classify } from '../tools/first-load.mjs';
import { frameStats, playAndMeasure } from './animation_frames.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const DIST = process.env.RAILCAR_DIST || join(ROOT, 'dist');
const READY_ONLY = process.argv.includes('--ready-only');
const VIEWPORT = { width: 1280, height: 800 };
const LOADS = 5;
const COLD_LOADS = 5;
const SWEEP = 100; // slider values, f_g 4.0 → 5.3
const SWEEP_GAP_MS = 60;
const FULL_RUNS = 8; // single input events, each followed by the settle redraw
/** The cold loads' CPU throttling: a CPU this many times slower (CDP Emulation.setCPUThrottlingRate). */
const THROTTLE_RATE = 2;
/** The animated ride: the paper's car over FRA class 4, 20 s (as tests/browser/animation.test.mjs). */
const ANIMATION_RIDE = 'input=random&track=fra4&ride=track&ride_s=20';

const median = (xs) => quantile(xs, 0.5);
function quantile(xs, q) {
  if (!xs.length) return null;
  const s = [...xs].sort((a, b) => a - b);
  const i = (s.length - 1) * q;
  const lo = Math.floor(i);
  const hi = Math.ceil(i);
  return s[lo] + (s[hi] - s[lo]) * (i - lo);
}
const r1 = (x) => (x == null ? null : Math.round(x * 10) / 10);


// What a visit loads before the page is ready, gzipped at level 9: the served app (HTML, JS, CSS,
// wasm) without the standalone railcar.html and without what is fetched on first use (the profile
// worker, the import and SVG-export wasm, the on-demand controls and tables, and the chunks only
// they import: tools/first-load.mjs), which the service worker caches after the page is ready.
function transferGzipKiB() {
  const files = [...classify(DIST)].filter(([f, g]) => g === 'page' && /\.(html|js|mjs|css|wasm)$/.test(f)).map(([f]) => f);
  let total = 0;
  for (const f of files) total += gzipSync(readFileSync(join(DIST, f)), { level: 9 }).length;
  return { kib: total / 1024, files };
}

// In every page, before its scripts: the time body[data-ready] turns "true", and the duration of
// every requestAnimationFrame callback (the page draws its figures in rAF callbacks).
function instrument() {
  window.__bench = { readyAt: null, frames: [] };
  new MutationObserver((_, obs) => {
    if (document.body?.dataset.ready === 'true') {
      window.__bench.readyAt = performance.now();
      obs.disconnect();
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((ts) => {
    const t0 = performance.now();
    try {
      cb(ts);
    } finally {
      window.__bench.frames.push({ start: t0, end: performance.now() });
    }
  });
}

/**
 * Ready and complete, or ready for a build older than session 11 (no data-complete).
 * @param {import('playwright-core').Page} page
 */
const waitStarted = (page) => waitReady(page, { timeout: 30000, beforeComplete: true });

/** @param {import('playwright-core').BrowserContext} context */
async function pageOf(context) {
  await context.addInitScript(instrument);
  const page = context.pages()[0] ?? await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  return { context, page, errors };
}

/** @param {import('playwright-core').Browser} browser */
async function newPage(browser) {
  return pageOf(await browser.newContext({ viewport: VIEWPORT, serviceWorkers: 'block' }));
}

/**
 * One load to ready: {ready, dcl, wasm} in ms from navigation start (the page's own marks where
 * it sets them, else the observer's time).
 * @param {{ context: any, page: import('playwright-core').Page, errors: string[] }} p @param {string} url
 */
async function loadOnce({ context, page, errors }, url) {
  await page.goto(url);
  await waitStarted(page);
  const t = await page.evaluate(() => {
    // A fixed loop after ready: its time, throttled against not, says the throttle held.
    const t0 = performance.now();
    let x = 0;
    for (let i = 0; i < 2e7; i++) x = (x + i * i) % 1000003;
    const loop = performance.now() - t0 + (x < 0 ? 1 : 0);
    return {
      ready: performance.getEntriesByName('railcar:ready')[0]?.startTime ?? window.__bench.readyAt,
      wasm: performance.getEntriesByName('railcar:wasm-ready')[0]?.startTime ?? null,
      complete: performance.getEntriesByName('railcar:complete')[0]?.startTime ?? null,
      dcl: /** @type {PerformanceNavigationTiming} */ (performance.getEntriesByType('navigation')[0])?.domContentLoadedEventStart ?? null,
      loop,
    };
  });
  if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
  await context.close();
  return t;
}

/** @param {{ ready: number, wasm: number | null, dcl: number | null, complete: number | null }[]} loads */
const marks = (loads) => ({
  dcl_ms: r1(median(loads.map((l) => l.dcl).filter((x) => x != null))),
  wasm_ready_ms: r1(median(loads.map((l) => l.wasm).filter((x) => x != null))),
  ready_ms: r1(median(loads.map((l) => l.ready))),
  complete_ms: r1(median(loads.map((l) => l.complete).filter((x) => x != null))),
});

/** Warm browser, fresh context each load. @param {import('playwright-core').Browser} browser @param {string} url */
async function measureReady(browser, url) {
  const loads = [];
  for (let i = 0; i < LOADS; i++) loads.push(await loadOnce(await newPage(browser), url));
  return loads;
}

/**
 * A newly launched browser with an empty user-data directory for each load; with `throttle`, its
 * CPU `throttle` times slower from before the navigation starts (the CDP session made on the
 * blank page, the rate set, then the page navigated).
 * @param {string} url @param {number} [throttle]
 */
async function measureColdReady(url, throttle = 1) {
  const loads = [];
  for (let i = 0; i < COLD_LOADS; i++) {
    const dir = mkdtempSync(join(tmpdir(), 'railcar-cold-'));
    try {
      const context = await chromium.launchPersistentContext(dir, {
        executablePath: CHROMIUM, args: ARGS, viewport: VIEWPORT, serviceWorkers: 'block',
      });
      try {
        const p = await pageOf(context);
        if (throttle !== 1) {
          const cdp = await context.newCDPSession(p.page);
          await cdp.send('Emulation.setCPUThrottlingRate', { rate: throttle });
        }
        loads.push(await loadOnce(p, url));
      } finally {
        await context.close();
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }
  return loads;
}

async function measureRedraw(browser, url) {
  const { context, page, errors } = await newPage(browser);
  await page.goto(url);
  await waitStarted(page);
  await page.waitForTimeout(800); // the first settle / visibility redraws are done
  const visible = await page.evaluate(() => [...document.querySelectorAll('canvas[data-figure]')]
    .filter((c) => {
      const r = c.getBoundingClientRect();
      return r.bottom > 0 && r.top < innerHeight && r.right > 0 && r.left < innerWidth;
    })
    .map((c) => /** @type {HTMLCanvasElement} */ (c).dataset.figure));

  // (b) draft: sweep the f_g slider, one input event every 60 ms.
  const draft = await page.evaluate(async ({ n, gap }) => {
    const { metricsLog } = await import('/www/app.js');
    const slider = /** @type {HTMLInputElement} */ (document.querySelector('input[type=range][data-key=fg]'));
    const start = metricsLog.length;
    for (let i = 0; i < n; i++) {
      slider.value = String(4.0 + (1.3 * i) / (n - 1));
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise((r) => setTimeout(r, gap));
    }
    await new Promise((r) => setTimeout(r, 100));
    return metricsLog.slice(start);
  }, { n: SWEEP, gap: SWEEP_GAP_MS });
  await page.waitForTimeout(800);

  // Full resolution: one input event, then wait past the settle; the last frame that ran
  // after the settle pause is the full-resolution redraw.
  const full = [];
  const settled = [];
  for (let i = 0; i < FULL_RUNS; i++) {
    const r = await page.evaluate(async (v) => {
      const slider = /** @type {HTMLInputElement} */ (document.querySelector('input[type=range][data-key=fg]'));
      const before = window.__bench.frames.length;
      slider.value = String(v);
      const ev = new Event('input', { bubbles: true });
      slider.dispatchEvent(ev);
      await new Promise((res) => setTimeout(res, 900));
      const frames = window.__bench.frames.slice(before);
      // Frames that did work (draws take milliseconds; idle rAFs from elsewhere take ~0).
      const busy = frames.filter((f) => f.end - f.start > 0.5);
      const settle = busy.filter((f) => f.start - ev.timeStamp >= 240).at(-1);
      return settle ? { full: settle.end - settle.start, settled: settle.end - ev.timeStamp, frames: busy.length } : null;
    }, 4.2 + 0.1 * i);
    if (r) {
      full.push(r.full);
      settled.push(r.settled);
    }
  }
  if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
  await context.close();
  return { visible, draft, full, settled };
}

/**
 * The animation's frame: a 20-s ride run, its animation played at 1× ([`playAndMeasure`]).
 * @param {import('playwright-core').Browser} browser @param {string} url
 */
async function measureAnimation(browser, url) {
  const { context, page, errors } = await newPage(browser);
  await page.goto(`${url}#${ANIMATION_RIDE}`);
  await waitStarted(page);
  await page.waitForFunction(() => ['done', 'refused', 'cancelled'].includes(document.body.dataset.ride ?? ''), null, { timeout: 60000 });
  const ride = await page.evaluate(() => document.body.dataset.ride);
  if (ride !== 'done') throw new Error(`the animation's ride: ${ride}`);
  await page.evaluate(() => import('/www/animation.js').then((m) => m.mountAnimation()));
  await page.locator('#animation-canvas').waitFor({ state: 'visible' });
  await page.locator('#animation-canvas').scrollIntoViewIfNeeded();
  const stats = frameStats(await playAndMeasure(page));
  if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
  await context.close();
  return stats;
}

async function main() {
  for (const f of ['index.html', 'www/app.js', 'railcar_bg.wasm']) {
    if (!existsSync(join(DIST, f))) throw new Error(`dist/${f} missing: run ./build.sh build first`);
  }
  const { url, child } = await startServer(DIST);
  let browser;
  try {
    browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
    const ready = await measureReady(browser, url);
    const cold = await measureColdReady(url);
    const throttled = await measureColdReady(url, THROTTLE_RATE);
    const loops = (/** @type {{ loop: number }[]} */ loads) => median(loads.map((l) => l.loop));
    const start = {
      ready_ms: r1(median(ready.map((l) => l.ready))),
      cold_ready_ms: r1(median(cold.map((l) => l.ready))),
      cold_ready_throttled_ms: r1(median(throttled.map((l) => l.ready))),
      cold_throttle_rate: THROTTLE_RATE,
      cold_throttle_ratio: Math.round(100 * loops(throttled) / loops(cold)) / 100,
      ready_marks: marks(ready),
      cold_ready_marks: marks(cold),
      cold_ready_throttled_marks: marks(throttled),
      ready_runs_ms: ready.map((l) => r1(l.ready)),
      cold_ready_runs_ms: cold.map((l) => r1(l.ready)),
      cold_ready_throttled_runs_ms: throttled.map((l) => r1(l.ready)),
    };
    if (READY_ONLY) {
      console.log(JSON.stringify({ dist: DIST, ...start, viewport: `${VIEWPORT.width}x${VIEWPORT.height}` }));
      return;
    }
    const { visible, draft, full, settled } = await measureRedraw(browser, url);
    // The heaviest figure in view instead: Fig. 11, an rms sweep (201 rms integrals when full).
    const heavy = await measureRedraw(browser, `${url}#view=11`);
    const animation = await measureAnimation(browser, url);
    const transfer = transferGzipKiB();
    console.log(JSON.stringify({
      ...start,
      redraw_median_ms: r1(median(draft)),
      redraw_p95_ms: r1(quantile(draft, 0.95)),
      full_redraw_median_ms: r1(median(full)),
      fig11_view: heavy.visible.join(' '),
      fig11_redraw_median_ms: r1(median(heavy.draft)),
      fig11_redraw_p95_ms: r1(quantile(heavy.draft, 0.95)),
      fig11_full_redraw_median_ms: r1(median(heavy.full)),
      settled_median_ms: r1(median(settled)),
      animation_frame_median_ms: Math.round(1000 * animation.median_ms) / 1000,
      animation_frame_p90_ms: Math.round(1000 * animation.p90_ms) / 1000,
      animation_frames: animation.frames,
      transfer_gzip_kb: r1(transfer.kib),
      ready_samples: ready.length,
      cold_ready_samples: cold.length,
      redraw_samples: draft.length,
      full_redraw_samples: full.length,
      visible_figures: visible,
      viewport: `${VIEWPORT.width}x${VIEWPORT.height}`,
    }));
  } finally {
    await browser?.close();
    stopServer(child);
  }
}

main().catch((e) => {
  console.error(e?.stack || String(e));
  process.exit(1);
});
