#!/usr/bin/env bash
# railcar build / test / bench driver.  Every subcommand installs what it is missing.
#
#   ./build.sh check   the fast checks (CI's first stage): fmt, clippy (native + wasm), lint, typecheck, layers
#   ./build.sh build   wasm build into dist/ (cargo → wasm-bindgen → wasm-opt), prints gzipped sizes
#   ./build.sh serve   build, then serve dist/ on http://127.0.0.1:8000/
#   ./build.sh test    check, native tests, wasm tests (node), test counts, build, node tests
#   ./build.sh bench   criterion benches (native) + tests/bench_*.mjs, prints one JSON summary
#   ./build.sh clean   remove dist/ and cargo's target/
#   ./build.sh help    this usage
#
# Each stage logs "==> name" when it starts and "==> [12.3 s] name" when it ends; check, test and
# bench end with a table of the stages' times (printed too when a stage fails).  The node programs
# the build runs live in tools/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
ROOT="$PWD"

WASM_TARGET=wasm32-unknown-unknown
DIST=dist
PORT="${PORT:-8000}"
# The profile of the test binaries, native and wasm (see Cargo.toml).
TEST_PROFILE=ci
LOGS=target/test-logs
# enforce (default): a test binary running fewer tests in wasm than natively fails `test`;
# warn: the table is printed and the shortfall reported, and `test` goes on.
RAILCAR_TEST_COUNTS="${RAILCAR_TEST_COUNTS:-enforce}"
# Features rustc (>= 1.82) enables by default for wasm32-unknown-unknown; wasm-opt must be told about
# them or it refuses the module / lowers it badly.  All are supported by every current browser and node.
WASM_OPT_FEATURES=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
                   --enable-mutable-globals --enable-reference-types --enable-multivalue)
# Features of one module beside those (cmd_build sets them: --enable-simd for the on-demand one).
WASM_OPT_MODULE_FEATURES=()
# rustc's flags for the on-demand module (wasm's 128-bit SIMD, with the crate's feature simd), and
# for the wasm tests and the wasm clippy run, so that they test and check the code as it ships
# there (the page's module, built without them, has no code of its own under simd128).
WASM_SIMD_RUSTFLAGS="${RUSTFLAGS:+$RUSTFLAGS }-C target-feature=+simd128"

log() { printf '==> %s\n' "$*"; }
die() { printf 'error: %s\n' "$*" >&2; exit 1; }

