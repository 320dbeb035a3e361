// @ts-check
// The ride in the time domain (issue 13), fetched on first use: the panel's controls (what the
// ride runs over: a synthetic profile of the page's track spectrum with a seed, or a discrete
// defect; the duration and the step), the ride run in the worker by the on-demand module's
// simulate_ride with progress and cancel, its comfort table and its three figures, laid out and
// drawn by the core (draw_plot on a canvas, plot_svg for the SVG export). The settings are the
// state's ride keys (the link's), checked by the core; a link with a ride runs it once the page
// is ready. The last ride's result is kept here (lastRide) for whatever later reads it (an
// animation).

import { el } from './dom.js';
import { getState, getDefaults, keySchema, schema, setState, onStateChange } from './state.js';
import { errorText, extraModule, session } from './session.js';
import { scheduleHash } from './links.js';
import { fmtNum } from './units.js';
import { download, sizeCanvas } from './figures.js';

/** @typedef {{ history: any, rms: any, psd: any }} RideFigures */

/** @type {any} the last ride's result (the binding's), or null */
let last = null;
/** @type {Record<string, any> | null} the state it ran for */
let lastState = null;

/** The last ride's result (simulate_ride's) and the state it ran for, or null before any. */
export const lastRide = () => (last ? { result: last, state: lastState } : null);

/** The panel's elements, built once. @type {any} */
let ui = null;

/** The figures' kinds, in order, and their file names. */
const KINDS = /** @type {const} */ (['history', 'rms', 'psd']);

/** The core's error fields of a ride, as the state's keys. @type {Record<string, string>} */
const FIELD_KEYS = { duration: 'ride_s', length: 'ride_s', dt: 'ride_dt', defect_length: 'defect_ft', defect_depth: 'defect_in', ride_seed: 'ride_seed' };

const si = () => getState().units === 'si';

/** The display factor of a ride key (1 for a number without a unit): length ft|m, depth in|mm. @param {string} key */
function factor(key) {
  const q = keySchema(key)?.quantity;
  if (!si()) return 1;
  if (q === 'length') return schema().m_per_ft;
  if (q === 'depth') return schema().m_per_in * 1000;
  return 1;
}

/** @param {string} key */
function unitText(key) {
  const q = keySchema(key)?.quantity;
  if (q === 'length') return si() ? 'm' : 'ft';
  if (q === 'depth') return si() ? 'mm' : 'in';
  return '';
}

/** A number field of a ride key: label (the core's, with the unit), input, its error. @param {string} key */
function numberField(key) {
  const id = `field-${key}`;
  const input = /** @type {HTMLInputElement} */ (el('input', { type: 'number', id, name: key, inputmode: 'decimal', step: 'any' }));
  const label = el('label', { for: id });
  const error = el('span', { class: 'field-error', role: 'alert' });
  const wrap = el('div', { class: 'field', 'data-key': key });
  wrap.append(label, input, error);
  input.addEventListener('change', () => setKey(key, input.value.trim() === '' ? '' : Number(input.value) / factor(key)));
  return { wrap, input, label, error };
}

/** A choice of a ride key, its options the schema's. @param {string} key @param {Record<string, string>} words */
function choiceField(key, words) {
  const id = `field-${key}`;
  const select = /** @type {HTMLSelectElement} */ (el('select', { id, name: key }));
  for (const c of keySchema(key)?.choices ?? []) if (c in words) select.append(el('option', { value: c }, words[c]));
  const wrap = el('div', { class: 'field', 'data-key': key });
  const error = el('span', { class: 'field-error', role: 'alert' });
  wrap.append(el('label', { for: id }, keySchema(key)?.label ?? key), select, error);
  select.addEventListener('change', () => setKey(key, select.value));
  return { wrap, select, error };
}

/**
 * Checks a ride key's value with the core and sets it (the link follows), or shows the core's
 * message next to its field. The on-demand module checks it (ride_check: the page's module
 * checks the ride's numbers only for being numbers, to keep the first load small).
 * @param {string} key @param {number | string} value
 */
async function setKey(key, value) {
  const v = value === '' ? 0 : value;
  const problem = (await extraModule()).ride_check(getState(), key, v);
  showError(key, problem ?? '');
  if (problem) return;
  setState({ [key]: v });
  scheduleHash();
  render();
}

/** @param {string} key @param {string} message */
function showError(key, message) {
  const f = ui?.fields[key];
  if (!f) return;
  f.error.textContent = message;
  (f.input ?? f.select).setAttribute('aria-invalid', String(message !== ''));
}

