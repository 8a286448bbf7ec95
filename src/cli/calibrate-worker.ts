/**
 * Worker thread of `npm run calibrate`: receives { id, config, seconds, observed }, runs measureRun and
 * posts { id, result } (progress as { id, progress }). Started by calibrate.ts through tsx's
 * tsImport so that it runs the TypeScript sources directly.
 */
import { parentPort } from 'node:worker_threads';
import type { ObservedTables } from '../observe/observed-tables';
import type { SimConfig } from '../sim/config/config-schema';
import { measureRun } from './measure-run';

interface Job {
  id: number;
  config: SimConfig;
  seconds: number;
  observed: ObservedTables | null;
}

const port = parentPort;
if (!port) throw new Error('calibrate-worker must run in a worker thread');
port.on('message', (job: Job) => {
  try {
    const result = measureRun(job.config, job.seconds, (progress) => port.postMessage({ id: job.id, progress }), job.observed);
    port.postMessage({ id: job.id, result });
  } catch (e) {
    port.postMessage({ id: job.id, error: e instanceof Error ? (e.stack ?? e.message) : String(e) });
  }
});
