// @ts-check
// Unit tests of www/state.js's own logic, in node with no wasm: the store, and how it hands the
// state, the profile and its fit to the core's binding and what it makes of the answers. A
// stand-in binding records the calls; tests/unit/state-wasm.test.mjs runs the same module on
// the real one (dist/railcar.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  absolute, bandsOf, carParameters, check, getDefaults, getState, hashOf, initState, inputOf, isMeasured, keySchema,
  onStateChange, params, quantityOf, replaceState, request, runFrom, schema, setState, settings, stateFromHash,
} from '../../www/state.js';

/** A schema of two car parameters, a choice and a number, in the binding's shape. */
const SCHEMA = {
  keys: [
    { key: 'car_lb', kind: 'number', default: 100, choices: [], range: null, slider: { min: 1, max: 2, step: 1 }, label: 'W', quantity: 'weight', field: 'car_weight_lb' },
    { key: 'fg', kind: 'number', default: 4, choices: [], range: null, slider: { min: 2, max: 8, step: 0.1 }, label: 'f_g', quantity: 'frequency', field: 'fg_hz' },
    { key: 'track', kind: 'choice', default: 'paper', choices: ['paper', 'fra4', 'measured'], range: null, slider: null, label: null, quantity: null, field: null },
    { key: 'speed', kind: 'number', default: 110, choices: [], range: null, slider: { min: 10, max: 250, step: 1 }, label: null, quantity: 'speed', field: null },
  ],
  tracks: ['paper', 'fra4', 'measured'],
  measured: ['measured'],
};
const DEFAULTS = { car_lb: 100, fg: 4, track: 'paper', speed: 110 };

/** @type {{ fn: string, args: any[] }[]} */
let calls = [];
/** @param {string} fn @param {any} answer */
const record = (fn, answer) => (/** @type {any[]} */ ...args) => {
  calls.push({ fn, args });
  return typeof answer === 'function' ? answer(...args) : answer;
};
const binding = /** @type {any} */ ({
  state_schema: record('state_schema', SCHEMA),
  state_defaults: record('state_defaults', () => ({ ...DEFAULTS })),
  state_check: record('state_check', (/** @type {any} */ s, /** @type {string} */ key) => (key === 'fg' ? 'fg: must be 2–8' : undefined)),
  state_decode: record('state_decode', { state: { ...DEFAULTS, fg: 5 }, problems: ['unknown key “x” ignored'] }),
  state_encode: record('state_encode', 'fg=5'),
  state_car: record('state_car', { car_weight_lb: 100, fg_hz: 4 }),
  state_settings: record('state_settings', { points: 21, peak_band: { lo_hz: 0, hi_hz: 15 }, rms_band: { lo_hz: 0, hi_hz: 10 } }),
  state_input: record('state_input', { kind: 'sine' }),
  state_request: record('state_request', { car: {}, objective: {}, free: ['fg'], bounds: {} }),
  state_run_from: record('state_run_from', null),
});

const profile = { result: { fit_us: { kind: 'power_law', k: 1e-6, n: 2 }, measured: { points: [] } } };

test('initState reads the schema and the defaults once; params are the keys with a field', () => {
  calls = [];
  initState(binding);
  assert.deepEqual(calls.map((c) => c.fn), ['state_schema', 'state_defaults']);
  assert.deepEqual(getState(), DEFAULTS);
  assert.deepEqual(getDefaults(), DEFAULTS);
  assert.notEqual(getState(), getDefaults(), 'the store and the defaults are two objects');
  assert.equal(schema(), SCHEMA);
  assert.deepEqual(params().map((p) => p.key), ['car_lb', 'fg']);
  assert.equal(keySchema('track')?.kind, 'choice');
  assert.equal(keySchema('nope'), undefined);
  assert.equal(quantityOf('fg'), 'frequency');
  assert.equal(quantityOf('speed'), 'speed');
  assert.equal(quantityOf('track'), null);
  assert.ok(isMeasured('measured') && !isMeasured('fra4'));
  // Absolute units for every track but the schema's first (the paper's per-unit-K input).
  assert.equal(absolute({ track: 'paper' }), false);
  assert.equal(absolute({ track: 'fra4' }), true);
});

test('the store: setState merges and tells the listeners; replaceState does not', () => {
  initState(binding);
  /** @type {object[]} */
  const heard = [];
  onStateChange((s, patch) => heard.push({ fg: s.fg, patch }));
  setState({ fg: 4.5 });
  assert.equal(getState().fg, 4.5);
  assert.equal(getState().car_lb, 100);
  assert.deepEqual(heard, [{ fg: 4.5, patch: { fg: 4.5 } }]);
  replaceState({ ...DEFAULTS, fg: 5 });
  assert.equal(getState().fg, 5);
  assert.equal(heard.length, 1);
  assert.equal(getDefaults().fg, 4, 'the defaults are never written');
});

test('check: the binding gets the state, the key, the value and the profile’s fit; no message is null', () => {
  initState(binding);
  calls = [];
  assert.equal(check('fg', 9, getState(), null), 'fg: must be 2–8');
  assert.equal(check('car_lb', 120, getState(), profile), null);
  assert.deepEqual(calls.map((c) => c.args.slice(1)), [['fg', 9, null], ['car_lb', 120, profile.result.fit_us]]);
  assert.equal(calls[0].args[0], getState());
});

test('the link: decode gives {s, problems} and is told the fit; encode is the binding’s text', () => {
  initState(binding);
  calls = [];
  const r = stateFromHash('#fg=5&x=1', profile);
  assert.deepEqual(r, { s: { ...DEFAULTS, fg: 5 }, problems: ['unknown key “x” ignored'] });
  assert.deepEqual(calls[0].args, ['#fg=5&x=1', profile.result.fit_us]);
  stateFromHash('', null);
  assert.deepEqual(calls[1].args, ['', null]);
  assert.equal(hashOf(getState()), 'fg=5');
});

test('the conversions hand the profile’s analysis (or null) to the binding', () => {
  initState(binding);
  calls = [];
  const s = getState();
  assert.deepEqual(carParameters(s), { car_weight_lb: 100, fg_hz: 4 });
  assert.deepEqual(inputOf(s, profile), { kind: 'sine' });
  settings(true, s, null, { fg_hz: 4 });
  assert.deepEqual(bandsOf(s, profile), { peak: { lo_hz: 0, hi_hz: 15 }, rms: { lo_hz: 0, hi_hz: 10 } });
  assert.deepEqual(request(binding, s, null).free, ['fg']);
  assert.equal(runFrom(binding, s), null);
  assert.deepEqual(calls.map((c) => [c.fn, ...c.args.slice(1)]), [
    ['state_car'],
    ['state_input', profile.result],
    ['state_settings', true, null, { fg_hz: 4 }],
    ['state_settings', false, profile.result, null],
    ['state_request', null],
    ['state_run_from'],
  ]);
  for (const c of calls) assert.equal(c.args[0], s);
});
