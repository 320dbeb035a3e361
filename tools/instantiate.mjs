// Checks that a wasm-bindgen module (--target web) instantiates under node, e.g. after wasm-opt.
//   node tools/instantiate.mjs dist/railcar.js dist/railcar_bg.wasm
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [glue, wasm] = process.argv.slice(2);
if (!glue || !wasm) {
  console.error('usage: node tools/instantiate.mjs GLUE.js MODULE_bg.wasm');
  process.exit(2);
}
const { initSync } = await import(pathToFileURL(resolve(glue)).href);
initSync({ module: readFileSync(wasm) });
