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
import { getState, getDefaults, keySchema, schema, setState, onStateChange, isMeasured } from './state.js';
import { errorText, extraModule, session } from './session.js';
import { scheduleHash } from './links.js';
import { fmtNum } from './units.js';
import { cursorStep, describePoint, download, nearestPoint, sizeCanvas, toPixels } from './figures.js';

/** @typedef {{ history: any, rms: any, psd: any }} RideFigures */

/** @type {any} the last ride's result (the binding's), or null */
let last = null;
/** @type {Record<string, any> | null} the state it ran for */
let lastState = null;
/** @type {string} what the last ride ran over, in words (its exports' `#` line) */
let lastLine = '';
/** @type {any} the measured profile the last ride ran over (session.profile), or null */
let lastProfile = null;

/**
 * State keys that do not change a ride (the figures' display, the design searches' settings,
 * the walkthrough, presentation, compare): any other key changed after a ride marks it stale.
 */
const NEUTRAL_KEYS = new Set(['units', 'view', 'walk', 'present', 'pins', 'yaxes', 'points', 'fmin', 'fmax', 'rms_fmin', 'rms_fmax', 'input',
  'crit', 'loc', 'seats', 'vary', 'fg_lo', 'fg_hi', 'ng_lo', 'ng_hi', 'ns_lo', 'ns_hi', 'run', 'run_from']);

/** Whether the page's track is the imported measured profile (the ride then runs over it). @param {Record<string, any>} s */
const overMeasured = (s) => (s.ride || 'track') === 'track' && isMeasured(s.track) && session.profile !== null;

/**
 * What has changed since the last ride (the car, the track, the ride's settings, the imported
 * profile), in words, or '' if nothing that changes the ride.
 */
export function staleReason() {
  if (!last || !lastState) return '';
  const s = getState();
  const changed = Object.keys(s).filter((k) => !NEUTRAL_KEYS.has(k) && JSON.stringify(s[k]) !== JSON.stringify(lastState?.[k]));
  if (overMeasured(s) !== (lastProfile !== null) || (lastProfile !== null && session.profile !== lastProfile)) changed.push('the measured profile');
  return changed.map((k) => keySchema(k)?.label ?? k).join(', ');
}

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
  const stale = el('p', { class: 'note', id: 'ride-stale', role: 'status', hidden: '', style: 'border-left: 4px solid #b35900; padding-left: 0.5em; font-weight: bold' });
  const tableWrap = el('div', { class: 'table-wrap', tabindex: '0', role: 'region', 'aria-label': 'Comfort of the ride' });
  const table = el('table', { id: 'ride-table', hidden: '' });
  tableWrap.append(table);
  const figs = {};
  for (const kind of KINDS) {
    const title = el('h3', { id: `ride-${kind}-title` });
    const canvas = /** @type {HTMLCanvasElement} */ (el('canvas', { id: `ride-${kind}-canvas`, role: 'img', 'aria-labelledby': `ride-${kind}-title`, 'aria-describedby': `ride-${kind}-desc` }));
    const desc = el('p', { class: 'description', id: `ride-${kind}-desc` });
    canvas.tabIndex = 0;
    const readout = /** @type {HTMLOutputElement} */ (el('output', { class: 'readout', id: `ride-${kind}-readout`, 'aria-live': 'polite' }, ' '));
    // The point read out, marked on the figure (the readout says it in words).
    const marker = el('span', { class: 'marker', 'aria-hidden': 'true', hidden: '',
      style: 'position: absolute; width: 10px; height: 10px; margin: -6px 0 0 -6px; border: 2px solid currentColor; border-radius: 50%; pointer-events: none' });
    const svg = el('button', { type: 'button' }, 'SVG');
    const png = el('button', { type: 'button' }, 'PNG');
    const csv = el('button', { type: 'button' }, 'CSV data');
    const buttons = el('div', { class: 'row export' });
    buttons.append(svg, png, csv);
    const figure = el('figure', { class: 'figure ride-figure', id: `ride-${kind}`, hidden: '', style: 'position: relative' });
    figure.append(title, canvas, marker, readout, desc, buttons);
    svg.addEventListener('click', () => exportRide(kind, 'svg'));
    png.addEventListener('click', () => exportRide(kind, 'png'));
    csv.addEventListener('click', () => exportRide(kind, 'csv'));
    const f = { figure, title, canvas, desc, readout, marker, plot: null, frame: null, cursor: null };
    canvas.addEventListener('pointermove', (e) => readAt(f, e));
    canvas.addEventListener('pointerdown', (e) => readAt(f, e));
    canvas.addEventListener('pointerleave', (e) => e.pointerType === 'mouse' && clearPoint(f));
    canvas.addEventListener('keydown', (e) => keyPoint(f, e));
    figs[kind] = f;
  }
  const controls = el('div', { class: 'ride-controls', role: 'group', 'aria-label': 'what the ride runs over' });
  controls.append(fields.ride.wrap, fields.ride_seed.wrap, defectGroup, fields.ride_s.wrap, fields.ride_dt.wrap);
  const buttons = el('div', { class: 'row buttons' });
  buttons.append(run, cancel, progress);
  const where = el('div', { class: 'row' });
  where.append(locLabel, location);
  panel.append(controls, buttons, status, stale, tableWrap, note, where, ...KINDS.map((k) => figs[k].figure));
  run.addEventListener('click', () => runRide());
  cancel.addEventListener('click', () => session.rideJobs?.cancel());
  location.addEventListener('change', () => drawFigures());
  ui = { panel, fields, defectGroup, run, cancel, progress, status, stale, tableWrap, location, locLabel, note, table, figs };
  // The units shown follow the page's; a change of the car or the track marks a shown ride stale.
  onStateChange((_s, patch) => {
    if (!ui) return;
    if ('units' in patch) {
      render();
      if (last) showResult();
    }
    markStale();
  });
}

