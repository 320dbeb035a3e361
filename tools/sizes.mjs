// The built files' raw and gzipped sizes, and what a visit loads in total.
//   node tools/sizes.mjs [DIST]            (./build.sh build runs it; DIST defaults to dist)
// Groups: "page" (what a visit loads), "import" (fetched on demand: the profile worker and the
// module of import and SVG export, the extended car's controls, the reproduction's tables) and the
// self-contained railcar.html,
// reported on its own line.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';

const root = process.argv[2] || 'dist';
const files = [];
(function walk(dir) {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p);
    else files.push(p);
  }
})(root);

const kib = (n) => (n / 1024).toFixed(1).padStart(9) + ' KiB';
// www/extended.js (the extended car's presets and vehicle files) is imported on first use.
const group = (f) => (/railcar_extra|worker|www\/extended\.js|www\/reproduce\.js/.test(f) ? 'import' : f.endsWith('railcar.html') ? 'standalone' : 'page');
const sums = { page: [0, 0], import: [0, 0], standalone: [0, 0] };
console.log('    ' + 'file'.padEnd(36) + 'raw'.padStart(13) + 'gzip'.padStart(13));
for (const f of files) {
  const b = readFileSync(f);
  const g = gzipSync(b, { level: 9 }).length;
  const s = sums[group(relative(root, f))];
  s[0] += b.length;
  s[1] += g;
  console.log('    ' + relative(root, f).padEnd(36) + kib(b.length) + kib(g));
}
console.log('    ' + 'page (a visit loads these)'.padEnd(36) + kib(sums.page[0]) + kib(sums.page[1]));
console.log('    ' + 'on demand (import, SVG export)'.padEnd(36) + kib(sums.import[0]) + kib(sums.import[1]));
