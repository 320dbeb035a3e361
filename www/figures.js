// @ts-check
// The figures: their canvases (built here), drawing in wasm at the device pixel ratio, drafts
// while a control moves, the hover and keyboard readout, and the SVG / PNG / CSV exports.

import { dom, el } from './dom.js';
import { carParameters, getState, isExtended, schema, setState, settings } from './state.js';
import { errorText, extraModule, session } from './session.js';
import { fmtNum } from './units.js';
import { pickOnFront } from './design.js';
import { scheduleHash } from './links.js';

const DRAFT_MIN_RATIO = 0.25; // a figure less in view than this waits for the settled redraw

/**
 * @typedef {{ name: string, x: number[], y: (number | null)[], faint?: boolean }} Series
 * @typedef {{ title: string, description: string, x_label: string, y_label: string, reciprocal_x_label?: string | null, series: Series[] }} Plot
 * @typedef {{ area_px: number[], x_range: number[], y_range: number[], log_axes: boolean }} Frame
 * @typedef {{ id: string, element: HTMLElement, canvas: HTMLCanvasElement, readout: HTMLOutputElement, desc: HTMLElement,
 *   marker: HTMLElement, plot: Plot | null, frame: Frame | null, dirty: boolean, cursor: number | null,
 *   cursorX: number | null, pointer: { x: number, y: number } | null }} Figure
 *   `pointer`: where a pointer reads the figure out (CSS px from the canvas's corner), kept while
 *   it rests there, so that the readout follows a redraw under it; `cursor`: the keyboard's point
 *   (an index of the first thick series), `cursorX` its x, kept across redraws of other lengths
 */

/** @type {Map<string, Figure>} id → its canvas, readout and what was drawn last */
export const figures = new Map();
const visible = new Set();
/** @type {Map<string, number>} id → fraction of the figure in view */
const visibleRatio = new Map();
/**
 * The page's scroll offset when a navigation (a link's view, the reproduce button) last set the
 * view, or null once the page has scrolled since. Until it scrolls, the view stays what the
 * navigation set, even when content growing (the reproduction's tables) moves another figure
 * further into sight.
 * @type {number | null}
 */
let viewHeldAtY = null;
let drawQueued = false;
/** @type {Event | null} */
let pendingEvent = null;

/** Redraw times (ms) after input events, read by the benchmark and the tests. @type {number[]} */
export const metricsLog = [];

/** @param {string} id */
const figure = (id) => /** @type {Figure} */ (figures.get(id));

/**
 * Every figure's id in the page's order: the extended car's list (the paper's figures and the
 * extended car's own: the geometric filters, the modes), the paper's not in it, then the front.
 */
export function figureIds() {
  const { figures: paper, extended_figures: ext, front } = schema();
  return [...ext, ...paper.filter((id) => !ext.includes(id)), front];
}

/** Whether a figure is drawn for the extended car only. @param {string} id */
const extendedOnly = (id) => !schema().figures.includes(id) && id !== schema().front;

/** Whether the current model shows figure `id` (the extended car's own only for it). @param {string} id */
const shownFor = (id) => !extendedOnly(id) || isExtended(getState());

/** The on-demand module once loaded (the extended car's figures are drawn by it). @type {any} */
let extra = null;

/**
 * Whether figure `id` is drawn by the on-demand module for the current state: every figure of
 * the extended car, and the paper model's comfort figures (the core's `on_demand_figures`, which
 * the page's module does not lay out: they would be a twentieth of the first load).
 * @param {string} id
 */
export const drawnByExtra = (id) => isExtended(getState()) || schema().on_demand_figures.includes(id);

/** @type {Promise<void> | null} the on-demand module's arrival and the figures it drew then */
let extraArrival = null;

/** Resolves once the figures waiting for the on-demand module are drawn (at once when none waits). */
export const onDemandDrawn = () => extraArrival ?? Promise.resolve();

