// @ts-check
// Unit tests of www/state.js, the page's state and share-link codec, in node (no browser, no
// wasm: a stand-in for the core's validation that accepts everything or refuses one field).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  LINK_KEYS, PARAMS, TEXT_KEYS, bounds, carParameters, check, getState, hashOf, initState, inputOf, makeDefaults,
  objective, onStateChange, parseSeats, replaceState, setState, settings, stateFromHash,
} from '../../www/state.js';

// The paper's car, as the core's paper_parameters() gives it.
const PAPER = { car_weight_lb: 153600, transformer_weight_lb: 13000, length_ft: 85, truck_ft: 12.5, fs_hz: 1, fb_hz: 5, fg_hz: 4.65, ng: 0.18, ns: 0.085 };
const defaults = makeDefaults(PAPER);
/** A core that accepts every value. */
const lenient = { validate_parameters() {}, validate_settings() {}, validate_design() {} };
/** A core that checks what the real one checks for these tests: x_t < L/2, fmin < fmax. */
const core = {
  /** @param {any} c */
  validate_parameters(c) {
    if (!(c.truck_ft < c.length_ft / 2)) throw new Error(`truck_ft: the suspension point must lie within the car's half length (${c.length_ft / 2} ft)`);
  },
  /** @param {any} s */
  validate_settings(s) {
    if (!(s.peak_band.lo_hz < s.peak_band.hi_hz)) throw new Error('fmin: must be below fmax');
  },
  validate_design() {},
};
const ctx = { core, profile: null };

test('the defaults are the paper car and the README example', () => {
  assert.equal(defaults.car_lb, 153600);
  assert.equal(defaults.ns, 0.085);
  assert.equal(defaults.n, 2.07);
  assert.equal(defaults.speed, 110);
  assert.equal(defaults.points, 201);
  assert.equal(defaults.view, '3');
  for (const key of LINK_KEYS) assert.ok(key in defaults, `no default for ${key}`);
  assert.deepEqual(carParameters(defaults), PAPER);
});

test('a default state has an empty link, and each change appears once', () => {
  assert.equal(hashOf(defaults, defaults), '');
  assert.equal(hashOf({ ...defaults, fg: 4.2, track: 'fra4' }, defaults), 'fg=4.2&track=fra4');
  // Numbers are written in 10 significant digits.
  assert.equal(hashOf({ ...defaults, ns: 0.1 + 0.2 }, defaults), 'ns=0.3');
  assert.equal(hashOf({ ...defaults, seats: '0.5:1' }, defaults), 'seats=0.5%3A1');
});

test('a link round-trips every key', () => {
  const s = {
    ...defaults, car_lb: 120000, tr_lb: 9000, length_ft: 70, truck_ft: 10, fs: 1.2, fb: 6, fg: 4, ng: 0.2, ns: 0.3,
    input: 'random', track: 'erri_high', n: 2.64, k: 1e-5, speed: 80, fmin: 1, fmax: 12, rms_fmin: 0.5, rms_fmax: 8,
    points: 101, units: 'si', view: '12', crit: 'rms', loc: 'seats', seats: '0.1:2, 0.9:1', vary: 'ng,ns',
    fg_lo: 3.5, fg_hi: 6, ng_lo: 0.05, ng_hi: 0.5, ns_lo: 0.01, ns_hi: 0.9, run: 'joint', run_from: '4,0.2,0.3',
  };
  const h = hashOf(s, defaults);
  const back = stateFromHash(`#${h}`, defaults, { core: lenient, profile: null });
  assert.deepEqual(back.problems, []);
  assert.deepEqual(back.s, s);
  assert.equal(LINK_KEYS.length, Object.keys(s).length);
  for (const k of TEXT_KEYS) assert.equal(typeof back.s[k], 'string', k);
});

test('unknown keys and bad values are listed and ignored, good ones applied', () => {
  const { s, problems } = stateFromHash('#fg=4.2&evil=<b>x</b>&ns=abc&track=moon&units=', defaults, ctx);
  assert.equal(s.fg, 4.2);
  assert.equal(s.ns, defaults.ns);
  assert.equal(s.track, 'paper');
  assert.deepEqual(problems, [
    // Unknown keys first, then the rejected ones in the link's key order.
    'unknown key “evil” ignored',
    'ns=abc ignored: ns: not a number',
    'track=moon ignored: track must be one of paper, power_law, fra1, fra2, fra3, fra4, fra5, fra6, erri_low, erri_high, measured, measured_fit',
    'units= ignored: units must be us or si',
  ]);
});

test('values that depend on each other are read in any order', () => {
  // x_t = 30 ft needs L > 60 ft, and fmin = 20 needs fmax above it; both come later in the link.
  const { s, problems } = stateFromHash('#truck_ft=30&fmin=20&length_ft=100&fmax=25', defaults, ctx);
  assert.deepEqual(problems, []);
  assert.equal(s.truck_ft, 30);
  assert.equal(s.fmin, 20);
  // Alone, each is refused with the core's message.
  const bad = stateFromHash('#truck_ft=50', defaults, ctx);
  assert.equal(bad.s.truck_ft, 12.5);
  assert.deepEqual(bad.problems, ['truck_ft=50 ignored: truck_ft: the suspension point must lie within the car\'s half length (42.5 ft)']);
});

