// Entry of the self-contained dist/railcar.html: the wasm comes inlined as base64 (the build
// replaces RAILCAR_WASM_BASE64), so the page opens from file:// with no server.
import * as rc from '../railcar.js';
import { start } from './app.js';

function bytes(base64) {
  const s = atob(base64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

start(async () => {
  // eslint-disable-next-line no-undef
  rc.initSync({ module: bytes(RAILCAR_WASM_BASE64) });
  return rc;
}, { serviceWorker: false });
