// @ts-check
// Combines criterion's native results (target/criterion/<id>/new/estimates.json, medians in ns)
// with the wasm medians printed by tests/bench_wasm.mjs (and, when given, the browser numbers
// printed by tests/bench_browser.mjs) into ONE JSON object on stdout:
//   {"machine": "...", "native": {tf_eval_ns, figure3_ms, all_figures_ms, reproduce_ms, profile_import_1m_ms}, "wasm": {...},
//    "browser": {ready_ms, cold_ready_ms, cold_ready_throttled_ms, redraw_median_ms, redraw_p95_ms, full_redraw_median_ms,
//                settled_median_ms, transfer_gzip_kb, animation_frame_median_ms, animation_frame_p90_ms}}
// usage: node tests/bench_summary.mjs <bench_wasm.json> [criterion dir] [--browser <bench_browser.json>]
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { availableParallelism, cpus } from 'node:os';
import { join } from 'node:path';

const USAGE = 'usage: node tests/bench_summary.mjs <bench_wasm.json> [criterion dir] [--browser <bench_browser.json>]';
const args = process.argv.slice(2);
let browserFile = null;
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--browser') {
    browserFile = args[i + 1];
    if (!browserFile) {
      console.error(USAGE);
      process.exit(2);
    }
    args.splice(i, 2);
    i--;
  } else if (args[i].startsWith('--browser=')) {
    browserFile = args[i].slice('--browser='.length);
    args.splice(i, 1);
    i--;
  }
}
const [wasmFile, criterionDir = 'target/criterion'] = args;
if (!wasmFile) {
  console.error(USAGE);
  process.exit(2);
}

const IDS = ['tf_eval', 'figure3', 'all_figures', 'reproduce', 'import_welch_1m', 'joint_rms_centre', 'pareto_21'];

const sig3 = (x) => (x == null ? null : Number(x.toPrecision(3)));
const dec1 = (x) => (x == null ? null : Math.round(x * 10) / 10);

// Finds <dir>/**/<id>/new/estimates.json (the id may sit inside a criterion group).
function findEstimates(dir, id) {
  const direct = join(dir, id, 'new', 'estimates.json');
  if (existsSync(direct)) return direct;
  if (!existsSync(dir)) return null;
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (name === 'report' || !statSync(p).isDirectory()) continue;
    const hit = findEstimates(p, id);
    if (hit) return hit;
  }
  return null;
}

function nativeMedianNs(id) {
  const f = findEstimates(criterionDir, id);
  if (!f) {
    console.error(`warning: no criterion estimates for '${id}' under ${criterionDir}`);
    return null;
  }
  return JSON.parse(readFileSync(f, 'utf8')).median.point_estimate;
}

function machine() {
  const n = availableParallelism();
  let model = cpus()[0]?.model?.trim() || 'unknown CPU';
  try {
    const info = readFileSync('/proc/cpuinfo', 'utf8');
    const m = info.match(/^model name\s*:\s*(.+)$/m);
    if (m) model = m[1].trim();
  } catch {
    /* not Linux: keep os.cpus() */
  }
  return `${n} cores, ${model.replace(/\s+/g, ' ')}`;
}

function shape({ tf_eval_ns, figure3_ms, all_figures_ms, reproduce_ms, profile_import_1m_ms, joint_rms_centre_ms, pareto_21_ms }) {
  return {
    tf_eval_ns: dec1(tf_eval_ns),
    figure3_ms: sig3(figure3_ms),
    all_figures_ms: sig3(all_figures_ms),
    reproduce_ms: sig3(reproduce_ms),
    profile_import_1m_ms: sig3(profile_import_1m_ms),
    joint_rms_centre_ms: sig3(joint_rms_centre_ms),
    pareto_21_ms: sig3(pareto_21_ms),
  };
}

const ns = Object.fromEntries(IDS.map((id) => [id, nativeMedianNs(id)]));
const ms = (x) => (x == null ? null : x / 1e6);
const native = shape({
  tf_eval_ns: ns.tf_eval,
  figure3_ms: ms(ns.figure3),
  all_figures_ms: ms(ns.all_figures),
  reproduce_ms: ms(ns.reproduce),
  profile_import_1m_ms: ms(ns.import_welch_1m),
  joint_rms_centre_ms: ms(ns.joint_rms_centre),
  pareto_21_ms: ms(ns.pareto_21),
});

// Each bench file holds one JSON line (the last non-empty line is used).
function lastJsonLine(file) {
  const lines = readFileSync(file, 'utf8').split('\n').filter((l) => l.trim());
  return JSON.parse(lines[lines.length - 1]);
}
const wasm = shape(lastJsonLine(wasmFile));

// The page in headless Chromium (tests/bench_browser.mjs): milliseconds and gzipped KiB.
function browserNumbers(file) {
  let b;
  try {
    b = lastJsonLine(file);
  } catch (e) {
    console.error(`warning: no browser numbers in ${file}: ${/** @type {Error} */ (e).message}`);
    return null;
  }
  const keys = ['ready_ms', 'cold_ready_ms', 'cold_ready_throttled_ms', 'redraw_median_ms', 'redraw_p95_ms', 'full_redraw_median_ms', 'settled_median_ms', 'transfer_gzip_kb'];
  const out = Object.fromEntries(keys.map((k) => [k, typeof b[k] === 'number' ? dec1(b[k]) : null]));
  // The animation's frame is under a millisecond: three significant digits, not one decimal.
  for (const k of ['animation_frame_median_ms', 'animation_frame_p90_ms']) out[k] = typeof b[k] === 'number' ? sig3(b[k]) : null;
  return out;
}

const summary = { machine: machine(), native, wasm };
if (browserFile) summary.browser = browserNumbers(browserFile);
console.log(JSON.stringify(summary));