usage() {
    cat <<'EOF'
usage: ./build.sh <command>

commands:
  check   the fast checks, failing fast: cargo fmt --check, clippy -D warnings (native, all targets;
          wasm lib), then, when they exist, npm run lint, npm run typecheck, node tools/layers.mjs
  build   build the wasm app into dist/ (cargo, wasm-bindgen, wasm-opt) and print gzipped sizes
  serve   build, then serve dist/ on http://127.0.0.1:8000/ (PORT=... to change)
  test    check, then native tests, wasm tests under node, the test-count check (every test binary
          but the CLI's runs at least as many tests in wasm as natively), build, and the node tests
          (tests/*.test.mjs, tests/unit/*.test.mjs, tests/browser/*.test.mjs)
          RAILCAR_TEST_COUNTS=warn reports a test-count shortfall without failing
  bench   build, run the criterion benches and the wasm and browser benches, print one JSON summary
  clean   remove dist/ and target/
  help    show this message
EOF
}

# ---------------------------------------------------------------------------------------------------
# stages: timed, logged, summarised
# ---------------------------------------------------------------------------------------------------

STAGE_LABELS=()
STAGE_SECONDS=()
STAGE_RESULTS=()
STAGE_CPU=()
STAGE_CURRENT=""
STAGE_T0=""
STAGE_CPU0=""
RUN_T0="$EPOCHREALTIME"

elapsed_since() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; }

# CPU seconds (user + system) of every finished child of this shell so far, from the `times`
# builtin (run in this shell, hence the file).  Beside the wall time it tells a slow stage from a
# busy machine: on an idle machine with N cores a stage's wall time is at least CPU / N.
TIMES_FILE="$(mktemp "${TMPDIR:-/tmp}/railcar-times.XXXXXX")"
# cpu_now: sets CPU_NOW (not a $(...), whose subshell would count its own children only).
CPU_NOW=0
cpu_now() {
    times >"$TIMES_FILE"
    CPU_NOW="$(awk 'NR == 2 { t = 0; for (i = 1; i <= 2; i++) { split($i, p, "m"); t += p[1] * 60 + p[2] }
                              printf "%.1f", t }' "$TIMES_FILE")"
}

# stage LABEL COMMAND [ARGS...]: runs the command (errexit applies inside it), then logs its time.
stage() {
    local label="$1"
    shift
    log "$label"
    STAGE_CURRENT="$label"
    STAGE_T0="$EPOCHREALTIME"
    cpu_now
    STAGE_CPU0="$CPU_NOW"
    "$@"
    local dt cpu
    dt="$(elapsed_since "$STAGE_T0")"
    cpu_now
    cpu="$(awk -v a="$STAGE_CPU0" -v b="$CPU_NOW" 'BEGIN { printf "%.1f", b - a }')"
    STAGE_LABELS+=("$label")
    STAGE_SECONDS+=("$dt")
    STAGE_CPU+=("$cpu")
    STAGE_RESULTS+=(ok)
    STAGE_CURRENT=""
    printf '==> [%s s, %s s CPU] %s\n' "$dt" "$cpu" "$label"
}

# skip LABEL REASON: a stage whose input does not exist (yet).
skip() {
    log "skipped: $1 ($2)"
    STAGE_LABELS+=("$1")
    STAGE_SECONDS+=("-")
    STAGE_CPU+=("-")
    STAGE_RESULTS+=("skipped: $2")
}

SUMMARY_WANTED=0
print_summary() {
    [ "$SUMMARY_WANTED" = 1 ] && [ "${#STAGE_LABELS[@]}" -gt 0 ] || return 0
    local i
    printf '\n==> stage times (load average: %s)\n' "$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
    printf '    %-66s %9s %9s  %s\n' stage "wall s" "CPU s" result
    for i in "${!STAGE_LABELS[@]}"; do
        printf '    %-66s %9s %9s  %s\n' "${STAGE_LABELS[$i]}" "${STAGE_SECONDS[$i]}" "${STAGE_CPU[$i]}" \
            "${STAGE_RESULTS[$i]}"
    done
    cpu_now
    printf '    %-66s %9s %9s\n' total "$(elapsed_since "$RUN_T0")" "$CPU_NOW"
}

on_exit() {
    local rc=$?
    if [ -n "$STAGE_CURRENT" ]; then
        local dt
        dt="$(elapsed_since "$STAGE_T0")"
        printf '==> [%s s] %s FAILED (exit %s)\n' "$dt" "$STAGE_CURRENT" "$rc" >&2
        STAGE_LABELS+=("$STAGE_CURRENT")
        STAGE_SECONDS+=("$dt")
        cpu_now
        STAGE_CPU+=("$(awk -v a="$STAGE_CPU0" -v b="$CPU_NOW" 'BEGIN { printf "%.1f", b - a }')")
        STAGE_RESULTS+=(FAILED)
    fi
    print_summary
    rm -f "$TIMES_FILE"
    exit "$rc"
}
trap on_exit EXIT

# ---------------------------------------------------------------------------------------------------
# tool installation
# ---------------------------------------------------------------------------------------------------

ensure_cargo() {
    if ! command -v cargo >/dev/null 2>&1 && [ -x "$HOME/.cargo/bin/cargo" ]; then
        export PATH="$HOME/.cargo/bin:$PATH"
    fi
    command -v cargo >/dev/null 2>&1 || die "cargo not found (install Rust with rustup)"
    ensure_toolchain
}

# rust-toolchain.toml pins a release.  Nothing is downloaded for it: when that toolchain is not
# installed under its own name but rustup's stable is the same release, stable is used (the same
# compiler); when stable is another release, it is used with a warning (CI machines cannot reach
# the toolchain server).  RUSTUP_TOOLCHAIN, when set, wins as usual.
ensure_toolchain() {
    [ -z "${RUSTUP_TOOLCHAIN:-}" ] && [ -f rust-toolchain.toml ] && command -v rustup >/dev/null 2>&1 || return 0
    [ -z "${TOOLCHAIN_CHECKED:-}" ] || return 0
    TOOLCHAIN_CHECKED=1
    local pin stable
    pin="$(sed -n 's/^channel *= *"\(.*\)"/\1/p' rust-toolchain.toml)"
    [ -n "$pin" ] || return 0
    if rustup toolchain list 2>/dev/null | grep -q "^$pin-"; then return 0; fi
    stable="$(RUSTUP_TOOLCHAIN=stable rustc --version 2>/dev/null | cut -d' ' -f2 || true)"
    [ -n "$stable" ] || die "rust-toolchain.toml pins $pin, which is not installed, and neither is stable"
    export RUSTUP_TOOLCHAIN=stable
    if [ "$stable" = "$pin" ]; then
        log "toolchain $pin not installed under that name: using stable, which is rustc $pin"
    else
        log "warning: rust-toolchain.toml pins $pin but only stable ($stable) is installed: using stable"
    fi
}

ensure_wasm_target() {
    ensure_cargo
    if ! rustup target list --installed 2>/dev/null | grep -qx "$WASM_TARGET"; then
        stage "install rust target $WASM_TARGET" rustup target add "$WASM_TARGET"
    fi
}

ensure_components() {
    ensure_cargo
    local c
    for c in rustfmt clippy; do
        if ! rustup component list --installed 2>/dev/null | grep -q "^$c"; then
            stage "install rustup component $c" rustup component add "$c"
        fi
    done
}

# The wasm-bindgen version pinned in Cargo.lock; wasm-bindgen-cli must match it exactly.
wasm_bindgen_version() {
    [ -f Cargo.lock ] || { log "generating Cargo.lock"; cargo generate-lockfile >&2; }
    awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock
}

# Sets WASM_BINDGEN and WASM_BINDGEN_TEST_RUNNER to a wasm-bindgen-cli matching Cargo.lock,
# preferring (1) PATH, (2) ~/.cargo/bin, (3) .tools/bin, else installs into .tools/.
ensure_wasm_bindgen() {
    ensure_cargo
    if [ -n "${WASM_BINDGEN:-}" ]; then return 0; fi
    local want cand dir
    want="$(wasm_bindgen_version)"
    [ -n "$want" ] || die "wasm-bindgen not found in Cargo.lock"
    for cand in "$(command -v wasm-bindgen 2>/dev/null || true)" \
                "$HOME/.cargo/bin/wasm-bindgen" \
                "$ROOT/.tools/bin/wasm-bindgen"; do
        [ -n "$cand" ] && [ -x "$cand" ] || continue
        if [ "$("$cand" --version 2>/dev/null)" = "wasm-bindgen $want" ]; then
            dir="$(dirname "$cand")"
            if [ -x "$dir/wasm-bindgen-test-runner" ]; then
                WASM_BINDGEN="$cand"
                WASM_BINDGEN_TEST_RUNNER="$dir/wasm-bindgen-test-runner"
                return 0
            fi
        fi
    done
    # No --locked: the CLI's own lockfile pins a webpki-roots version the index lacks.
    stage "install wasm-bindgen-cli $want into .tools/" \
        cargo install wasm-bindgen-cli --version "=$want" --root "$ROOT/.tools"
    WASM_BINDGEN="$ROOT/.tools/bin/wasm-bindgen"
    WASM_BINDGEN_TEST_RUNNER="$ROOT/.tools/bin/wasm-bindgen-test-runner"
    [ "$("$WASM_BINDGEN" --version)" = "wasm-bindgen $want" ] || die "installed wasm-bindgen has the wrong version"
}

npm_install() {
    if [ -f package-lock.json ]; then
        npm ci --no-audit --no-fund
    else
        npm install --no-audit --no-fund
    fi
    touch node_modules/.package-lock.json
}

# npm ci (or npm install without a lockfile) when node_modules is missing or older than the manifests.
ensure_npm_deps() {
    command -v npm >/dev/null 2>&1 || die "npm not found (install Node.js)"
    local stamp=node_modules/.package-lock.json
    if [ ! -f "$stamp" ] || [ ! -x node_modules/.bin/wasm-opt ] \
        || [ package.json -nt "$stamp" ] || { [ -f package-lock.json ] && [ package-lock.json -nt "$stamp" ]; }; then
        stage "npm $([ -f package-lock.json ] && echo ci || echo install)" npm_install
    fi
}

# has_npm_script NAME: package.json defines scripts.NAME.
has_npm_script() {
    [ -f package.json ] && node -e '
        const s = JSON.parse(require("fs").readFileSync("package.json", "utf8")).scripts || {};
        process.exit(s[process.argv[1]] ? 0 : 1);' "$1"
}

browser_tests_exist() {
    local f
    for f in tests/*.test.mjs tests/browser/*.test.mjs; do
        [ -f "$f" ] && grep -q playwright "$f" && return 0
    done
    return 1
}

apt_install_chromium() {
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y chromium
}

ensure_chromium() {
    if [ ! -x /usr/bin/chromium ]; then
        stage "install chromium (apt)" apt_install_chromium
    fi
}

# ---------------------------------------------------------------------------------------------------
# subcommands
# ---------------------------------------------------------------------------------------------------

# wasm_module NAME PROFILE WASM_OPT_LEVEL: wasm-bindgen and wasm-opt on the built crate, into DIST,
# then a check that the optimised module instantiates under node.
# The result is kept in target/wasm-cache/NAME/ under a key of the input's hash, the two tools'
# versions and the flags: when cargo's output has not changed, the kept files are copied instead
# of running wasm-bindgen and wasm-opt again (a minute of a warm ./build.sh test).
wasm_module() {
    local name="$1" profile="$2" opt="$3"
    local input="target/$WASM_TARGET/$profile/railcar.wasm" cache="target/wasm-cache/$name" key
    key="$(sha256sum "$input" | cut -d' ' -f1) $("$WASM_BINDGEN" --version) \
$(node_modules/.bin/wasm-opt --version) $opt ${WASM_OPT_FEATURES[*]} ${WASM_OPT_MODULE_FEATURES[*]}"
    if [ -f "$cache/key" ] && [ "$(cat "$cache/key")" = "$key" ] \
        && [ -f "$cache/$name.js" ] && [ -f "$cache/${name}_bg.wasm" ]; then
        mkdir -p "$DIST"
        cp "$cache/$name.js" "$cache/${name}_bg.wasm" "$DIST/"
        echo "    $name: cargo's output unchanged, wasm-bindgen and wasm-opt output reused ($cache)"
    else
        "$WASM_BINDGEN" --target web --no-typescript --out-dir "$DIST" --out-name "$name" "$input"
        # $opt unquoted: the level and, for the page's module, its flags (cmd_build).
        # shellcheck disable=SC2086
        node_modules/.bin/wasm-opt $opt "${WASM_OPT_FEATURES[@]}" "${WASM_OPT_MODULE_FEATURES[@]}" \
            --strip-debug --strip-producers \
            "$DIST/${name}_bg.wasm" -o "$DIST/${name}_bg.opt.wasm"
        mv "$DIST/${name}_bg.opt.wasm" "$DIST/${name}_bg.wasm"
        rm -rf "$cache"
        mkdir -p "$cache"
        cp "$DIST/$name.js" "$DIST/${name}_bg.wasm" "$cache/"
        printf '%s' "$key" >"$cache/key"
    fi
    node tools/instantiate.mjs "$DIST/$name.js" "$DIST/${name}_bg.wasm" \
        || die "optimised $DIST/${name}_bg.wasm does not instantiate in node"
}

# index.html and every www/*.js and www/*.css into DIST (the service worker at DIST's root, so that
# its scope is the whole app); the wasm-bindgen glue and the style sheets minified in place. The copied scripts are the
# input of the self-contained page (tools/standalone.mjs) and of the bundle (tools/bundle.mjs),
# which replaces them.
copy_static() {
    # The markup without its indentation (no <pre> or <textarea> in it: nothing else changes).
    sed -E 's/^[[:space:]]+//' index.html >"$DIST/index.html"
    mkdir -p "$DIST/www"
    local f
    for f in www/*.js www/*.css; do
        [ -f "$f" ] || continue
        [ "$f" = www/sw.js ] && continue
        cp "$f" "$DIST/www/"
    done
    node_modules/.bin/esbuild "$DIST/railcar.js" "$DIST/railcar_extra.js" "$DIST"/www/*.css \
        --minify --format=esm --outbase="$DIST" --outdir="$DIST" --allow-overwrite --log-level=warning
}

cmd_build() {
    ensure_wasm_target
    ensure_wasm_bindgen
    ensure_npm_deps

    rm -rf "$DIST"
    # Two modules from the one crate: the page's (feature page) and what it loads on demand
    # (feature extra: profile analysis in a worker, SVG export). The on-demand module is not
    # optimised again by wasm-opt (-O0: its debug sections stripped only): measured in session 9,
    # wasm-opt -O3 (or -O2) made the ride in the time domain 60 % slower under node
    # (ride_600s_200hz_manchester 109.5 → 171.4 ms, tests/bench_wasm.mjs) and gained nothing
    # elsewhere (the extended car's figures 126 vs 122 ms, the same within the noise), for 10 KB
    # gzipped of size (566.9 → 576.6 KB) on a module fetched on demand.
    # The page's module is -Oz with --low-memory-unused (binaryen may fold a pointer's constant
    # additions into load/store offsets, assuming no access below address 1024: rustc's wasm32
    # layout puts the 1-MiB stack first, growing down from 1 MiB, and the data above it, so only
    # a stack within 1 KiB of overflowing reaches there): 1.7 KiB gzipped off the first load
    # (session 10, docs/benchmarks.md).
    # The on-demand module is built with wasm's 128-bit SIMD (rustc's simd128 target feature and
    # the crate's feature simd: the ride's step, its weighting filters and rustfft's FFTs two f64
    # at a time; session 10, docs/benchmarks.md); the page's module without it, as before.
    local name feature profile opt rustflags
    for name in railcar railcar_extra; do
        feature=page profile=wasm-release opt="-Oz --low-memory-unused" rustflags="${RUSTFLAGS:-}"
        WASM_OPT_MODULE_FEATURES=()
        if [ "$name" = railcar_extra ]; then
            feature=extra,simd profile=wasm-extra opt=-O0
            rustflags="$WASM_SIMD_RUSTFLAGS"
            WASM_OPT_MODULE_FEATURES=(--enable-simd)
        fi
        stage "cargo build (wasm, $profile, feature $feature${rustflags:+, RUSTFLAGS $rustflags})" \
            env RUSTFLAGS="$rustflags" \
            cargo build -p railcar --lib --profile "$profile" --target "$WASM_TARGET" \
                --no-default-features --features "$feature"
        stage "wasm-bindgen $("$WASM_BINDGEN" --version | cut -d' ' -f2), wasm-opt $opt, load in node: $name" \
            wasm_module "$name" "$profile" "$opt"
    done

    stage "copy index.html, www/*.js, www/*.css; minify the wasm-bindgen glue" copy_static
    stage "self-contained $DIST/railcar.html (tools/standalone.mjs)" node tools/standalone.mjs "$DIST"
    stage "bundle $DIST/www/ (tools/bundle.mjs: esbuild, code splitting, modulepreload)" node tools/bundle.mjs "$DIST"
    stage "service worker $DIST/sw.js (tools/sw.mjs)" node tools/sw.mjs "$DIST"
    log "sizes ($DIST/)"
    node tools/sizes.mjs "$DIST"
}

cmd_serve() {
    cmd_build
    command -v python3 >/dev/null 2>&1 || die "python3 not found"
    log "serving $DIST/ on http://127.0.0.1:$PORT/ (Ctrl-C to stop)"
    exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory "$DIST"
}

# npm_check SCRIPT: npm run SCRIPT when package.json has it.
npm_check() {
    if has_npm_script "$1"; then
        ensure_npm_deps
        stage "npm run $1" npm run -s "$1"
    else
        skip "npm run $1" "package.json has no \"$1\" script"
    fi
}

cmd_check() {
    ensure_components
    ensure_wasm_target

    stage "cargo fmt --check" cargo fmt --all -- --check
    # Under the test profile: the build scripts and proc macros it compiles (serde_derive,
    # wasm-bindgen-macro, clap_derive, …) are the ones the test builds reuse, and the reverse.
    stage "cargo clippy (native, all targets)" cargo clippy --all-targets --profile "$TEST_PROFILE" -- -D warnings
    stage "cargo clippy (wasm lib, features page,extra,simd, simd128)" \
        env RUSTFLAGS="$WASM_SIMD_RUSTFLAGS" \
        cargo clippy -p railcar --lib --target "$WASM_TARGET" --no-default-features --features page,extra,simd \
            --profile "$TEST_PROFILE" -- -D warnings
    npm_check lint
    npm_check typecheck
    if [ -f tools/layers.mjs ]; then
        stage "layering (node tools/layers.mjs)" node tools/layers.mjs
    else
        skip "layering (node tools/layers.mjs)" "tools/layers.mjs not there"
    fi
}

# cargo_test LOG ARGS...: cargo test ARGS, its output (stdout and stderr) also kept in LOG for the
# test-count check.
cargo_test() {
    local out="$1"
    shift
    mkdir -p "$LOGS"
    cargo test "$@" 2>&1 | tee "$out"
}

# cargo_test_wasm LOG ARGS...: the same through tools/wasm-test-runner.sh, which also keeps each test
# binary's output in $LOGS/wasm/NAME.log for the count check; built with WASM_SIMD_RUSTFLAGS.
cargo_test_wasm() {
    local -x CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER="$ROOT/tools/wasm-test-runner.sh"
    local -x WASM_BINDGEN_TEST_RUNNER="$WASM_BINDGEN_TEST_RUNNER" RAILCAR_WASM_LOGS="$ROOT/$LOGS/wasm"
    local -x RUSTFLAGS="$WASM_SIMD_RUSTFLAGS"
    rm -rf "$RAILCAR_WASM_LOGS"
    cargo_test "$@"
}

test_counts() {
    if [ "$RAILCAR_TEST_COUNTS" = warn ]; then
        node tools/test-counts.mjs "$LOGS/native.log" "$LOGS/wasm" \
            || log "warning: test-count shortfall (RAILCAR_TEST_COUNTS=warn: not failing)"
    else
        node tools/test-counts.mjs "$LOGS/native.log" "$LOGS/wasm"
    fi
}

cmd_test() {
    cmd_check
    ensure_wasm_bindgen

    stage "cargo test (native, profile $TEST_PROFILE)" \
        cargo_test "$LOGS/native.log" --workspace --profile "$TEST_PROFILE"
    stage "cargo test (wasm with simd128 as the on-demand module ships, profile $TEST_PROFILE, node via wasm-bindgen-test-runner)" \
        cargo_test_wasm "$LOGS/wasm.log" \
            -p railcar --target "$WASM_TARGET" --no-default-features --features page,extra,simd --profile "$TEST_PROFILE"
    stage "test counts, native vs wasm (tools/test-counts.mjs)" test_counts

    cmd_build
    run_node_tests
    log "all tests passed"
}

# node's test runner over tests/*.test.mjs, tests/unit/*.test.mjs and tests/browser/*.test.mjs
# (browser tests among them need chromium).
run_node_tests() {
    local node_tests=() f
    for f in tests/*.test.mjs tests/unit/*.test.mjs tests/browser/*.test.mjs; do
        if [ -f "$f" ]; then node_tests+=("$f"); fi
    done
    if [ "${#node_tests[@]}" -eq 0 ]; then
        skip "node tests" "no tests/*.test.mjs, tests/unit/*.test.mjs or tests/browser/*.test.mjs"
        return 0
    fi
    if browser_tests_exist; then ensure_chromium; fi
    # Three files at a time: the browser tests mostly wait on the page (one at a time they used
    # 38.6 s of CPU in 98.4 s), each file with its own Chromium and server port.
    stage "node --test (${#node_tests[@]} files, 3 at a time)" node --test --test-concurrency=3 "${node_tests[@]}"
}

bench_to() {
    local out="$1"
    shift
    mkdir -p target
    "$@" | tee "$out"
}

cmd_bench() {
    cmd_build

    stage "cargo bench (native, criterion)" cargo bench -p railcar --bench core
    stage "wasm bench (node tests/bench_wasm.mjs)" bench_to target/bench_wasm.json node tests/bench_wasm.mjs
    ensure_chromium
    stage "browser bench (headless chromium: ready, cold ready and 2× CPU-throttled, redraw, animation frame, transfer size)" \
        bench_to target/bench_browser.json node tests/bench_browser.mjs
    log "summary"
    node tests/bench_summary.mjs target/bench_wasm.json --browser target/bench_browser.json | tee target/bench_summary.json
}

cmd_clean() {
    log "removing $DIST/ and target/"
    rm -rf "$DIST"
    if command -v cargo >/dev/null 2>&1 || [ -x "$HOME/.cargo/bin/cargo" ]; then
        ensure_cargo
        cargo clean
    else
        rm -rf target
    fi
}

case "${1:-help}" in
    check) SUMMARY_WANTED=1; cmd_check; log "all checks passed" ;;
    build) cmd_build ;;
    serve) cmd_serve ;;
    test)  SUMMARY_WANTED=1; cmd_test ;;
    bench) SUMMARY_WANTED=1; cmd_bench ;;
    clean) cmd_clean ;;
    help|-h|--help) usage ;;
    *) printf 'unknown command: %s\n\n' "$1" >&2; usage >&2; exit 2 ;;
esac
