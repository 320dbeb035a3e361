// @ts-check
// www/state.js on the real binding: the page's module as the build makes it (dist/railcar.js and
// dist/railcar_bg.wasm, loaded with initSync as tools/instantiate.mjs does), so that what the
// page does with a link is what the Rust codec (crate/src/state) does. Skipped, saying so, when
// dist/ has not been built (./build.sh build).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import {
  bandsOf, carParameters, check, getDefaults, hashOf, initState, inputOf, params, request, runFrom, schema, settings,
  stateFromHash,
} from '../../www/state.js';

const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
const glue = `${dist}railcar.js`;
const wasm = `${dist}railcar_bg.wasm`;
const extraGlue = `${dist}railcar_extra.js`;
const extraWasm = `${dist}railcar_extra_bg.wasm`;
const built = [glue, wasm, extraGlue, extraWasm].every((f) => existsSync(f));
const skip = built ? false : `no ${glue}, ${wasm} and the on-demand module: run ./build.sh build first`;
if (!built) console.log(`# skipped: ${skip}`);

/** @type {any} */
let rc = null;
/** @type {any} the on-demand module, whose searches check a design request as the page's does */
let extra = null;
if (built) {
  rc = await import(pathToFileURL(glue).href);
  rc.initSync({ module: readFileSync(wasm) });
  initState(rc);
  extra = await import(pathToFileURL(extraGlue).href);
  extra.initSync({ module: readFileSync(extraWasm) });
}
const d = () => getDefaults();
const paper = { car_weight_lb: 153600, transformer_weight_lb: 13000, length_ft: 85, truck_ft: 12.5, fs_hz: 1, fb_hz: 5, fg_hz: 4.65, ng: 0.18, ns: 0.085 };

test('the defaults are the paper car and the README example', { skip }, () => {
  assert.equal(d().car_lb, 153600);
  assert.equal(d().ns, 0.085);
  assert.equal(d().n, 2.07);
  assert.equal(d().speed, 110);
  assert.equal(d().points, 201);
  assert.equal(d().view, '3');
  assert.equal(d().run, '');
  for (const key of schema().link_keys) assert.ok(key in d(), `no default for ${key}`);
  assert.deepEqual(Object.keys(d()).sort(), [...schema().link_keys].sort());
  assert.deepEqual(carParameters(d()), paper);
  assert.deepEqual(carParameters(d()), rc.paper_parameters());
  assert.equal(params().length, 9);
  assert.deepEqual(params().map((p) => p.field), Object.keys(paper));
});

test('a default state has an empty link, and each change appears once', { skip }, () => {
  assert.equal(hashOf(d()), '');
  assert.equal(hashOf({ ...d(), fg: 4.2, track: 'fra4' }), 'fg=4.2&track=fra4');
  // Numbers are written in 10 significant digits.
  assert.equal(hashOf({ ...d(), ns: 0.1 + 0.2 }), 'ns=0.3');
  assert.equal(hashOf({ ...d(), seats: '0.5:1' }), 'seats=0.5%3A1');
});

test('a link round-trips every key', { skip }, () => {
  const s = {
    ...d(), car_lb: 120000, tr_lb: 9000, length_ft: 70, truck_ft: 10, fs: 1.2, fb: 6, fg: 4, ng: 0.2, ns: 0.3,
    input: 'random', track: 'erri_high', n: 2.64, k: 1e-5, speed: 80, fmin: 1, fmax: 12, rms_fmin: 0.5, rms_fmax: 8,
    points: 101, units: 'si', view: '12', crit: 'rms', loc: 'seats', seats: '0.1:2, 0.9:1', vary: 'ng,ns',
    fg_lo: 3.5, fg_hi: 6, ng_lo: 0.05, ng_hi: 0.5, ns_lo: 0.01, ns_hi: 0.9, run: 'joint', run_from: '4,0.2,0.3',
    // The extended car's keys (issue 11).
    model: 'extended', delay: 'off', pitch_radius_ft: 20, nb: 0.015, transformer_x_ft: 30, bogie_lb: 5765,
    bogie_radius_ft: 2.5, axle_spacing_ft: 8.4, fp: 6.2, np: 0.1, fb_ff: 6.5,
    // The walkthrough's step and presentation mode (issue 12).
    walk: 3, present: 'on',
    // The compare's pins and fixed axes (issue 12), in their canonical form.
    pins: 'softer~153600~13000~85~12.5~1~5~4.2~0.18~0.12', yaxes: '4:0:40,9:0:62.5',
  };
  assert.equal(schema().link_keys.length, Object.keys(s).length);
  for (const key of schema().link_keys) assert.notDeepEqual(s[key], d()[key], `${key} is not changed`);
  const h = hashOf(s);
  assert.deepEqual(h.split('&').map((p) => p.split('=')[0]), schema().link_keys, 'every key, in the link’s order');
  const back = stateFromHash(`#${h}`, null);
  assert.deepEqual(back.problems, []);
  assert.deepEqual(back.s, s);
  for (const k of schema().text_keys) assert.equal(typeof back.s[k], 'string', k);
  // One key at a time, too.
  for (const key of schema().link_keys) {
    const one = { ...d(), [key]: s[key] };
    if (key === 'truck_ft') one.length_ft = s.length_ft; // x_t = 10 needs no partner, but keep it honest
    const r = stateFromHash(hashOf(one), null);
    assert.deepEqual(r.problems, [], key);
    assert.deepEqual(r.s, one, key);
  }
});