/** The panel's controls and figures, built once into #ride-panel. */
function build() {
  const panel = /** @type {HTMLElement} */ (document.getElementById('ride-panel'));
  const fields = {
    ride: choiceField('ride', { track: 'a synthetic profile of the chosen track spectrum', defect: 'a discrete defect on level track' }),
    ride_seed: numberField('ride_seed'),
    defect: choiceField('defect', { dip: 'dipped joint', cosine: 'cosine dip (negative depth: a bump)', step: 'step (length 0: sharp)' }),
    defect_ft: numberField('defect_ft'),
    defect_in: numberField('defect_in'),
    ride_s: numberField('ride_s'),
    ride_dt: numberField('ride_dt'),
  };
  const defectGroup = el('div', { class: 'ride-defect', role: 'group', 'aria-label': 'the defect' });
  defectGroup.append(fields.defect.wrap, fields.defect_ft.wrap, fields.defect_in.wrap);
  const run = el('button', { type: 'button', id: 'run-ride' }, 'Run the ride');
  const cancel = el('button', { type: 'button', id: 'cancel-ride', hidden: '' }, 'Cancel');
  const progress = /** @type {HTMLProgressElement} */ (el('progress', { id: 'ride-progress', max: '1', value: '0', 'aria-label': 'ride progress', hidden: '' }));
  const status = el('output', { id: 'ride-status', 'aria-live': 'polite' });
  const location = /** @type {HTMLSelectElement} */ (el('select', { id: 'ride-location', name: 'ride-location' }));
  const locLabel = el('label', { for: 'ride-location' }, 'Figures at');
  const note = el('p', { class: 'note', id: 'ride-note' });
  const tableWrap = el('div', { class: 'table-wrap', tabindex: '0', role: 'region', 'aria-label': 'Comfort of the ride' });
  const table = el('table', { id: 'ride-table', hidden: '' });
  tableWrap.append(table);
  const figs = {};
  for (const kind of KINDS) {
    const title = el('h3', { id: `ride-${kind}-title` });
    const canvas = /** @type {HTMLCanvasElement} */ (el('canvas', { id: `ride-${kind}-canvas`, role: 'img', 'aria-labelledby': `ride-${kind}-title`, 'aria-describedby': `ride-${kind}-desc` }));
    const desc = el('p', { class: 'description', id: `ride-${kind}-desc` });
    const svg = el('button', { type: 'button' }, 'SVG');
    const png = el('button', { type: 'button' }, 'PNG');
    const buttons = el('div', { class: 'row export' });
    buttons.append(svg, png);
    const figure = el('figure', { class: 'figure ride-figure', id: `ride-${kind}`, hidden: '' });
    figure.append(title, canvas, desc, buttons);
    svg.addEventListener('click', () => exportRide(kind, 'svg'));
    png.addEventListener('click', () => exportRide(kind, 'png'));
    figs[kind] = { figure, title, canvas, desc };
  }
  const controls = el('div', { class: 'ride-controls', role: 'group', 'aria-label': 'what the ride runs over' });
  controls.append(fields.ride.wrap, fields.ride_seed.wrap, defectGroup, fields.ride_s.wrap, fields.ride_dt.wrap);
  const buttons = el('div', { class: 'row buttons' });
  buttons.append(run, cancel, progress);
  const where = el('div', { class: 'row' });
  where.append(locLabel, location);
  panel.append(controls, buttons, status, tableWrap, note, where, ...KINDS.map((k) => figs[k].figure));
  run.addEventListener('click', () => runRide());
  cancel.addEventListener('click', () => session.rideJobs?.cancel());
  location.addEventListener('change', () => drawFigures());
  ui = { panel, fields, defectGroup, run, cancel, progress, status, location, locLabel, note, table, figs };
  // The units shown follow the page's.
  onStateChange((_s, patch) => {
    if ('units' in patch && ui) {
      render();
      if (last) showResult();
    }
  });
}

/** The controls from the state, in the shown units. */
function render() {
  if (!ui) return;
  const s = getState();
  const source = s.ride || 'track';
  ui.fields.ride.select.value = source;
  ui.fields.defect.select.value = s.defect;
  for (const key of ['ride_seed', 'defect_ft', 'defect_in', 'ride_s', 'ride_dt']) {
    const f = ui.fields[key];
    const u = unitText(key);
    f.label.textContent = `${keySchema(key)?.label ?? key}${u ? ` (${u})` : ''}`;
    const v = s[key];
    const blank = schema().blank_is_none.includes(key) && v === 0;
    if (document.activeElement !== f.input) f.input.value = blank ? '' : String(Number((v * factor(key)).toPrecision(10)));
  }
  ui.defectGroup.hidden = source !== 'defect';
  ui.fields.ride_seed.wrap.hidden = source !== 'track';
}

