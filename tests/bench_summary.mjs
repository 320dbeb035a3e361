// Combines criterion's native results (target/criterion/<id>/new/estimates.json, medians in ns)
// with the wasm medians printed by tests/bench_wasm.mjs into ONE JSON object on stdout:
//   {"machine": "...", "native": {tf_eval_ns, figure3_ms, all_figures_ms, reproduce_ms}, "wasm": {...}}
// usage: node tests/bench_summary.mjs <bench_wasm.json> [criterion dir]
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { availableParallelism, cpus } from 'node:os';
import { join } from 'node:path';

const [wasmFile, criterionDir = 'target/criterion'] = process.argv.slice(2);
if (!wasmFile) {
  console.error('usage: node tests/bench_summary.mjs <bench_wasm.json> [criterion dir]');
  process.exit(2);
}

const IDS = ['tf_eval', 'figure3', 'all_figures', 'reproduce'];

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

function shape({ tf_eval_ns, figure3_ms, all_figures_ms, reproduce_ms }) {
  return {
    tf_eval_ns: dec1(tf_eval_ns),
    figure3_ms: sig3(figure3_ms),
    all_figures_ms: sig3(all_figures_ms),
    reproduce_ms: sig3(reproduce_ms),
  };
}

const ns = Object.fromEntries(IDS.map((id) => [id, nativeMedianNs(id)]));
const ms = (x) => (x == null ? null : x / 1e6);
const native = shape({
  tf_eval_ns: ns.tf_eval,
  figure3_ms: ms(ns.figure3),
  all_figures_ms: ms(ns.all_figures),
  reproduce_ms: ms(ns.reproduce),
});

// The wasm file holds one JSON line (the last non-empty line is used).
const lines = readFileSync(wasmFile, 'utf8').split('\n').filter((l) => l.trim());
const wasm = shape(JSON.parse(lines[lines.length - 1]));

console.log(JSON.stringify({ machine: machine(), native, wasm }));
