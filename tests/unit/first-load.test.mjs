// @ts-check
// The page's first load within its budget, 200 kB (200,000 bytes) gzipped (issue 12;
// docs/benchmarks.md): what a visit loads before the page is ready (tools/first-load.mjs:
// index.html, what its <head> links, their static imports, the glue's wasm, and the other files
// that are neither scripts nor wasm), gzipped at level 9 as `./build.sh build` prints it.
// Skipped, saying so, when dist/ has not been built.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { FIRST_LOAD_BUDGET_BYTES, firstLoad, pageSizes } from '../../tools/first-load.mjs';

const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
const built = existsSync(`${dist}index.html`) && existsSync(`${dist}railcar_bg.wasm`);
const skip = built ? false : `no ${dist}index.html: run ./build.sh build first`;
if (!built) console.log(`# skipped: ${skip}`);

const budget = `${FIRST_LOAD_BUDGET_BYTES / 1000} kB (${FIRST_LOAD_BUDGET_BYTES.toLocaleString('en-US')} bytes) gzipped`;
test(`the first load is at most ${budget}`, { skip }, () => {
  const { gzip, files } = pageSizes(dist);
  const sizes = `${gzip.toLocaleString('en-US')} bytes (${(gzip / 1024).toFixed(1)} KiB)`;
  console.log(`# first load ${sizes} gzipped (${files.length} files)`);
  assert.ok(gzip <= FIRST_LOAD_BUDGET_BYTES, `first load ${sizes} gzipped > ${budget}: ${files.join(' ')}`);
  // What was moved out to make room stays out: the on-demand module and its worker.
  const first = firstLoad(dist);
  assert.ok(first.has('railcar_bg.wasm') && !first.has('railcar_extra_bg.wasm') && !first.has('www/worker.js'), [...first].join(' '));
});
