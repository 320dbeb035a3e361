// @ts-check
// Shared by the browser tests (tests/browser/*.test.mjs): the build check, the server on 127.0.0.1,
// Chromium, and the helpers the tests use. Needs dist/ built (./build.sh build) and /usr/bin/chromium;
// each test file serves dist/ with python3's http.server on a free port for its duration;
// screenshots go to tests/output/.
import { after, before } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS as ARGS, startServer, stopServer, waitReady } from '../serve.mjs';

export { waitReady };

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const DIST = process.env.RAILCAR_DIST || join(ROOT, 'dist'); // RAILCAR_DIST: test another build
export const OUT = join(ROOT, 'tests', 'output');
/**
 * Where a test's screenshot for the docs goes: docs/NAME with RAILCAR_DOC_SCREENSHOTS=1 (to
 * refresh the pictures the README and docs/page.md show), else tests/output/NAME, so that a test
 * run leaves the tree as it was.
 * @param {string} name
 */
export const docScreenshot = (name) => (process.env.RAILCAR_DOC_SCREENSHOTS === '1' ? join(ROOT, 'docs', name) : join(OUT, name));
export const DESKTOP = { width: 1280, height: 800 };
export const PHONE = { width: 390, height: 844 };
export const FIGURE_IDS = ['3', '4', '5', '6', '7', '8', '9', '10a', '10b', '11', '12', '13a', '13b', '14'];
export const KG_PER_LB = 0.45359237;
export const M_PER_FT = 0.3048;
export const PAPER = { car_lb: 153600, tr_lb: 13000, length_ft: 85, truck_ft: 12.5, fs: 1, fb: 5, fg: 4.65, ng: 0.18, ns: 0.085 };
// Time for the settle redraw (250 ms) and the hash (300 ms) to have happened, with margin.
export const SETTLE_WAIT_MS = 1000;

/** @type {import('playwright-core').Browser} */
export let browser;
export const servers = new Set(); // child processes we started, killed by PID in after()
export let base; // http://127.0.0.1:PORT/

// --- helpers ------------------------------------------------------------------------------------

export async function serve() {
  const s = await startServer(DIST);
  servers.add(s.child);
  return s;
}

export function stop(child) {
  stopServer(child);
  servers.delete(child);
}

// A page in a new context, with its console errors, page errors and dialogs recorded.
export async function openPage({ viewport = DESKTOP, context: ctxOptions = {} } = {}) {
  const context = await browser.newContext({ viewport, ...ctxOptions });
  const page = await context.newPage();
  const errors = [];
  const dialogs = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()} (${m.location()?.url ?? ''})`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('dialog', (d) => {
    dialogs.push(`${d.type()}: ${d.message()}`);
    d.dismiss().catch(() => {});
  });
  return { context, page, errors, dialogs };
}

/**
 * openPage, then the page at `hash` (the part after base's '#'; '' for none) until it is ready:
 * the block every test file began its tests with. `init`, when given, runs in the page before
 * its own scripts (addInitScript: a recorder of what the core draws).
 * @param {string} [hash] @param {Parameters<typeof openPage>[0] & { init?: () => void }} [options]
 */
export async function openReady(hash = '', { init, ...options } = {}) {
  const opened = await openPage(options);
  if (init) await opened.page.addInitScript(init);
  await opened.page.goto(hash ? `${base}#${hash}` : base);
  await waitReady(opened.page);
  return opened;
}

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/**
 * axe-core's violations on the page as it is (every rule axe runs by default: WCAG 2.x A and AA
 * and its best practices), each as `id: ` and up to three of its nodes (with `detail`, each
 * node's failure summary too). Evaluated through the DevTools protocol, so the page's
 * Content-Security-Policy (scripts from 'self' only) stays as it is.
 * @param {import('playwright-core').Page} page @param {{ detail?: boolean }} [options]
 */
export async function axeViolations(page, { detail = false } = {}) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(AXE);
  return page.evaluate(async (detail) => {
    const r = await /** @type {any} */ (window).axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((/** @type {any} */ v) => `${v.id}: ${v.nodes.slice(0, 3).map((/** @type {any} */ n) => (detail ? `${n.target.join(' ')}: ${n.failureSummary}` : n.target.join(' '))).join('; ')}`);
  }, detail);
}

// Per canvas: size, pixels that are not (near-)white background, distinct colours (capped) and a
// hash of the whole bitmap, for "drawn" and "changed / unchanged" checks.
export async function canvasStats(page, ids = FIGURE_IDS) {
  return page.evaluate((ids) => {
    const out = {};
    for (const id of ids) {
      const c = /** @type {HTMLCanvasElement} */ (document.querySelector(`canvas[data-figure="${id}"]`));
      if (!c) {
        out[id] = null;
        continue;
      }
      const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
      const px = new Uint32Array(data.buffer);
      const colours = new Set();
      let ink = 0;
      let h = 0x811c9dc5;
      for (let i = 0; i < px.length; i++) {
        const v = px[i];
        h = Math.imul(h ^ v, 16777619);
        const r = v & 255, g = (v >>> 8) & 255, b = (v >>> 16) & 255, a = v >>> 24;
        if (a > 0 && (r < 235 || g < 235 || b < 235)) ink++;
        if (colours.size < 4096) colours.add(v);
      }
      out[id] = { width: c.width, height: c.height, pixels: px.length, ink, colours: colours.size, hash: h >>> 0 };
    }
    return out;
  }, ids);
}