/** The on-demand module, loaded now if need be; the figures are drawn again once it is there. */
function needExtra() {
  extraArrival ??= extraModule().then((m) => {
    if (extra) return;
    extra = m;
    // Every figure it draws at once, as the page's first draw does: those out of view as drafts.
    for (const id of figureIds()) if (id !== schema().front && drawnByExtra(id)) drawFigure(id, !onScreen(id));
    document.body.dataset.extended = 'ready';
  }).catch((e) => dom.messages.replaceChildren(el('p', {}, `The on-demand module (the extended car’s and the comfort figures) failed to load: ${errorText(e)}`)));
}

/** A figure's <figure> element (undefined for an id that is none). @param {string} id */
export const figureElement = (id) => figures.get(id)?.element;

/** The compare module once loaded (www/compare.js: pins and the paper's car as ghosts). @type {any} */
let compare = null;

/** The compare module, loaded on first use. */
async function needCompare() {
  if (!compare) {
    // The ghosts are drawn by the on-demand module: both arrive before the first pin is drawn.
    const [m, x] = await Promise.all([import('./compare.js'), extraModule()]);
    extra ??= x;
    document.body.dataset.extended = 'ready';
    if (!compare) {
      const redraw = () => {
        markAllDirty();
        scheduleDraw(false);
      };
      m.init(/** @type {HTMLElement} */ (document.querySelector('#compare-bar')), session.rc.paper_parameters(), redraw, (/** @type {string} */ id) => figures.get(id)?.frame?.y_range ?? null, x);
      m.useSettings(currentSettings);
      compare = m;
      redraw();
    }
  }
  return compare;
}

/** Loads the compare when the state (a link) carries pins or fixed axes. */
export function syncCompare() {
  const s = getState();
  if (!compare && (s.pins || s.yaxes)) needCompare().catch((e) => dom.messages.replaceChildren(el('p', {}, `Compare failed to load: ${errorText(e)}`)));
}

/**
 * The compare bar above the figures: pin the current design, the paper's car as a ghost, fixed
 * axes, the PNG exports' size, the report (each module fetched on first use).
 */
function buildCompareBar() {
  const bar = el('div', { id: 'compare-bar', class: 'compare-bar', role: 'group', 'aria-label': 'compare designs' });
  const fail = (/** @type {unknown} */ e) => dom.messages.replaceChildren(el('p', {}, `Compare failed to load: ${errorText(e)}`));
  const pin = el('button', { type: 'button', id: 'pin-design' }, 'Pin this design');
  // The design as it is at the click: the compare module may still be loading when a control
  // changes the car after it.
  pin.addEventListener('click', () => {
    const s = getState();
    needCompare().then((m) => m.pinCurrent(s)).catch(fail);
  });
  bar.append(pin);
  for (const [id, text, act] of [['ghost-paper', ' the paper’s car as a ghost', 'showPaper'], ['fix-axes', ' fixed axes', 'fixAxes']]) {
    const box = /** @type {HTMLInputElement} */ (el('input', { type: 'checkbox', id }));
    const label = el('label', { for: id }, text);
    label.prepend(box);
    box.addEventListener('change', () => {
      const on = box.checked; // before the module's first render sets the box from the state
      needCompare().then((m) => m[act](on)).catch(fail);
    });
    bar.append(label);
  }
  const png = el('label', {}, 'PNG ');
  const size = el('select', { id: 'png-scale' });
  for (const k of ['1', '2', '4']) size.append(el('option', { value: k }, `${k}×`));
  png.append(size);
  const report = el('button', { type: 'button', id: 'make-report' }, 'Report');
  report.addEventListener('click', () => import('./report.js').then((m) => m.openReport()).catch((e) => dom.messages.replaceChildren(el('p', {}, `Report failed: ${errorText(e)}`))));
  bar.append(png, report);
  return bar;
}

