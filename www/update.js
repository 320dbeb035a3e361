// @ts-check
// The one path from a change to the page: setState(patch), then (optionally) every control shown
// again, then changed(): the figures redrawn as drafts at once and in full once the controls
// settle, the summary, and the hash (which also follows every setState, see app.js).

import { setState } from './state.js';
import { renderControls } from './controls.js';
import { clearDesign } from './design.js';
import { markAllDirty, scheduleDraw } from './figures.js';
import { renderSummary } from './summary.js';
import { scheduleHash } from './links.js';

const SETTLE_MS = 250; // idle time before the full-resolution redraw

/** @type {ReturnType<typeof setTimeout> | undefined} */
let settleTimer;

/**
 * The state changed (by an input event when `event` is given: a redraw-time sample).
 * @param {Event} [event]
 */
export function changed(event) {
  if (event && /** @type {HTMLElement | null} */ (event.target)?.id !== 'units') {
    // The car or the input changed by hand: an earlier optimum no longer applies.
    clearDesign();
  }
  markAllDirty();
  scheduleDraw(true, event);
  clearTimeout(settleTimer);
  settleTimer = setTimeout(() => {
    markAllDirty();
    scheduleDraw(false);
    renderSummary();
  }, SETTLE_MS);
  scheduleHash();
}

/**
 * setState(patch) and its rendering.
 * @param {import('./state.js').State} patch
 * @param {{ event?: Event, controls?: boolean, render?: () => void }} [how] controls: show every
 *   control again; render: what else to show again, before the figures
 */
export function update(patch, { event, controls = false, render } = {}) {
  setState(patch);
  if (controls) renderControls();
  render?.();
  changed(event);
}
