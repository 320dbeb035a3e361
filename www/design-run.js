// @ts-check
// The design searches (fetched on the first run, by design.js): the cyclic and joint searches and
// the Pareto front in the worker (progress, cancel, only the latest run touches the page), and
// their results (tables, the front, a design picked on it).

import { dom, el } from './dom.js';
import { absolute, bandsOf, getState, isExtended, request as stateRequest, schema, setState } from './state.js';
import { errorText, extraModule, session, shown, unitOf } from './session.js';
import { fmtCar, fmtNum } from './units.js';
import { drawFigure, figureElement, markDirty, scheduleDraw, showFront } from './figures.js';
import { writeHash } from './links.js';
import { CRITERION_NAMES, clearDesign, runSeq } from './design.js';

/**
 * The unit of the objective's values, and a function giving them in display units (a_w stays
 * in the standard's m/s², W_z has none).
 * @param {string} [crit]
 * @returns {{ unit: string, show: (v: number | null) => string }}
 */
function objectiveUnits(crit = getState().crit) {
  if (crit === 'wz') return { unit: '', show: (v) => fmtNum(v) };
  if (crit === 'aw') return { unit: 'm/s²', show: (v) => fmtNum(v) };
  const state = getState();
  const q = state.input === 'sine' ? 'transfer_function' : (crit === 'rms' ? 'rms' : 'output_psd') + (absolute(state) ? '_abs' : '');
  return { unit: unitOf(q), show: (v) => fmtNum(v === null ? null : shown(q, v)) };
}


/**
 * The design request of the current state: the core builds and checks it (a bad field rejects
 * with its message before any worker starts), in the state's model; with the extended model the
 * state goes along, so that the worker searches its extended car (its pitch, delays, bogies,
 * bending damping and transformer position held while f_g, n_g and n_s vary).
 */
const request = async () => {
  const extra = await extraModule(); // the request is the on-demand module's (the first load's budget)
  return { ...stateRequest(extra, getState(), session.profile), state: isExtended(getState()) ? getState() : null };
};


/**
 * Which car a result is of, in the page's words: on the extended car the location "car end" is
 * its front end (x = 0, the leading end) and the front's "end" the worse of its two ends.
 * @param {string} model the result's model ("paper" or "extended")
 */
const modelText = (model) => (model === 'extended' ? ' (extended car: “car end” is its front end, x = 0)' : '');


/** @param {string[]} keys the varied parameters that ended at a bound @param {any} b the request's bounds */
function onBoundNote(keys, b) {
  if (!keys.length) return '';
  /** @type {Record<string, string>} */
  const range = { fg: `${b.fg_hz[0]}–${b.fg_hz[1]} Hz`, ng: `${b.ng[0]}–${b.ng[1]}`, ns: `${b.ns[0]}–${b.ns[1]}` };
  return ` ${keys.join(', ')} stopped at a bound (${keys.map((k) => `${k} ${range[k]}`).join(', ')}): the optimum may lie beyond it.`;
}


/** The paper's one-at-a-time procedure, in the worker like the other searches. */
export async function runCyclic() {
  const out = dom.design.result;
  let q;
  try {
    q = await request();
  } catch (e) {
    out.textContent = errorText(e);
    return;
  }
  clearDesign();
  const seq = runSeq;
  let r;
  try {
    r = (await /** @type {WorkerJobs} */ (session.designJobs).run('cyclic', q)).result;
  } catch (e) {
    if (seq === runSeq && /** @type {Error} */ (e).name !== 'Cancelled') out.textContent = errorText(e);
    return;
  }
  if (seq !== runSeq) return;
  session.lastOptimum = r.optimum;
  dom.design.apply.disabled = false;
  const u = objectiveUnits();
  const note = r.at_bound.length ? `${onBoundNote(r.at_bound, q.bounds)} A local optimum of the one-at-a-time procedure is likely: try the joint optimum.` : '';
  out.textContent = `Cyclic optimum${modelText(q.state ? 'extended' : 'paper')} after ${r.history.at(-1)?.cycle ?? 0} cycle(s)${r.converged ? '' : ' (not yet converged)'}: ${fmtCar(r.optimum)}; ${CRITERION_NAMES[getState().crit]} = ${u.show(r.value)} ${u.unit}.${note}`;
  renderHistory(r.history, u);
}


