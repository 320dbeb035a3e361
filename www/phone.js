// @ts-check
// The phone layout (issue 12): on a narrow screen the controls stack above the figures, so the
// figure in use (the link's `view`) is docked at the top of the viewport (position: sticky) while
// the controls scroll beneath it, with a picker of which figure is docked. The figure's own
// element is moved into the dock (its canvas, readout and text alternative go with it) and back
// to its place in the list when the screen widens, in presentation mode (one figure per screen
// already) or when "none" is picked; docked, its canvas is taller (a long axis label fits at the
// phone's text size), and the walkthrough's drawer lower, a focused control kept between them.
// Fetched once the page is ready, only on a narrow screen.

import { dom, el } from './dom.js';
import { getState, onStateChange, schema, setState } from './state.js';
import { drawFigure, figureElement, figureIds, figures, markAllDirty, scheduleDraw, textScalePercent } from './figures.js';
import { scheduleHash } from './links.js';

/** The width below which the layout is one column (style.css's breakpoint). */
export const PHONE_QUERY = '(max-width: 760px)';

/** The walkthrough's drawer's height, at most, beside a docked figure (45vh without one). */
const DRAWER_MAX_VH = 36;

const PHONE_CSS = `
/* --- the phone layout (issue 12): the figure in use docked at the top ---------------------- */
.dock {
  position: sticky; top: 0; z-index: 4; background: #fff; border-bottom: 1px solid var(--line);
  padding: 0.2rem 0.4rem 0; box-shadow: 0 2px 6px rgb(0 0 0 / 10%);
}
.dock[hidden] { display: none; }
.dock-bar { display: flex; gap: 0.4rem; align-items: center; font-size: 0.85rem; }
.dock-bar select { flex: 1; min-width: 0; font-size: 0.85rem; }
.dock .figure { border: 0; padding: 0; }
.dock .figure figcaption { display: none; }
.dock .readout { min-height: 1.2em; font-size: 0.8rem; }
body[data-dock=on][data-walk=open] .walk-panel { max-height: ${DRAWER_MAX_VH}vh; }
body[data-dock=on][data-walk=open] .layout { padding-bottom: ${DRAWER_MAX_VH + 1}vh; }
.dock-slot { margin: 0; padding: 0.6rem; border: 1px dashed var(--line); border-radius: 6px; color: var(--muted); font-size: 0.85rem; }
@media print { .dock { position: static; box-shadow: none; } .dock-bar { display: none; } }
`;

/**
 * The room, CSS px, the docked canvas keeps beyond its vertical axis label's length: the title,
 * the horizontal axis and the margins (the core centres the label on the plotting area).
 */
const LABEL_ROOM_CSS_PX = 44;
/** The room of a top axis, the core's nominal px (draw.rs: top_x_label_area_size 40). */
const TOP_AXIS_NOMINAL_PX = 40;
/** The list's canvas shape, height over width (figures.js sizeCanvas). */
const LIST_ASPECT = 0.62;

/**
 * A figure's canvas's height over its width on the phone, docked or in the list: the list's,
 * or taller where the vertical axis label would not fit at the plot text the core draws on the
 * phone (11 CSS px, which it does not shrink below): "peak acceleration / track displacement
 * (g per ft)" on Fig. 4 was cut at the top, docked and in the list. The label measured in the
 * canvas font at the core's size for this canvas (10 px scaled by its width over 640 and its
 * text scale).
 * @param {string} id @param {HTMLCanvasElement} canvas
 */
function labelAspect(id, canvas) {
  const plot = figures.get(id)?.plot;
  const width = Math.max(1, canvas.clientWidth);
  // One of the core's nominal text pixels in CSS px on this canvas.
  const unit = (width / 640) * (textScalePercent(width, false) / 100);
  const ctx = /** @type {CanvasRenderingContext2D} */ (document.createElement('canvas').getContext('2d'));
  ctx.font = `${10 * unit}px sans-serif`;
  // A second axis along the top (Fig. 7's wavelengths) moves the plotting area, and the label, down.
  const room = LABEL_ROOM_CSS_PX + (plot?.reciprocal_x_label ? TOP_AXIS_NOMINAL_PX * unit : 0);
  const need = (ctx.measureText(plot?.y_label ?? '').width + room) / width;
  return Math.min(1, Math.max(LIST_ASPECT, need)).toFixed(3);
}

/** @type {HTMLElement | null} */
let dock = null;
/** @type {HTMLSelectElement | null} */
let picker = null;
/** @type {{ id: string, slot: HTMLElement } | null} the docked figure and its place in the list */
let docked = null;
/** Whether "none" was picked: the dock stays empty until a figure is picked again. */
let off = false;
const media = window.matchMedia(PHONE_QUERY);

/** The figures that can be docked now (shown, not the front), in the page's order. */
const dockable = () => figureIds().filter((id) => id !== schema().front && !figureElement(id)?.hidden);

/** The figure the dock should hold now, or null. */
function wanted() {
  if (!media.matches || off || document.body.dataset.presentation === 'true') return null;
  const ids = dockable();
  const view = getState().view;
  return ids.includes(view) ? view : null;
}

/** The picker's options: every dockable figure by its title, and "none". */
function fillPicker() {
  const p = /** @type {HTMLSelectElement} */ (picker);
  const ids = dockable();
  const names = ids.map((id) => {
    const title = figures.get(id)?.plot?.title ?? '';
    return title ? `Fig. ${id}: ${title.replace(/^Fig(ure|\.)\s*\S+\s*[:.]?\s*/i, '')}` : `Fig. ${id}`;
  });
  const had = [...p.options].map((o) => o.value);
  if (had.join() === [...ids, ''].join()) {
    // The same figures: their titles renamed in place (an open picker stays as it is).
    names.forEach((name, i) => {
      if (p.options[i].textContent !== name) p.options[i].textContent = name;
    });
  } else {
    p.replaceChildren(...ids.map((id, i) => el('option', { value: id }, names[i])), el('option', { value: '' }, 'none (the figures below)'));
  }
  p.value = docked?.id ?? '';
}

