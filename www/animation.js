// @ts-check
// The car animated (issue 13), fetched on first use (ride.js imports it with its panel): the
// last ride's car running over its track (ride.js's lastRide(): the result's `animation`, the
// coordinates the worker recorded, at most 60 frames per simulated second) or a mode of the car
// oscillating at its frequency, both drawn from the on-demand module's CarAnimation: every
// frame's geometry (the body bending and pitching, the bogies with their axles and primary
// springs, the secondary springs, the transformer on its spring, the track under the car) comes
// from the core in feet, and this module only maps feet to pixels and strokes it. Played at the
// display's frame rate (requestAnimationFrame, time-based), slowed by a speed factor; a time
// slider; an exaggeration factor. A ride plays when it arrives, a mode when it is chosen; under
// prefers-reduced-motion nothing plays until asked.

import { el } from './dom.js';
import { getState } from './state.js';
import { errorText, extraModule, shown, unitOf } from './session.js';
import { lastRide } from './ride.js';
import { fmtNum } from './units.js';

/** The speed factors offered (slow motion for a class). */
const SPEEDS = [0.05, 0.1, 0.25, 0.5, 1];
/** Drawn room above the roof and below the rail, ft (the exaggerated motion's). */
const PAD_FT = 3;
/** Per-frame drawing costs kept for frameTimes(), ms. */
const KEEP = 600;

const COLOURS = { body: '#d6dce6', ink: '#1e1e1e', track: '#5a4a3a', bogie: '#787878', transformer: '#c4e2c8', spring: '#1e5ac8' };

/** @type {any} the panel's elements */
let ui = null;
/** @type {any} the CarAnimation shown */
let anim = null;
/** @type {any} its info() */
let info = null;
/** @type {any} the ride result it was made from */
let rideShown = null;
let t = 0;
/** Whether the car drawn has a transformer. */
let hasTransformer = false;
let playing = false;
let rafId = 0;
let lastNow = 0;
/** @type {number[]} */
const costs = [];

const reduceMotion = () => window.matchMedia('(prefers-reduced-motion: reduce)').matches;

/** Frames drawn since the module loaded (frameTimes keeps the last KEEP of them). */
let drawnCount = 0;

/** The last frames' drawing costs (the core's frame and the canvas strokes), ms. */
export const frameTimes = () => costs.slice();

/** How many frames have been drawn (a reader takes frameTimes' last ones since its count). */
export const framesDrawn = () => drawnCount;

/** The animation's state, for a reader (a test). */
export const animationState = () => ({ t, playing, kind: info?.kind ?? null, duration_s: info?.duration_s ?? 0, scale: scale(), speed: speed() });

const scale = () => Number(ui?.scale.value) || 1;
const speed = () => Number(ui?.speed.value) || 1;

