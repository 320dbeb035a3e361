// @ts-check
// Browser tests (headless Chromium, playwright-core) of the built page: Exports of a figure (SVG, PNG, CSV) and the copy-link button.
//   node --test tests/browser/exports.test.mjs   (needs ./build.sh build; see helpers.mjs)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { base, csvBody, openPage, waitReady, setup } from './helpers.mjs';

setup();

test('10. exports: SVG, PNG and CSV downloads of a figure; copy link', { timeout: 30000 }, async () => {
  const { context, page, errors } = await openPage({ context: { acceptDownloads: true } });
  await page.goto(`${base}#ns=0.1`);
  await waitReady(page);
  const get = async (kind) => {
    const [dl] = await Promise.all([
      page.waitForEvent('download', { timeout: 10000 }),
      page.click(`button[data-export=${kind}][data-figure-id="3"]`),
    ]);
    return { name: dl.suggestedFilename(), body: readFileSync(await dl.path()) };
  };
  const svg = await get('svg');
  assert.equal(svg.name, 'railcar-fig3.svg');
  assert.match(svg.body.toString('utf8'), /<svg[\s\S]*<\/svg>\s*$/);
  const png = await get('png');
  assert.equal(png.name, 'railcar-fig3.png');
  assert.deepEqual([...png.body.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  assert.ok(png.body.length > 5000, `PNG only ${png.body.length} bytes`);
  const csv = await get('csv');
  assert.equal(csv.name, 'railcar-fig3.csv');
  // The parameters as `# ` lines above the header (helpers.mjs csvBody skips them).
  const { notes, body } = csvBody(csv.body.toString('utf8'));
  assert.ok(notes.some((l) => /^# Car: .*n_s = 0\.1$/.test(l)), notes.join('\n'));
  const lines = body.trim().split(/\r?\n/);
  assert.ok(lines.length > 100, `CSV has ${lines.length} lines`);
  assert.match(lines[0], /^"frequency/, `CSV header: ${lines[0]}`);
  assert.ok(lines[0].split(',').length >= 2, `CSV header: ${lines[0]}`);

  // Copy link: either copied, or shown in a field for copying by hand; either way the URL is current.
  await page.click('#copy-link');
  await page.locator('#messages').filter({ hasText: /\S/ }).waitFor({ timeout: 3000 });
  const href = await page.evaluate(() => location.href);
  assert.match(href, /#ns=0\.1$/);
  const copyField = page.locator('#messages input.link-copy');
  if (await copyField.count()) assert.equal(await copyField.inputValue(), href);
  else assert.match(await page.locator('#messages').textContent(), /Link copied/);
  assert.deepEqual(errors, []);
  await context.close();
});