test('a measured track without the profile falls back to its fitted K·ν^−n', () => {
  const { s, problems } = stateFromHash('#track=measured&k=2e-6&n=2.5', defaults, ctx);
  assert.equal(s.track, 'power_law');
  assert.equal(s.k, 2e-6);
  assert.equal(s.n, 2.5);
  assert.equal(problems.length, 1);
  assert.match(problems[0], /^track=measured: this link was made with a measured profile, which a link cannot carry/);
  // With a kept profile whose fit differs, the link's K and n are used.
  const profile = { result: { fit_us: { k: 1e-6, n: 2 }, measured: {} } };
  const other = stateFromHash('#track=measured&k=2e-6&n=2.5', defaults, { core, profile });
  assert.equal(other.s.track, 'power_law');
  assert.match(other.problems[0], /the profile kept in this browser is not the one this link was made with/);
  const same = stateFromHash('#track=measured_fit&k=1e-6&n=2', defaults, { core, profile });
  assert.equal(same.s.track, 'measured_fit');
  assert.deepEqual(same.problems, []);
});

test('check names the field and its allowed values', () => {
  assert.equal(check('input', 'square', defaults, ctx), 'input must be sine or random');
  assert.equal(check('track', 'measured', defaults, ctx), 'track: import a measured profile first');
  assert.equal(check('view', '99', defaults, ctx), 'view must be one of 3, 4, 5, 6, 7, 8, 9, 10a, 10b, 11, 12, 13a, 13b, 14, front or reproduce');
  assert.equal(check('points', 20.5, defaults, ctx), 'points: values per sweep must be a whole number');
  assert.equal(check('fg', NaN, defaults, ctx), 'fg: not a number');
  assert.equal(check('crit', 'max', defaults, ctx), 'crit must be one of peak, rms, aw, wz');
  assert.equal(check('loc', 'roof', defaults, ctx), 'loc must be one of end, centre, transformer, seats');
  assert.equal(check('vary', 'fg,fg', defaults, ctx), 'vary: a list of fg, ng, ns, each at most once');
  assert.equal(check('vary', 'ns,fg', defaults, ctx), null);
  assert.equal(check('run', 'pareto', defaults, ctx), 'run must be joint or front');
  assert.equal(check('run_from', '1,2', defaults, ctx), 'run_from: f_g, n_g and n_s of the run’s start');
  assert.equal(check('fmin', 16, defaults, ctx), 'fmin: must be below fmax');
  assert.equal(check('fmin', 1, defaults, ctx), null);
});

test('seats: x/L:weight pairs, each checked', () => {
  assert.deepEqual(parseSeats('0.25:1, 0.5 : 2,0.75:1'), { seats: [{ x: 0.25, w: 1 }, { x: 0.5, w: 2 }, { x: 0.75, w: 1 }] });
  assert.deepEqual(parseSeats(' , '), { error: 'seats: give at least one x/L:weight pair, e.g. 0.5:1' });
  assert.deepEqual(parseSeats('1.5:1'), { error: 'seats: “1.5:1”: x/L must be 0–1 (0 the car end, 0.5 the centre)' });
  assert.deepEqual(parseSeats('0.5:-1'), { error: 'seats: “0.5:-1”: the weight must be 0–1e6' });
  assert.deepEqual(parseSeats('0.5:0'), { error: 'seats: at least one weight must be above 0' });
  assert.deepEqual(parseSeats(Array(65).fill('0.5:1').join(',')), { error: 'seats: at most 64 pairs' });
});

test('the core\'s inputs from a state', () => {
  assert.deepEqual(inputOf(defaults, null), { kind: 'sine' });
  assert.deepEqual(inputOf({ ...defaults, input: 'random' }, null), { kind: 'random', k: 1, n: 2.07 });
  assert.deepEqual(inputOf({ ...defaults, input: 'random', track: 'fra4' }, null), { kind: 'random', spectrum: { kind: 'fra', class: 4 }, speed_mph: 110 });
  assert.deepEqual(inputOf({ ...defaults, input: 'random', track: 'erri_low' }, null), { kind: 'random', spectrum: { kind: 'erri', level: 'low' }, speed_mph: 110 });
  assert.deepEqual(bounds(defaults), { fg_hz: [3, 7], ng: [0, 0.6], ns: [0, 1] });
  const o = objective({ ...defaults, loc: 'seats', seats: '0.5:2', crit: 'rms' }, null);
  assert.deepEqual(o.seats, [{ location: { kind: 'point', x_ft: 42.5 }, weight: 2 }]);
  assert.deepEqual(o.location, { kind: 'end' });
  assert.deepEqual(o.band, { lo_hz: 0, hi_hz: 10 });
  assert.equal(settings(true, defaults, null).points, 21);
  assert.equal(settings(false, defaults, null).points, 201);
});

test('the store: setState merges and tells the listeners; replaceState does not', () => {
  assert.ok(PARAMS.length === 9);
  initState(defaults);
  /** @type {object[]} */
  const heard = [];
  onStateChange((s, patch) => heard.push({ fg: s.fg, patch }));
  setState({ fg: 4 });
  assert.equal(getState().fg, 4);
  assert.equal(getState().ns, defaults.ns);
  assert.deepEqual(heard, [{ fg: 4, patch: { fg: 4 } }]);
  replaceState({ ...defaults, fg: 5 });
  assert.equal(getState().fg, 5);
  assert.equal(heard.length, 1);
  assert.equal(defaults.fg, 4.65, 'the defaults are never written');
});
