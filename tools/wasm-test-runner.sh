#!/usr/bin/env bash
# cargo's runner for the wasm tests of ./build.sh test (CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER):
# wasm-bindgen-test-runner on one test binary, its output also kept in $RAILCAR_WASM_LOGS/NAME.log
# (NAME the binary's crate name, e.g. railcar for the library's unit tests, profile for
# tests/profile.rs), so that tools/test-counts.mjs attributes each count to its binary by file,
# not by the order of cargo's "Running" headers (stderr) among the runner's results (stdout).
set -o pipefail
: "${WASM_BINDGEN_TEST_RUNNER:?the path of wasm-bindgen-test-runner}" "${RAILCAR_WASM_LOGS:?a folder for the logs}"
name=$(basename "$1" .wasm)
name=${name%-*}
mkdir -p "$RAILCAR_WASM_LOGS"
"$WASM_BINDGEN_TEST_RUNNER" "$@" 2>&1 | tee "$RAILCAR_WASM_LOGS/$name.log"
