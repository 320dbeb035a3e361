// @ts-check
// The extended car's pure JS: a vehicle file's text to the object the on-demand module reads.
//   node --test tests/unit/extended.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseVehicleText } from '../../www/extended.js';

test('a vehicle file is parsed as JSON; text that is not JSON is refused naming the file', () => {
  assert.deepEqual(parseVehicleText('{"units": "si", "nb": 0.02}'), { units: 'si', nb: 0.02 });
  // Any JSON value goes on to the core, which names what is wrong with it.
  assert.deepEqual(parseVehicleText('[1]'), [1]);
  for (const bad of ['{units: si', '', '{"a": 1,}', 'NaN']) {
    assert.throws(() => parseVehicleText(bad), (e) => e instanceof Error && /^vehicle: not JSON \(/.test(e.message) && e.cause instanceof SyntaxError, bad);
  }
});
