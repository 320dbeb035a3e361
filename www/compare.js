// @ts-check
// Compare (issue 12), loaded on first use (or when a link carries pins or fixed axes): pinned
// designs (named, up to the core's max_pins; a pin of the extended car keeps its extended
// parameters and delay) and the paper's car drawn as thin grey ghost curves under the figures
// of either model (each ghost in its own model; on the filters those with the axles' delay, on
// the mode shapes row by row, the core's with_ghost_designs), optional fixed axes (the vertical
// range of every figure of either model frozen, so a change is seen against the same axes),
// and the criteria side by side. The
// pins and the fixed axes are the link's `pins` and `yaxes` keys: their texts are read and
// written by the core (compare_of, compare_link: names sanitised there), the ghosts drawn and
// the criteria computed by the core (compare_draw_figure, criteria_table). Names are shown only
// as text (textContent, an input's value), never as markup.

import { dom, el } from './dom.js';
import { carParameters, getState, onStateChange, schema, setState } from './state.js';
import { errorText } from './session.js';
import { scheduleHash, showMessages } from './links.js';
import { fmtNum } from './units.js';

// Its styles, adopted when the module arrives (the first load carries none of them).
const COMPARE_CSS = `
.criteria { overflow-x: auto; margin: 0 0 0.8rem; }
.criteria-table { border-collapse: collapse; font-size: 0.85rem; font-variant-numeric: tabular-nums; }
.criteria-table caption { text-align: left; font-size: 0.85rem; padding: 0.2rem 0; }
.criteria-table th, .criteria-table td { border: 1px solid var(--line); padding: 0.15rem 0.4rem; text-align: left; }
.criteria-table td[data-value] { text-align: right; }
@media print {
  .compare-bar label, .compare-bar select { display: none !important; }
  .compare-bar .pins input { border: 0; }
  .criteria { overflow: visible; break-inside: avoid; }
}
`;
const sheet = new CSSStyleSheet();
sheet.replaceSync(COMPARE_CSS);
document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];

/** @typedef {{ name: string, params: any }} Ghost */
/** @typedef {{ figure: string, lo: number, hi: number }} FixedAxis */

let paper = false;
/** @type {any} the paper's car (the core's paper_parameters()) */
let paperParams = null;
/** @type {any} the on-demand module */
let extra = null;
/** @type {HTMLElement | null} */
let list = null;
/** @type {HTMLElement | null} */
let tableBox = null;
/** @type {HTMLInputElement | null} */
let fixBox = null;
/** @type {() => void} */
let redraw = () => {};
/** @type {(id: string) => number[] | null} each drawn figure's vertical range */
let rangeOf = () => null;
/** The link's texts last read, and what they hold. */
let readPins = '';
let readAxes = '';
/** @type {{ pins: Ghost[], yaxes: FixedAxis[] }} */
let parsed = { pins: [], yaxes: [] };

/**
 * The state's pins and fixed axes, read by the core (once per text). The page's module checked
 * only their length; what this reading refuses is listed as a link's problems and dropped.
 */
function current() {
  const s = getState();
  if (s.pins !== readPins || s.yaxes !== readAxes) {
    /** @type {string[]} */
    let problems = [];
    try {
      const r = extra.compare_of(s);
      parsed = { pins: r.pins, yaxes: r.yaxes };
      problems = r.problems;
    } catch (e) {
      parsed = { pins: [], yaxes: [] };
      problems = [errorText(e)];
    }
    readPins = s.pins;
    readAxes = s.yaxes;
    if (problems.length) queueMicrotask(() => refuse(problems));
  }
  return parsed;
}

/** Lists the refused compare texts with the link's other problems, and drops them. @param {string[]} problems */
function refuse(problems) {
  const list = dom.messages.querySelector('ul');
  if (list) for (const p of problems) list.append(el('li', {}, p));
  else showMessages(problems);
  /** @type {Record<string, string>} */
  const patch = {};
  for (const key of ['pins', 'yaxes']) if (problems.some((p) => p.startsWith(`${key}=`))) patch[key] = '';
  setState(patch);
  readPins = getState().pins;
  readAxes = getState().yaxes;
  scheduleHash();
}

