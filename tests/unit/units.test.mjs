// @ts-check
// Unit tests of www/units.js: the page's number format and its display units.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { factor, fmtCar, fmtNum, fromDisplay, parseNumber, symbol, toDisplay } from '../../www/units.js';

test('fmtNum: significant digits, exponents for the very small and large, unbounded', () => {
  assert.equal(fmtNum(4.65), '4.65');
  assert.equal(fmtNum(1 / 3), '0.3333');
  assert.equal(fmtNum(123456.7), '123500');
  assert.equal(fmtNum(2.5e-4), '2.500e-4');
  assert.equal(fmtNum(1234567), '1.235e+6');
  assert.equal(fmtNum(0), '0');
  assert.equal(fmtNum(-0.0123456, 3), '-0.0123');
  assert.equal(fmtNum(null), 'unbounded');
  assert.equal(fmtNum(undefined), 'unbounded');
  assert.equal(fmtNum(Infinity), 'Infinity');
  assert.equal(fmtNum(0.45359237, 6), '0.453592');
});

test('fmtCar and parseNumber', () => {
  assert.equal(fmtCar({ fg_hz: 4.123456, ng: 0.2, ns: 0.0851 }), 'f_g = 4.123 Hz, n_g = 0.2, n_s = 0.0851');
  assert.ok(Number.isNaN(parseNumber('  ')));
  assert.equal(parseNumber(' 12.5 '), 12.5);
  assert.ok(Number.isNaN(parseNumber('1,5')));
});

test('display units: factors from the table, and K in SI depends on the slope', () => {
  const si = { weight: { factor: 0.45359237, symbol: 'kg' }, length: { factor: 0.3048, symbol: 'm' } };
  const s = { units: 'si', n: 2 };
  assert.equal(toDisplay(si, 'weight', 153600, s), 153600 * 0.45359237);
  assert.ok(Math.abs(fromDisplay(si, 'length', toDisplay(si, 'length', 85, s), s) - 85) < 1e-12);
  assert.equal(symbol(si, 'length'), 'm');
  assert.equal(symbol(si, 'ratio'), '');
  assert.equal(factor(si, 'ratio', s), 1);
  // K ft²·(cycle/ft)^(n−1) → m²·(cycle/m)^(n−1): 0.3048^(3−n); with n = 3 the units cancel.
  assert.equal(factor(si, 'k', { units: 'si', n: 2 }), 0.3048);
  assert.equal(factor(si, 'k', { units: 'si', n: 3 }), 1);
  assert.equal(factor(si, 'k', { units: 'us', n: 2 }), 1);
  assert.ok(Math.abs(factor(si, 'k', { units: 'si', n: 2.07 }) - 0.3048 ** 0.93) < 1e-15);
});

test('K’s factor takes m per ft from the table (no constant of its own)', () => {
  const table = { length: { factor: 0.5, symbol: 'half-ft' } };
  assert.equal(factor(table, 'k', { units: 'si', n: 1 }), 0.25);
  assert.equal(factor({}, 'k', { units: 'si', n: 1 }), 1);
});
