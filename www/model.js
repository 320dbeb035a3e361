// @ts-check
// "The model" (issue 12), loaded after the page is ready: the car of the paper's Fig. 2 (or the
// extended car with its bogies, axles and pitch), drawn by the core's figures layer on demand
// (railcar_extra's draw_model) so that the first load stays within its budget. It follows the
// state: x_t, x_g, 2a … move the drawn parts. Each symbol's label is a button over the canvas,
// at the box the core returns with its state key: activating it focuses that control. The
// buttons form one toolbar (one Tab stop; the arrow keys move between them).

import { el } from './dom.js';
import { getState, onStateChange } from './state.js';
import { errorText, extraModule } from './session.js';
import { textScalePercent } from './figures.js';

/** Height over width of the drawing (the core’s nominal 640 × 240). */
const ASPECT = 0.375;
/** A label's button: transparent over the drawn label, which shows through. */
const LABEL_STYLE = 'position:absolute;pointer-events:auto;margin:0;padding:0;border:0;border-radius:3px;background:transparent;cursor:pointer';
const HOVER_RING = '0 0 0 2px #1d4ed8';
/** Above this text scale (a percentage) the drawing grows taller in proportion. */
const STRETCH_FROM_PERCENT = 120;

/**
 * @typedef {{ symbol: string, text: string, name: string, key: string, box_px: number[] }} LabelBox
 * @typedef {{ width_px: number, height_px: number, labels: LabelBox[], marks_px: any, font_px: number }} DiagramFrame
 */

/** The last drawing, read by the browser tests. @type {{ diagram: any, frame: DiagramFrame } | null} */
export let drawn = null;
/** @type {any} */
let extra = null;
let queued = false;
let current = 0; // the toolbar's Tab stop

const figure = () => /** @type {HTMLElement} */ (document.getElementById('model-figure'));
const canvas = () => /** @type {HTMLCanvasElement} */ (figure().querySelector('canvas'));
const bar = () => /** @type {HTMLElement} */ (figure().querySelector('.model-labels'));

/** Loads the on-demand module and draws the model; redraws on every change of the state. */
export async function start() {
  const f = figure();
  if (!f) return;
  // index.html holds only the figure and its heading (the first load stays small): the rest here.
  // Styled here, not in style.css, which every visit loads.
  const wrap = el('div', { class: 'model-wrap', style: 'position:relative' });
  wrap.append(
    el('canvas', { role: 'img', 'aria-label': 'The model', style: 'display:block;width:100%;height:auto' }),
    el('div', { class: 'model-labels', role: 'toolbar', 'aria-label': 'the model’s symbols: each goes to its control (arrow keys move between them)', style: 'position:absolute;inset:0;pointer-events:none' }),
  );
  const tools = el('div', { class: 'tools', role: 'group', 'aria-label': 'export the model' });
  tools.append(el('button', { type: 'button', 'data-model-export': 'svg' }, 'SVG'), el('button', { type: 'button', 'data-model-export': 'png' }, 'PNG'));
  const caption = el('figcaption');
  caption.append(el('p', { class: 'desc' }), tools);
  f.append(wrap, caption);
  extra = await extraModule();
  document.body.dataset.extended = 'ready';
  draw();
  onStateChange(schedule);
  new ResizeObserver(schedule).observe(canvas());
  bar().addEventListener('keydown', onKey);
  for (const b of f.querySelectorAll('button[data-model-export]')) {
    b.addEventListener('click', () => exportAs(/** @type {HTMLElement} */ (b).dataset.modelExport ?? '').catch((e) => {
      /** @type {HTMLElement} */ (f.querySelector('.desc')).textContent = `Export failed: ${errorText(e)}`;
    }));
  }
  f.dataset.drawn = 'true';
}

function schedule() {
  if (queued) return;
  queued = true;
  requestAnimationFrame(() => {
    queued = false;
    draw();
  });
}

/** The control a label leads to: the field of its key, or its select. @param {string} key */
export function controlOf(key) {
  return document.getElementById(`field-${key}`) ?? document.getElementById(key);
}

/**
 * The drawing's height over its width at a text scale of `percent`: larger text (a phone, a
 * projector) gets a taller drawing, the core stretching its stack.
 * @param {number} percent
 */
const aspectOf = (percent) => ASPECT * Math.max(1, percent / STRETCH_FROM_PERCENT);