/** The ghosts to draw: the pins, then the paper's car when asked for. @returns {Ghost[]} */
export function ghosts() {
  const out = [...current().pins];
  if (paper && paperParams) out.push({ name: 'paper’s car', params: paperParams });
  return out;
}

/** Whether the figures' axes are fixed. */
export const fixed = () => current().yaxes.length > 0;

/**
 * What the compare adds to figure `id` of either model (`compare_draw_figure`'s view), or
 * null when nothing: its ghosts and its fixed vertical range.
 * @param {string} id
 */
export function view(id) {
  const g = ghosts();
  const axis = current().yaxes.find((a) => a.figure === id);
  if (!g.length && !axis) return null;
  return { ghosts: g, y_range: axis ? [axis.lo, axis.hi] : null };
}

/**
 * Sets up the compare once: `bar` holds its controls, `paperCar` is the paper's car, `onChange`
 * redraws the figures, `ranges` gives a drawn figure's vertical range, `x` is the on-demand
 * module.
 * @param {HTMLElement} bar @param {any} paperCar @param {() => void} onChange
 * @param {(id: string) => number[] | null} ranges @param {any} x
 */
export function init(bar, paperCar, onChange, ranges, x) {
  paperParams = paperCar;
  redraw = onChange;
  rangeOf = ranges;
  extra = x;
  fixBox = /** @type {HTMLInputElement | null} */ (bar.querySelector('#fix-axes'));
  list = el('ul', { class: 'pins', 'aria-label': 'pinned designs' });
  tableBox = el('div', { id: 'criteria', class: 'criteria table-wrap', role: 'region', tabindex: '0', 'aria-label': 'criteria side by side' });
  bar.append(list);
  bar.after(tableBox);
  let timer = /** @type {ReturnType<typeof setTimeout> | undefined} */ (undefined);
  let last = '';
  // The list and the table follow the state (a link, a change), once it settles.
  onStateChange(() => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      const key = JSON.stringify(getState());
      if (key !== last) {
        last = key;
        render();
      }
    }, 300);
  });
  render();
}

/** Writes the pins and fixed axes into the state (the link), through the core's texts. @param {Ghost[]} pins @param {FixedAxis[]} yaxes */
function store(pins, yaxes) {
  const t = extra.compare_link(pins, yaxes);
  setState({ pins: t.pins, yaxes: t.yaxes });
  scheduleHash();
  render();
  redraw();
}

/**
 * Pins the design of `s` (the state when "Pin this design" was pressed; the current one unless
 * given) under a name (the oldest pin goes beyond the most).
 * @param {import('./state.js').State} [s]
 */
export function pinCurrent(s = getState()) {
  const p = carParameters(s);
  const pins = [...current().pins];
  const taken = new Set(pins.map((x) => x.name.slice(0, 8)));
  let letter = 0;
  while (taken.has(`design ${String.fromCharCode(65 + letter)}`) && letter < 25) letter++;
  const name = `design ${String.fromCharCode(65 + letter)} (f_g ${fmtNum(p.fg_hz, 3)}, n_g ${fmtNum(p.ng, 3)}, n_s ${fmtNum(p.ns, 3)})`;
  // The core's pin of the state: with the extended model, the extended car and its delay too.
  pins.push(extra.compare_pin(s, name.slice(0, schema().max_pin_name_chars)));
  while (pins.length > schema().max_pins) pins.shift();
  store(pins, current().yaxes);
}

/** Shows or hides the paper's car as a ghost. @param {boolean} on */
export function showPaper(on) {
  paper = on;
  render();
  redraw();
}

/**
 * Fixes the axes at every drawn figure's current vertical range (on), or lets them follow the
 * data again (off).
 * @param {boolean} on
 */
