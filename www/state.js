// @ts-check
// The page's state and its share-link codec, in one place and with no DOM: every key a link
// carries, their defaults, the checks of a changed value, the core's inputs built from a state,
// and the link's text. The one store: getState() reads, setState(patch) writes (and tells the
// listeners), replaceState(s) swaps in a whole state read from a link. `core` below is the part
// of the wasm module that validates (validate_parameters, validate_settings, validate_design);
// later the Rust side defines this state once and this module becomes calls into it.

/**
 * @typedef {Record<string, any>} State every share-link key → its number or text
 * @typedef {{ result: { fit_us: { kind?: string, k: number, n: number }, measured: object, analysis?: any } }} ProfileLike
 * @typedef {{ validate_parameters(car: object): void, validate_settings(settings: object): void,
 *   validate_design(car: object, objective: object, free: string[], bounds: object): void }} Validator
 * @typedef {{ core: Validator, profile: ProfileLike | null }} CheckContext
 */

export const FIGURES = ['3', '4', '5', '6', '7', '8', '9', '10a', '10b', '11', '12', '13a', '13b', '14'];
export const FRONT = 'front'; // the Pareto front: a figure the worker computes, shown once it has
export const FIGURE_POINTS = 201; // values per sweep when idle
export const DRAFT_POINTS = 21; // values per sweep while a control moves (minimisers unrefined)

// Car parameters: share-link key, field of the core's CarParameters, quantity, slider range
// in the paper's units.
export const PARAMS = [
  { key: 'car_lb', field: 'car_weight_lb', label: 'Car weight W', q: 'weight', min: 50000, max: 300000, step: 100 },
  { key: 'tr_lb', field: 'transformer_weight_lb', label: 'Transformer weight W_g', q: 'weight', min: 100, max: 40000, step: 50 },
  { key: 'length_ft', field: 'length_ft', label: 'Car length L', q: 'length', min: 40, max: 120, step: 0.5 },
  { key: 'truck_ft', field: 'truck_ft', label: 'Suspension point x_t', q: 'length', min: 1, max: 30, step: 0.1 },
  { key: 'fs', field: 'fs_hz', label: 'Car bounce frequency f_s', q: 'frequency', min: 0.3, max: 3, step: 0.01 },
  { key: 'fb', field: 'fb_hz', label: 'Car bending frequency f_B', q: 'frequency', min: 2, max: 15, step: 0.05 },
  { key: 'fg', field: 'fg_hz', label: 'Transformer frequency f_g', q: 'frequency', min: 2, max: 8, step: 0.01 },
  { key: 'ng', field: 'ng', label: 'Transformer damping n_g', q: 'ratio', min: 0, max: 1, step: 0.005 },
  { key: 'ns', field: 'ns', label: 'Car damping n_s', q: 'ratio', min: 0, max: 1, step: 0.005 },
];
/** @typedef {typeof PARAMS[number]} Param */
export const BAND_KEYS = ['fmin', 'fmax', 'rms_fmin', 'rms_fmax'];
// The design search: criterion, location or seats, varied parameters, their bounds, and which
// result is open (joint or front) with the f_g, n_g, n_s it started from: a link re-runs it.
export const CRITERIA = ['peak', 'rms', 'aw', 'wz'];
export const LOCATIONS = ['end', 'centre', 'transformer', 'seats'];
export const VARIED = ['fg', 'ng', 'ns'];
export const BOUND_KEYS = ['fg_lo', 'fg_hi', 'ng_lo', 'ng_hi', 'ns_lo', 'ns_hi'];
export const DESIGN_KEYS = ['crit', 'loc', 'seats', 'vary', ...BOUND_KEYS, 'run', 'run_from'];
export const RUNS = ['', 'joint', 'front'];
export const MAX_SEATS = 64;
export const SLOPES = { high: 2.07, middle: 2.64 };
// Roughness choices: the paper's per-unit-K input, or a track spectrum at a speed.
export const TRACKS = ['paper', 'power_law', 'fra1', 'fra2', 'fra3', 'fra4', 'fra5', 'fra6', 'erri_low', 'erri_high', 'measured', 'measured_fit'];
export const MEASURED = ['measured', 'measured_fit'];

/** Every key a share link carries, in the order they are written. */
export const LINK_KEYS = [...PARAMS.map((p) => p.key), 'input', 'track', 'n', 'k', 'speed', ...BAND_KEYS, 'points', 'units', 'view', ...DESIGN_KEYS];
/** The keys whose values are text (the rest are numbers). */
export const TEXT_KEYS = ['input', 'track', 'units', 'view', 'crit', 'loc', 'seats', 'vary', 'run', 'run_from'];