export function assertDrawn(stats, ids = FIGURE_IDS) {
  for (const id of ids) {
    const s = stats[id];
    assert.ok(s, `canvas for Fig. ${id} missing`);
    assert.ok(s.width >= 200 && s.height >= 100, `Fig. ${id} canvas is ${s.width}×${s.height}`);
    // Axes, tick labels, grid and three curves: well over 1 % of the bitmap is ink.
    assert.ok(s.ink > s.pixels * 0.01, `Fig. ${id}: only ${s.ink} of ${s.pixels} pixels drawn`);
    assert.ok(s.colours > 8, `Fig. ${id}: only ${s.colours} distinct colours`);
  }
}

/**
 * An exported CSV without the `# ` lines above it (the parameters it was computed with, as
 * every export carries them): its header is then the first line. Also returns those lines.
 * @param {string} text
 */
export function csvBody(text) {
  const lines = text.split(/\r?\n/);
  const notes = [];
  while (lines.length && lines[0].startsWith('#')) notes.push(/** @type {string} */ (lines.shift()));
  return { notes, body: lines.join('\n') };
}

export const hashParams = (page) => page.evaluate(() => Object.fromEntries(new URLSearchParams(location.hash.slice(1))));
export const fieldValue = (page, name) => page.locator(`[name="${name}"]`).first().inputValue();

export async function alertsText(page) {
  return page.evaluate(() => ({
    messages: document.querySelector('#messages').textContent.trim(),
    fieldErrors: [...document.querySelectorAll('.field-error[role=alert]')].map((e) => e.textContent.trim()).filter(Boolean),
    bannerHidden: /** @type {HTMLElement} */ (document.querySelector('#banner')).hidden,
    banner: document.querySelector('#banner').textContent.trim(),
  }));
}

export function near(actual, expected, tol, what) {
  assert.ok(Math.abs(Number(actual) - expected) <= tol, `${what}: got ${actual}, expected ≈ ${expected} (±${tol})`);
}

// A synthetic measured profile: K ν^−2.5 roughness by random phases (a seeded generator), plus a
// 12 m sinusoid (a rail length of 39 ft) that the analysis should find as a spectral peak.
export function profileCsv({ points = 4096, dx = 0.25, seed = 7 } = {}) {
  let s = seed >>> 0;
  const rand = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const n = points;
  const dnu = 1 / (n * dx);
  const y = new Float64Array(n);
  for (let k = 1; k <= n / 2; k++) {
    const nu = k * dnu;
    const a = Math.sqrt(2 * 1e-7 * nu ** -2.5 * dnu);
    const ph = 2 * Math.PI * rand();
    for (let i = 0; i < n; i++) y[i] += a * Math.cos(2 * Math.PI * nu * i * dx + ph);
  }
  const lines = ['distance_m,elevation_mm'];
  for (let i = 0; i < n; i++) {
    const x = i * dx;
    lines.push(`${x.toFixed(3)},${((y[i] + 0.004 * Math.sin((2 * Math.PI * x) / 12)) * 1000).toFixed(5)}`);
  }
  return lines.join('\n') + '\n';
}

// The design panel's result, once the worker has answered (or failed, or was cancelled).
export const designState = (page) => page.evaluate(() => document.body.dataset.design ?? '');

export async function waitDesign(page, states = ['done', 'failed'], timeout = 30000) {
  await page.waitForFunction((s) => s.includes(document.body.dataset.design), states, { timeout });
  return designState(page);
}

// Records every value the progress bar takes while a job runs.
export async function recordProgress(page) {
  await page.evaluate(() => {
    window.__progress = [];
    const bar = /** @type {HTMLProgressElement} */ (document.querySelector('#design-progress'));
    clearInterval(window.__progressTimer);
    window.__progressTimer = setInterval(() => {
      if (!/** @type {HTMLElement} */ (document.querySelector('#design-busy')).hidden) window.__progress.push(bar.value);
    }, 5);
  });
}

// The browser and the server for one test file: call setup() at its top level.
export function setup() {
  before(async () => {
    for (const f of ['index.html', 'www/main.js', 'www/app.js', 'railcar.js', 'railcar_bg.wasm', 'sw.js', 'railcar.html']) {
      if (!existsSync(join(DIST, f))) throw new Error(`dist/${f} missing: run ./build.sh build first`);
    }
    mkdirSync(OUT, { recursive: true });
    browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
    ({ url: base } = await serve());
  });

  after(async () => {
    await browser?.close();
    for (const child of [...servers]) stop(child);
  });
}
