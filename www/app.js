// @ts-check
// The page: wires the DOM to the Rust core. All numerics and all drawing happen in wasm
// (plotters on each canvas); the modules here own events, the device pixel ratio, the URL hash
// and the text of the page: state.js (the state and its link), dom.js (the elements), controls.js,
// figures.js, design.js, profile-panel.js, reproduce.js (loaded on first use), summary.js; update.js is the one path
// from a setState() to the page.

import { WorkerJobs } from './jobs.js';
import { ProfileImporter, loadProfile } from './profile.js';
import { getDefaults, getState, initState, onStateChange, replaceState, schema, stateFromHash } from './state.js';
import { errorText, session } from './session.js';
import { dom, el, lookupDom } from './dom.js';
import { buildParameterFields, renderControls, wireControls } from './controls.js';
import { buildFigures, drawFigure, drawOutOfView, figureElement, figureIds, layoutFigure, onDemandDrawn, onScreen, scrollToView, syncCompare } from './figures.js';
import { dropResult, reopenRun, wireDesign } from './design.js';
import { renderProfile, showProfileOptions, wireProfile } from './profile-panel.js';
import { renderSummary } from './summary.js';
import { changed } from './update.js';
import { currentHash, scheduleHash, showMessages } from './links.js';

export { metricsLog } from './figures.js';

/** @param {string} message */
function fatal(message) {
  const b = dom?.banner ?? /** @type {HTMLElement} */ (document.getElementById('banner'));
  b.hidden = false;
  b.textContent = `Something failed: ${message}. Reload the page; if it persists, the browser may lack WebAssembly.`;
}

/** A state read from a link becomes the page's. @param {import('./state.js').State} s */
function applyState(s) {
  replaceState(s);
  session.unitTable = session.rc.units_table(s.units);
  // Before any figure is drawn: presentation mode's plot text is larger (figures.js).
  document.body.dataset.presentation = String(s.present === 'on');
  renderControls();
}

/**
 * The walkthrough and presentation mode as the state says, their modules fetched only when a
 * link asks for them (or was open before it changed).
 */
function showPanels() {
  const s = getState();
  if (s.present === 'on' || document.body.dataset.panel) import('./present.js').then((m) => m.showPresent());
  if (s.walk > 0) import('./walkthrough.js').then((m) => m.showWalk());
  // A link with a ride reopens its panel and runs it (on demand: after ready).
  if (s.ride) import('./ride.js').then((m) => m.reopenRide());
  else if (document.body.dataset.walk === 'open') import('./walkthrough.js').then((m) => m.closeWalk());
  syncCompare(); // a link's pins or fixed axes (compare.js, on demand)
}

/**
 * The kept profile (if it has a result) becomes the session's. @param {any} kept
 * @returns {boolean} whether there was one
 */
function useKept(kept) {
  if (!kept?.result) return false;
  session.profile = kept;
  showProfileOptions(kept.options);
  renderProfile();
  return true;
}

/**
 * The first picture, at start-up: the figures in view at full resolution and the summary; those
 * out of view only laid out (shown or hidden, their canvases sized) and left for drawOutOfView
 * (drafts when the page is idle, after `ready`). A link to a view further down draws the figures
 * out of view as drafts now instead, so that the page above the view is laid out before it is
 * scrolled to.
 */
function drawFirstPicture() {
  drawFigures(getState().view === getDefaults().view ? layoutFigure : draftFigure);
}

/** Every figure for the current state: those in view at full resolution, the others as drafts. */
function drawEveryFigure() {
  drawFigures(draftFigure);
}

/**
 * The figures and the summary for the current state: the figures in view at full resolution,
 * `outOfView` done to the others; either way a figure out of view is refined when it scrolls
 * into view. Which figures are in view is read once, before any is drawn: one layout instead of
 * one per figure (each draw writes the figure's description, and a read after that write lays
 * the page out again); a figure the descriptions move into view is refined when it is reported
 * visible, as after a scroll.
 * @param {(id: string) => unknown} outOfView
 */
function drawFigures(outOfView) {
  const target = viewTarget();
  const moved = getState().view !== getDefaults().view;
  if (moved) scrollToView(target);
  const ids = figureIds().filter((id) => id !== schema().front);
  const inView = new Set(ids.filter(onScreen));
  for (const id of ids) {
    if (inView.has(id)) drawTimed(id, false);
    else outOfView(id);
  }
  renderSummary();
  if (moved) scrollToView(target); // again, now that the text above is laid out
}

/** @param {string} id */
const draftFigure = (id) => drawTimed(id, true);

/**
 * Figure `id` drawn, as the performance measure `railcar:figure:ID[:draft]`.
 * @param {string} id @param {boolean} draft
 */
function drawTimed(id, draft) {
  const t0 = performance.now();
  drawFigure(id, draft);
  performance.measure(`railcar:figure:${id}${draft ? ':draft' : ''}`, { start: t0 });
}

/** The figure (or the reproduction) a state's view names. */
const viewTarget = () => (getState().view === schema().reproduce ? dom.reproduce.section : figureElement(getState().view));

/**
 * `loadWasm` gives the page's module; `makeWorker` the profile worker, `workerWasm` (optional) the
 * bytes it needs when it cannot fetch them, `loadExtra` the on-demand module on this thread.
 * @param {() => Promise<any>} loadWasm
 * @param {{ serviceWorker?: boolean, makeWorker: () => Worker, workerWasm?: () => Uint8Array, loadExtra: () => Promise<any> }} options
 */
