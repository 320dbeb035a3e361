// @ts-check
// The design search: its fields and buttons, the open result dropped when the car changes,
// "Apply", a link's result run again. The searches themselves (the cyclic and joint searches
// and the Pareto front in the worker, progress, cancel, their results) are design-run.js,
// fetched on the first run: the page's first load carries only this wiring.

import { dom, fieldError } from './dom.js';
import { check, getState, runFrom, schema, setState } from './state.js';
import { errorText, extraModule, session } from './session.js';
import { fmtCar, parseNumber, roundSignificant, RESULT_DIGITS } from './units.js';
import { figureElement, figures, markDirty, scheduleDraw } from './figures.js';
import { update } from './update.js';

/** The searches and their results (www/design-run.js), loaded on first use. */
const runner = () => import('./design-run.js');

/** @type {Record<string, string>} */
export const CRITERION_NAMES = { peak: 'largest peak', rms: 'rms', aw: 'a_w', wz: 'W_z', wb: 'a_w (W_b)' };

// Only the latest run touches the page: a run remembers runSeq when it starts (design-run.js
// reads it; dropResult() moves it on).
export let runSeq = 0;

export function wireDesign() {
  const d = dom.design;
  /** @param {string} key @param {any} value */
  const set = (key, value) => {
    const problem = check(key, value, getState(), session.profile);
    fieldError(key, problem);
    if (problem) return false;
    setState({ [key]: value });
    clearDesign();
    return true;
  };
  d.panel.addEventListener('change', (e) => {
    const t = /** @type {HTMLInputElement} */ (e.target);
    if (t.id === 'criterion' && !set('crit', t.value)) t.value = getState().crit;
    if (t.id === 'location') {
      if (set('loc', t.value)) d.seatsField.hidden = getState().loc !== 'seats';
      else t.value = getState().loc;
    }
    if (t.name === 'vary') {
      const keys = schema().varied.filter((k) => d.vary.find((c) => c.value === k)?.checked);
      if (!keys.length || !set('vary', keys.join(','))) {
        t.checked = true;
        d.result.textContent = 'Choose at least one parameter to vary.';
      }
    }
  });
  d.panel.addEventListener('input', (e) => {
    const t = /** @type {HTMLInputElement} */ (e.target);
    if (t.name === 'seats') set('seats', t.value);
    else if (t.name in d.bounds) {
      set(t.name, parseNumber(t.value));
      // The partner bound may be valid now.
      const partner = t.name.endsWith('_lo') ? t.name.replace('_lo', '_hi') : t.name.replace('_hi', '_lo');
      const other = d.bounds[partner];
      if (other.getAttribute('aria-invalid') === 'true') set(partner, parseNumber(other.value));
    }
  });
  const fail = (/** @type {unknown} */ e) => (d.result.textContent = errorText(e));
  /**
   * A run, once its module is here. The page says at once that a run is starting (body
   * data-design, as it did when the run began in this module), and says again what it said
   * before if the run did not start (a field refused).
   * @param {(m: typeof import('./design-run.js')) => Promise<void>} run
   */
  const start = (run) => {
    const was = document.body.dataset.design;
    document.body.dataset.design = 'starting';
    runner().then(run).catch(fail).finally(() => {
      if (document.body.dataset.design !== 'starting') return;
      if (was) document.body.dataset.design = was;
      else delete document.body.dataset.design;
    });
  };
  d.runCyclic.addEventListener('click', () => start((m) => m.runCyclic()));
  d.runJoint.addEventListener('click', () => start((m) => m.runDesign('joint')));
  d.runFront.addEventListener('click', () => start((m) => m.runDesign('front')));
  d.cancel.addEventListener('click', () => session.designJobs?.cancel());
  d.apply.addEventListener('click', applyOptimum);
  // The keyboard on the front: the arrow keys walk along its designs (figures.js moves the
  // cursor along its first series, the front), Enter or Space picks that design and applies it.
  const front = /** @type {HTMLElement} */ (figureElement(schema().front)).querySelector('canvas');
  front?.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' && e.key !== ' ') return;
    const f = figures.get(schema().front);
    if (session.design?.kind !== 'front' || !f?.plot) return;
    e.preventDefault();
    pickOnFront(f.cursor ?? 0).then(() => {
      const picked = session.design?.picked;
      if (!picked) return;
      applyOptimum();
      d.result.textContent = `Applied the design picked on the front: ${fmtCar(picked.car)}. The arrow keys choose another.`;
    }).catch(fail);
  });
}


/**
 * Drops the open result and stops a running search (its promise then ends as superseded, and
 * only the latest run touches the page: runSeq).
 */
export function dropResult() {
  runSeq++;
  session.lastOptimum = null;
  const d = dom.design;
  d.apply.disabled = true;
  const had = session.design !== null;
  session.design = null;
  if (session.designJobs?.busy) session.designJobs.cancel();
  for (const e of [d.jointTable, d.absorberNote, d.sensitivityTable, d.history]) e.hidden = true;
  /** @type {HTMLElement} */ (figureElement(schema().front)).hidden = true;
  d.busy.hidden = true;
  d.result.textContent = '';
  delete document.body.dataset.design;
  if (had) {
    markDirty('14');
    scheduleDraw(false);
  }
}


/** The same, and the link no longer names a result. */
export function clearDesign() {
  dropResult();
  if (getState().run) setState({ run: '', run_from: '' });
}


/** A design picked on the front (its i-th point) becomes the result to apply (and is said). @param {number} i */
export async function pickOnFront(i) {
  const design = session.design;
  if (design?.kind !== 'front') return;
  design.picked = design.result.front.points[i];
  session.lastOptimum = design.picked.car;
  dom.design.apply.disabled = false;
  // A front is open, so its module is here already.
  (await runner()).showPicked();
}


/** The open result shown again (in new units). */
export function rerenderDesign() {
  if (session.design) runner().then((m) => m.rerenderDesign());
}


/**
 * The result (or the picked design) becomes the current car, each value in the digits the
 * result quotes (RESULT_DIGITS): the fields, the link and the text then agree, and no digit
 * finer than the search's own tolerance is shown as if it were known.
 */
export function applyOptimum() {
  const o = session.lastOptimum;
  if (!o) return;
  const r = (/** @type {number} */ v) => roundSignificant(v, RESULT_DIGITS);
  update({ fg: r(o.fg_hz), ng: r(o.ng), ns: r(o.ns) }, { controls: true });
}


/**
 * A link with a result open (run=joint or front) runs it again from the car it started from:
 * the search is deterministic, so the page shows what the link's author saw.
 */
export function reopenRun() {
  const { run } = getState();
  if (!run) return;
  Promise.all([runner(), extraModule()])
    .then(([m, extra]) => m.runDesign(run, runFrom(extra, getState())), (e) => (dom.design.result.textContent = errorText(e)));
}

