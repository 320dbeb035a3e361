// @ts-check
// The page's first load within its budget (docs/benchmarks.md): what a visit loads before the
// page is ready (tools/first-load.mjs: index.html, what its <head> links, their static imports,
// the glue's wasm, and the other files that are neither scripts nor wasm), gzipped at level 9 as
// `./build.sh build` prints it. Skipped, saying so, when dist/ has not been built.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { FIRST_LOAD_BUDGET_KIB, firstLoad, pageSizes } from '../../tools/first-load.mjs';

const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
const built = existsSync(`${dist}index.html`) && existsSync(`${dist}railcar_bg.wasm`);
const skip = built ? false : `no ${dist}index.html: run ./build.sh build first`;
if (!built) console.log(`# skipped: ${skip}`);

test(`the first load is at most ${FIRST_LOAD_BUDGET_KIB} KiB gzipped`, { skip }, () => {
  const { gzip, files } = pageSizes(dist);
  const kib = gzip / 1024;
  console.log(`# first load ${kib.toFixed(1)} KiB gzipped (${files.length} files)`);
  assert.ok(kib <= FIRST_LOAD_BUDGET_KIB, `first load ${kib.toFixed(1)} KiB gzipped > ${FIRST_LOAD_BUDGET_KIB} KiB: ${files.join(' ')}`);
  // What was moved out to make room stays out: the on-demand module and its worker.
  const first = firstLoad(dist);
  assert.ok(first.has('railcar_bg.wasm') && !first.has('railcar_extra_bg.wasm') && !first.has('www/worker.js'), [...first].join(' '));
});