export function buildFigures() {
  const list = dom.figureList;
  list.before(buildCompareBar());
  const observer = new IntersectionObserver(onVisibility, { threshold: [0, 0.1, 0.25, 0.5, 0.75, 1] });
  for (const id of figureIds()) {
    const fig = el('figure', { id: `fig-${id}`, class: 'figure' });
    if (id === schema().front || extendedOnly(id)) fig.hidden = true;
    const canvas = el('canvas', { 'data-figure': id, role: 'img', tabindex: '0', 'aria-label': `Figure ${id}` });
    const readout = el('output', { class: 'readout', 'aria-live': 'off' }, ' ');
    // The point read out, marked on the figure (the readout says it in words).
    const marker = el('span', { class: 'marker', 'aria-hidden': 'true', hidden: '' });
    const caption = el('figcaption');
    const desc = el('p', { class: 'desc' });
    const tools = el('div', { class: 'tools', role: 'group', 'aria-label': `export figure ${id}` });
    for (const [kind, label] of [['svg', 'SVG'], ['png', 'PNG'], ['csv', 'CSV data']]) {
      tools.append(el('button', { type: 'button', 'data-export': kind, 'data-figure-id': id }, label));
    }
    caption.append(desc, tools);
    fig.append(canvas, marker, readout, caption);
    list.append(fig);
    figures.set(id, { id, element: fig, canvas, readout, desc, marker, plot: null, frame: null, dirty: true, cursor: null, cursorX: null, pointer: null });
    observer.observe(fig);
    // Hover with a mouse or pen; a tap (touch, or a click) reads out too, and stays until the next.
    const point = (/** @type {PointerEvent} */ e) => {
      readout.setAttribute('aria-live', 'off');
      hover(id, e);
    };
    canvas.addEventListener('pointermove', point);
    canvas.addEventListener('pointerdown', point);
    canvas.addEventListener('pointerleave', (e) => {
      if (e.pointerType !== 'touch') clearReadout(figure(id));
    });
    canvas.addEventListener('keydown', (e) => keyCursor(id, e));
  }
  // A design picked on the front becomes the result to apply.
  figure(schema().front).canvas.addEventListener('click', (e) => {
    const f = figure(schema().front);
    const hit = f.frame && nearestAt(f, e);
    if (hit && hit.s.name === 'Pareto front') pickOnFront(hit.i);
  });
  observer.observe(dom.reproduce.section);
  list.addEventListener('click', (e) => {
    const b = /** @type {HTMLElement} */ (e.target).closest('button[data-export]');
    if (b instanceof HTMLElement) {
      // The exports live in the report's module (on demand), as the SVG backend in the core's.
      import('./report.js').then((m) => m.exportFigure(b.dataset.figureId ?? '', b.dataset.export ?? ''))
        .catch((err) => dom.messages.replaceChildren(el('p', {}, `Export failed: ${errorText(err)}`)));
    }
  });
  new ResizeObserver(() => {
    markAllDirty();
    scheduleDraw(false);
  }).observe(list);
}

/** @param {IntersectionObserverEntry[]} entries */
/**
 * Brings the element of a view into sight and holds the view there until the page scrolls.
 * @param {Element | null | undefined} target
 */
export function scrollToView(target) {
  if (!target) return;
  target.scrollIntoView();
  viewHeldAtY = window.scrollY;
}

function onVisibility(entries) {
  for (const e of entries) {
    const id = e.target.id.replace('fig-', '');
    visibleRatio.set(id, e.intersectionRatio);
    if (figures.has(id)) {
      // An edge-adjacent figure "intersects" with ratio 0: it shows nothing and is not drawn.
      if (e.isIntersecting && e.intersectionRatio > 0) visible.add(id);
      else visible.delete(id);
    }
  }
  // The view follows the scroll only once the current one is mostly out of sight, and only after
  // the page has scrolled since a navigation set it.
  if (viewHeldAtY !== null && Math.abs(window.scrollY - viewHeldAtY) >= 1) viewHeldAtY = null;
  const view = getState().view;
  if (document.body.dataset.ready === 'true' && viewHeldAtY === null && (visibleRatio.get(view) ?? 0) < 0.5) {
    /** @type {{ id: string, ratio: number } | null} */
    let best = null;
    for (const [id, ratio] of visibleRatio) if (ratio >= 0.5 && (!best || ratio > best.ratio)) best = { id, ratio };
    if (best && best.id !== view) {
      setState({ view: best.id });
      scheduleHash();
    }
  }
  scheduleDraw(false);
}

