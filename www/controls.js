// @ts-check
// The controls: the car's fields and sliders (built here), the input, the track and its speed,
// the bands, the units; their rendering from the state and their events, each a setState().

import { dom, el, fieldError, fieldInput } from './dom.js';
import { allParams, check, extParams, getDefaults, getState, isExtended, isMeasured, params, quantityOf, schema, setState } from './state.js';
import { session, shown, unitOf, unshown } from './session.js';
import { convertedValue, factor, fmtNum, parseNumber, sliderInUnits } from './units.js';
import { changed, update } from './update.js';
import { rerenderDesign } from './design.js';
import { copyLink, writeHash } from './links.js';
import { renderProfile, renderProfileUnits } from './profile-panel.js';
import { scrollToView } from './figures.js';

/** Each car parameter's slider and number field, by key (made by buildParameterFields()). */
/** @type {Map<string, { slider: HTMLInputElement, number: HTMLInputElement }>} */
const paramInputs = new Map();
/** Each car parameter's note of a value accepted but unusual, by key. @type {Map<string, HTMLElement>} */
const warnings = new Map();
/** @type {HTMLElement[]} */
let unitSpans = [];

export function buildParameterFields() {
  buildFields(dom.parameterFields, params(), 'paper');
  buildFields(dom.extended.fields, extParams(), 'default');
  unitSpans = /** @type {HTMLElement[]} */ ([...document.querySelectorAll('.unit')]);
  // The paper's slopes (Fig. 8), high then middle, as the core has them.
  const { high, middle } = schema().slopes;
  /** @type {[string, number][]} */ ([['high', high], ['middle', middle]]).forEach(([name, n], i) => {
    const b = dom.slopeButtons[i];
    if (!b) return;
    b.dataset.slope = String(n);
    b.textContent = `${name} ${n}`;
  });
}

/**
 * One slider, number field and reset button per parameter.
 * @param {HTMLElement} box @param {import('./state.js').Param[]} list @param {string} resetText
 */
function buildFields(box, list, resetText) {
  for (const p of list) {
    const f = el('div', { class: 'field', 'data-key': p.key });
    const label = el('label', { for: `field-${p.key}` });
    label.append(document.createTextNode(p.label + ' '), el('span', { class: 'unit', 'data-q': p.quantity }));
    const slider = el('input', { type: 'range', 'data-key': p.key, 'aria-label': `${p.label} slider` });
    const number = el('input', { type: 'number', id: `field-${p.key}`, name: p.key, inputmode: 'decimal' });
    const reset = el('button', { type: 'button', class: 'reset', 'data-key': p.key, title: `${resetText} value of ${p.label}`, 'aria-label': `reset ${p.label} to the ${resetText} value` }, resetText);
    const warning = el('span', { class: 'field-warning', id: `warning-${p.key}`, 'aria-live': 'polite' });
    number.setAttribute('aria-describedby', warning.id);
    f.append(label, slider, number, reset, el('span', { class: 'field-error', role: 'alert' }), warning);
    box.append(f);
    paramInputs.set(p.key, { slider, number });
    warnings.set(p.key, warning);
  }
}

/** @param {import('./state.js').Param} p */
function sliderRange(p) {
  const k = session.unitTable[p.quantity]?.factor ?? 1;
  const { min, step } = p.slider;
  // x_t lies within the half length (the core's check): the slider stops just short of it.
  const max = p.key === 'truck_ft' ? Math.min(p.slider.max, getState().length_ft / 2 - 0.1) : p.slider.max;
  return sliderInUnits({ min, max, step }, k);
}

/** A slider's value as its number field shows it (its float noise dropped). @param {number} v */
const shownText = (v) => String(Number(v.toPrecision(8)));
/**
 * A value in the core's units as its field shows it: in the shown units, in the digits of the
 * value (units.js convertedValue: 69670 kg for 153600 lb).
 * @param {string} q @param {number} v
 */
const fieldText = (q, v) => String(convertedValue(v, factor(session.unitTable, q, /** @type {{ units: string, n: number }} */ (getState()))));
/**
 * A car parameter's field text: empty for a key whose none is 0 (schema().blank_is_none: the
 * measured free-free bending frequency), else fieldText.
 * @param {import('./state.js').Param} p @param {number} v
 */
const paramText = (p, v) => (v === 0 && schema().blank_is_none.includes(p.key) ? '' : fieldText(p.quantity, v));
/** A number field's value: an empty field of a blank_is_none key is none, 0. @param {HTMLInputElement} t */
const numberOf = (t) => (t.value.trim() === '' && schema().blank_is_none.includes(t.name) ? 0 : parseNumber(t.value));
const kText = () => fieldText('k', getState().k);

