// @ts-check
// The page's state: the one store, and what the Rust core says about it. getState() reads,
// setState(patch) writes (and tells the listeners), replaceState(s) swaps in a whole state read
// from a link. Everything else comes from the page's wasm module (crate/src/state through
// crate/src/web/state.rs): the schema (every key, its default, choices, range, slider, label and
// quantity; the figure ids, tracks, slopes, limits), the check of one changed value, the link's
// encode and decode, and the conversions to the core's inputs. No number, bound or key of the
// core is written here: initState(binding) reads them once.

/**
 * @typedef {Record<string, any>} State every share-link key → its number or text
 * @typedef {{ result: { fit_us: { kind?: string, k: number, n: number }, measured: object, analysis?: any } }} ProfileLike
 * @typedef {{ min: number, max: number, step: number }} Slider
 * @typedef {{ key: string, kind: 'number' | 'choice' | 'text', default: number | string, choices: string[],
 *   range: { min: number, min_inclusive: boolean, max: number, max_inclusive: boolean } | null,
 *   slider: Slider | null, label: string | null, quantity: string | null, field: string | null }} KeySchema
 * @typedef {{ key: string, field: string, label: string, quantity: string, slider: Slider }} Param a car parameter's control
 * @typedef {{ keys: KeySchema[], link_keys: string[], text_keys: string[], figures: string[], front: string,
 *   extended_figures: string[], on_demand_figures: string[], extended_params: string[], presets: string[], free_free_bending_ratio: number, blank_is_none: string[],
 *   reproduce: string, tracks: string[], measured: string[], track_sources: Record<string, string>,
 *   slopes: { high: number, middle: number }, max_seats: number, front_points: number, figure_points: number,
 *   draft_points: number, walk_steps: number, max_pins: number, max_pin_name_chars: number, criteria: string[], locations: string[], varied: string[], runs: string[], units: string[],
 *   speed_slider_mph: Slider, default_k: number, m_per_ft: number, m_per_in: number, partners: Record<string, string>,
 *   plausible: Plausible[] }} Schema
 * @typedef {{ key: string, per: string | null, lo: number, hi: number, below: string, above: string }} Plausible
 *   a realistic range (the core's table, crate/src/state/plausible.rs): a value (or the ratio
 *   key / per) outside lo…hi is accepted but flagged with the reason
 * @typedef {{ state_schema(): Schema, state_defaults(): State,
 *   state_check(s: State, key: string, value: number | string, fit: object | null): string | null,
 *   state_decode(hash: string, fit: object | null): { state: State, problems: string[] },
 *   state_encode(s: State): string, state_car(s: State): Record<string, number>,
 *   state_settings(s: State, draft: boolean, profile: object | null, optimum: object | null): any,
 *   state_input(s: State, profile: object | null): any
 *   }} StateBinding the page module's state functions
 */

/** @type {StateBinding} */
let core = /** @type {any} */ (null);
/** @type {Schema} */
let currentSchema = /** @type {any} */ (null);
/** @type {Param[]} */
let paramList = [];
/** @type {Param[]} */
let extParamList = [];

// --- the store ----------------------------------------------------------------------------------

/** @type {State} */
let current = {};
/** @type {State} */
let defaultState = {};
/** @type {Set<(s: State, patch: State) => void>} */
const listeners = new Set();

/**
 * Starts the store at the core's defaults (also what a link's omitted keys mean), and reads the
 * schema. `binding` is the page's wasm module (or anything with its state_* functions).
 * @param {StateBinding} binding
 */
