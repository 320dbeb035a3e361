// @ts-check
// Long computations in a Web Worker, one at a time per runner: a new job supersedes an
// unfinished one, and cancel() stops it at once (its worker is terminated, so nothing keeps the
// CPU busy). The worker (worker.js) runs railcar_extra.wasm; `wasm`, when given, is that module's
// bytes for a worker that cannot fetch it (the standalone page). Nothing here touches the DOM.

export class Cancelled extends Error {
  /** @param {string} why */
  constructor(why) {
    super(why);
    this.name = 'Cancelled';
  }
}

/**
 * @typedef {{ id: number, resolve: (r: { result: any, ms: number }) => void, reject: (e: Error) => void,
 *   onProgress: (fraction: number) => void }} Pending
 */

export class WorkerJobs {
  /** @param {() => Worker} makeWorker @param {Uint8Array | null} [wasm] */
  constructor(makeWorker, wasm = null) {
    this.makeWorker = makeWorker;
    this.wasm = wasm;
    /** @type {Worker | null} */
    this.worker = null;
    this.seq = 0;
    /** @type {Pending | null} */
    this.pending = null;
  }

  // Runs `job` ('profile', 'joint' or 'front') with `args`; `onProgress(fraction)` hears its
  // progress. Resolves with {result, ms}; rejects with the core's message, or Cancelled.
  /**
   * @param {string} job @param {any} args @param {(fraction: number) => void} [onProgress]
   * @param {Transferable[]} [transfer]
   * @returns {Promise<{ result: any, ms: number }>}
   */
  run(job, args, onProgress = () => {}, transfer = []) {
    this.stop(new Cancelled('superseded by a newer request'));
    const worker = (this.worker ??= this.spawn());
    const id = ++this.seq;
    return new Promise((resolve, reject) => {
      this.pending = { id, resolve, reject, onProgress };
      worker.postMessage({ id, job, args, wasm: this.wasm }, transfer);
    });
  }

  get busy() {
    return this.pending !== null;
  }

  cancel() {
    this.stop(new Cancelled('cancelled'));
  }

  /** @param {Error} error */
  stop(error) {
    if (!this.pending) return;
    this.worker?.terminate();
    this.worker = null;
    const p = this.pending;
    this.pending = null;
    p.reject(error);
  }

  spawn() {
    const w = this.makeWorker();
    w.onmessage = ({ data }) => {
      const p = this.pending;
      if (!p || data.id !== p.id) return;
      if (data.progress !== undefined) {
        p.onProgress(data.progress);
        return;
      }
      this.pending = null;
      if (data.error) {
        // A fresh worker for the next job: this one's module may have failed to load or
        // trapped (out of memory), and a wasm instance does not recover from either.
        this.worker?.terminate();
        this.worker = null;
        p.reject(new Error(data.error));
      } else p.resolve({ result: data.result, ms: data.ms });
    };
    w.onerror = (e) => {
      e.preventDefault();
      const p = this.pending;
      this.pending = null;
      this.worker?.terminate();
      this.worker = null;
      p?.reject(new Error(`the worker failed: ${e.message || 'no message'}`));
    };
    return w;
  }
}