// The smallest plot text (a crowded legend) is 10 px of a 640-pixel-wide figure: at a CSS
// width of W it shows at 10·W/640 CSS px. The core scales the text by the canvas's
// data-text-scale (a percentage) so that it is at least this many CSS px.
const MIN_TEXT_CSS_PX = 11;
const MIN_TEXT_PRESENTING_CSS_PX = 18; // presentation mode (body[data-presentation="true"]): a projector

/**
 * The text scale (a whole percentage, 100–400) that keeps a figure of `cssWidth` CSS px
 * readable: at least 11 CSS px of plot text, 18 in presentation mode.
 * @param {number} cssWidth @param {boolean} presenting
 */
export function textScalePercent(cssWidth, presenting) {
  const min = presenting ? MIN_TEXT_PRESENTING_CSS_PX : MIN_TEXT_CSS_PX;
  const need = (min * 640) / (10 * Math.max(1, cssWidth));
  // Up, never down: the text the core draws is never below the minimum.
  return Math.ceil(100 * Math.min(4, Math.max(1, need)) - 1e-9);
}

/**
 * A figure canvas's height over its width: the list's 0.62, or the shape the phone layout gave it
 * for its vertical label (`data-aspect`, www/phone.js).
 * @param {HTMLCanvasElement} canvas
 */
export const canvasAspect = (canvas) => +(canvas.dataset.aspect ?? 0) || 0.62;

/** Sizes `canvas` to its CSS width at the device's pixel ratio (its height `data-aspect` times that, 0.62 unless set) and sets its text scale. @param {HTMLCanvasElement} canvas */
export function sizeCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(200, Math.round(canvas.clientWidth * dpr));
  const h = Math.round(w * canvasAspect(canvas));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const scale = String(textScalePercent(canvas.clientWidth, document.body.dataset.presentation === 'true'));
  if (canvas.dataset.textScale !== scale) canvas.dataset.textScale = scale;
}

/** The settings of the figures for the current state. @param {boolean} draft */
export function currentSettings(draft) {
  const d = session.design;
  return settings(draft, getState(), session.profile, d?.kind === 'joint' ? d.result.joint.optimum : null);
}

/**
 * A figure shown or hidden as the model asks (the extended car's own figures only for it), its
 * canvas sized: its place on the page as it will be drawn, without drawing it.
 * @param {string} id @returns {boolean} whether it is shown
 */
export function layoutFigure(id) {
  const f = figure(id);
  if (id !== schema().front) f.element.hidden = !shownFor(id);
  if (f.element.hidden) return false;
  sizeCanvas(f.canvas);
  return true;
}

/** @param {string} id @param {boolean} draft */
export function drawFigure(id, draft) {
  if (!layoutFigure(id)) return;
  const f = figure(id);
  let res;
  if (id === schema().front) res = drawFront(f);
  else if (!drawnByExtra(id)) res = drawPaper(f.canvas, id, draft);
  else if (!extra) {
    needExtra();
    f.desc.textContent = isExtended(getState()) ? 'The extended car’s figures are loading…' : 'This figure is loading…';
    return;
  } else res = drawOnDemand(f, draft);
  if (!res) return;
  delete f.element.dataset.note;
  f.plot = res.plot;
  f.frame = res.frame;
  f.dirty = draft;
  f.canvas.setAttribute('aria-label', `${res.plot.title}. ${res.plot.description}`);
  f.desc.textContent = res.plot.description;
  followReadout(f);
}

/**
 * A figure of the paper's model (one the page's module lays out, not `drawnByExtra`) on
 * `canvas`: with the compare's ghosts and fixed axes through the on-demand module (loaded with
 * the compare module), else by the page's.
 * @param {HTMLCanvasElement} canvas @param {string} id @param {boolean} draft
 */
export function drawPaper(canvas, id, draft) {
  const view = compare?.view(id);
  return view && extra
    ? extra.compare_draw_figure(canvas, id, getState(), currentSettings(draft), view)
    : session.rc.draw_figure(canvas, id, carParameters(getState()), currentSettings(draft));
}

/**
 * A figure the on-demand module draws (`drawnByExtra`: an extended car's, or a comfort figure of
 * either model), with the compare's ghosts and fixed axes; one it cannot draw for this car (the
 * filters with the delay off) is cleared and says why.
 * @param {Figure} f @param {boolean} draft
 */