export function initState(binding) {
  core = binding;
  currentSchema = binding.state_schema();
  const withField = /** @type {Param[]} */ (currentSchema.keys.filter((k) => k.field !== null));
  const ext = new Set(currentSchema.extended_params);
  paramList = withField.filter((k) => !ext.has(k.key));
  extParamList = withField.filter((k) => ext.has(k.key));
  defaultState = { ...binding.state_defaults() };
  current = { ...defaultState };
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

// --- the schema -----------------------------------------------------------------------------------

/** The core's schema of the state (after initState). */
export const schema = () => currentSchema;

/** The paper's car parameters' controls, in the core's order. */
export const params = () => paramList;

/** The extended car's own parameters' controls (their own group), in the core's order. */
export const extParams = () => extParamList;

/** Every car parameter's control: the paper's, then the extended car's. */
export const allParams = () => [...paramList, ...extParamList];

/** Whether the state's model is the extended car. @param {State} s */
export const isExtended = (s) => s.model === 'extended';

/** @param {string} key */
export const keySchema = (key) => currentSchema.keys.find((k) => k.key === key);

/** The display quantity of a key (a car parameter's, the speed's, K's), or null. @param {string} key */
export const quantityOf = (key) => keySchema(key)?.quantity ?? null;

/** Whether a roughness choice needs the profile kept in this browser. @param {string} track */
export const isMeasured = (track) => currentSchema.measured.includes(track);

/** Results in absolute units (a track at a speed), not per unit K. @param {State} s */
export const absolute = (s) => s.track !== currentSchema.tracks[0];

// --- what the core is given ---------------------------------------------------------------------

/** @param {ProfileLike | null | undefined} profile */
const fitOf = (profile) => profile?.result.fit_us ?? null;
/** @param {ProfileLike | null | undefined} profile */
const spectraOf = (profile) => profile?.result ?? null;

/** The core's CarParameters. @param {State} s */
export const carParameters = (s) => core.state_car(s);

/**
 * The core's Input: sine, or the random input of the roughness chosen.
 * @param {State} s @param {ProfileLike | null} profile
 */
export const inputOf = (s, profile) => core.state_input(s, spectraOf(profile));

/**
 * The core's figure settings (`{points, peak_band, rms_band, spectrum, draft, optimum, units}`).
 * @param {boolean} draft @param {State} s @param {ProfileLike | null} profile
 * @param {object | null} [optimum] the joint optimum to mark on Fig. 14
 */
export const settings = (draft, s, profile, optimum = null) => core.state_settings(s, draft, spectraOf(profile), optimum);

/**
 * The analysis bands: peaks over one, rms and the comfort indices over the other.
 * @param {State} s @param {ProfileLike | null} profile
 */
export function bandsOf(s, profile) {
  const f = settings(false, s, profile);
  return { peak: f.peak_band, rms: f.rms_band };
}

/**
 * The design request: `{car, objective, free, bounds}` (seats in ft from the car end). Built by
 * the on-demand module (`extra`, railcar_extra.js), not the page's: only a search needs it.
 * @param {{ state_request: (s: State, p: object | null) => any }} extra @param {State} s @param {ProfileLike | null} profile
 */
export const request = (extra, s, profile) => extra.state_request(s, spectraOf(profile));

/**
 * f_g, n_g, n_s the open result started from, or null: the on-demand module's (`extra`), as the
 * search that needs them is.
 * @param {{ state_run_from: (s: State) => number[] | null }} extra @param {State} s
 */
export const runFrom = (extra, s) => extra.state_run_from(s);

// --- checks and links -----------------------------------------------------------------------------

/**
 * Checks one changed value against the rest of the state; returns an error message or null.
 * @param {string} key @param {number | string} value @param {State} s @param {ProfileLike | null} profile
 * @returns {string | null}
 */
export const check = (key, value, s, profile) => core.state_check(s, key, value, fitOf(profile)) ?? null;

/** The link's hash (without '#') for a state: the keys that differ from the defaults. @param {State} s */
export const hashOf = (s) => core.state_encode(s);

/**
 * Reads a share link into a state: unknown keys and bad values are listed and ignored, the rest
 * applied (the core checks each in an order where it sees the values it depends on).
 * @param {string} hash @param {ProfileLike | null} profile
 * @returns {{ s: State, problems: string[] }}
 */
export function stateFromHash(hash, profile) {
  const { state, problems } = core.state_decode(hash, fitOf(profile));
  return { s: state, problems };
}