export async function start(loadWasm, { serviceWorker = true, makeWorker, workerWasm, loadExtra }) {
  session.loadExtra = loadExtra;
  window.addEventListener('error', (e) => fatal(e.message || 'script error'));
  window.addEventListener('unhandledrejection', (e) => fatal(String(e.reason?.message || e.reason)));
  // The kept profile is read from IndexedDB while the wasm loads, not after it.
  const keptProfile = loadProfile().catch(() => null);
  let keptRead = false;
  keptProfile.then(() => (keptRead = true));
  try {
    const rc = await loadWasm();
    session.rc = rc;
    performance.mark('railcar:wasm-ready');
    initState(rc);
    performance.mark('railcar:state');
    onStateChange(scheduleHash); // the hash follows every change
    session.unitTable = rc.units_table('us');
    lookupDom();
    buildParameterFields();
    buildFigures();
    wireControls();
    wireDesign();
    // The reproduction's module is fetched on the first click.
    dom.reproduce.run.addEventListener('click', () => import('./reproduce.js').then((m) => m.runReproduce()));
    session.importer = new ProfileImporter(makeWorker, workerWasm?.() ?? null);
    session.designJobs = new WorkerJobs(makeWorker, workerWasm?.() ?? null);
    session.studyJobs = new WorkerJobs(makeWorker, workerWasm?.() ?? null);
    session.rideJobs = new WorkerJobs(makeWorker, workerWasm?.() ?? null);
    // The ride's module is fetched on the first click (or by a link with a ride, below).
    const rideButton = /** @type {HTMLButtonElement} */ (document.getElementById('open-ride'));
    rideButton.addEventListener('click', () => import('./ride.js').then((m) => (rideButton.getAttribute('aria-expanded') === 'true' ? m.closeRide() : m.showRide())));
    wireProfile();
    performance.mark('railcar:controls');
    // The last imported profile, kept in this browser (IndexedDB), counts before the link is
    // read. It is usually read by now (it was asked for before the wasm); when it is not, its
    // answer would wait behind every figure's drawing and the frame after, so the figures come
    // first if the link needs no profile: read without one, it refuses nothing (a profile
    // enters the reading only through a measured track, which is refused without one).
    // Otherwise the page waits for the profile first.
    let link = stateFromHash(location.hash, null);
    const early = !keptRead && link.problems.length === 0;
    if (!early) {
      useKept(await keptProfile);
      performance.mark('railcar:kept-profile');
      link = stateFromHash(location.hash, session.profile);
    }
    applyState(link.s);
    showMessages(link.problems);
    performance.mark('railcar:link');
    drawFirstPicture();
    performance.mark('railcar:figures');
    // `ready`: the first picture (the figures in view, in full, and the summary) is on the screen
    // and the controls answer. What is not in it comes after, and `complete` says when it is all
    // there (the tests wait for both): the figures out of view as drafts, when the page is idle,
    // and a kept profile not yet read: it makes the measured track a choice; should the link
    // read with it differ after all, it is applied and every figure drawn again.
    performance.mark('railcar:ready');
    document.body.dataset.complete = 'false';
    document.body.dataset.ready = 'true';
    const settle = async () => {
      if (early) {
        const kept = await keptProfile;
        performance.mark('railcar:kept-profile');
        if (useKept(kept)) {
          const again = stateFromHash(location.hash, session.profile);
          if (JSON.stringify(again) === JSON.stringify(link)) renderControls(); // the measured track can be chosen now
          else {
            applyState(again.s);
            showMessages(again.problems);
            drawEveryFigure();
          }
        }
      }
      await drawOutOfView();
      await onDemandDrawn(); // the figures the on-demand module draws (www/figures.js drawnByExtra)
      performance.mark('railcar:complete');
      document.body.dataset.complete = 'true';
    };
    settle().catch((e) => fatal(errorText(e)));
    reopenRun();
    showPanels();
    // On a phone the figure in use is docked at the top (www/phone.js, fetched on a narrow screen).
    const narrow = matchMedia('(max-width: 760px)');
    const phone = () => narrow.matches && import('./phone.js').then((m) => m.startPhone());
    narrow.addEventListener('change', phone);
    phone();
    // The model's diagram is drawn by the on-demand module, after the first picture.
    import('./model.js').then((m) => m.start()).catch((e) => dom.messages.append(el('p', {}, `The model’s drawing failed to load: ${errorText(e)}`)));
    window.addEventListener('hashchange', () => {
      if (location.hash.replace(/^#/, '') === currentHash()) return;
      const r = stateFromHash(location.hash, session.profile);
      dropResult(); // the result belongs to the old state; reopenRun() below runs the link's
      applyState(r.s);
      showMessages(r.problems);
      scrollToView(viewTarget());
      changed();
      reopenRun();
      showPanels();
    });
    if (serviceWorker && 'serviceWorker' in navigator && location.protocol.startsWith('http')) {
      navigator.serviceWorker.register('sw.js').catch((e) => console.warn('offline cache unavailable:', e.message));
    }
  } catch (e) {
    fatal(errorText(e));
    throw e;
  }
}