function drawOnDemand(f, draft) {
  try {
    return extra.compare_draw_figure(f.canvas, f.id, getState(), currentSettings(draft), compare?.view(f.id));
  } catch (e) {
    f.canvas.getContext('2d')?.clearRect(0, 0, f.canvas.width, f.canvas.height);
    f.plot = null;
    f.frame = null;
    f.dirty = draft;
    const note = `Not drawn for this car: ${errorText(e)}`;
    f.element.dataset.note = note;
    f.desc.textContent = note;
    f.canvas.setAttribute('aria-label', note);
    return null;
  }
}

/**
 * The front as the worker laid it out in the current units (null when there is none), drawn by
 * the on-demand module (loaded before the front is shown).
 * @param {Figure} f
 */
function drawFront(f) {
  const d = session.design;
  if (d?.kind !== 'front' || !d.drawer) return null;
  const plot = d.result[getState().units].plot;
  return { plot, frame: d.drawer.draw_plot(f.canvas, plot) };
}

export function markAllDirty() {
  for (const f of figures.values()) f.dirty = true;
}

/** @param {string} id */
export function markDirty(id) {
  figure(id).dirty = true;
}

/** The front is shown (and counts as in view). */
export function showFront() {
  visible.add(schema().front);
}

/**
 * Redraws the dirty figures in view at the next frame (drafts: every figure in view enough).
 * @param {boolean} draft @param {Event} [event] the input event, for the redraw time
 */
export function scheduleDraw(draft, event) {
  if (event) pendingEvent = event;
  if (drawQueued) return;
  drawQueued = true;
  requestAnimationFrame(() => {
    drawQueued = false;
    const t0 = pendingEvent?.timeStamp;
    pendingEvent = null;
    for (const id of figureIds()) {
      const f = figure(id);
      const inView = visible.has(id) && (!draft || (visibleRatio.get(id) ?? 0) >= DRAFT_MIN_RATIO);
      if (inView && (f.dirty || draft)) drawFigure(id, draft);
    }
    if (t0 !== undefined) metricsLog.push(performance.now() - t0);
    if (!draft) refreshHidden();
  });
}

/** @type {string[] | null} the figures out of view still to refresh, one per idle moment */
let hiddenQueue = null;
/** @type {(() => void)[]} who waits for the refresh of the figures out of view to end */
const hiddenDone = [];

/**
 * The figures out of view (dirty: never drawn, or drawn before a change) drawn as drafts when
 * the page is idle, as after a change; resolves once none is left to draw.
 * @returns {Promise<void>}
 */
export function drawOutOfView() {
  return new Promise((resolve) => {
    hiddenDone.push(resolve);
    refreshHidden();
  });
}

/**
 * The figures out of view drawn as drafts when the page is idle, one at a time: their text
 * alternatives (and descriptions) then follow every change whether or not they are in view, at
 * a draft's accuracy (1e-4 of the axis), and a figure scrolled into view is drawn in full (a
 * draft leaves it dirty). Drafts, not full figures: a full sweep of an implausible car (a 10 lb
 * car carrying a 13,000 lb transformer, n_s = 5) takes 30 s for Fig. 10b alone, which would
 * hold the page; its draft 19 ms (Fig. 11's 3 s). A control moved again takes over.
 */
function refreshHidden() {
  const pending = hiddenQueue === null;
  // The figures shown, and those the model shows now though hidden (the extended car's filters
  // and modes after the model changed: shown when drawn); one shown that the model hides now is
  // hidden when its turn comes, without drawing.
  hiddenQueue = figureIds().filter((id) => id !== schema().front && !visible.has(id) && figure(id).dirty && (shownFor(id) || !figure(id).element.hidden));
  // body[data-offscreen]: "drawing" while figures out of view are refreshed, then "done".
  document.body.dataset.offscreen = hiddenQueue.length ? 'drawing' : 'done';
  if (!pending) return;
  const idle = window.requestIdleCallback ?? ((/** @type {() => void} */ f) => setTimeout(f, 50));
  const step = () => {
    if (drawQueued) return idle(step); // a redraw is due first
    const id = hiddenQueue?.shift();
    if (id === undefined) {
      hiddenQueue = null;
      document.body.dataset.offscreen = 'done';
      for (const done of hiddenDone.splice(0)) done();
      return;
    }
    if (figure(id).dirty && !visible.has(id)) drawFigure(id, true);
    idle(step);
  };
  idle(step);
}

