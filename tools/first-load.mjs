// What a visit loads before the page is ready, and what it fetches only on demand, read from the
// built files themselves: the first load is index.html, what its <head> links (stylesheets,
// module scripts), every module those import statically (`import … from "…"`, `import "…"`,
// `export … from "…"`, followed transitively; a dynamic `import("…")` is on demand), and the
// wasm of every wasm-bindgen glue among them (NAME.js → NAME_bg.wasm). Everything else that is a
// script or a wasm module (the profile worker, railcar_extra, the extended car's controls, the
// reproduction's tables and the chunks only they import) is on demand; the other files (the
// service worker, …) count with the page; the self-contained railcar.html is reported alone.
// Used by tools/sizes.mjs and tests/bench_browser.mjs; works on any build of the page (bundled
// or not), so that an older checkout's dist/ is measured the same way.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, normalize, relative, sep } from 'node:path';
import { gzipSync } from 'node:zlib';

/**
 * The first load's budget, bytes gzipped: issue 12's "200 KB", read as 200 kB = 200,000 bytes
 * (the stricter of its two readings; 200 KiB would be 204,800). docs/benchmarks.md.
 */
export const FIRST_LOAD_BUDGET_BYTES = 200_000;

/** Every file under `dir`, as paths relative to it with '/' separators, sorted. @param {string} dir */
export function listFiles(dir) {
  /** @type {string[]} */
  const files = [];
  (function walk(d) {
    for (const name of readdirSync(d).sort()) {
      const p = join(d, name);
      if (statSync(p).isDirectory()) walk(p);
      else files.push(relative(dir, p).split(sep).join('/'));
    }
  })(dir);
  return files;
}

// Static imports and re-exports in source or minified ES modules: `import{a as b}from"./x.js"`,
// `import "./x.js"`, `export*from"./x.js"`. A dynamic import( is not matched (the parenthesis).
const STATIC_IMPORT = /(?:^|[^\w$.])(?:import|export)\s*(?:[\w$*{}\s,]*?\s*from\s*)?["']([^"'\n]+\.m?js)["']/g;

/**
 * The files of a visit's first load in `dist`, relative paths.
 * @param {string} dist
 * @returns {Set<string>}
 */
export function firstLoad(dist) {
  const seen = new Set(['index.html']);
  const html = readFileSync(join(dist, 'index.html'), 'utf8');
  const head = html.slice(0, html.indexOf('</head>') + 1 || html.length);
  /** @type {string[]} */
  const queue = [];
  const add = (/** @type {string} */ file) => {
    if (seen.has(file) || !existsSync(join(dist, file))) return;
    seen.add(file);
    if (file.endsWith('.js') || file.endsWith('.mjs')) queue.push(file);
  };
  for (const [, href] of head.matchAll(/<(?:link|script)\b[^>]*?\b(?:href|src)="([^":]+)"/g)) add(normalize(href).split(sep).join('/'));
  while (queue.length) {
    const file = /** @type {string} */ (queue.shift());
    const glue = file.replace(/\.m?js$/, '_bg.wasm');
    add(glue);
    const src = readFileSync(join(dist, file), 'utf8');
    for (const [, spec] of src.matchAll(STATIC_IMPORT)) {
      if (!spec.startsWith('.')) continue;
      add(normalize(join(dirname(file), spec)).split(sep).join('/'));
    }
  }
  return seen;
}

/**
 * Each file of `dist` → 'page' (the first load, and files that are neither scripts nor wasm),
 * 'import' (scripts and wasm fetched on demand) or 'standalone' (railcar.html).
 * @param {string} dist
 * @returns {Map<string, 'page' | 'import' | 'standalone'>}
 */
export function classify(dist) {
  const first = firstLoad(dist);
  /** @type {Map<string, 'page' | 'import' | 'standalone'>} */
  const groups = new Map();
  for (const f of listFiles(dist)) {
    if (f === 'railcar.html') groups.set(f, 'standalone');
    else if (first.has(f) || f === 'sw.js' || !/\.(m?js|wasm)$/.test(f)) groups.set(f, 'page');
    else groups.set(f, 'import');
  }
  return groups;
}

/**
 * The raw and gzipped (level 9) bytes of what a visit loads: the 'page' group of `classify`.
 * @param {string} dist
 * @returns {{ raw: number, gzip: number, files: string[] }}
 */
export function pageSizes(dist) {
  let raw = 0;
  let gzip = 0;
  /** @type {string[]} */
  const files = [];
  for (const [f, group] of classify(dist)) {
    if (group !== 'page') continue;
    const b = readFileSync(join(dist, f));
    raw += b.length;
    gzip += gzipSync(b, { level: 9 }).length;
    files.push(f);
  }
  return { raw, gzip, files };
}