export function fixAxes(on) {
  /** @type {FixedAxis[]} */
  const axes = [];
  if (on) {
    // Every figure of either model (the extended car's list holds the paper's and its filters and modes).
    for (const id of schema().extended_figures) {
      const r = rangeOf(id);
      if (r && Number.isFinite(r[0]) && Number.isFinite(r[1]) && r[0] < r[1]) axes.push({ figure: id, lo: r[0], hi: r[1] });
    }
  }
  store(current().pins, axes);
}

/** The designs the criteria table compares with the current one: the pins, then the paper's car. */
export const compared = () => [...current().pins, { name: 'paper’s car', params: paperParams }];

/**
 * The criteria side by side (the core's criteria_table) as a table element: one row per
 * criterion and location, a column per design, and each design's difference to the current one.
 * @param {any} t the core's table
 */
export function tableElement(t) {
  const table = el('table', { class: 'criteria-table' });
  const cap = el('caption', {}, `The criteria side by side (the difference to the current design in brackets). Comfort rows: ${t.comfort_input}.`);
  const head = el('tr');
  head.append(el('th', { scope: 'col' }, 'criterion'), el('th', { scope: 'col' }, 'where'), el('th', { scope: 'col' }, 'unit'));
  for (const d of t.designs) head.append(el('th', { scope: 'col' }, d));
  const body = el('tbody');
  for (const r of t.rows) {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, r.criterion), el('td', {}, r.location), el('td', {}, r.unit));
    r.values.forEach((/** @type {number | null} */ v, /** @type {number} */ i) => {
      const d = r.differences[i];
      const rel = r.relative[i];
      const diff = i === 0 || d === null ? '' : ` (${d >= 0 ? '+' : ''}${fmtNum(d, 3)}${rel === null ? '' : `, ${rel >= 0 ? '+' : ''}${fmtNum(100 * rel, 3)} %`})`;
      tr.append(el('td', { 'data-value': v === null ? '' : String(v) }, v === null ? 'unbounded' : `${fmtNum(v, 4)}${diff}`));
    });
    body.append(tr);
  }
  table.append(cap, el('thead'), body);
  /** @type {HTMLElement} */ (table.querySelector('thead')).append(head);
  return table;
}

/** The core's criteria table for the current state. @param {any} settings the figures' settings */
export const criteria = (settings) => extra.criteria_table(getState(), settings, compared());

/** @type {(draft: boolean) => any} the figures' settings (figures.js currentSettings) */
let settingsOf = () => null;

/** @param {(draft: boolean) => any} f */
export function useSettings(f) {
  settingsOf = f;
  render();
}

/** The pins the list shows (their JSON): it is built again only when they change. */
let listed = '';

function render() {
  if (!list || !tableBox) return;
  if (fixBox) fixBox.checked = fixed();
  const pins = current().pins;
  // The same pins keep their list, so that a name being typed is not swept away by a render
  // that follows (the state's settling, a redraw's settings).
  const key = JSON.stringify(pins);
  if (key !== listed) showPins(pins);
  listed = key;
  const settings = settingsOf(false);
  if (!settings) return;
  try {
    tableBox.replaceChildren(tableElement(criteria(settings)));
  } catch (e) {
    tableBox.replaceChildren(el('p', { class: 'note' }, `The criteria: ${errorText(e)}`));
  }
}

/** The list of pins: each name editable, each with its Unpin button. @param {Ghost[]} pins */
function showPins(pins) {
  /** @type {HTMLElement} */ (list).replaceChildren(
    ...pins.map((p, i) => {
      const name = /** @type {HTMLInputElement} */ (el('input', { type: 'text', maxlength: String(schema().max_pin_name_chars), 'aria-label': `name of pinned design ${i + 1}` }));
      name.value = p.name;
      name.addEventListener('change', () => {
        const next = current().pins.map((q, j) => (j === i ? { ...q, name: name.value } : q));
        store(next, current().yaxes);
      });
      const remove = el('button', { type: 'button', 'aria-label': `unpin ${p.name}` }, 'Unpin');
      remove.addEventListener('click', () => store(current().pins.filter((_, j) => j !== i), current().yaxes));
      const li = el('li');
      li.append(name, remove);
      return li;
    }),
  );
}