/**
 * A frame's data → canvas pixel mapping; a point above the top (its curve cut there) maps to the
 * frame.
 * @param {Frame} frame
 */
export function toPixels(frame) {
  const { area_px: [l, t, r, b], x_range: [x0, x1], y_range: [y0, y1], log_axes: log } = frame;
  const tx = (/** @type {number} */ v) => (log ? Math.log(v) : v);
  return {
    x: (/** @type {number} */ v) => l + ((tx(v) - tx(x0)) / (tx(x1) - tx(x0))) * (r - l),
    y: (/** @type {number} */ v) => b - ((tx(Math.min(v, y1)) - tx(y0)) / (tx(y1) - tx(y0))) * (b - t),
  };
}

/**
 * Pointer position in data coordinates, and the nearest point of any series (with its canvas
 * pixel position `px`, `py`).
 * @param {Figure} f @param {number} px @param {number} py
 * @returns {{ d: number, s: Series, i: number, px: number, py: number } | null}
 */
export function nearestPoint(f, px, py) {
  const frame = /** @type {Frame} */ (f.frame);
  const { y_range: [y0], log_axes: log } = frame;
  const at = toPixels(frame);
  /** @type {{ d: number, s: Series, i: number, px: number, py: number } | null} */
  let best = null;
  for (const s of /** @type {Plot} */ (f.plot).series) {
    for (let i = 0; i < s.x.length; i++) {
      const y = s.y[i];
      if (y === null || (log && y <= 0) || y < y0) continue;
      // A point above the top is where its curve was cut: read out at the frame.
      const x = at.x(s.x[i]);
      const yy = at.y(y);
      const d = Math.hypot(x - px, yy - py);
      if (!best || d < best.d) best = { d, s, i, px: x, py: yy };
    }
  }
  return best;
}

/**
 * A point in words; one above the plot's top (its curve cut at the frame) says so, with the
 * curve's true maximum and where.
 * @param {Plot} plot @param {Series} s @param {number} i @param {Frame | null} [frame]
 */