/** The ride request of the state. @param {Record<string, any>} s */
function request(s) {
  const source = s.ride || 'track';
  return {
    source,
    seed: s.ride_seed,
    duration_s: s.ride_s > 0 ? s.ride_s : undefined,
    dt_s: s.ride_dt > 0 ? s.ride_dt : undefined,
    defect_kind: s.defect,
    defect_length_ft: s.defect_ft,
    defect_depth_in: s.defect_in,
  };
}

/** Buckets of the plotted histories: about one per device pixel of the figure's width. */
function buckets() {
  const c = ui.figs.history.canvas;
  const w = (c.clientWidth || ui.panel.clientWidth || 640) * (window.devicePixelRatio || 1);
  return Math.max(100, Math.min(4000, Math.round(w)));
}

let runSeq = 0;

/**
 * Runs the ride of the current state in the worker, with progress and cancel; the previous
 * result stays until the new one is there (and stays on a cancel or a refusal).
 */
export async function runRide() {
  if (!ui) build();
  const s = getState();
  if (!s.ride) {
    setState({ ride: ui.fields.ride.select.value });
    scheduleHash();
  }
  const state = getState();
  for (const key of Object.keys(ui.fields)) showError(key, '');
  const seq = ++runSeq;
  ui.progress.value = 0;
  ui.progress.hidden = false;
  ui.cancel.hidden = false;
  ui.run.disabled = true;
  ui.status.textContent = 'Running the ride…';
  document.body.dataset.ride = 'running';
  try {
    const { result, ms } = await /** @type {import('./jobs.js').WorkerJobs} */ (session.rideJobs).run(
      'ride',
      { state, ride: request(state), buckets: buckets() },
      (f) => {
        if (seq !== runSeq) return;
        ui.progress.value = f;
        ui.status.textContent = `Running the ride… ${Math.round(100 * f)} %`;
        document.body.dataset.rideProgress = String(f);
      },
    );
    if (seq !== runSeq) return;
    last = result;
    lastState = state;
    showResult();
    ui.status.textContent = `${result.samples} samples every ${fmtNum(result.dt_s, 4)} s (${fmtNum(result.duration_s, 4)} s of ride) in ${fmtNum(ms, 3)} ms.`;
    document.body.dataset.ride = 'done';
  } catch (e) {
    if (seq !== runSeq) return;
    const cancelled = /** @type {Error} */ (e).name === 'Cancelled';
    const message = errorText(e);
    if (cancelled) ui.status.textContent = last ? 'Ride cancelled; the previous result is kept.' : 'Ride cancelled.';
    else {
      const field = message.split(':')[0];
      const key = FIELD_KEYS[field];
      if (key) showError(key, message);
      ui.status.textContent = `Ride refused: ${message}`;
    }
    document.body.dataset.ride = cancelled ? 'cancelled' : 'refused';
  } finally {
    if (seq === runSeq) {
      ui.progress.hidden = true;
      ui.cancel.hidden = true;
      ui.run.disabled = false;
    }
  }
}

/** A table cell holding a number (its exact value in data-value, for a reader that checks it). @param {number | null} v @param {number} [digits] */
function num(v, digits = 4) {
  return el('td', v === null || v === undefined ? {} : { 'data-value': String(v) }, v === null || v === undefined ? '—' : fmtNum(v, digits));
}