/** @typedef {import('./jobs.js').WorkerJobs} WorkerJobs */


/** @param {any[]} history @param {{ show: (v: number | null) => string }} u */
function renderHistory(history, u) {
  const t = dom.design.history;
  t.tBodies[0].replaceChildren(...history.map((s) => row([s.cycle, s.parameter, fmtNum(s.from), fmtNum(s.to), u.show(s.objective)])));
  t.hidden = false;
}


/** @param {unknown[]} cells @param {boolean} [header] */
function row(cells, header = false) {
  const tr = el('tr');
  cells.forEach((c, i) => tr.append(el(header || i === 0 ? 'th' : 'td', header ? { scope: 'col' } : i === 0 ? { scope: 'row' } : {}, String(c))));
  return tr;
}


/**
 * The joint search or the Pareto front, in the worker, with progress and cancel. `from`, when
 * given, is the f_g, n_g, n_s the run starts from (a share link's run_from).
 * @param {'joint' | 'front'} kind @param {number[] | null} [from]
 */
export async function runDesign(kind, from = null) {
  const d = dom.design;
  const out = d.result;
  let q;
  try {
    q = await request();
    if (from) q.car = { ...q.car, fg_hz: from[0], ng: from[1], ns: from[2] };
  } catch (e) {
    out.textContent = errorText(e);
    return;
  }
  clearDesign();
  const seq = runSeq;
  const bar = d.progress;
  bar.value = 0;
  d.busy.hidden = false;
  document.body.dataset.design = 'running';
  out.textContent = kind === 'joint' ? 'Searching f_g, n_g and n_s jointly…' : `Computing the ${schema().front_points}-point Pareto front…`;
  const args = kind === 'joint' ? { ...q, bands: bandsOf(getState(), session.profile) } : { ...q, points: schema().front_points };
  try {
    // The front is drawn by the on-demand module: loaded while the worker searches.
    if (kind === 'front') extraModule();
    const { result, ms } = await /** @type {WorkerJobs} */ (session.designJobs).run(kind, args, (p) => (bar.value = p));
    const drawer = kind === 'front' ? await extraModule() : null;
    if (seq !== runSeq) return; // a newer run, or a change of the inputs, took over
    session.design = { kind, result, ms, drawer, bounds: q.bounds };
    setState({ run: kind, run_from: [q.car.fg_hz, q.car.ng, q.car.ns].map((v) => Number(v.toPrecision(10))).join(',') });
    writeHash();
    if (kind === 'joint') renderJoint(result, ms, q.bounds);
    else renderFront(result, ms);
    document.body.dataset.design = 'done';
  } catch (e) {
    if (seq !== runSeq) return; // superseded: the newer run owns the page
    const cancelled = /** @type {Error} */ (e).name === 'Cancelled';
    out.textContent = cancelled ? 'Cancelled; nothing changed.' : errorText(e);
    document.body.dataset.design = cancelled ? 'cancelled' : 'failed';
  } finally {
    if (seq === runSeq) d.busy.hidden = true;
  }
}