/**
 * The whole default state, the paper's car (the core's `paper_parameters()`) among it.
 * @param {Record<string, number>} paper
 * @returns {State}
 */
export function makeDefaults(paper) {
  // K: about FRA class 4 at a 10 m wavelength with n = 2.07; 110 mph, the README's example.
  /** @type {State} */
  const d = { input: 'sine', track: 'paper', n: SLOPES.high, k: 3.5e-6, speed: 110, fmin: 0, fmax: 15, rms_fmin: 0, rms_fmax: 10, points: FIGURE_POINTS, units: 'us', view: '3' };
  // The design search: the core's Bounds::PAPER, and seats spread over the car's middle.
  Object.assign(d, { crit: 'peak', loc: 'end', seats: '0.25:1, 0.5:1, 0.75:1', vary: 'fg,ng,ns', fg_lo: 3, fg_hi: 7, ng_lo: 0, ng_hi: 0.6, ns_lo: 0, ns_hi: 1, run: '', run_from: '' });
  for (const p of PARAMS) d[p.key] = paper[p.field];
  return d;
}

// --- the store ----------------------------------------------------------------------------------

/** @type {State} */
let current = {};
/** @type {State} */
let defaultState = {};
/** @type {Set<(s: State, patch: State) => void>} */
const listeners = new Set();

/** Starts the store at `defaults` (also what a link's omitted keys mean). @param {State} defaults */
export function initState(defaults) {
  defaultState = { ...defaults };
  current = { ...defaults };
}

/** The current state (read-only by convention: write with setState). @returns {Readonly<State>} */
export const getState = () => current;

/** @returns {Readonly<State>} */
export const getDefaults = () => defaultState;

/**
 * The one way to change the state: merges `patch` and tells every listener.
 * @param {State} patch
 */
export function setState(patch) {
  current = { ...current, ...patch };
  for (const f of listeners) f(current, patch);
}

/** A whole new state (read from a link), with no listener told. @param {State} s */
export function replaceState(s) {
  current = { ...s };
}

/** @param {(s: State, patch: State) => void} f */
export function onStateChange(f) {
  listeners.add(f);
}

// --- what the core is given ---------------------------------------------------------------------

/** The core's CarParameters. @param {State} s */
export function carParameters(s) {
  /** @type {Record<string, number>} */
  const out = {};
  for (const p of PARAMS) out[p.field] = s[p.key];
  return out;
}

/**
 * The core's TrackSpectrum for a roughness choice (null for the paper's per-unit-K input).
 * @param {State} s @param {ProfileLike | null} profile
 * @returns {object | null}
 */
export function trackSpectrum(s, profile) {
  if (s.track === 'paper') return null;
  if (s.track === 'measured_fit') return { ...profile?.result.fit_us };
  if (s.track === 'power_law') return { kind: 'power_law', k: s.k, n: s.n };
  if (s.track.startsWith('fra')) return { kind: 'fra', class: Number(s.track.slice(3)) };
  if (s.track.startsWith('erri')) return { kind: 'erri', level: s.track.slice(5) };
  return { kind: 'measured', ...profile?.result.measured };
}

/**
 * The random input: {k, n} for the paper's, {spectrum, speed_mph} for a track.
 * @param {State} s @param {ProfileLike | null} profile
 */
export function randomInput(s, profile) {
  const t = trackSpectrum(s, profile);
  return t ? { spectrum: t, speed_mph: s.speed } : { k: 1, n: s.n };
}

/** Results in absolute units (a track at a speed), not per unit K. @param {State} s */
export const absolute = (s) => s.track !== 'paper';

/**
 * The core's Input: sine, or the random input above.
 * @param {State} s @param {ProfileLike | null} profile
 */
export const inputOf = (s, profile) => (s.input === 'sine' ? { kind: 'sine' } : { kind: 'random', ...randomInput(s, profile) });

/** The analysis bands: peaks over one, rms and the comfort indices over the other. @param {State} s */
export const bandsOf = (s) => ({ peak: { lo_hz: s.fmin, hi_hz: s.fmax }, rms: { lo_hz: s.rms_fmin, hi_hz: s.rms_fmax } });

/**
 * The core's Settings of the figures.
 * @param {boolean} draft @param {State} s @param {ProfileLike | null} profile
 * @param {object | null} [optimum] the joint optimum to mark on Fig. 14
 */
