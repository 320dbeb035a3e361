// Replaced by the build (esbuild define) in the self-contained page: see build_standalone in build.sh.
declare const RAILCAR_WASM_BASE64: string;
declare const RAILCAR_EXTRA_WASM_BASE64: string;
declare const RAILCAR_WORKER_SOURCE: string;
