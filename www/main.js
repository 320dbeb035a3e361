// @ts-check
// Entry of the served page: load the wasm next to the page, then start the app. What the page
// needs only sometimes (profile analysis in a module worker, SVG export) is railcar_extra.wasm,
// fetched on first use.
import init, * as rc from '../railcar.js';
import { start } from './app.js';

start(
  async () => {
    await init({ module_or_path: new URL('../railcar_bg.wasm', import.meta.url) });
    return rc;
  },
  {
    makeWorker: () => new Worker(new URL('./worker.js', import.meta.url), { type: 'module' }),
    loadExtra: async () => {
      const extra = await import('../railcar_extra.js');
      await extra.default({ module_or_path: new URL('../railcar_extra_bg.wasm', import.meta.url) });
      return extra;
    },
  },
);