export function settings(draft, s, profile, optimum = null) {
  return {
    points: draft ? Math.min(DRAFT_POINTS, s.points) : s.points,
    peak_band: bandsOf(s).peak,
    rms_band: bandsOf(s).rms,
    spectrum: randomInput(s, profile),
    units: s.units,
    draft,
    optimum,
  };
}

/** The design search's bounds. @param {State} s */
export const bounds = (s) => ({ fg_hz: [s.fg_lo, s.fg_hi], ng: [s.ng_lo, s.ng_hi], ns: [s.ns_lo, s.ns_hi] });

/**
 * The design search's seats: "x/L:weight" pairs, comma-separated.
 * @param {string} text
 * @returns {{ seats: { x: number, w: number }[], error?: undefined } | { error: string, seats?: undefined }}
 */
export function parseSeats(text) {
  const items = text.split(',').map((t) => t.trim()).filter(Boolean);
  if (!items.length) return { error: 'seats: give at least one x/L:weight pair, e.g. 0.5:1' };
  if (items.length > MAX_SEATS) return { error: `seats: at most ${MAX_SEATS} pairs` };
  const seats = [];
  for (const item of items) {
    const m = /^([0-9.eE+-]+)\s*:\s*([0-9.eE+-]+)$/.exec(item);
    const x = m ? Number(m[1]) : NaN;
    const w = m ? Number(m[2]) : NaN;
    if (!(x >= 0 && x <= 1)) return { error: `seats: “${item.slice(0, 20)}”: x/L must be 0–1 (0 the car end, 0.5 the centre)` };
    if (!(w >= 0 && w <= 1e6)) return { error: `seats: “${item.slice(0, 20)}”: the weight must be 0–1e6` };
    seats.push({ x, w });
  }
  if (!seats.some((t) => t.w > 0)) return { error: 'seats: at least one weight must be above 0' };
  return { seats };
}

/**
 * The core's Objective for the design fields.
 * @param {State} s @param {ProfileLike | null} profile
 */
export function objective(s, profile) {
  const band = bandsOf(s)[s.crit === 'peak' ? 'peak' : 'rms'];
  const seats = s.loc === 'seats'
    ? (parseSeats(s.seats).seats ?? []).map(({ x, w }) => ({ location: { kind: 'point', x_ft: x * s.length_ft }, weight: w }))
    : [];
  return { input: inputOf(s, profile), criterion: s.crit, location: { kind: s.loc === 'seats' ? 'end' : s.loc }, band, seats };
}

// --- checks ---------------------------------------------------------------------------------------

/** @param {unknown} e */
const message = (e) => String(/** @type {any} */ (e)?.message || e);

/**
 * Checks one changed value against the rest of the state; returns an error message or null.
 * @param {string} key @param {any} value @param {State} s @param {CheckContext} ctx
 * @returns {string | null}
 */
export function check(key, value, s, ctx) {
  if (key === 'input') return ['sine', 'random'].includes(value) ? null : 'input must be sine or random';
  if (key === 'track') {
    if (!TRACKS.includes(value)) return `track must be one of ${TRACKS.join(', ')}`;
    return MEASURED.includes(value) && !ctx.profile ? 'track: import a measured profile first' : null;
  }
  if (key === 'units') return ['us', 'si'].includes(value) ? null : 'units must be us or si';
  if (key === 'view') return [...FIGURES, FRONT, 'reproduce'].includes(value) ? null : `view must be one of ${FIGURES.join(', ')}, front or reproduce`;
  if (DESIGN_KEYS.includes(key)) return checkDesign(key, value, s, ctx);
  if (typeof value !== 'number' || Number.isNaN(value)) return `${key}: not a number`;
  const next = { ...s, [key]: value };
  try {
    if (PARAMS.some((p) => p.key === key)) {
      ctx.core.validate_parameters(carParameters(next));
    } else {
      if (key === 'points' && !Number.isInteger(value)) return 'points: values per sweep must be a whole number';
      // n, K and the speed are checked whatever the track (they apply once it changes).
      const probe = ['n', 'k', 'speed'].includes(key) ? { ...next, track: 'power_law' } : next;
      ctx.core.validate_settings(settings(false, probe, ctx.profile));
    }
  } catch (e) {
    return message(e);
  }
  return null;
}

/**
 * The design search's fields. Seats are "x/L:weight" pairs; bounds are checked by the core.
 * @param {string} key @param {any} value @param {State} s @param {CheckContext} ctx
 * @returns {string | null}
 */
