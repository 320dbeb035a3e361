// @ts-check
// Entry of the self-contained dist/railcar.html: both wasm modules come inlined as base64 (the
// build replaces RAILCAR_WASM_BASE64 and RAILCAR_EXTRA_WASM_BASE64), so the page opens from
// file:// with no server. The profile worker comes inlined too (RAILCAR_WORKER_SOURCE), starts
// from a blob: URL and is sent the on-demand module's bytes.
import * as rc from '../railcar.js';
import * as extra from '../railcar_extra.js';
import { start } from './app.js';

/** @param {string} base64 */
function bytes(base64) {
  const s = atob(base64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

const extraWasm = () => bytes(RAILCAR_EXTRA_WASM_BASE64);

start(
  async () => {
    rc.initSync({ module: bytes(RAILCAR_WASM_BASE64) });
    return rc;
  },
  {
    serviceWorker: false,
    makeWorker: () => new Worker(URL.createObjectURL(new Blob([RAILCAR_WORKER_SOURCE], { type: 'text/javascript' }))),
    workerWasm: extraWasm,
    loadExtra: async () => {
      extra.initSync({ module: extraWasm() });
      return extra;
    },
  },
);