/** The comfort table, the location choice and the figures of the last ride. */
function showResult() {
  const r = last;
  const units = si() ? 'si' : 'us';
  const rmsUnit = si() ? 'm/s²' : 'g';
  const g = si() ? session.unitTable.rms_abs?.factor ?? 1 : 1;
  const head = ['location', 'a_w (m/s²)', 'MTVV (m/s²)', 'VDV (m/s^1.75)', 'crest factor', 'C_Cz P95 a_ZP95 (m/s²)', 'N_MV,z (vertical term only)', `rms, simulated (${rmsUnit})`, `rms, frequency domain (${rmsUnit})`];
  const thead = el('thead');
  const tr = el('tr');
  for (const h of head) tr.append(el('th', { scope: 'col' }, h));
  thead.append(tr);
  const tbody = el('tbody');
  for (const p of r.points) {
    const row = el('tr', { 'data-point': p.name });
    const nmv = num(p.comfort.n_mv_z, 3);
    nmv.append(` (${p.n_mv_z_rating})`);
    row.append(
      el('th', { scope: 'row' }, p.name.replace('_', ' ')),
      num(p.comfort.a_w_m_s2), num(p.comfort.mtvv_m_s2), num(p.comfort.vdv_m_s1_75), num(p.comfort.crest_factor, 3),
      num(p.comfort.cc_z_p95_m_s2), nmv, num(p.comfort.rms_g * g), num(p.frequency_rms_g === null ? null : p.frequency_rms_g * g),
    );
    tbody.append(row);
  }
  ui.table.replaceChildren(el('caption', {}, `The ride’s comfort (${r.model === 'extended' ? 'the extended car' : 'the paper’s car'}, ISO 2631-1 and EN 12299)`), thead, tbody);
  ui.table.hidden = false;
  ui.note.textContent = `N_MV,z = 6·a_ZP95 is only the vertical term of EN 12299’s mean comfort index N_MV: its lateral and longitudinal terms need a model with those motions, which this vertical model does not have, so N_MV,z is a lower bound of N_MV. ${r.synthetic ? 'The frequency-domain rms is that of the same car, speed and track spectrum (0 Hz to the Nyquist frequency).' : 'A defect has no spectrum to compare with: there is no frequency-domain rms or PSD.'}`;
  const keep = ui.location.value;
  ui.location.replaceChildren(...r.points.map((/** @type {any} */ p, /** @type {number} */ i) => el('option', { value: String(i) }, p.name.replace('_', ' '))));
  ui.location.value = keep && Number(keep) < r.points.length ? keep : '0';
  drawFigures(units);
}

/** The figures of the chosen point. @param {string} [units] */
async function drawFigures(units = si() ? 'si' : 'us') {
  if (!last) return;
  const i = Number(ui.location.value) || 0;
  /** @type {RideFigures} */
  const figs = last.figures[units][i];
  const m = await extraModule();
  for (const kind of KINDS) {
    const f = ui.figs[kind];
    const plot = figs[kind];
    f.figure.hidden = false;
    if (!plot) {
      f.title.textContent = 'Ride: simulated PSD and the frequency domain’s';
      f.canvas.hidden = true;
      f.desc.textContent = 'A defect ride has no spectrum to compare with: its PSD is not the frequency domain’s of any track, so none is drawn.';
      continue;
    }
    f.canvas.hidden = false;
    f.title.textContent = plot.title;
    sizeCanvas(f.canvas);
    f.frame = m.draw_plot(f.canvas, plot);
    f.desc.textContent = plot.description;
    f.plot = plot;
  }
}

/** @param {string} kind @param {string} as svg or png */
async function exportRide(kind, as) {
  const f = ui.figs[kind];
  if (!f.plot) return;
  const name = `railcar-ride-${kind}`;
  if (as === 'svg') download(`${name}.svg`, new Blob([(await extraModule()).plot_svg(f.plot, 1280, 794)], { type: 'image/svg+xml' }));
  else f.canvas.toBlob((/** @type {Blob | null} */ b) => download(`${name}.png`, b), 'image/png');
}

/** Opens the panel (built on first use) with the state's settings. */
export function showRide() {
  if (!ui) build();
  const panel = /** @type {HTMLElement} */ (document.getElementById('ride-panel'));
  panel.hidden = false;
  document.getElementById('open-ride')?.setAttribute('aria-expanded', 'true');
  render();
}

/** Closes the panel; the link then carries no ride. */
export function closeRide() {
  const panel = /** @type {HTMLElement} */ (document.getElementById('ride-panel'));
  panel.hidden = true;
  document.getElementById('open-ride')?.setAttribute('aria-expanded', 'false');
  session.rideJobs?.cancel();
  if (getState().ride) {
    setState({ ride: '' });
    scheduleHash();
  }
}

/**
 * A link with a ride: the panel opened and the ride run (after the page is ready). The link's
 * ride values the on-demand module refuses (the page's module read them without their ranges)
 * are put back to their defaults first, each message shown next to its field.
 */
export async function reopenRide() {
  const problems = /** @type {{ key: string, message: string }[]} */ ((await extraModule()).ride_link_problems(getState()));
  if (problems.length) {
    const defaults = getDefaults();
    setState(Object.fromEntries(problems.map((p) => [p.key, defaults[p.key]])));
    scheduleHash();
  }
  showRide();
  for (const p of problems) showError(p.key, `${p.message} (the link's value; the default is used)`);
  if (problems.length) ui.status.textContent = `The link's ${problems.map((p) => p.key).join(', ')} refused (${problems[0].message}); the default is used. Run the ride to go on.`;
  return problems.length ? undefined : runRide();
}