function checkDesign(key, value, s, ctx) {
  if (key === 'crit') return CRITERIA.includes(value) ? null : `crit must be one of ${CRITERIA.join(', ')}`;
  if (key === 'loc') return LOCATIONS.includes(value) ? null : `loc must be one of ${LOCATIONS.join(', ')}`;
  if (key === 'seats') return parseSeats(value).error ?? null;
  if (key === 'run') return RUNS.includes(value) ? null : 'run must be joint or front';
  if (key === 'vary') {
    const keys = value.split(',');
    if (!keys.length || keys.some((/** @type {string} */ k) => !VARIED.includes(k)) || new Set(keys).size !== keys.length) return 'vary: a list of fg, ng, ns, each at most once';
    return null;
  }
  if (key === 'run_from') {
    const v = value.split(',').map(Number);
    if (v.length !== 3 || v.some((/** @type {number} */ x) => !Number.isFinite(x))) return 'run_from: f_g, n_g and n_s of the run’s start';
    try {
      ctx.core.validate_parameters(carParameters({ ...s, fg: v[0], ng: v[1], ns: v[2] }));
    } catch (e) {
      return `run_from: ${message(e)}`;
    }
    return null;
  }
  if (typeof value !== 'number' || Number.isNaN(value)) return `${key}: not a number`;
  try {
    // Bounds alone: checked with an objective that is always valid.
    const probe = { input: { kind: 'sine' }, criterion: 'peak', location: { kind: 'end' }, band: { lo_hz: 0, hi_hz: 15 }, seats: [] };
    ctx.core.validate_design(carParameters(s), probe, VARIED, bounds({ ...s, [key]: value }));
  } catch (e) {
    return message(e);
  }
  return null;
}

// --- share links ----------------------------------------------------------------------------------

/**
 * The link's hash (without '#') for a state: the keys that differ from the defaults.
 * @param {State} s @param {State} defaults
 */
export function hashOf(s, defaults) {
  const q = new URLSearchParams();
  for (const key of LINK_KEYS) {
    if (s[key] !== defaults[key]) q.set(key, typeof s[key] === 'number' ? String(Number(s[key].toPrecision(10))) : s[key]);
  }
  return q.toString();
}

/**
 * Reads a share link into a state: unknown keys and bad values are listed and ignored, the rest
 * applied. Values are checked in an order where each check sees the values it depends on.
 * @param {string} hash @param {State} defaults @param {CheckContext} ctx
 * @returns {{ s: State, problems: string[] }}
 */
export function stateFromHash(hash, defaults, ctx) {
  const s = { ...defaults };
  const { profile } = ctx;
  const problems = [];
  const q = new URLSearchParams(hash.replace(/^#/, ''));
  const known = new Set(LINK_KEYS);
  const order = ['length_ft', ...LINK_KEYS.filter((k) => k !== 'length_ft')];
  for (const key of q.keys()) {
    if (!known.has(key)) problems.push(`unknown key “${key.slice(0, 40)}” ignored`);
  }
  // A value checked against a default may pass once its partner (fmax for fmin, the length
  // for x_t) is read: retry the rejected ones until a pass applies nothing new.
  let pending = order.filter((key) => q.has(key));
  /** @type {Map<string, string>} */
  const rejected = new Map();
  for (let applied = true; applied && pending.length; ) {
    applied = false;
    const next = [];
    for (const key of pending) {
      const raw = q.get(key) ?? '';
      const isText = TEXT_KEYS.includes(key);
      const value = isText ? raw : raw.trim() === '' ? NaN : Number(raw);
      const problem = check(key, value, s, ctx);
      if (problem) {
        rejected.set(key, `${key}=${raw.slice(0, 40)} ignored: ${problem}`);
        next.push(key);
      } else {
        s[key] = value;
        rejected.delete(key);
        applied = true;
      }
    }
    pending = next;
  }
  const fit = profile?.result.fit_us;
  /** @param {number} a @param {number} b */
  const same = (a, b) => Math.abs(a - b) <= 1e-6 * Math.abs(b);
  if (MEASURED.includes(s.track) && profile && fit && !(same(s.k, fit.k) && same(s.n, fit.n))) {
    s.track = 'power_law';
    problems.push(`track=${q.get('track')}: the profile kept in this browser is not the one this link was made with; the link’s fitted K and n are used as K·ν^−n`);
  } else if (MEASURED.includes(q.get('track') ?? '') && !profile) {
    rejected.delete('track');
    s.track = 'power_law';
    problems.push(`track=${q.get('track')}: this link was made with a measured profile, which a link cannot carry; it carries the profile’s fitted K and n, used here as K·ν^−n (import the profile for its whole spectrum)`);
  }
  problems.push(...rejected.values());
  return { s, problems };
}