/** Whether a note of an unusual value is shown. */
let warningsShown = false;

/**
 * The notes of the values accepted but outside the realistic ranges of the core's table
 * (schema().plausible): each row's value, or ratio of two, against its ends (included), as
 * Plausible::flag compares them. Their text is written by plausible.js, fetched only when a
 * value is outside.
 */
export function renderWarnings() {
  const s = getState();
  const outside = schema().plausible.some((r) => {
    const v = r.per ? s[r.key] / s[r.per] : s[r.key];
    return v < r.lo || v > r.hi;
  });
  if (!outside && !warningsShown) return;
  warningsShown = outside;
  import('./plausible.js').then((m) => m.showWarnings(warnings, paramInputs, fieldText));
}

/** Every control from the state. */
export function renderControls() {
  const state = getState();
  for (const span of unitSpans) {
    const s = unitOf(span.dataset.q ?? '');
    span.textContent = s ? `(${s})` : '';
  }
  for (const p of allParams()) {
    const { slider, number } = /** @type {{ slider: HTMLInputElement, number: HTMLInputElement }} */ (paramInputs.get(p.key));
    const r = sliderRange(p);
    Object.assign(slider, { min: r.min, max: r.max, step: r.step });
    number.step = String(r.step);
    slider.value = String(shown(p.quantity, state[p.key]));
    number.value = paramText(p, state[p.key]);
    fieldError(p.key, '');
  }
  dom.input.value = state.input;
  dom.track.value = state.track;
  dom.fieldN.value = state.n;
  dom.fieldK.value = kText();
  const kv = session.unitTable.speed?.factor ?? 1;
  const sp = schema().speed_slider_mph;
  Object.assign(dom.speedSlider, sliderInUnits(sp, kv));
  dom.speedSlider.value = String(shown('speed', state.speed));
  dom.fieldSpeed.value = fieldText('speed', state.speed);
  for (const k of Object.keys(dom.bands)) dom.bands[k].value = state[k];
  for (const k of ['n', 'k', 'speed', ...Object.keys(dom.bands)]) fieldError(k, '');
  renderTrack();
  dom.units.value = state.units;
  renderModel();
  renderDesignControls();
  renderWarnings();
  renderProfileUnits();
}

/** Whether the extended car's presets and vehicle files are wired (extended.js, loaded on first use). */
let extendedWired = false;

/** The model choice and the extended car's group (shown for the extended model). */
export function renderModel() {
  const state = getState();
  const x = dom.extended;
  if (isExtended(state) && !extendedWired) {
    extendedWired = true;
    import('./extended.js').then((m) => m.wireExtended())
      .catch((e) => { x.status.textContent = `The extended car’s controls failed to load: ${e?.message ?? e}`; });
  }
  x.model.value = state.model;
  x.delay.value = state.delay;
  x.group.hidden = !isExtended(state);
  x.modelError.textContent = '';
  fieldError('delay', '');
  // The paper's f_B is not the free-free bending frequency (issue 11): show both, in the note
  // and, for the extended model, in f_B's own label; a measured one (fb_ff) replaces it.
  const ratio = schema().free_free_bending_ratio;
  const measured = state.fb_ff > 0;
  x.bendingNote.textContent = measured
    ? `The body’s free-free bending frequency is the measured ${fmtNum(state.fb_ff, 4)} Hz: it replaces the paper’s 1.034 f_B (f_B = ${fmtNum(state.fb, 4)} Hz is then not used by the extended car; the same stiffness in the paper’s terms is f_B = ${fmtNum(state.fb_ff / ratio, 4)} Hz). The modes figure shows every mode’s frequency and damping.`
    : `The paper’s f_B = ${fmtNum(state.fb, 4)} Hz is a parameter: with its stiffness M ω_B²/4 and modal mass (π²/8 − 1) M the body’s free-free bending frequency is ${fmtNum(ratio, 4)} f_B = ${fmtNum(ratio * state.fb, 4)} Hz. The modes figure shows every mode’s frequency and damping.`;
  // The design search's "car end" is the extended car's front end (x = 0, the leading end).
  const end = dom.design.location.querySelector('option[value="end"]');
  if (end) end.textContent = isExtended(state) ? 'car end: the front end (x = 0)' : 'car end';
  // The note after the label's unit, "f_B (Hz): the paper's parameter; …", so that the unit is
  // said once, where every label says it.
  const fbLabel = document.querySelector('label[for="field-fb"]');
  if (fbLabel) {
    const note = fbLabel.querySelector('.label-note') ?? fbLabel.appendChild(el('span', { class: 'label-note' }));
    note.textContent = !isExtended(state) ? ''
      : measured ? ': the paper’s parameter, replaced by the measured free-free frequency'
        : `: the paper’s parameter; free-free ${fmtNum(ratio, 4)} f_B = ${fmtNum(ratio * state.fb, 4)} Hz`;
  }
}

