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
import { dom, lookupDom } from './dom.js';
import { buildParameterFields, renderControls, wireControls } from './controls.js';
import { buildFigures, drawFigure, figureElement, figureIds, onScreen } from './figures.js';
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
  renderControls();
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
  try {
    const rc = await loadWasm();
    session.rc = rc;
    performance.mark('railcar:wasm-ready');
    initState(rc);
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
    wireProfile();
    // The last imported profile, kept in this browser, before the link is read.
    const kept = await keptProfile;
    if (kept?.result) {
      session.profile = kept;
      showProfileOptions(kept.options);
      renderProfile();
    }
    const { s, problems } = stateFromHash(location.hash, session.profile);
    applyState(s);
    showMessages(problems);
    // The figures in view at full resolution first, the rest as drafts, refined when they
    // scroll into view: the page is ready (every figure drawn) sooner.
    const target = viewTarget();
    if (getState().view !== getDefaults().view) target?.scrollIntoView();
    for (const id of figureIds()) if (id !== schema().front) drawFigure(id, !onScreen(id));
    renderSummary();
    if (getState().view !== getDefaults().view) target?.scrollIntoView(); // again, now that the text above is laid out
    performance.mark('railcar:ready');
    document.body.dataset.ready = 'true';
    reopenRun();
    window.addEventListener('hashchange', () => {
      if (location.hash.replace(/^#/, '') === currentHash()) return;
      const r = stateFromHash(location.hash, session.profile);
      dropResult(); // the result belongs to the old state; reopenRun() below runs the link's
      applyState(r.s);
      showMessages(r.problems);
      viewTarget()?.scrollIntoView();
      changed();
      reopenRun();
    });
    if (serviceWorker && 'serviceWorker' in navigator && location.protocol.startsWith('http')) {
      navigator.serviceWorker.register('sw.js').catch((e) => console.warn('offline cache unavailable:', e.message));
    }
  } catch (e) {
    fatal(errorText(e));
    throw e;
  }
}
