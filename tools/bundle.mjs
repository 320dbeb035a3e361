// DIST/www/*.js (copies of the ES modules of www/) bundled for serving, with esbuild: code
// splitting, ES modules, minified. The entries keep their names and places:
//   www/main.js         the page's entry (index.html's module script)
//   www/app.js          the app's root, an entry too so that the browser tests' and the
//                       benchmark's import('/www/app.js') reaches the very module instance the
//                       page runs (both are thin files over the same shared chunk)
//   www/figures.js      an entry for the same reason (the browser tests read its figure map)
//   www/reproduce.js, www/extended.js, www/compare.js, www/glossary.js, www/plausible.js,
//   www/walkthrough.js, www/present.js, www/model.js, www/phone.js, www/design-run.js, www/ride.js,
//   www/report.js, www/animation.js
//                       imported on first use (tools/first-load.mjs counts them on demand, and
//                       any chunk only they import); their names kept, as the tests look for them
//   www/worker.js       the profile worker, bundled on its own (a module worker)
// The shared code goes into www/chunk-HASH.js files. The wasm-bindgen glue (../railcar.js,
// ../railcar_extra.js) stays a module of its own beside the wasm: the unit tests and the wasm
// benchmark load it too. Every other DIST/www/*.js is removed, and dist/index.html gets a
// <link rel="modulepreload"> for every module the entry imports statically, so that the browser
// fetches the whole first load at once instead of discovering it import by import.
//   node tools/bundle.mjs [DIST]           (./build.sh build runs it after tools/standalone.mjs)
import { readdirSync, readFileSync, unlinkSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'esbuild';
import { firstLoad } from './first-load.mjs';

const dist = process.argv[2] || 'dist';
const www = join(dist, 'www');
const PAGE_ENTRIES = ['main', 'app', 'figures', 'reproduce', 'extended', 'compare', 'glossary', 'plausible', 'walkthrough', 'present', 'model', 'phone', 'design-run', 'ride', 'report', 'animation'];

/** The wasm-bindgen glue stays external, imported by its path as written (../railcar.js). @type {import('esbuild').Plugin} */
const glueExternal = {
  name: 'glue-external',
  setup(b) {
    b.onResolve({ filter: /^\.\.\/railcar(_extra)?\.js$/ }, (args) => ({ path: args.path, external: true }));
  },
};

/** @type {import('esbuild').BuildOptions} */
const common = {
  bundle: true, format: 'esm', minify: true, write: false, target: 'es2022', outdir: www,
  plugins: [glueExternal], logLevel: 'warning', allowOverwrite: true,
};
const page = await build({
  ...common,
  entryPoints: PAGE_ENTRIES.map((n) => join(www, `${n}.js`)),
  splitting: true, entryNames: '[name]', chunkNames: 'chunk-[hash]',
});
const worker = await build({ ...common, entryPoints: [join(www, 'worker.js')], entryNames: '[name]' });

// The sources go, the bundle comes.
for (const name of readdirSync(www)) if (name.endsWith('.js')) unlinkSync(join(www, name));
for (const out of [...page.outputFiles, ...worker.outputFiles]) writeFileSync(out.path, out.contents);

// index.html: a modulepreload for every module of the first load (besides www/main.js, which its
// <script> fetches anyway), before the script tag.
const indexFile = join(dist, 'index.html');
let html = readFileSync(indexFile, 'utf8');
const script = '<script type="module" src="www/main.js"></script>';
if (!html.includes(script)) throw new Error(`${indexFile} lacks ${script}`);
const modules = [...firstLoad(dist)].filter((f) => /\.m?js$/.test(f) && f !== 'www/main.js').sort();
const links = modules.map((f) => `<link rel="modulepreload" href="${f}">`).join('\n  ');
html = html.replace(script, () => (links ? `${links}\n  ${script}` : script));
writeFileSync(indexFile, html);
const n = page.outputFiles.length + worker.outputFiles.length;
console.log(`    ${n} files in ${www}/ (entries ${[...PAGE_ENTRIES, 'worker'].join(', ')} and chunks); modulepreload: ${modules.join(', ')}`);
