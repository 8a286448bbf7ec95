import { Worker } from 'node:worker_threads';
import type { ObservedTables } from '../observe/observed-tables';
import type { SimConfig } from '../sim/config/config-schema';
import type { RunMeasure } from './measure-run';

/**
 * A small pool of worker threads running measureRun jobs in parallel (one per core by default),
 * each worker loading the TypeScript sources through tsx. `progress` is called with the job's
 * index and its fraction done.
 */
export class MeasurePool {
  private readonly workers: Worker[] = [];
  constructor(size: number) {
    const url = new URL('./calibrate-worker.ts', import.meta.url).href;
    const boot = `import('tsx/esm/api').then((api) => api.tsImport(${JSON.stringify(url)}, ${JSON.stringify(import.meta.url)}))`;
    for (let i = 0; i < size; i++) this.workers.push(new Worker(boot, { eval: true }));
  }

  /** Runs every job (config, seconds, the observations to compare with), at most one per worker at a time; results in job order. */
  run(jobs: { config: SimConfig; seconds: number; observed?: ObservedTables | null }[], progress?: (job: number, fraction: number) => void): Promise<RunMeasure[]> {
    return new Promise((resolve, reject) => {
      const results: RunMeasure[] = new Array(jobs.length);
      let next = 0;
      let done = 0;
      if (jobs.length === 0) resolve(results);
      const feed = (w: Worker) => {
        if (next >= jobs.length) return;
        const id = next++;
        const onMsg = (m: { id: number; progress?: number; result?: RunMeasure; error?: string }) => {
          if (m.id !== id) return;
          if (m.progress !== undefined) {
            progress?.(id, m.progress);
            return;
          }
          w.off('message', onMsg);
          w.off('error', onErr);
          if (m.error !== undefined) {
            reject(new Error(`job ${id}: ${m.error}`));
            return;
          }
          results[id] = m.result!;
          progress?.(id, 1);
          if (++done === jobs.length) resolve(results);
          else feed(w);
        };
        const onErr = (e: Error) => reject(e);
        w.on('message', onMsg);
        w.on('error', onErr);
        w.postMessage({ id, config: jobs[id]!.config, seconds: jobs[id]!.seconds, observed: jobs[id]!.observed ?? null });
      };
      for (const w of this.workers) feed(w);
    });
  }

  async close(): Promise<void> {
    await Promise.all(this.workers.map((w) => w.terminate()));
  }
}
