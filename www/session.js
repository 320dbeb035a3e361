// @ts-check
// What the page holds besides the link's state: the wasm module, the units table, the imported
// profile, the open design result and the workers. One object, filled by start() and by the
// modules that own each part; the current display units read through the helpers below.

import { getState } from './state.js';
import { toDisplay, fromDisplay, symbol } from './units.js';

/**
 * @typedef {{ name: string | undefined, file: Blob & { name?: string }, options: any, result: any }} Profile
 * @typedef {{ kind: 'joint' | 'front', result: any, ms: number, drawer: any, picked?: any, bounds?: any }} Design
 * @typedef {import('./jobs.js').WorkerJobs} WorkerJobs
 * @typedef {import('./profile.js').ProfileImporter} ProfileImporter
 */

export const session = {
  /** @type {any} the page's wasm module (railcar.js) */
  rc: null,
  /** @type {import('./units.js').UnitTable} */
  unitTable: {},
  /** @type {Profile | null} the imported profile */
  profile: null,
  /** @type {Design | null} the open result */
  design: null,
  /** @type {{ fg_hz: number, ng: number, ns: number } | null} the car of the last optimisation, for "Apply result" */
  lastOptimum: null,
  /** @type {WorkerJobs | null} the searches (cyclic, joint) and the front */
  designJobs: null,
  /** @type {WorkerJobs | null} the reproduction of the paper */
  studyJobs: null,
  /** @type {ProfileImporter | null} */
  importer: null,
  /** @type {() => Promise<any>} loads the on-demand module (SVG export, the front's drawing) */
  loadExtra: () => Promise.reject(new Error('no on-demand module')),
  /** @type {Promise<any> | null} its promise, once asked for */
  extra: null,
};

/** The on-demand module, loaded on first use. */
export function extraModule() {
  session.extra ??= session.loadExtra();
  return session.extra;
}

/** A value of quantity `q` in the shown units. @param {string} q @param {number} v */
export const shown = (q, v) => toDisplay(session.unitTable, q, v, /** @type {{ units: string, n: number }} */ (getState()));

/** A shown value back in the core's units. @param {string} q @param {number} v */
export const unshown = (q, v) => fromDisplay(session.unitTable, q, v, /** @type {{ units: string, n: number }} */ (getState()));

/** @param {string} q */
export const unitOf = (q) => symbol(session.unitTable, q);

/** @param {unknown} e */
export const errorText = (e) => String(/** @type {any} */ (e)?.message || e);