/**
 * A shown ride whose car, track or settings have changed since it ran is marked out of date,
 * visibly (its table and figures faded, a note above them) and in words, until it is run again.
 */
export function markStale() {
  if (!ui || !last) return;
  const why = staleReason();
  ui.stale.hidden = why === '';
  ui.stale.textContent = why ? `Out of date: ${why} changed since this ride ran. Run the ride again to see the ride of the current car and track.` : '';
  ui.panel.dataset.stale = String(why !== '');
  const fade = why ? '0.45' : '';
  ui.tableWrap.style.opacity = fade;
  for (const k of KINDS) ui.figs[k].canvas.style.opacity = fade;
}

/** The point of the ride figure `f` nearest a pointer event, read out and marked. @param {any} f @param {PointerEvent} e */
function readAt(f, e) {
  if (!f.plot || !f.frame) return;
  const rect = f.canvas.getBoundingClientRect();
  const dpr = f.canvas.width / (f.canvas.clientWidth || 1);
  const hit = nearestPoint(f, (e.clientX - rect.left) * dpr, (e.clientY - rect.top) * dpr);
  if (!hit || hit.d > 40 * dpr) return clearPoint(f);
  f.cursor = hit.i;
  showPoint(f, hit.s, hit.i, hit.px / dpr, hit.py / dpr);
}

/** @param {any} f @param {any} s @param {number} i @param {number} x CSS px on the canvas @param {number} y */
function showPoint(f, s, i, x, y) {
  f.readout.textContent = describePoint(f.plot, s, i, f.frame);
  f.marker.style.left = `${f.canvas.offsetLeft + x}px`;
  f.marker.style.top = `${f.canvas.offsetTop + y}px`;
  f.marker.hidden = false;
}

/** @param {any} f */
function clearPoint(f) {
  f.readout.textContent = ' ';
  f.marker.hidden = true;
}

