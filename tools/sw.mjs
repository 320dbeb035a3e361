// DIST/sw.js from www/sw.js: the offline cache's file list and name filled in at build time, so
// that neither is kept by hand.  The list is every file in DIST except the service worker itself
// and the self-contained railcar.html (which never goes through it), plus './' for the page; the
// cache name is 'railcar-' and the first 16 hex digits of a SHA-256 over those files' names and
// contents, so a build that changes any of them replaces the old cache on activation, and one
// that changes none keeps it.
//   node tools/sw.mjs [DIST]               (./build.sh build runs it last, after every file is in DIST)
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { join, relative, sep } from 'node:path';

const dist = process.argv[2] || 'dist';
const SKIP = new Set(['sw.js', 'railcar.html']);

const files = [];
(function walk(dir) {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p);
    else files.push(relative(dist, p).split(sep).join('/'));
  }
})(dist);
const cached = files.filter((f) => !SKIP.has(f));
if (!cached.includes('index.html')) throw new Error(`${dist}/index.html missing: build the page first`);

const sha = createHash('sha256');
for (const f of cached) sha.update(f).update('\0').update(readFileSync(join(dist, f))).update('\0');
const cache = `railcar-${sha.digest('hex').slice(0, 16)}`;

let src = readFileSync('www/sw.js', 'utf8');
const fill = (marker, line) => {
  const re = new RegExp(`^.*// @build ${marker}$`, 'm');
  if (!re.test(src)) throw new Error(`www/sw.js lacks the line ending in "// @build ${marker}"`);
  src = src.replace(re, () => line);
};
fill('cache', `const CACHE = ${JSON.stringify(cache)};`);
fill('files', `const APP = ${JSON.stringify(['./', ...cached])};`);
writeFileSync(join(dist, 'sw.js'), src);
console.log(`    ${dist}/sw.js: cache ${cache}, ${cached.length + 1} entries`);
