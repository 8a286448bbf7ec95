// Entry of SimThread's worker thread: node cannot load TypeScript by itself, and a worker does
// not inherit the parent's tsx loader, so this plain module registers tsx and loads the worker.
import { tsImport } from 'tsx/esm/api';

await tsImport('./sim-worker.ts', import.meta.url);
