// @ts-check
// Numbers as the page shows them, and the display units: the core's units_table(units) gives
// each quantity's factor from the paper's US units and its symbol. No DOM, no wasm.

/** @typedef {Record<string, { factor: number, symbol: string }>} UnitTable quantity → factor and symbol */

/**
 * A number in at most `digits` significant digits, in exponent form when very small or large;
 * null (an unbounded value) reads "unbounded".
 * @param {number | null | undefined} v @param {number} [digits]
 */
export function fmtNum(v, digits = 4) {
  if (v === null || v === undefined) return 'unbounded';
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(digits - 1);
  return String(Number(v.toPrecision(digits)));
}

/** A car's transformer and damping: "f_g = … Hz, n_g = …, n_s = …". @param {{ fg_hz: number, ng: number, ns: number }} o */
export const fmtCar = (o) => `f_g = ${fmtNum(o.fg_hz)} Hz, n_g = ${fmtNum(o.ng)}, n_s = ${fmtNum(o.ns)}`;

/** A field's value as typed: NaN when empty. @param {string} text */
export function parseNumber(text) {
  const t = text.trim();
  return t === '' ? NaN : Number(t);
}

/**
 * The factor from the core's units to the shown ones. The level K of K ν^−n is in
 * ft²·(cycle/ft)^(n−1) in the core: in m²·(cycle/m)^(n−1) it is K · (m per ft)^(3−n), a factor
 * that depends on the slope (m per ft: the table's length factor).
 * @param {UnitTable} table @param {string} q @param {{ units: string, n: number }} s
 */
export function factor(table, q, s) {
  if (q === 'k') return s.units === 'si' ? (table.length?.factor ?? 1) ** (3 - s.n) : 1;
  return table[q]?.factor ?? 1;
}

/** @param {UnitTable} table @param {string} q @param {number} v @param {{ units: string, n: number }} s */
export const toDisplay = (table, q, v, s) => v * factor(table, q, s);

/** @param {UnitTable} table @param {string} q @param {number} v @param {{ units: string, n: number }} s */
export const fromDisplay = (table, q, v, s) => v / factor(table, q, s);

/** @param {UnitTable} table @param {string} q */
export const symbol = (table, q) => table[q]?.symbol ?? '';