/** Arrow keys (Home, End) walk along the figure's first series, for keyboard users. @param {any} f @param {KeyboardEvent} e */
function keyPoint(f, e) {
  const c = f.frame ? cursorStep(f.plot, f.cursor, e) : null;
  if (!c) return;
  f.cursor = c.i;
  const at = toPixels(f.frame);
  const dpr = f.canvas.width / (f.canvas.clientWidth || 1);
  showPoint(f, c.s, c.i, at.x(c.s.x[c.i]) / dpr, at.y(c.s.y[c.i] ?? f.frame.y_range[0]) / dpr);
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
  const measured = overMeasured(s) || (source === 'track' && isMeasured(s.track));
  ui.fields.ride_seed.wrap.hidden = source !== 'track' || measured;
  const trackOption = /** @type {HTMLOptionElement | null} */ (ui.fields.ride.select.querySelector('option[value="track"]'));
  if (trackOption) {
    trackOption.textContent = isMeasured(s.track)
      ? `the imported measured profile itself${session.profile?.name ? ` (${session.profile.name})` : ''}`
      : 'a synthetic profile of the chosen track spectrum';
  }
}

/**
 * The ride request of the state: over the track (a synthetic profile of its spectrum; the
 * imported measured profile itself when the track is a measured one), or a defect.
 * @param {Record<string, any>} s
 */
function request(s) {
  const source = overMeasured(s) ? 'measured' : s.ride || 'track';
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
      { state, ride: request(state), buckets: buckets(), profile: overMeasured(state) ? { file: session.profile?.file, options: session.profile?.options } : undefined },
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
    lastProfile = overMeasured(state) ? session.profile : null;
    lastLine = `Ride over ${overWords(state)} at ${fmtNum(result.speed_mph, 6)} mph: ${result.samples} samples every ${fmtNum(result.dt_s, 6)} s (${fmtNum(result.duration_s, 6)} s), the exact discretisation with a first-order hold`;
    showResult();
    markStale();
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

/** What a ride ran over, in words (the share link's units). @param {Record<string, any>} s */
function overWords(s) {
  if (overMeasured(s)) return `the imported measured profile ${session.profile?.name ?? ''}`.trim();
  if ((s.ride || 'track') === 'defect') return `a ${s.defect} defect ${fmtNum(s.defect_ft, 6)} ft long, ${fmtNum(s.defect_in, 6)} in deep`;
  return `a synthetic profile of the track ${s.track} (seed ${s.ride_seed})`;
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
    clearPoint(f);
  }
}

/**
 * A ride figure exported: SVG and CSV carry the parameters of the state it ran for and what it
 * ran over (`#` lines above the CSV, the SVG's footer and metadata), the core's writers.
 * @param {string} kind @param {string} as svg, png or csv
 */
async function exportRide(kind, as) {
  const f = ui.figs[kind];
  if (!f.plot) return;
  const name = `railcar-ride-${kind}`;
  if (as === 'png') return f.canvas.toBlob((/** @type {Blob | null} */ b) => download(`${name}.png`, b), 'image/png');
  const m = await extraModule();
  const state = lastState ?? getState();
  if (as === 'svg') download(`${name}.svg`, new Blob([m.export_ride_svg(f.plot, state, lastLine, 1280, 794)], { type: 'image/svg+xml' }));
  else download(`${name}.csv`, new Blob([m.export_ride_csv(f.plot, state, lastLine)], { type: 'text/csv' }));
}

/** Opens the panel (built on first use) with the state's settings. */
export function showRide() {
  if (!ui) build();
  const panel = /** @type {HTMLElement} */ (document.getElementById('ride-panel'));
  panel.hidden = false;
  document.getElementById('open-ride')?.setAttribute('aria-expanded', 'true');
  render();
  // The car animated (animation.js, on demand): its panel under the ride's, fed each new ride.
  import('./animation.js').then((m) => m.mountAnimation());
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