/** Puts the docked figure back in its place in the list. */
function undock() {
  if (!docked) return;
  const f = figureElement(docked.id);
  if (f) docked.slot.replaceWith(f);
  else docked.slot.remove();
  docked = null;
}

/** Docks what the state and the screen ask for (nothing on a wide screen), and redraws. */
export function syncDock() {
  if (!dock) return;
  const id = wanted();
  const was = docked?.id ?? null;
  if (id !== was) {
    undock();
    if (id) {
      const f = /** @type {HTMLElement} */ (figureElement(id));
      const slot = el('p', { class: 'dock-slot', 'data-for': id }, `Fig. ${id} is docked at the top of the screen.`);
      f.replaceWith(slot);
      dock.append(f);
      docked = { id, slot };
    }
    // The canvas changed its width: every figure is sized and drawn again.
    markAllDirty();
    scheduleDraw(false);
  }
  if (fitCanvases().length) {
    markAllDirty();
    scheduleDraw(false);
  }
  dock.hidden = !media.matches || document.body.dataset.presentation === 'true';
  document.body.dataset.dock = docked ? 'on' : 'off';
  fillPicker();
  padScroll();
}

/**
 * Every shown figure's canvas, docked or in the list, shaped to its vertical axis label
 * (labelAspect: a figure, the units; the list's shape where that fits); on a wide screen or in
 * presentation mode the list's shape. Returns the figures whose shape changed. A figure's
 * label is known once it is drawn (an extended car's by the on-demand module, after the dock
 * took it: the modes' "normalised deflection, each mode 2.5 above the last" was cut at both
 * ends in the list's shape).
 */
function fitCanvases() {
  const phone = media.matches && document.body.dataset.presentation !== 'true';
  const list = LIST_ASPECT.toFixed(3);
  /** @type {string[]} */
  const changed = [];
  for (const id of figureIds()) {
    const canvas = figureElement(id)?.querySelector('canvas');
    if (!canvas || id === schema().front || figureElement(id)?.hidden) continue;
    const aspect = phone && figures.get(id)?.plot ? labelAspect(id, canvas) : list;
    if ((canvas.dataset.aspect ?? list) === aspect) continue;
    if (aspect === list) delete canvas.dataset.aspect;
    else canvas.dataset.aspect = aspect;
    changed.push(id);
  }
  return changed;
}

/**
 * After figures were drawn (their canvases' aria-labels set, figures.js drawFigure): the
 * canvases refitted to the labels just drawn, and each whose shape changed drawn again at once,
 * in the same task (a mutation observer's callback runs before the frame is painted), as a
 * draft if its draw was one: a label cut by the former shape is never shown (refitted at the
 * next frame, p8 saw it so under load). Then the picker's titles.
 */
function afterDraw() {
  for (const id of fitCanvases()) {
    const f = figures.get(id);
    drawFigure(id, !!f?.dirty);
  }
  if (picker) fillPicker();
}

/**
 * Focusing a control scrolls it into view below the dock, not under it, and above the
 * walkthrough's drawer when it is open.
 */
function padScroll() {
  const h = dock && !dock.hidden ? dock.offsetHeight : 0;
  const root = document.documentElement.style;
  root.scrollPaddingTop = h ? `${h + 8}px` : '';
  const drawer = /** @type {HTMLElement | null} */ (document.querySelector('.walk-panel'));
  const open = h && drawer && !drawer.hidden && document.body.dataset.walk === 'open';
  root.scrollPaddingBottom = open ? `${drawer.offsetHeight + 8}px` : '';
}

/** Builds the dock before the layout (once) and keeps it in step with the state and the screen. */
export function startPhone() {
  if (dock) return syncDock();
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(PHONE_CSS);
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  dock = el('section', { id: 'dock', class: 'dock', 'aria-label': 'Docked figure' });
  picker = /** @type {HTMLSelectElement} */ (el('select', { id: 'dock-pick' }));
  const label = el('label', { for: 'dock-pick' }, 'Docked');
  const bar = el('div', { class: 'dock-bar' });
  bar.append(label, picker);
  dock.append(bar);
  /** @type {HTMLElement} */ (document.querySelector('.layout')).before(dock);
  picker.addEventListener('change', () => {
    const id = /** @type {HTMLSelectElement} */ (picker).value;
    off = id === '';
    if (id) {
      setState({ view: id });
      scheduleHash();
    }
    syncDock();
  });
  onStateChange((_, patch) => {
    if ('view' in patch || 'present' in patch || 'model' in patch || 'units' in patch) {
      if ('view' in patch && patch.view && patch.view !== docked?.id) off = false;
      queueMicrotask(syncDock);
    }
  });
  // A link read (replaceState tells no listener), presentation mode and the screen's width.
  window.addEventListener('hashchange', () => queueMicrotask(syncDock));
  new MutationObserver(() => syncDock()).observe(document.body, { attributes: true, attributeFilter: ['data-presentation', 'data-walk'] });
  media.addEventListener('change', syncDock);
  // Each draw of a figure sets its canvas's aria-label (figures.js drawFigure): its label, and
  // its title for the picker (filled before the figures are drawn), are known then.
  for (const where of [dock, dom.figureList]) new MutationObserver(afterDraw).observe(where, { subtree: true, attributes: true, attributeFilter: ['aria-label'] });
  new ResizeObserver(padScroll).observe(dock);
  syncDock();
}