function draw() {
  const c = canvas();
  const dpr = window.devicePixelRatio || 1;
  const percent = textScalePercent(c.clientWidth, document.body.dataset.presentation === 'true');
  const aspect = aspectOf(percent);
  const w = Math.max(200, Math.round(c.clientWidth * dpr));
  const h = Math.round(w * aspect);
  if (c.width !== w || c.height !== h) {
    c.width = w;
    c.height = h;
  }
  c.style.aspectRatio = `1 / ${aspect.toFixed(4)}`;
  c.dataset.textScale = String(percent);
  const desc = /** @type {HTMLElement} */ (figure().querySelector('.desc'));
  let res;
  try {
    res = extra.draw_model(c, getState());
  } catch (e) {
    // A car the model cannot take: its field says why; the drawing says it is not drawn.
    c.getContext('2d')?.clearRect(0, 0, c.width, c.height);
    desc.textContent = `Not drawn for this car: ${errorText(e)}`;
    bar().replaceChildren();
    drawn = null;
    return;
  }
  drawn = res;
  const { diagram, frame } = res;
  c.setAttribute('aria-label', `${diagram.title}. ${diagram.description}`);
  desc.textContent = diagram.description;
  const scale = c.clientWidth / w; // canvas pixels to CSS pixels
  current = Math.min(current, frame.labels.length - 1);
  bar().replaceChildren(...frame.labels.map((l, i) => {
    const [x, y, bw, bh] = l.box_px;
    const b = el('button', {
      type: 'button',
      class: 'model-label',
      'data-key': l.key,
      'data-symbol': l.symbol,
      tabindex: i === current ? '0' : '-1',
      'aria-label': `${l.text}: ${l.name}. Go to its control`,
      title: `${l.name}: go to its control`,
      style: `${LABEL_STYLE};left:${(x * scale).toFixed(1)}px;top:${(y * scale).toFixed(1)}px;width:${(bw * scale).toFixed(1)}px;height:${(bh * scale).toFixed(1)}px`,
    });
    const ring = (/** @type {boolean} */ on) => (b.style.boxShadow = on ? HOVER_RING : '');
    b.addEventListener('pointerenter', () => ring(true));
    b.addEventListener('pointerleave', () => ring(false));
    b.addEventListener('click', () => goTo(l.key));
    b.addEventListener('focus', () => (current = i));
    return b;
  }));
}

/** Focuses the control of `key`, its extended group shown if need be. @param {string} key */
function goTo(key) {
  const target = controlOf(key);
  if (!(target instanceof HTMLElement)) return;
  target.scrollIntoView({ block: 'center' });
  target.focus({ preventScroll: true });
  // The field's row is marked for a moment, so the eye finds it.
  const field = target.closest('.field') ?? target.closest('label');
  if (field instanceof HTMLElement) {
    field.style.outline = HOVER_RING.replace('0 0 0 2px', '2px solid');
    setTimeout(() => (field.style.outline = ''), 1500);
  }
}

/** Arrow keys, Home and End move along the labels (a toolbar). @param {KeyboardEvent} e */
function onKey(e) {
  const buttons = [...bar().querySelectorAll('button')];
  if (!buttons.length) return;
  let i = buttons.indexOf(/** @type {HTMLButtonElement} */ (document.activeElement));
  if (i < 0) i = current;
  if (e.key === 'ArrowRight' || e.key === 'ArrowDown') i = (i + 1) % buttons.length;
  else if (e.key === 'ArrowLeft' || e.key === 'ArrowUp') i = (i - 1 + buttons.length) % buttons.length;
  else if (e.key === 'Home') i = 0;
  else if (e.key === 'End') i = buttons.length - 1;
  else return;
  e.preventDefault();
  for (const [j, b] of buttons.entries()) b.tabIndex = j === i ? 0 : -1;
  current = i;
  buttons[i].focus();
}

/**
 * The model as a PNG at `scale` times its CSS size (the compare bar's PNG size, as the figures'
 * PNGs), drawn again by the core on an offscreen canvas of that size with the page's text
 * scale, not the screen's bitmap scaled. @param {number} scale @returns {Promise<Blob | null>}
 */
export function modelPng(scale) {
  const c = /** @type {HTMLCanvasElement} */ (el('canvas'));
  const percent = Number(canvas().dataset.textScale) || 100;
  c.width = Math.max(200, Math.round(canvas().clientWidth * scale));
  c.height = Math.round(c.width * aspectOf(percent));
  c.dataset.textScale = String(percent);
  extra.draw_model(c, getState());
  return new Promise((resolve) => c.toBlob(resolve, 'image/png'));
}

/**
 * Downloads the model as SVG (drawn by the core's SVG backend) or PNG (railcar-model@Nx.png at
 * the chosen scale, carrying the state's parameters in an iTXt chunk as every figure's PNG:
 * report.js withNotes). @param {string} kind
 */
async function exportAs(kind) {
  /** @param {Blob | null} blob @param {string} name */
  const save = (blob, name) => {
    if (!blob) return;
    const url = URL.createObjectURL(blob);
    const a = el('a', { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  };
  if (kind === 'svg') return save(new Blob([extra.model_svg(getState(), 1280, 512)], { type: 'image/svg+xml' }), 'railcar-model.svg');
  const scale = Number(/** @type {HTMLSelectElement | null} */ (document.querySelector('#png-scale'))?.value) || 1;
  const { withNotes } = await import('./report.js');
  save(await withNotes(await modelPng(scale)), `railcar-model${scale === 1 ? '' : `@${scale}x`}.png`);
}