function renderDesignControls() {
  const state = getState();
  const d = dom.design;
  d.criterion.value = state.crit;
  d.location.value = state.loc;
  d.seats.value = state.seats;
  d.seatsField.hidden = state.loc !== 'seats';
  const vary = state.vary.split(',');
  for (const c of d.vary) c.checked = vary.includes(c.value);
  for (const k of Object.keys(d.bounds)) d.bounds[k].value = state[k];
  for (const k of ['seats', ...Object.keys(d.bounds)]) fieldError(k, '');
}

/** Which track fields apply to the roughness chosen, and where it comes from. */
export function renderTrack() {
  const state = getState();
  const t = state.track;
  dom.nField.hidden = !['paper', 'power_law', 'measured_fit'].includes(t);
  dom.kField.hidden = !['power_law', 'measured_fit'].includes(t);
  dom.speedField.hidden = t === 'paper';
  const fromProfile = t === 'measured_fit';
  dom.fieldN.readOnly = fromProfile;
  dom.fieldK.readOnly = fromProfile;
  for (const b of dom.slopeButtons) b.disabled = fromProfile;
  dom.kUnit.textContent = state.units === 'si' ? '(m²·(cycle/m)^(n−1))' : '(ft²·(cycle/ft)^(n−1))';
  for (const o of dom.trackOptions) {
    if (isMeasured(o.value)) o.disabled = !session.profile;
  }
  const key = t.startsWith('fra') ? 'fra' : t.startsWith('erri') ? 'erri' : t;
  dom.trackSource.textContent = schema().track_sources[key];
  dom.trackNote.textContent = t === 'paper'
    ? 'Figures 4–6 are for sine input, 9–11 for random input K·f^−n with this slope (per unit K); Fig. 12 takes K·ν^−n at each speed.'
    : 'Figures 4–6 are for sine input; 7–12 and the random results for this track at this speed, in absolute units.';
}

/**
 * A new value for `key` from a control (in display units for car parameters, K and speed).
 * @param {string} key @param {any} displayValue @param {Event | { target: EventTarget | null }} [event]
 * @returns {boolean} whether it was taken
 */
function setValue(key, displayValue, event) {
  const q = quantityOf(key);
  return setCoreValue(key, q ? unshown(q, displayValue) : displayValue, event);
}

/**
 * A new value for `key` in the core's units (a reset to the paper's value, which a round trip
 * through the shown units would change in its last digit).
 * @param {string} key @param {any} value @param {Event | { target: EventTarget | null }} [event]
 * @returns {boolean} whether it was taken
 */
function setCoreValue(key, value, event) {
  const p = allParams().find((x) => x.key === key);
  let problem = check(key, value, getState(), session.profile);
  if (problem && p && getState().units === 'si' && ['weight', 'length'].includes(p.quantity)) {
    const us = p.quantity === 'weight' ? 'lb' : 'ft';
    problem += ` (the core checks ${us}; 1 ${us} = ${fmtNum(session.unitTable[p.quantity].factor, 6)} ${unitOf(p.quantity)})`;
  }
  fieldError(key, problem);
  if (problem) return false;
  /** @type {Record<string, any>} */
  const patch = { [key]: value };
  // A measured track's K and n are its fit's (what a link carries), whatever was typed before.
  const fit = session.profile?.result.fit_us;
  if (key === 'track' && isMeasured(value) && fit) Object.assign(patch, { k: fit.k, n: fit.n });
  setState(patch);
  renderWarnings();
  const target = event?.target;
  if (p) {
    const { slider, number } = /** @type {{ slider: HTMLInputElement, number: HTMLInputElement }} */ (paramInputs.get(key));
    if (target !== slider) slider.value = String(shown(p.quantity, value));
    if (target !== number) number.value = target === slider ? shownText(Number(slider.value)) : paramText(p, value);
    if (key === 'length_ft') {
      const t = /** @type {import('./state.js').Param} */ (params().find((x) => x.key === 'truck_ft'));
      /** @type {{ slider: HTMLInputElement }} */ (paramInputs.get('truck_ft')).slider.max = String(sliderRange(t).max);
    }
  }
  if (key === 'speed') {
    if (target !== dom.speedSlider) dom.speedSlider.value = String(shown('speed', value));
    if (target !== dom.fieldSpeed) dom.fieldSpeed.value = target === dom.speedSlider ? shownText(Number(dom.speedSlider.value)) : fieldText('speed', value);
  }
  if (key === 'model' || key === 'delay' || key === 'fb' || key === 'fb_ff') renderModel();
  if (key === 'track') {
    if (isMeasured(value)) {
      dom.fieldN.value = getState().n;
      dom.fieldK.value = kText();
    }
    renderTrack();
  }
  // K in SI depends on n: show it again for the new slope.
  if (key === 'n' && getState().units === 'si') dom.fieldK.value = kText();
  // A field refused because of its partner may be valid now: take its shown value again.
  const partner = schema().partners[key];
  const other = partner ? fieldInput(partner) : null;
  if (other?.getAttribute('aria-invalid') === 'true') setValue(partner, parseNumber(other.value), { target: other });
  changed(/** @type {Event | undefined} */ (event));
  return true;
}