test('the page’s module checks only the compare texts’ length (the on-demand module reads them)', { skip }, () => {
  const loose = stateFromHash('#pins=x~1&yaxes=modes:0:1', null);
  assert.deepEqual(loose.problems, []);
  assert.deepEqual([loose.s.pins, loose.s.yaxes], ['x~1', 'modes:0:1']);
  const long = stateFromHash(`#pins=${'a'.repeat(1001)}&ns=0.1`, null);
  assert.equal(long.s.ns, 0.1);
  assert.deepEqual(long.problems, [`pins=${'a'.repeat(40)} ignored: pins: at most 1000 characters, got 1001`]);
});

test('a hostile link: unknown keys and bad values are listed as text and ignored, good ones applied', { skip }, () => {
  const { s, problems } = stateFromHash('#fg=4.2&evil=<b>x</b>&ns=abc&track=moon&units=', null);
  assert.equal(s.fg, 4.2);
  assert.equal(s.ns, d().ns);
  assert.equal(s.track, 'paper');
  assert.deepEqual(problems, [
    // Unknown keys first, then the rejected ones in the link's key order.
    'unknown key “evil” ignored',
    'ns=abc ignored: ns: not a number',
    'track=moon ignored: track must be one of paper, power_law, fra1, fra2, fra3, fra4, fra5, fra6, erri_low, erri_high, measured, measured_fit',
    'units= ignored: units must be us or si',
  ]);
  // Long, repeated and odd keys and values: every problem a line of text, the state still whole.
  const long = 'x'.repeat(5000);
  const r = stateFromHash(`#${long}=1&fg=${long}&fg=5&seats=${encodeURIComponent('<script>')}&points=1e9&%E0%A4%A=1&=`, null);
  assert.ok(r.problems.length >= 3, r.problems.join('\n'));
  for (const p of r.problems) {
    assert.equal(typeof p, 'string');
    assert.ok(p.length < 400, `a short line: ${p.slice(0, 80)}…`);
  }
  assert.deepEqual(Object.keys(r.s).sort(), Object.keys(d()).sort());
  assert.equal(r.s.seats, d().seats);
  assert.equal(r.s.points, d().points);
});

test('values that depend on each other are read in any order', { skip }, () => {
  // x_t = 30 ft needs L > 60 ft, and fmin = 20 needs fmax above it; both come later in the link.
  const { s, problems } = stateFromHash('#truck_ft=30&fmin=20&length_ft=100&fmax=25', null);
  assert.deepEqual(problems, []);
  assert.equal(s.truck_ft, 30);
  assert.equal(s.fmin, 20);
  const bad = stateFromHash('#truck_ft=50', null);
  assert.equal(bad.s.truck_ft, 12.5);
  assert.equal(bad.problems.length, 1);
  assert.match(bad.problems[0], /^truck_ft=50 ignored: .*truck_ft/);
});

