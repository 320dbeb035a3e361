// @ts-check
// Wasm benchmarks under node: loads dist/railcar.js (wasm-bindgen --target web) and times the same
// workloads as the criterion benches in crate/benches/core.rs.  Prints ONE JSON line on stdout:
//   {"tf_eval_ns":…, "figure3_ms":…, "all_figures_ms":…, "reproduce_ms":…, "profile_import_1m_ms":…,
//    "joint_rms_centre_ms":…, "pareto_21_ms":…, "extended_all_figures_ms":…, "extended_draft_ms":…,
//    "ride_600s_200hz_ms":…}
// (medians).  Progress goes to stderr.  Run `./build.sh build` first.
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
// Imported by URL, so that the type check reads the glue's declarations (types/), not the built glue.
/** @type {typeof import('../types/railcar.js')} */
const rc = await import(new URL('../dist/railcar.js', import.meta.url).href);
/** @type {typeof import('../types/railcar_extra.js')} */
const extra = await import(new URL('../dist/railcar_extra.js', import.meta.url).href);

rc.initSync({ module: readFileSync(new URL('../dist/railcar_bg.wasm', import.meta.url)) });
extra.initSync({ module: readFileSync(new URL('../dist/railcar_extra_bg.wasm', import.meta.url)) });

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

// Something the results feed into, so no call can be optimised away.
let sink = 0;

// Runs `fn` `warmup` times, then up to `reps` timed runs (at least `minReps`, stopping early once
// `budgetMs` of timed runs have elapsed).  Returns the median time of one run in ms.
function bench(name, fn, { warmup = 3, reps, minReps = 5, budgetMs = 30000 }) {
  for (let i = 0; i < warmup; i++) fn();
  const times = [];
  const start = performance.now();
  while (times.length < reps && (times.length < minReps || performance.now() - start < budgetMs)) {
    const t0 = performance.now();
    fn();
    times.push(performance.now() - t0);
  }
  const m = median(times);
  process.stderr.write(`  ${name}: median ${m.toPrecision(4)} ms over ${times.length} runs\n`);
  return m;
}

const params = rc.paper_parameters();
// The transfer functions and every figure's data are the on-demand module's bindings since
// session 8 (the page's module keeps what its first picture needs): railcar_extra.wasm, built
// with no wasm-opt passes (-O0, debug sections stripped; build.sh says why) where the page's is -Oz, the same core code.
const car = new extra.CarResponse(params);

// tf_eval: one frequency, three locations, inside wasm: a batch of 100000 frequencies over
// 0.1–15 Hz through CarResponse.transfer_functions_at (one boundary crossing per batch), per frequency.
const CALLS = 100000;
const freqs = new Float64Array(CALLS);
for (let i = 0; i < CALLS; i++) freqs[i] = 0.1 + (14.9 * (i % 1024)) / 1023;
const tfBatchMs = bench(
  'tf_eval (batch of 100000 frequencies)',
  () => {
    const h = car.transfer_functions_at(freqs);
    sink += h[0];
  },
  { warmup: 2, reps: 20, minReps: 5 },
);

const figure3Ms = bench(
  'figure3 (transfer_functions 0–15 Hz, 1501 points)',
  () => {
    const tf = car.transfer_functions(0, 15, 1501);
    sink += tf.end.length;
  },
  { reps: 50 },
);

const allFiguresMs = bench(
  'all_figures (201 points)',
  () => {
    const figs = extra.all_figures(params, { points: 201 });
    sink += Object.keys(figs).length;
  },
  { warmup: 2, reps: 20 },
);

const reproduceMs = bench(
  'reproduce_paper',
  () => {
    const r = extra.reproduce_paper();
    sink += r.cases.length;
  },
  { warmup: 1, reps: 15, minReps: 3 },
);

// profile_import_1m: a 1,000,000-point measured profile (distance in ft, elevation in inches, as
// CSV bytes, the way the worker gets a file) parsed, detrended and turned into a Welch PSD with
// its fit and peaks, inside wasm: what the page's worker does on an import.
const rows = ['distance_ft,elevation_in'];
let y = 0;
let seed = 12345;
for (let i = 0; i < 1_000_000; i++) {
  seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
  y = 0.999 * y + (seed / 2 ** 32 - 0.5) * 0.02; // a red-noise profile
  rows.push(`${(i * 0.5).toFixed(3)},${y.toFixed(5)}`);
}
const csv = new TextEncoder().encode(rows.join('\n'));
process.stderr.write(`  (profile CSV: ${(csv.length / 1048576).toFixed(1)} MiB)\n`);
const importMs = bench(
  'profile_import_1m (parse + Welch + fit of 1,000,000 points)',
  () => {
    const r = extra.analyse_profile_csv(csv, undefined);
    sink += r.analysis.points;
  },
  { warmup: 1, reps: 10, minReps: 5 },
);

