// @ts-check
// The report (issue 12), fetched on first use: one self-contained HTML page made in the browser
// (no network, no script in it), downloaded as a file the browser can open and print to PDF:
// the parameters (the core's export notes), the model's diagram (drawn by the core, its labels
// the car's values), the input, the results (the summary line and the
// criteria side by side), comfort, the comparisons (the pinned designs) and every figure on the
// page as inline SVG drawn by the core, each with its caption. Everything written as text
// (textContent) into a separate document and serialised, so every name and description is
// escaped; the SVGs come from the core, which escapes their text, and are parsed as XML before
// they are put in.

import { dom, el } from './dom.js';
import { getState, schema } from './state.js';
import { extraModule, session } from './session.js';
import { canvasAspect, compareView, currentSettings, download, drawFigure, drawnByExtra, drawPaper, figureIds, figures } from './figures.js';

const REPORT_CSS = `
body { font: 14px/1.4 system-ui, sans-serif; color: #1b1b1b; margin: 1.5rem auto; max-width: 60rem; padding: 0 1rem; }
h1 { font-size: 1.5rem; margin: 0 0 0.3rem; } h2 { font-size: 1.15rem; margin: 1.4rem 0 0.4rem; border-bottom: 1px solid #ccc; }
ul.notes { font-family: ui-monospace, monospace; font-size: 0.8rem; padding-left: 1.2rem; }
table { border-collapse: collapse; font-size: 0.8rem; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #bbb; padding: 0.15rem 0.4rem; text-align: left; } td[data-value] { text-align: right; }
caption { text-align: left; padding: 0.2rem 0; }
figure { margin: 1rem 0; break-inside: avoid; } figure svg { width: 100%; height: auto; display: block; }
figcaption { font-size: 0.85rem; }
@media print { body { margin: 0; max-width: none; } h2 { break-after: avoid; } tr { break-inside: avoid; } }
`;

/**
 * Builds the report of the page as it is now (figures in full, the compare's ghosts and fixed
 * axes as drawn) and downloads it as railcar-report.html. Resolves to its text.
 */
