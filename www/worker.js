// @ts-check
// The page's worker: runs what takes longer than a frame in railcar_extra.wasm, off the page's
// thread: the analysis of a measured profile, the optimisations (the paper's cyclic one, the joint
// one, the Pareto front), the reproduction of the paper's study and the ride in the time domain.
// Messages: {id, job, args, wasm?} in; {id, progress} while it runs, then {id, result, ms} or
// {id, error}. The served page's worker fetches the module beside railcar.js; the standalone
// page sends its inlined bytes as `wasm`.
import init, { initSync, analyse_profile_csv, design_optimise, design_front, optimise, reproduce_paper, simulate_ride } from '../railcar_extra.js';

let ready = null;

function load(wasm) {
  ready ??= wasm
    ? Promise.resolve(initSync({ module: wasm }))
    : init({ module_or_path: new URL('../railcar_extra_bg.wasm', import.meta.url) });
  return ready;
}

const JOBS = {
  profile: async ({ file, options }) => analyse_profile_csv(new Uint8Array(await file.arrayBuffer()), options),
  // `state`: the page state when its model is extended (the searches then run on its extended
  // car), else null (the paper's model).
  joint: ({ car, objective, free, bounds, bands, state }, progress) => design_optimise(car, objective, free, bounds, bands, progress, state),
  front: ({ car, objective, free, bounds, points, state }, progress) => design_front(car, objective, free, bounds, points, progress, state),
  cyclic: ({ car, objective, free, bounds, state }) => optimise(car, objective, free, bounds, state),
  reproduce: () => reproduce_paper(),
  // The ride in the time domain (issue 13): the page state, the ride's request, the plots' buckets;
  // over the imported measured profile, its file and import options.
  ride: async ({ state, ride, buckets, profile }, progress) =>
    simulate_ride(state, ride, buckets, progress, profile ? new Uint8Array(await profile.file.arrayBuffer()) : undefined, profile?.options),
};

self.onmessage = async ({ data }) => {
  const { id, job, args, wasm } = data;
  try {
    if (!Object.hasOwn(JOBS, job)) throw new Error(`no job ${String(job).slice(0, 40)}`);
    await load(wasm);
    const t0 = performance.now();
    const result = await JOBS[job](args, (progress) => self.postMessage({ id, progress }));
    self.postMessage({ id, result, ms: performance.now() - t0 });
  } catch (e) {
    self.postMessage({ id, error: String(/** @type {any} */ (e)?.message || e) });
  }
};
