// The test-count check of ./build.sh test: every test binary runs in wasm (wasm-bindgen-test-runner
// under node) at least the tests it runs natively, and none runs zero.  Reads the native `cargo test`
// log (stdout and stderr together) and the folder of per-binary wasm logs that
// tools/wasm-test-runner.sh writes (one NAME.log per test binary: no reliance on the order of
// cargo's headers in a log), prints a table (binary, native, wasm) and exits 1 on a shortfall.
//   node tools/test-counts.mjs target/test-logs/native.log target/test-logs/wasm
// A binary is named by its source: "lib" (the library's unit tests, src/lib.rs), "bin" (src/main.rs)
// or the file stem of tests/NAME.rs.  Exempt from the wasm side: the CLI's binaries (bin, tests/cli.rs:
// the CLI is native only), the benches, and the doc-tests (run natively only); and the few tests
// that are native only by design (NATIVE_ONLY, each with its reason) are not counted natively.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

// Native only: the CLI's binaries (bin, tests/cli.rs, tests/extended_cli.rs, tests/simulate_cli.rs), the profile reader's
// property tests (proptest seeds itself from the OS's random source, which wasm32-unknown-unknown
// lacks) and the vehicle file's reader (JSON text through serde_json, which only the CLI links;
// the page reads a vehicle as a JS object).
const EXEMPT = new Set(['bin', 'cli', 'extended_cli', 'simulate_cli', 'proptest_profile', 'vehicle']);
// Tests that are native only by design, each with its reason: not counted on the native side.
const PROPTEST = 'proptest: needs the OS random source, absent on wasm32-unknown-unknown';
const NATIVE_ONLY = new Map([
  ['lib', new Map([['figures::export::tests::svg_draws_every_figure', 'plotters measures SVG text with a canvas: no document under node (the browser tests export SVG)']])],
  ['extended_figures', new Map([
    ['native::svg_draws_the_new_figures', 'plotters measures SVG text with a canvas: no document under node'],
    ['native::the_cli_draws_the_extended_figures', 'runs the railcar binary (the CLI is native only)'],
  ])],
  ['figure_axes', new Map([['fig4_and_fig9_cut_their_curves_at_the_frame_and_mark_them', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node']])],
  ['figure_diagram', new Map([['the_svg_draws_a_wheel_at_every_axle_and_every_label', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node']])],
  ['figure_export', new Map([['an_svg_export_carries_its_notes_escaped_in_a_footer_desc_and_metadata', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node']])],
  ['figure_compare', new Map([['the_legend_names_each_ghost_design_once', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node']])],
  ['figure_styles', new Map([
    ['drawn_symbols_labels_and_text_scale', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node'],
    ['legends_fit_their_plotting_area_on_a_phone_and_the_modes_legend_covers_no_mode', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node'],
    ['fig14s_boundary_labels_stay_clear_of_the_legend', 'reads the drawn SVG: plotters measures SVG text with a canvas, no document under node'],
  ])],
  ['state', new Map([
    ['properties::any_text_decodes_without_panic', PROPTEST],
    ['properties::hostile_pairs_are_named', PROPTEST],
    ['properties::valid_states_round_trip', PROPTEST],
  ])],
]);

// Maps binary name → tests passed, from cargo's "Running <source> (<path>)" header and the
// harness's "test result: ok. N passed; …" line (or "no tests to run!" from wasm-bindgen-test-runner).
export function parseCounts(log, { native = false } = {}) {
  const counts = new Map();
  let current = null;
  for (const line of log.split('\n')) {
    const run = /^\s*Running (?:unittests )?(\S+)/.exec(line);
    if (run) {
      const src = run[1];
      current = src === 'src/lib.rs' ? 'lib' : src === 'src/main.rs' ? 'bin'
        : src.startsWith('benches/') ? null : src.replace(/^tests\//, '').replace(/\.rs$/, '');
      if (current) counts.set(current, 0);
      continue;
    }
    if (/^\s*Doc-tests /.test(line)) {
      current = null;
      continue;
    }
    const result = /^test result: \w+\. (\d+) passed/.exec(line);
    if (result && current) counts.set(current, counts.get(current) + Number(result[1]));
    const passed = /^test (\S+) \.\.\. ok$/.exec(line);
    if (native && passed && current && NATIVE_ONLY.get(current)?.has(passed[1])) counts.set(current, counts.get(current) - 1);
  }
  return counts;
}

// Maps binary name → tests passed, from a folder of one log per wasm test binary (NAME.log, NAME the
// binary's crate name: railcar for the library's unit tests, else the file stem of tests/NAME.rs).
export function wasmCounts(dir) {
  const counts = new Map();
  for (const file of readdirSync(dir).filter((f) => f.endsWith('.log')).sort()) {
    const stem = file.replace(/\.log$/, '');
    const name = stem === 'railcar' ? 'lib' : stem;
    let n = 0;
    for (const m of readFileSync(join(dir, file), 'utf8').matchAll(/^test result: \w+\. (\d+) passed/gm)) n += Number(m[1]);
    counts.set(name, n);
  }
  return counts;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const [nativeLog, wasmDir] = process.argv.slice(2);
  if (!nativeLog || !wasmDir) {
    console.error('usage: node tools/test-counts.mjs NATIVE.log WASM_LOG_DIR');
    process.exit(2);
  }
  const native = parseCounts(readFileSync(nativeLog, 'utf8'), { native: true });
  const wasm = wasmCounts(wasmDir);
  if (native.size === 0) {
    console.error(`test-counts: no test binary found in ${nativeLog}`);
    process.exit(1);
  }
  const problems = [];
  const rows = [];
  for (const name of [...new Set([...native.keys(), ...wasm.keys()])].sort()) {
    const n = native.get(name);
    const w = wasm.get(name);
    let note = '';
    let bad = true;
    if (EXEMPT.has(name)) [note, bad] = ['exempt (CLI)', false];
    else if (w === undefined) note = 'NOT RUN IN WASM';
    else if (w === 0) note = 'ZERO IN WASM';
    else if (!n) [note, bad] = ['wasm only', false]; // e.g. tests/bindings.rs (the JS-facing API)
    else if (w < n) note = `FEWER IN WASM (${n - w} missing)`;
    else bad = false;
    if (bad) problems.push(`${name}: ${note.toLowerCase()}`);
    rows.push([name, n ?? '-', w ?? '-', note]);
  }
  const widths = [Math.max(18, ...rows.map((r) => String(r[0]).length)), 7, 7];
  const fmt = (r) => '    ' + String(r[0]).padEnd(widths[0]) + String(r[1]).padStart(widths[1]) +
    String(r[2]).padStart(widths[2]) + (r[3] ? '   ' + r[3] : '');
  console.log(fmt(['binary', 'native', 'wasm', '']));
  for (const r of rows) console.log(fmt(r));
  const total = (m) => [...m.entries()].filter(([k]) => !EXEMPT.has(k)).reduce((s, [, v]) => s + v, 0);
  console.log(fmt(['total (not exempt)', total(native), total(wasm), '']));
  if (problems.length) {
    console.error(`test-counts: ${problems.length} test binar${problems.length === 1 ? 'y' : 'ies'} short in wasm:`);
    for (const p of problems) console.error(`    ${p}`);
    process.exit(1);
  }
}
