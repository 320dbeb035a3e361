// Replaced by the build (esbuild define) in the self-contained page: see build_standalone in build.sh.
declare const RAILCAR_WASM_BASE64: string;
declare const RAILCAR_EXTRA_WASM_BASE64: string;
declare const RAILCAR_WORKER_SOURCE: string;

// What the browser tests and the benchmark keep on the page's window between evaluate() calls.
interface Window {
  __bench: any;
  __progress: number[];
  __progressTimer: ReturnType<typeof setInterval> | undefined;
}

