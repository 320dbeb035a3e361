// @ts-check
// The line above the figures: each body's largest peak over the peak band, and the rms.

import { dom } from './dom.js';
import { absolute, bandsOf, carParameters, getState, inputOf, isExtended } from './state.js';
import { errorText, session, shown, unitOf } from './session.js';
import { fmtNum } from './units.js';

export function renderSummary() {
  const state = getState();
  const { rc, profile } = session;
  if (isExtended(state)) {
    dom.summary.textContent = 'Extended car: its transfer functions, geometric filters, modes, rms and comfort are the figures below (this line and the design search are the paper model’s).';
    return;
  }
  let text;
  try {
    const input = inputOf(state, profile);
    const bands = bandsOf(state, profile);
    const car = new rc.Car(carParameters(state));
    const m = car.metrics(input, bands.peak);
    const rms = state.input === 'random' ? car.metrics(input, bands.rms).rms : null;
    car.free();
    const abs = absolute(state);
    const q = state.input === 'sine' ? 'transfer_function' : abs ? 'output_psd_abs' : 'output_psd';
    const names = ['car end', 'car centre', 'transformer'];
    // Absolute rms in both g and m/s², whichever the units (the core's factor of SI).
    const mPerS2 = rc.units_table('si').rms.factor;
    /** @param {number | null} v */
    const rmsText = (v) => {
      if (v === null) return 'unbounded';
      if (!abs) return fmtNum(shown('rms', v));
      return `${fmtNum(v)} g (${fmtNum(v * mPerS2)} m/s²)`;
    };
    /** @typedef {{ value: number | null, f_hz: number }} Peak */
    const parts = m.peaks.map((/** @type {Peak[]} */ peaks, /** @type {number} */ i) => {
      const top = peaks.reduce((/** @type {Peak | null} */ a, p) => (a && (a.value === null || (p.value !== null && a.value >= p.value)) ? a : p), null);
      const v = top ? (top.value === null ? 'unbounded' : `${fmtNum(shown(q, top.value))} at ${fmtNum(top.f_hz, 3)} Hz`) : 'none';
      const r = rms ? `, rms ${rmsText(rms[i].rms_g)}` : '';
      return `${names[i]} ${v}${r}`;
    });
    const track = dom.track.selectedOptions[0]?.textContent ?? state.track;
    const speed = `${fmtNum(shown('speed', state.speed))} ${unitOf('speed')}`;
    const what = state.input === 'sine'
      ? `Sine input: largest peak (${unitOf(q)})`
      : abs ? `${track} at ${speed}: largest peak of output PSD (${unitOf(q)})` : `Random input n = ${state.n}: largest peak of output PSD (${unitOf(q)})`;
    const unit = abs ? '' : ` in ${unitOf('rms')}`;
    text = `${what} over ${state.fmin}–${state.fmax} Hz — ${parts.join('; ')}.${rms ? ` rms over ${state.rms_fmin}–${state.rms_fmax} Hz${unit}.` : ''}`;
  } catch (e) {
    text = errorText(e);
  }
  dom.summary.textContent = text;
}
