// @ts-check
// The car animation's frame cost (issue 13: "the animation's frame ≤ 4 ms"), measured one way
// for tests/browser/animation.test.mjs (printed, never asserted: the machine is shared) and for
// tests/bench_browser.mjs (its animation_frame rows in ./build.sh bench): the animation panel
// (www/animation.js) plays what it shows at 1× for a while, and each frame's drawing cost (the
// core's frame geometry and the canvas strokes, performance.now in the page) is read back.

/** How long the animation plays at 1× for one measurement, ms. */
export const PLAY_MS = 3000;

/**
 * Plays the animation panel's current source at 1× for `ms` and returns the costs of the frames
 * drawn meanwhile, ms (www/animation.js frameTimes and framesDrawn; at most its last 600).
 * @param {import('playwright-core').Page} page @param {number} [ms]
 * @returns {Promise<number[]>}
 */
export async function playAndMeasure(page, ms = PLAY_MS) {
  await page.locator('#animation-speed').selectOption('1');
  const before = await page.evaluate(() => import('/www/animation.js').then((m) => m.framesDrawn()));
  if (!(await page.evaluate(() => import('/www/animation.js').then((m) => m.animationState().playing)))) {
    await page.locator('#animation-play').click();
  }
  await page.waitForTimeout(ms);
  return page.evaluate((n0) => import('/www/animation.js').then((m) => m.frameTimes().slice(-(m.framesDrawn() - n0))), before);
}

/**
 * The median and 90th percentile of frame costs (the sorted sample's middle and 90 % element).
 * @param {number[]} costs @returns {{ median_ms: number, p90_ms: number, frames: number }}
 */
export function frameStats(costs) {
  if (!costs.length) throw new Error('no animation frames were drawn');
  const sorted = [...costs].sort((x, y) => x - y);
  return { median_ms: sorted[Math.floor(sorted.length / 2)], p90_ms: sorted[Math.floor(0.9 * sorted.length)], frames: sorted.length };
}