// The design searches, as the page's worker runs them: f_g, n_g, n_s jointly on rms at the car
// centre (high estimate, with the cyclic search it is compared with), and a 21-point
// centre-versus-end Pareto front of that criterion.
const rmsCentre = {
  input: { kind: 'random', k: 1, n: 2.07 }, criterion: 'rms', location: { kind: 'centre' },
  band: { lo_hz: 0, hi_hz: 10 }, seats: [],
};
const free = ['fg', 'ng', 'ns'];
const jointMs = bench(
  'joint_rms_centre (cyclic + Nelder-Mead, 3 parameters)',
  () => {
    const r = extra.design_optimise(params, rmsCentre, free, null, null, () => {});
    sink += r.joint.value;
  },
  { warmup: 1, reps: 10, minReps: 5 },
);
const paretoMs = bench(
  'pareto_21 (21-point front, 3 parameters)',
  () => {
    const r = extra.design_front(params, rmsCentre, free, null, 21, () => {});
    sink += r.front.points.length;
  },
  { warmup: 1, reps: 5, minReps: 3 },
);

// The extended car (issue 11), as the page's on-demand module computes its figures: the preset
// "paper_pitch_delay" (the paper's car with pitch and the trucks' delay) on FRA class 4 at 110 mph,
// every figure of the schema's extended_figures (Figs. 3-14, the filters and the modes) laid out
// and its series written as CSV (extended_figure_csv: the plot without the drawing), at 201
// values per sweep, and as the slider's draft (state_settings with draft: 21 values, minimisers
// unrefined).  The criterion benches extended_all_figures and extended_draft time the same.
const extState = extra.extended_preset('paper_pitch_delay', {
  ...rc.state_defaults(), input: 'random', track: 'fra4', speed: 110,
});
const extIds = rc.state_schema().extended_figures;
const extFull = rc.state_settings(extState, false, null, null);
const extDraft = rc.state_settings(extState, true, null, null);
const extendedAll = (settings) => () => {
  for (const id of extIds) sink += extra.extended_figure_csv(id, extState, settings).length;
};
const extendedAllMs = bench('extended_all_figures (201 points)', extendedAll(extFull),
  { warmup: 1, reps: 15, minReps: 5 });
const extendedDraftMs = bench('extended_draft (21 points, unrefined)', extendedAll(extDraft),
  { warmup: 2, reps: 30, minReps: 5 });

// Issue 13's ride: the Manchester coach (extended car with bogies: 8 coordinates, 4 axles) at
// 110 mph over a 10-minute synthetic FRA class 4 profile sampled at 200 Hz (120,000 steps), as
// the page's worker runs it (simulate_ride: the profile drawn, the exact discretisation, the ride
// at four points, their comfort indices and 2,000-bucket plot envelopes). The criterion bench
// ride_600s_200hz_manchester times the ride alone.
const rideState = extra.extended_preset('manchester1', {
  ...rc.state_defaults(), input: 'random', track: 'fra4', speed: 110,
});
const rideMs = bench(
  'ride_600s_200hz_manchester (profile, ride, comfort at 4 points)',
  () => {
    const r = extra.simulate_ride(rideState, { source: 'track', seed: 1, duration_s: 600, dt_s: 0.005 }, 2000);
    sink += r.samples;
  },
  { warmup: 1, reps: 10, minReps: 5 },
);

if (typeof car.free === 'function') car.free();
if (!Number.isFinite(sink)) process.stderr.write('  (warning: non-finite checksum)\n');

console.log(
  JSON.stringify({
    tf_eval_ns: (tfBatchMs * 1e6) / CALLS,
    figure3_ms: figure3Ms,
    all_figures_ms: allFiguresMs,
    reproduce_ms: reproduceMs,
    profile_import_1m_ms: importMs,
    joint_rms_centre_ms: jointMs,
    pareto_21_ms: paretoMs,
    extended_all_figures_ms: extendedAllMs,
    extended_draft_ms: extendedDraftMs,
    ride_600s_200hz_ms: rideMs,
  }),
);