/** The panel, built once after the ride panel. */
function build() {
  const host = /** @type {HTMLElement} */ (document.getElementById('ride'));
  const panel = el('section', { id: 'animation-panel', class: 'animation', 'aria-labelledby': 'animation-title' });
  const title = el('h3', { id: 'animation-title' }, 'The car animated');
  const source = /** @type {HTMLSelectElement} */ (el('select', { id: 'animation-source', name: 'animation-source' }));
  const sourceLabel = el('label', { for: 'animation-source' }, 'Show');
  const play = /** @type {HTMLButtonElement} */ (el('button', { type: 'button', id: 'animation-play', 'aria-pressed': 'false' }, 'Play'));
  const slider = /** @type {HTMLInputElement} */ (el('input', { type: 'range', id: 'animation-time', name: 'animation-time', min: '0', max: '1', step: 'any', value: '0' }));
  const sliderLabel = el('label', { for: 'animation-time' }, 'Time (s)');
  const speedSelect = /** @type {HTMLSelectElement} */ (el('select', { id: 'animation-speed', name: 'animation-speed' }));
  for (const s of SPEEDS) speedSelect.append(el('option', { value: String(s) }, `${s}×`));
  speedSelect.value = '0.25';
  const speedLabel = el('label', { for: 'animation-speed' }, 'Speed');
  const scaleInput = /** @type {HTMLInputElement} */ (el('input', { type: 'number', id: 'animation-scale', name: 'animation-scale', min: '1', max: '10000', step: 'any', inputmode: 'decimal', value: '50' }));
  const scaleLabel = el('label', { for: 'animation-scale' }, 'Displacements × (exaggeration)');
  const scaleError = el('span', { class: 'field-error', role: 'alert' });
  const canvas = /** @type {HTMLCanvasElement} */ (el('canvas', { id: 'animation-canvas', role: 'img', 'aria-labelledby': 'animation-title', 'aria-describedby': 'animation-desc' }));
  canvas.style.width = '100%';
  canvas.style.display = 'block';
  const readout = el('output', { id: 'animation-readout', for: 'animation-time' });
  const desc = el('p', { class: 'description', id: 'animation-desc' });
  const status = el('p', { class: 'note', id: 'animation-status', role: 'status' });
  const row1 = el('div', { class: 'row' });
  row1.append(sourceLabel, source);
  const row2 = el('div', { class: 'row buttons' });
  row2.append(play, speedLabel, speedSelect, scaleLabel, scaleInput, scaleError);
  const row3 = el('div', { class: 'row' });
  row3.append(sliderLabel, slider, readout);
  panel.append(title, row1, canvas, row2, row3, desc, status);
  host.append(panel);
  source.addEventListener('change', () => choose(source.value, true));
  source.addEventListener('focus', () => refreshModes());
  play.addEventListener('click', () => (playing ? pause() : start()));
  slider.addEventListener('input', () => {
    t = Number(slider.value) || 0;
    render();
  });
  speedSelect.addEventListener('change', () => describe());
  scaleInput.addEventListener('change', () => {
    const v = Number(scaleInput.value);
    const bad = !(v > 0 && v <= 10000);
    scaleError.textContent = bad ? `the exaggeration must be a number with 0 < value ≤ 10000, got ${scaleInput.value}` : '';
    scaleInput.setAttribute('aria-invalid', String(bad));
    if (bad) scaleInput.value = String(ui.goodScale);
    else ui.goodScale = v;
    render();
  });
  ui = { panel, source, play, slider, speed: speedSelect, scale: scaleInput, scaleError, canvas, readout, desc, status, goodScale: 50 };
  // A new ride (ride.js marks it on the body) replaces the one shown; the ride panel closed
  // closes this one.
  new MutationObserver(() => {
    if (document.body.dataset.ride === 'done' && lastRide()?.result !== rideShown) refreshRide();
  }).observe(document.body, { attributes: true, attributeFilter: ['data-ride'] });
  const ridePanel = document.getElementById('ride-panel');
  if (ridePanel) {
    new MutationObserver(() => {
      panel.hidden = ridePanel.hidden;
      if (panel.hidden) pause();
    }).observe(ridePanel, { attributes: true, attributeFilter: ['hidden'] });
  }
  new ResizeObserver(() => render()).observe(canvas);
}

/** The source list: the last ride (if any) and the car's modes (the current state's). */
async function refreshModes() {
  const m = await extraModule();
  /** @type {any[]} */
  let modes = [];
  try {
    modes = m.animation_modes(getState());
  } catch (e) {
    ui.status.textContent = `The modes: ${errorText(e)}`;
  }
  const keep = ui.source.value;
  const options = [];
  if (lastRide()) options.push(el('option', { value: 'ride' }, 'the last ride: the car running over its track'));
  for (const mode of modes) options.push(el('option', { value: `mode-${mode.index}` }, mode.label));
  ui.source.replaceChildren(...options);
  if ([...ui.source.options].some((o) => o.value === keep)) ui.source.value = keep;
}

/** The last ride shown (its frames from lastRide()), not played under reduced motion. */
async function refreshRide() {
  await refreshModes();
  if (lastRide()) {
    ui.source.value = 'ride';
    await choose('ride', true);
  }
}

/**
 * Shows the ride or mode `value` ("ride", "mode-N"), playing it if `play` (a choice or a new
 * ride) unless reduced motion is asked for. @param {string} value @param {boolean} play
 */
async function choose(value, play) {
  const m = await extraModule();
  pause();
  try {
    const r = lastRide();
    const next = value === 'ride' && r ? m.CarAnimation.ride(r.state, r.result.animation) : m.CarAnimation.mode(getState(), Number(value.replace('mode-', '')) || 0);
    anim?.free();
    anim = next;
    info = anim.info();
    rideShown = value === 'ride' ? r?.result : null;
    ui.status.textContent = '';
  } catch (e) {
    ui.status.textContent = `Animation refused: ${errorText(e)}`;
    return;
  }
  t = 0;
  ui.slider.max = String(info.duration_s);
  ui.slider.step = info.frame_s > 0 ? String(info.frame_s) : String(info.duration_s / 100);
  ui.goodScale = info.suggested_scale;
  ui.scale.value = String(info.suggested_scale);
  ui.scaleError.textContent = '';
  ui.scale.setAttribute('aria-invalid', 'false');
  render();
  if (play && !reduceMotion()) start();
}

