// Entry of the served page: load the wasm next to the page, then start the app.
import init, * as rc from '../railcar.js';
import { start } from './app.js';

start(async () => {
  await init({ module_or_path: new URL('../railcar_bg.wasm', import.meta.url) });
  return rc;
});