/** Switches the input to random (a track or a slope was chosen). @param {Event} e */
function toRandom(e) {
  if (getState().input !== 'random') {
    dom.input.value = 'random';
    setValue('input', 'random', e);
  }
}

export function wireControls() {
  const form = dom.controls;
  form.addEventListener('submit', (e) => e.preventDefault());
  form.addEventListener('input', (e) => {
    const t = /** @type {HTMLInputElement} */ (e.target);
    if (t.closest('#profile') || t.closest('#optimise')) return; // wired in wireProfile(), wireDesign()
    if (t.type === 'range') setValue(t.dataset.key ?? '', Number(t.value), e);
    else if (t.type === 'number') setValue(t.name, numberOf(t), e);
  });
  form.addEventListener('change', (e) => {
    const t = /** @type {HTMLSelectElement} */ (e.target);
    if (t.id === 'input') setValue('input', t.value, e);
    if (t.id === 'model' && !setValue('model', t.value, e)) {
      dom.extended.modelError.textContent = /** @type {string} */ (check('model', t.value, getState(), session.profile));
      t.value = getState().model;
    }
    if (t.id === 'delay' && !setValue('delay', t.value, e)) t.value = getState().delay;
    if (t.id === 'track') {
      if (!setValue('track', t.value, e)) t.value = getState().track;
      else toRandom(e);
    }
  });
  form.addEventListener('click', (e) => {
    const t = /** @type {HTMLElement} */ (e.target).closest('button');
    if (!t) return;
    if (t.classList.contains('reset')) {
      const p = /** @type {import('./state.js').Param} */ (allParams().find((x) => x.key === t.dataset.key));
      setCoreValue(p.key, getDefaults()[p.key], e);
    } else if (t.dataset.slope) {
      dom.fieldN.value = t.dataset.slope;
      if (setValue('n', Number(t.dataset.slope), e)) toRandom(e);
    }
  });
  dom.resetAll.addEventListener('click', (e) => {
    update(Object.fromEntries(params().map((p) => [p.key, getDefaults()[p.key]])), { event: e, controls: true });
  });
  dom.units.addEventListener('change', (e) => {
    const units = /** @type {HTMLSelectElement} */ (e.target).value;
    setState({ units });
    session.unitTable = session.rc.units_table(units);
    renderControls();
    renderProfile();
    rerenderDesign();
    changed(e);
  });
  dom.copyLink.addEventListener('click', copyLink);
  dom.gotoReproduce.addEventListener('click', () => {
    // One click: to the reproduction, and run it (its module is fetched on this first use).
    scrollToView(dom.reproduce.section);
    setState({ view: schema().reproduce });
    writeHash();
    // A module that fails to load is a rejection: the page's banner says so (app.js).
    import('./reproduce.js').then((m) => m.runReproduce());
  });
  dom.glossaryButton.addEventListener('click', () => {
    // "Start here" and the glossary: fetched on the first click.
    const open = dom.glossary.hidden;
    dom.glossary.hidden = !open;
    dom.glossaryButton.setAttribute('aria-expanded', String(open));
    if (open) {
      import('./glossary.js').then((m) => m.showGlossary(dom.glossary));
    }
  });
  // The walkthrough and presentation mode: fetched on the first click (app.js opens them when
  // a link asks for them).
  dom.walkButton.addEventListener('click', () => {
    if (document.body.dataset.walk === 'open') import('./walkthrough.js').then((m) => m.closeWalk());
    else import('./walkthrough.js').then((m) => m.openWalk());
  });
  dom.presentButton.addEventListener('click', () => {
    import('./present.js').then((m) => m.togglePresent(document.body.dataset.presentation !== 'true'));
  });
  dom.skipLink.addEventListener('click', (e) => {
    // The hash carries the state, not an anchor: move the focus instead of following #figures.
    e.preventDefault();
    dom.figures.focus();
    dom.figures.scrollIntoView();
  });
}