function start() {
  if (!anim) return;
  playing = true;
  ui.play.textContent = 'Pause';
  ui.play.setAttribute('aria-pressed', 'true');
  lastNow = performance.now();
  cancelAnimationFrame(rafId);
  rafId = requestAnimationFrame(tick);
  describe();
}

function pause() {
  playing = false;
  cancelAnimationFrame(rafId);
  if (!ui) return;
  ui.play.textContent = 'Play';
  ui.play.setAttribute('aria-pressed', 'false');
  describe();
}

/** One display frame: the time advanced by the wall time since the last, × the speed. @param {number} now */
function tick(now) {
  if (!playing) return;
  const dt = Math.max(0, Math.min(0.25, (now - lastNow) / 1000));
  lastNow = now;
  const d = info.duration_s;
  t += dt * speed();
  if (t > d) t = info.kind === 'mode' ? t % d : 0;
  ui.slider.value = String(t);
  render();
  rafId = requestAnimationFrame(tick);
}

/** The canvas sized to its width, the drawing's aspect. */
function sizeCanvas() {
  const c = ui.canvas;
  const [x0, x1] = info.layout.x_range_ft;
  const [y0, y1] = info.layout.y_range_ft;
  const aspect = (y1 - y0 + 2 * PAD_FT) / (x1 - x0);
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(200, Math.round((c.clientWidth || 640) * dpr));
  const h = Math.round(w * aspect);
  if (c.width !== w || c.height !== h) {
    c.width = w;
    c.height = h;
  }
  c.style.aspectRatio = `${w} / ${h}`;
}

/** Draws the frame at t and updates the readout. */
function render() {
  if (!ui || !anim) return;
  const t0 = performance.now();
  let f;
  try {
    f = anim.frame(t, scale());
  } catch (e) {
    ui.status.textContent = `Animation: ${errorText(e)}`;
    pause();
    return;
  }
  hasTransformer = f.transformer.length === 4;
  sizeCanvas();
  draw(f);
  costs.push(performance.now() - t0);
  drawnCount++;
  if (costs.length > KEEP) costs.splice(0, costs.length - KEEP);
  ui.readout.textContent = `t = ${fmtNum(t, 3)} s of ${fmtNum(info.duration_s, 3)} s`;
  ui.slider.setAttribute('aria-valuetext', `${fmtNum(t, 3)} seconds`);
  if (!playing) describe();
}

/** The text alternative: what is shown, at which time, speed and scale. */
function describe() {
  if (!ui || !info) return;
  const lay = info.layout;
  const what = info.kind === 'ride'
    ? `The last ride: the car running at ${fmtNum(shown('speed', info.speed_mph), 3)} ${unitOf('speed')} over its track, its front end on the left (it runs to the left, the track scrolling to the right). ${lay.in_phase ? 'Every axle reads the same input (the paper’s model, or the delay off), so the track is drawn as that input, level under the whole car.' : 'Each axle sits on the track profile at its own position.'}`
    : `${info.mode.label}: the car oscillating in this mode at its damped frequency ${fmtNum(info.mode.damped_f_hz || info.mode.f_hz, 4)} Hz, drawn without its decay${info.mode.decay_per_cycle === null ? ' (an overdamped mode: shown decaying from its shape, then again)' : ` (it loses ${fmtNum(100 * info.mode.decay_per_cycle, 3)} % of its amplitude per cycle)`}, its largest displacement 1 in (25.4 mm) before exaggeration.`;
  ui.desc.textContent = `${what} The body moves as z(x) = z + (x − L/2)θ + φ(x)q_B (bounce, pitch, bending), the bogies bounce${lay.primary ? ' and pitch on their primary springs' : ' on their axles (massless, a rigid primary)'}, the secondary springs at the truck centres${hasTransformer ? ', the transformer on its spring under the body' : ''}; the view follows the track’s straight line under the car. Time ${fmtNum(t, 3)} s of ${fmtNum(info.duration_s, 3)} s, played at ${speed()}× speed, ${playing ? 'playing' : 'paused'}; displacements × ${fmtNum(scale(), 4)} (lengths along the car to scale, heights schematic).`;
}

/**
 * Draws a frame: feet to pixels (one scale both ways), then the track, the wheels, the
 * springs, the bogies, the transformer and the body. @param {any} f the core's frame
 */