export async function openReport() {
  const extra = await extraModule();
  const state = getState();
  const doc = document.implementation.createHTMLDocument('railcar report');
  /** @param {string} tag @param {Record<string, string>} [attrs] @param {string} [text] */
  const mk = (tag, attrs = {}, text) => {
    const e = doc.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  /** @param {string} id @param {string} title */
  const section = (id, title) => {
    const s = mk('section', { id });
    s.append(mk('h2', {}, title));
    doc.body.append(s);
    return s;
  };
  doc.body.append(
    mk('h1', {}, 'railcar: design report'),
    mk('p', {}, `Vertical suspension of a railroad car with a transformer hung under its centre, after Mixson & Steiner (NASA Langley, 1969). Made ${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC by the page, every number computed by its core.`),
  );

  const notes = /** @type {string[]} */ (extra.export_notes(state));
  const params = section('parameters', 'Parameters');
  const ul = mk('ul', { class: 'notes' });
  for (const n of notes) ul.append(mk('li', {}, n));
  params.append(ul);

  // The model drawn by the core (the car of the paper's Fig. 2, or the extended car), its
  // labels giving the parameters in the page's units: parsed as XML and checked like the figures.
  const model = section('model', 'The model');
  const parser = new DOMParser();
  /** An SVG document's root, parsed and checked, for the report. @param {string} text @param {string} label */
  const svgOf = (text, label) => {
    const svg = parser.parseFromString(text, 'image/svg+xml');
    if (svg.querySelector('parsererror') || svg.documentElement.localName !== 'svg') throw new Error('not an SVG document');
    for (const s of svg.querySelectorAll('script, foreignObject')) s.remove();
    svg.documentElement.setAttribute('role', 'img');
    svg.documentElement.setAttribute('aria-label', label);
    return doc.importNode(svg.documentElement, true);
  };
  const diagram = mk('figure', { 'data-figure': 'model' });
  try {
    diagram.append(svgOf(extra.model_svg(state, 1280, 480), 'The model'));
    diagram.append(mk('figcaption', {}, document.querySelector('#model-figure .desc')?.textContent || 'The car as the page draws it.'));
  } catch (e) {
    diagram.append(mk('p', {}, `The model not drawn: ${String(/** @type {any} */ (e)?.message ?? e)}`));
  }
  model.append(diagram);

  const input = section('input', 'Input');
  const track = dom.track.selectedOptions[0]?.textContent ?? state.track;
  input.append(
    mk('p', {}, state.input === 'sine' ? 'Sine input of unit amplitude (Figs. 4–6 are always for sine input).' : `Random input: ${track}${state.track === 'paper' ? `, slope n = ${state.n}` : ''}.`),
    mk('p', {}, `Figs. 7–12: the random input chosen (${track}). ${dom.trackSource.textContent ?? ''}`),
  );

  // Every figure in full before its caption is read.
  const shown = figureIds().filter((id) => !figures.get(id)?.element.hidden);
  for (const id of shown) if (id !== 'front' && figures.get(id)?.dirty) drawFigure(id, false);

  const results = section('results', 'Results');
  results.append(mk('p', {}, dom.summary.textContent ?? ''));
  const compare = await import('./compare.js');
  const { pins } = extra.compare_of(state);
  // Either model's: with an extended car among the designs at its front end, centre, rear end and transformer.
  const designs = [...pins, { name: 'paper’s car', params: session.rc.paper_parameters() }];
  const table = compare.tableElement(extra.criteria_table(state, currentSettings(false), designs));
  results.append(doc.importNode(table, true));

  const comfort = section('comfort', 'Comfort');
  for (const id of ['13a', '13b', '14']) {
    const f = figures.get(id);
    if (f?.plot && !f.element.hidden) comfort.append(mk('p', {}, `${f.plot.title}: ${f.desc.textContent ?? ''}`));
  }

  const comparisons = section('comparisons', 'Comparisons');
  if (!pins.length) comparisons.append(mk('p', {}, 'No pinned design.'));
  else {
    const list = mk('ul');
    for (const p of pins) {
      const c = p.params;
      const e = p.extended;
      const ext = e ? `; extended car: r = ${e.car.pitch_radius_ft} ft, n_B = ${e.car.nb}, x_g = ${e.car.transformer_x_ft} ft, W_t = ${e.car.bogie_weight_lb} lb, 2a = ${e.car.axle_spacing_ft} ft, f_p = ${e.car.fp_hz} Hz, n_p = ${e.car.np}, delay ${e.delay}` : '';
      list.append(mk('li', {}, `${p.name}: W = ${c.car_weight_lb} lb, W_g = ${c.transformer_weight_lb} lb, L = ${c.length_ft} ft, x_t = ${c.truck_ft} ft, f_s = ${c.fs_hz} Hz, f_B = ${c.fb_hz} Hz, f_g = ${c.fg_hz} Hz, n_g = ${c.ng}, n_s = ${c.ns}${ext}`));
    }
    comparisons.append(list);
  }
  if (state.yaxes) comparisons.append(mk('p', {}, 'Fixed axes: each figure against the vertical range frozen on the page (its description says what leaves it).'));

  const figs = section('figures', 'Figures');
  for (const id of shown) {
    const f = figures.get(id);
    if (!f) continue;
    const fig = mk('figure', { 'data-figure': id });
    try {
      fig.append(svgOf(id === 'front' ? frontSvg(extra) : await figureSvg(id), f.plot?.title ?? `Figure ${id}`));
    } catch (e) {
      fig.append(mk('p', {}, `Figure ${id} not drawn: ${String(/** @type {any} */ (e)?.message ?? e)}`));
    }
    fig.append(mk('figcaption', {}, `${f.plot?.title ?? `Figure ${id}`}. ${f.desc.textContent ?? ''}`));
    figs.append(fig);
  }

  // The head as text (a constant: no style element is made under the page's
  // Content-Security-Policy), the body as the document serialises it, escaped.
  const html = `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>railcar report</title><style>${REPORT_CSS}</style></head>${doc.body.outerHTML}</html>\n`;
  const url = URL.createObjectURL(new Blob([html], { type: 'text/html' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = 'railcar-report.html';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60000);
  return html;
}

/**
 * Downloads figure `id`'s PNG as `name`.png (name@Nx.png) at the compare bar's chosen scale
 * (figures.js figurePng: drawn again at that size), with the state's parameters in it.
 * @param {string} id @param {string} name
 */
export async function exportPng(id, name) {
  const scale = Number(/** @type {HTMLSelectElement | null} */ (document.querySelector('#png-scale'))?.value) || 1;
  download(`${name}${scale === 1 ? '' : `@${scale}x`}.png`, await withNotes(await figurePng(id, scale)));
}

/**
 * A PNG export with the state's parameters (the SVG's notes) in an iTXt chunk, written by the
 * core. @param {Blob | null} png @returns {Promise<Blob>}
 */
export async function withNotes(png) {
  const bytes = new Uint8Array(await /** @type {Blob} */ (png).arrayBuffer());
  return new Blob([(await extraModule()).png_with_notes(bytes, getState())], { type: 'image/png' });
}

/** The Pareto front (when it is shown) as an SVG carrying the state. @param {any} extra */
function frontSvg(extra) {
  const d = /** @type {any} */ (figures.get('front'));
  const plot = d?.plot;
  if (!plot) throw new Error('no front computed');
  return extra.export_plot_svg(plot, getState(), 1280, 794);
}

// --- a figure's exports (SVG, PNG, CSV), on demand with the report ------------------------------

/**
 * Figure `id` (any but the front) as an SVG document carrying the state's parameters, as the
 * page shows it (ghosts, fixed axes): for the exports and the report. @param {string} id
 */
export async function figureSvg(id) {
  const m = await extraModule();
  return m.export_figure_svg(id, getState(), currentSettings(false), compareView(id), 1280, 794);
}

/**
 * A PNG of figure `id` at `scale` times its CSS size, drawn again by the core on an offscreen
 * canvas of that size (not the screen's bitmap scaled), its text scaled as on the page.
 * @param {string} id @param {number} scale
 * @returns {Promise<Blob | null>}
 */
export async function figurePng(id, scale) {
  const f = /** @type {import('./figures.js').Figure} */ (figures.get(id));
  const canvas = /** @type {HTMLCanvasElement} */ (el('canvas'));
  canvas.width = Math.max(200, Math.round(f.canvas.clientWidth * scale));
  canvas.height = Math.round(canvas.width * canvasAspect(f.canvas)); // the page's shape (a phone's, fitted to its label)
  canvas.dataset.textScale = f.canvas.dataset.textScale ?? '100';
  if (id === schema().front) {
    const d = session.design;
    if (d?.kind === 'front' && d.drawer) d.drawer.draw_plot(canvas, d.result[getState().units].plot);
  } else if (drawnByExtra(id)) (await extraModule()).compare_draw_figure(canvas, id, getState(), currentSettings(false), compareView(id));
  else drawPaper(canvas, id, false);
  return new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
}

/** @param {string} id @param {string} kind svg, png or csv */
export async function exportFigure(id, kind) {
  const name = `railcar-fig${id}`;
  if (kind === 'png') return exportPng(id, name);
  if (id === schema().front) return exportFront(name, kind);
  // The SVG backend and the CSV writer live in the on-demand module, loaded on the first export.
  const m = await extraModule();
  const text = kind === 'svg'
    ? await figureSvg(id)
    : m.export_figure_csv(id, getState(), currentSettings(false), compareView(id));
  download(`${name}.${kind}`, new Blob([text], { type: kind === 'svg' ? 'image/svg+xml' : 'text/csv' }));
}

/** @param {string} name @param {string} kind svg or csv */
async function exportFront(name, kind) {
  const d = session.design;
  if (d?.kind !== 'front') return;
  const { plot, csv } = d.result[getState().units];
  const m = await extraModule();
  if (kind === 'svg') download(`${name}.svg`, new Blob([m.export_plot_svg(plot, getState(), 1280, 794)], { type: 'image/svg+xml' }));
  else download(`${name}.csv`, new Blob([m.export_csv_with_notes(csv, getState())], { type: 'text/csv' }));
}
