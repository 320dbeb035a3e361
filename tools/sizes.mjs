// The built files' raw and gzipped sizes, and what a visit loads in total.
//   node tools/sizes.mjs [DIST]            (./build.sh build runs it; DIST defaults to dist)
// Groups (tools/first-load.mjs): "page" (what a visit loads: index.html, what its <head> links
// and every module those import statically), "import" (fetched on demand: the profile worker and
// the module of import and SVG export, the extended car's controls, the reproduction's tables,
// and the chunks only they import) and the self-contained railcar.html, reported on its own line.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { FIRST_LOAD_BUDGET_BYTES, classify } from './first-load.mjs';

const root = process.argv[2] || 'dist';
const groups = classify(root);

const kib = (n) => (n / 1024).toFixed(1).padStart(9) + ' KiB';
const sums = { page: [0, 0], import: [0, 0], standalone: [0, 0] };
const tag = { page: '', import: '  (on demand)', standalone: '' };
console.log('    ' + 'file'.padEnd(36) + 'raw'.padStart(13) + 'gzip'.padStart(13));
for (const [f, group] of groups) {
  const b = readFileSync(join(root, f));
  const g = gzipSync(b, { level: 9 }).length;
  const s = sums[group];
  s[0] += b.length;
  s[1] += g;
  console.log('    ' + f.padEnd(36) + kib(b.length) + kib(g) + tag[group]);
}
console.log('    ' + 'page (a visit loads these)'.padEnd(36) + kib(sums.page[0]) + kib(sums.page[1]));
console.log('    ' + 'on demand (import, SVG export)'.padEnd(36) + kib(sums.import[0]) + kib(sums.import[1]));
const bytes = (n) => n.toLocaleString('en-US');
console.log(`    the first load: ${bytes(sums.page[1])} bytes gzipped; its budget ${bytes(FIRST_LOAD_BUDGET_BYTES)} (200 kB, tests/unit/first-load.test.mjs)`);