/** @param {any} r @param {number} ms @param {any} bounds the request's bounds */
function renderJoint(r, ms, bounds) {
  const d = dom.design;
  const j = r.joint;
  const u = objectiveUnits(j.objective.criterion);
  session.lastOptimum = j.optimum;
  d.apply.disabled = false;
  const better = j.improvement > 5e-5
    ? `${fmtNum(100 * j.improvement, 3)} % lower than the cyclic procedure’s ${u.show(j.cyclic.value)}`
    : `the same as the cyclic procedure’s (it found this optimum too)`;
  d.result.textContent = `Joint optimum${modelText(r.model)}: ${fmtCar(j.optimum)}; ${CRITERION_NAMES[j.objective.criterion]} = ${u.show(j.value)} ${u.unit}, ${better}. ${j.starts.length} starts, ${j.evaluations} evaluations, ${fmtNum(ms, 3)} ms.${onBoundNote(j.at_bound, bounds)}`;
  const a = r.absorber;
  const t = d.jointTable;
  t.tBodies[0].replaceChildren(
    row(['cyclic (paper)', fmtNum(j.cyclic.optimum.fg_hz), fmtNum(j.cyclic.optimum.ng), fmtNum(j.cyclic.optimum.ns), u.show(j.cyclic.value)]),
    row(['joint', fmtNum(j.optimum.fg_hz), fmtNum(j.optimum.ng), fmtNum(j.optimum.ns), u.show(j.value)]),
    // No absorber reference for an extended car without a transformer.
    ...(a ? [row([`Den Hartog (μ = ${fmtNum(a.mass_ratio, 3)})`, fmtNum(a.fg_hz), fmtNum(a.ng), '—', '—'])] : []),
  );
  const note = d.absorberNote;
  note.hidden = !a;
  if (a) {
    const of = r.model === 'extended' ? ' (of the paper’s 3-DOF model of the same body, its bending stiffness as f_B)' : '';
    note.textContent = `Den Hartog’s classical absorber${of}: the transformer (m_g = ${fmtNum(massRatio(), 3)} M) against the bending mode at ${fmtNum(a.primary_f_hz, 3)} Hz, whose effective mass at the centre is ${fmtNum(a.effective_mass_ratio, 3)} M, so μ = m_g/m_eff; f_g = f_B/(1+μ), and Den Hartog’s damping √(3μ/(8(1+μ)³)) on the bending frequency is n_g = √(3μ/(8(1+μ))) on the absorber’s own. The classical result is for an undamped car and one mode: a reference, not this model’s optimum.`;
  }
  t.hidden = false;
  const sens = r.sensitivity;
  const st = d.sensitivityTable;
  /** @type {HTMLTableSectionElement} */ (st.tHead).rows[0].replaceChildren(...['change', ...sens.criteria.map((/** @type {string} */ c) => CRITERION_NAMES[c])].map((h) => el('th', { scope: 'col' }, h)));
  st.tBodies[0].replaceChildren(...sens.rows.map((/** @type {{ parameter: string, change: number, relative: (number | null)[] }} */ x) => row([
    `${x.parameter} ${x.change > 0 ? '+' : '−'}${Math.round(Math.abs(x.change) * 100)} %`,
    // null: unbounded there, or the parameter is 0 (10 % of 0 changes nothing).
    ...x.relative.map((v) => (v === null ? '—' : `${v >= 0 ? '+' : '−'}${fmtNum(Math.abs(100 * v), 3)} %`)),
  ])));
  st.hidden = false;
  renderHistory(j.cyclic.history, u);
  markDirty('14');
  scheduleDraw(false);
}


function massRatio() {
  return getState().tr_lb / getState().car_lb;
}


export function showPicked() {
  const design = /** @type {import('./session.js').Design} */ (session.design);
  const p = design.picked;
  const u = objectiveUnits(design.result.front.objective.criterion);
  dom.design.result.textContent = `Picked on the front: ${fmtCar(p.car)}; centre ${u.show(p.centre)}, end ${u.show(p.end)} ${u.unit}. “Apply result” makes it the current car.`;
}


/** @param {any} r @param {number} ms @param {boolean} [scroll] */
function renderFront(r, ms, scroll = true) {
  const f = r.front;
  const u = objectiveUnits(f.objective.criterion);
  const [first, last] = [f.points[0], f.points.at(-1)];
  const against = r.model === 'extended' ? 'extended car: centre against the worse of its front and rear ends' : 'car centre against car end';
  dom.design.result.textContent = `Pareto front of ${CRITERION_NAMES[f.objective.criterion]}, ${against}: ${f.points.length} designs, from the centre’s optimum (${fmtCar(first.car)}: centre ${u.show(first.centre)}, end ${u.show(first.end)}) to the end’s (${fmtCar(last.car)}: centre ${u.show(last.centre)}, end ${u.show(last.end)}) ${u.unit}; ${fmtNum(ms, 3)} ms. Pick a compromise on the figure (a click, or the arrow keys and Enter on it).`;
  const fig = /** @type {HTMLElement} */ (figureElement(schema().front));
  fig.hidden = false;
  markDirty(schema().front);
  showFront();
  drawFigure(schema().front, false);
  if (scroll) fig.scrollIntoView({ block: 'nearest' });
}


/** The open result shown again (in new units). */
export function rerenderDesign() {
  const design = session.design;
  if (design?.kind === 'joint') renderJoint(design.result, design.ms, design.bounds);
  if (design?.kind === 'front') {
    renderFront(design.result, design.ms, false);
    if (design.picked) showPicked();
  }
}