export function describePoint(plot, s, i, frame) {
  const unit = plot.y_label.replace(/^.*\(/, '(');
  const text = `${s.name}: ${plot.x_label} ${fmtNum(s.x[i])}, ${fmtNum(s.y[i])} ${unit}`;
  const top = frame && !frame.log_axes ? frame.y_range[1] : Infinity;
  const y = s.y[i];
  if (y === null || y <= top) return text;
  let k = i;
  for (let j = 0; j < s.y.length; j++) if ((s.y[j] ?? -Infinity) > (s.y[k] ?? -Infinity)) k = j;
  return `${text}: ▲ off scale (axis top ${fmtNum(top)}; highest ${fmtNum(s.y[k])} at ${fmtNum(s.x[k])})`;
}

/**
 * The point of any series nearest a position (CSS px from the canvas's corner), if within 40 CSS
 * pixels.
 * @param {Figure} f @param {{ x: number, y: number }} at
 */
function nearestTo(f, at) {
  const dpr = f.canvas.width / f.canvas.clientWidth;
  const hit = nearestPoint(f, at.x * dpr, at.y * dpr);
  return hit && hit.d < 40 * dpr ? hit : null;
}

/** The position of a pointer event on a figure's canvas, CSS px. @param {Figure} f @param {MouseEvent} e */
function pointerAt(f, e) {
  const rect = f.canvas.getBoundingClientRect();
  return { x: e.clientX - rect.left, y: e.clientY - rect.top };
}

/** The point of any series nearest the pointer, if within 40 CSS pixels. @param {Figure} f @param {MouseEvent} e */
const nearestAt = (f, e) => nearestTo(f, pointerAt(f, e));

/** @param {string} id @param {MouseEvent} e */
function hover(id, e) {
  const f = figure(id);
  f.pointer = pointerAt(f, e);
  f.cursor = null;
  f.cursorX = null;
  followReadout(f);
}

/** No point read out: the readout and the marker cleared. @param {Figure} f */
function clearReadout(f) {
  f.pointer = null;
  f.cursor = null;
  f.cursorX = null;
  f.readout.textContent = ' ';
  f.marker.hidden = true;
}

/**
 * The readout and its marker for what is read out now (a resting pointer's nearest point, or the
 * keyboard's point), after a hover, a key or a redraw: a control changed under a still pointer
 * reads out the new curves there, or clears when no point is near any more.
 * @param {Figure} f
 */
function followReadout(f) {
  if (!f.plot || !f.frame || (!f.pointer && f.cursor === null)) {
    if (f.pointer || f.cursor !== null) clearReadout(f);
    return;
  }
  /** @type {{ s: Series, i: number, px: number, py: number } | null} */
  let hit = null;
  if (f.pointer) hit = nearestTo(f, f.pointer);
  else {
    const s = f.plot.series.find((x) => !x.faint) || f.plot.series[0];
    let i = Math.min(/** @type {number} */ (f.cursor), s.x.length - 1);
    // The same x after a redraw at another resolution (a draft, then the full figure).
    const cx = f.cursorX;
    if (cx !== null && s.x[i] !== cx) i = s.x.reduce((k, x, j) => (Math.abs(x - cx) < Math.abs(s.x[k] - cx) ? j : k), 0);
    const y = s.y[i];
    if (i >= 0 && y !== null) {
      f.cursor = i;
      const at = toPixels(f.frame);
      hit = { s, i, px: at.x(s.x[i]), py: at.y(y) };
    }
  }
  if (!hit) {
    f.readout.textContent = ' ';
    f.marker.hidden = true;
    return;
  }
  f.readout.textContent = describePoint(f.plot, hit.s, hit.i, f.frame);
  const dpr = f.canvas.width / f.canvas.clientWidth;
  f.marker.style.left = `${f.canvas.offsetLeft + hit.px / dpr}px`;
  f.marker.style.top = `${f.canvas.offsetTop + hit.py / dpr}px`;
  f.marker.hidden = false;
}

/**
 * The keyboard's step along a plot's first drawn series from the point `at` (arrow keys a
 * hundredth of it, Home and End its ends): `{ s, i }`, or null for another key (or no plot).
 * @param {Plot | null} plot @param {number | null} at @param {KeyboardEvent} e
 */
export function cursorStep(plot, at, e) {
  if (!plot || !['ArrowLeft', 'ArrowRight', 'Home', 'End'].includes(e.key)) return null;
  e.preventDefault();
  const s = plot.series.find((x) => !x.faint) || plot.series[0];
  const n = s.x.length;
  const step = Math.max(1, Math.round(n / 100));
  const i = Math.min(at ?? 0, n - 1);
  const to = { ArrowLeft: Math.max(0, i - step), ArrowRight: Math.min(n - 1, i + step), Home: 0, End: n - 1 };
  return { s, i: to[/** @type {'Home'} */ (e.key)] };
}

/** Arrow keys walk along the figure's first drawn series, for keyboard users. @param {string} id @param {KeyboardEvent} e */
function keyCursor(id, e) {
  const f = figure(id);
  const c = cursorStep(f.plot, f.cursor, e);
  if (!c) return;
  const { s, i } = c;
  f.cursor = i;
  f.cursorX = s.x[i];
  f.pointer = null;
  f.readout.setAttribute('aria-live', 'polite');
  followReadout(f);
}

/** @param {string} name @param {Blob | null} blob */
export function download(name, blob) {
  const url = URL.createObjectURL(/** @type {Blob} */ (blob));
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** The compare's view of figure `id` (its ghosts and fixed axes), if the compare is loaded. @param {string} id */
export const compareView = (id) => compare?.view(id);

/** Whether a figure's canvas is on screen now. @param {string} id */
export function onScreen(id) {
  const r = figure(id).canvas.getBoundingClientRect();
  return r.bottom > 0 && r.top < innerHeight;
}
