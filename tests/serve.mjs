// @ts-check
// Shared by the browser tests and the browser benchmark: Debian's Chromium and its flags,
// python3's http.server on a free loopback port serving a folder (stopped by PID), and the wait
// for the page's start-up signals.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';

export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
export const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.unref();
    s.on('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = /** @type {import('node:net').AddressInfo} */ (s.address());
      s.close(() => resolve(port));
    });
  });
}

// Serves `dir` on 127.0.0.1 and resolves once it answers: {url, child}.
export async function startServer(dir) {
  const port = await freePort();
  const child = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dir],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  child.stderr.resume(); // the request log; drained so the pipe never fills
  const url = `http://127.0.0.1:${port}/`;
  const deadline = Date.now() + 15000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`http.server exited with ${child.exitCode}`);
    try {
      if ((await fetch(url)).ok) return { url, child };
    } catch {
      /* not listening yet */
    }
    if (Date.now() > deadline) {
      stopServer(child);
      throw new Error(`http.server on ${port} did not answer`);
    }
    await new Promise((r) => setTimeout(r, 100));
  }
}

export function stopServer(child) {
  if (child && child.exitCode === null && child.signalCode === null) process.kill(child.pid, 'SIGTERM');
}

/**
 * Until the page is ready and complete (www/app.js): its first picture drawn (`data-ready`),
 * then every figure out of view drawn and a kept profile read (`data-complete`, "false" from
 * ready on until then). `beforeComplete`: also accept a build older than session 11, which has
 * no data-complete (its ready came with every figure drawn), for before/after benchmarks.
 * @param {import('playwright-core').Page} page
 * @param {{ timeout?: number, beforeComplete?: boolean }} [options]
 */
export async function waitReady(page, { timeout = 20000, beforeComplete = false } = {}) {
  try {
    await page.waitForFunction((old) => {
      const d = document.body?.dataset;
      return d?.ready === 'true' && (d.complete === 'true' || (old && d.complete === undefined));
    }, beforeComplete, { timeout });
  } catch (e) {
    const banner = await page.evaluate(() => document.querySelector('#banner')?.textContent).catch(() => '?');
    /** @type {Error} */ (e).message += ` (url ${page.url()}, banner: ${JSON.stringify(banner)})`;
    throw e;
  }
}