test('a measured track without the profile falls back to its fitted K·ν^−n', { skip }, () => {
  const { s, problems } = stateFromHash('#track=measured&k=2e-6&n=2.5', null);
  assert.equal(s.track, 'power_law');
  assert.equal(s.k, 2e-6);
  assert.equal(s.n, 2.5);
  assert.equal(problems.length, 1);
  assert.match(problems[0], /^track=measured: this link was made with a measured profile, which a link cannot carry/);
  // With a kept profile whose fit differs, the link's K and n are used.
  const measured = { nu_cycles_per_m: [0.01, 0.1], psd_m2_per_cycle_per_m: [1e-3, 1e-5], n: 2 };
  const profile = { result: { fit_us: { kind: 'power_law', k: 1e-6, n: 2 }, measured } };
  const other = stateFromHash('#track=measured&k=2e-6&n=2.5', profile);
  assert.equal(other.s.track, 'power_law');
  assert.match(other.problems[0], /the profile kept in this browser is not the one this link was made with/);
  const same = stateFromHash('#track=measured_fit&k=1e-6&n=2', profile);
  assert.equal(same.s.track, 'measured_fit');
  assert.deepEqual(same.problems, []);
});

test('check names the field and its allowed values', { skip }, () => {
  const s = d();
  assert.equal(check('input', 'square', s, null), 'input must be sine or random');
  assert.equal(check('track', 'measured', s, null), 'track: import a measured profile first');
  assert.equal(check('view', '99', s, null), 'view must be one of 3, 4, 5, 6, 7, 8, 9, 10a, 10b, 11, 12, 13a, 13b, 14, filters, modes, front or reproduce');
  assert.equal(check('points', 20.5, s, null), 'points: values per sweep must be a whole number');
  assert.equal(check('fg', NaN, s, null), 'fg: not a number');
  assert.equal(check('crit', 'max', s, null), 'crit must be one of peak, rms, aw, wz');
  assert.equal(check('loc', 'roof', s, null), 'loc must be one of end, centre, transformer, seats');
  assert.equal(check('vary', 'fg,fg', s, null), 'vary: a list of fg, ng, ns, each at most once');
  assert.equal(check('vary', 'ns,fg', s, null), null);
  assert.equal(check('run', 'pareto', s, null), 'run must be joint or front');
  assert.equal(check('run_from', '1,2', s, null), 'run_from: f_g, n_g and n_s of the run’s start');
  // The core's band check: the band start refused against its end, named as the end.
  assert.equal(check('fmin', 16, s, null), 'fmax: band end (Hz) must be greater than the band start 16 Hz, got 15');
  assert.equal(check('fmin', 1, s, null), null);
  assert.equal(check('seats', ' , ', s, null), 'seats: give at least one x/L:weight pair, e.g. 0.5:1');
  assert.equal(check('seats', Array(schema().max_seats + 1).fill('0.5:1').join(','), s, null), `seats: at most ${schema().max_seats} pairs`);
  assert.equal(check('seats', '0.25:1, 0.5 : 2,0.75:1', s, null), null);
});

test('the core\'s inputs from a state', { skip }, () => {
  const s = d();
  assert.deepEqual(inputOf(s, null), { kind: 'sine' });
  assert.deepEqual(inputOf({ ...s, input: 'random' }, null), { kind: 'random', k: 1, n: 2.07 });
  assert.deepEqual(inputOf({ ...s, input: 'random', track: 'fra4' }, null), { kind: 'random', spectrum: { kind: 'fra', class: 4 }, speed_mph: 110 });
  assert.deepEqual(inputOf({ ...s, input: 'random', track: 'erri_low' }, null), { kind: 'random', spectrum: { kind: 'erri', level: 'low' }, speed_mph: 110 });
  const q = request(extra, { ...s, input: 'random', loc: 'seats', seats: '0.5:2', crit: 'rms' }, null);
  assert.deepEqual(q.bounds, { fg_hz: [3, 7], ng: [0, 0.6], ns: [0, 1] });
  assert.deepEqual(q.objective.seats, [{ location: { kind: 'point', x_ft: 42.5 }, weight: 2 }]);
  assert.deepEqual(q.objective.location, { kind: 'end' });
  assert.deepEqual(q.objective.band, { lo_hz: 0, hi_hz: 10 });
  assert.deepEqual(q.car, carParameters(s));
  // The core's validation takes the request as it is.
  extra.validate_design(q.car, q.objective, q.free, q.bounds);
  assert.equal(settings(true, s, null).points, 21);
  assert.equal(settings(false, s, null).points, 201);
  assert.deepEqual(bandsOf(s, null), { peak: { lo_hz: 0, hi_hz: 15 }, rms: { lo_hz: 0, hi_hz: 10 } });
  assert.equal(runFrom(extra, s), null);
  assert.deepEqual(runFrom(extra, { ...s, run_from: '4,0.2,0.3' }), [4, 0.2, 0.3]);
});