function draw(f) {
  const c = ui.canvas;
  const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
  const [x0, x1] = info.layout.x_range_ft;
  const [, y1] = info.layout.y_range_ft;
  const k = c.width / (x1 - x0);
  const px = (/** @type {number} */ x) => (x - x0) * k;
  const py = (/** @type {number} */ y) => (y1 + PAD_FT - y) * k;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, c.width, c.height);
  ctx.lineJoin = 'round';
  // The track.
  ctx.strokeStyle = COLOURS.track;
  ctx.lineWidth = Math.max(2, 0.25 * k);
  polyline(ctx, f.track, px, py);
  // The wheels.
  const r = info.layout.wheel_radius_ft * k;
  ctx.lineWidth = Math.max(1, 0.12 * k);
  ctx.strokeStyle = COLOURS.ink;
  for (let i = 0; i < f.wheels.length; i += 2) {
    ctx.beginPath();
    ctx.arc(px(f.wheels[i]), py(f.wheels[i + 1]), r, 0, 2 * Math.PI);
    ctx.stroke();
  }
  // The springs: primary, secondary, the transformer's.
  ctx.strokeStyle = COLOURS.spring;
  for (const s of [f.primary, f.secondary, f.transformer]) for (let i = 0; i + 3 < s.length; i += 4) spring(ctx, px(s[i]), py(s[i + 1]), py(s[i + 3]), 0.5 * k);
  // The bogie frames.
  ctx.strokeStyle = COLOURS.bogie;
  ctx.lineCap = 'butt';
  ctx.lineWidth = 2 * info.layout.bogie_half_height_ft * k;
  for (let i = 0; i + 3 < f.bogies.length; i += 4) {
    ctx.beginPath();
    ctx.moveTo(px(f.bogies[i]), py(f.bogies[i + 1]));
    ctx.lineTo(px(f.bogies[i + 2]), py(f.bogies[i + 3]));
    ctx.stroke();
  }
  // The transformer's box under its spring.
  if (f.transformer.length === 4) {
    const [hw, hh] = info.layout.transformer_half_ft;
    const x = px(f.transformer[2]);
    const top = py(f.transformer[3]);
    ctx.fillStyle = COLOURS.transformer;
    ctx.fillRect(x - hw * k, top, 2 * hw * k, 2 * hh * k);
    ctx.lineWidth = 1;
    ctx.strokeStyle = COLOURS.ink;
    ctx.strokeRect(x - hw * k, top, 2 * hw * k, 2 * hh * k);
  }
  // The body: floor and roof, filled between.
  ctx.beginPath();
  const n = f.body_x.length;
  for (let i = 0; i < n; i++) ctx[i ? 'lineTo' : 'moveTo'](px(f.body_x[i]), py(f.floor[i]));
  for (let i = n - 1; i >= 0; i--) ctx.lineTo(px(f.body_x[i]), py(f.roof[i]));
  ctx.closePath();
  ctx.fillStyle = COLOURS.body;
  ctx.fill();
  ctx.lineWidth = Math.max(1.5, 0.15 * k);
  ctx.strokeStyle = COLOURS.ink;
  ctx.stroke();
}

/** @param {CanvasRenderingContext2D} ctx @param {Float64Array} xy @param {(x: number) => number} px @param {(y: number) => number} py */
function polyline(ctx, xy, px, py) {
  ctx.beginPath();
  for (let i = 0; i + 1 < xy.length; i += 2) ctx[i ? 'lineTo' : 'moveTo'](px(xy[i]), py(xy[i + 1]));
  ctx.stroke();
}

/** A vertical zig-zag spring at x from y0 to y1 (pixels), half `w` wide. @param {CanvasRenderingContext2D} ctx @param {number} x @param {number} y0 @param {number} y1 @param {number} w */
function spring(ctx, x, y0, y1, w) {
  const turns = 6;
  ctx.lineWidth = Math.max(1, w / 4);
  ctx.beginPath();
  ctx.moveTo(x, y0);
  for (let i = 1; i < 2 * turns; i++) ctx.lineTo(x + (i % 2 ? w : -w), y0 + ((y1 - y0) * i) / (2 * turns));
  ctx.lineTo(x, y1);
  ctx.stroke();
}

/**
 * Shows the panel (built on first use) with the last ride if there is one (playing), else the
 * car's first mode (paused); idempotent. ride.js calls it when its panel opens; later rides
 * replace the one shown (body[data-ride] turning "done"), and the ride panel closed hides it.
 */
export async function mountAnimation() {
  if (!ui) build();
  ui.panel.hidden = false;
  await refreshModes();
  const r = lastRide();
  if (r && r.result !== rideShown) return refreshRide();
  if (!anim && ui.source.options.length) return choose(ui.source.value, false);
}

/** Hides the panel and stops playing. */
export function unmountAnimation() {
  if (!ui) return;
  pause();
  ui.panel.hidden = true;
}
