import { buildChunkedBlob } from './src/io/chunked-blob';
import { traceJsonParts } from './src/io/trace-json-parts';
import { gazesCsvParts } from './src/io/gazes-csv';
import { gazesBmlParts } from './src/io/gazes-bml';
import { serializeTrace } from './src/trace/trace-io';
import { fixtureTrace, gazeRecord } from './tests/io/trace-fixture';
const t = fixtureTrace();
const N = 200_000;
t.gazes = Array.from({ length: N }, (_, i) => gazeRecord({ id: i, agent: 1 + (i % 2), start: i * 0.5, end: i * 0.5 + 0.4, direction: i % 3 ? 'entity' : 'ground', targetId: i % 3 ? 3 : null, targetKind: i % 3 ? 'person' : null, bearingDeg: i % 3 ? 12.5 : null }));
const S = 36000;
t.tracks.subjects = [1, 2].map((agent) => ({ agent, t: Array.from({ length: S }, (_, i) => i * 0.1), x: Array(S).fill(1.234), y: Array(S).fill(2.5), bodyYaw: Array(S).fill(0.1), torsoYaw: Array(S).fill(0), headYaw: Array(S).fill(0.2), headPitch: Array(S).fill(-0.1), eyeYaw: Array(S).fill(0), eyePitch: Array(S).fill(0), lid: Array(S).fill(0) }));
let t0 = performance.now(); const ref = serializeTrace(t); console.log('serializeTrace (one blocking call)', (performance.now() - t0).toFixed(0), 'ms');
for (const [name, parts] of [['trace', () => traceJsonParts(t)], ['csv', () => gazesCsvParts(t.gazes)], ['bml', () => gazesBmlParts(t.gazes, { tracks: t.tracks.subjects })]] as const) {
  let last = performance.now(); let maxGap = 0; let yields = 0;
  t0 = performance.now();
  const blob = await buildChunkedBlob(parts(), { type: 'x', yieldFn: async () => { const n = performance.now(); maxGap = Math.max(maxGap, n - last); yields++; await new Promise((r) => setTimeout(r, 0)); last = performance.now(); } });
  console.log(name, `${(blob.size / 1e6).toFixed(1)} MB`, `total ${(performance.now() - t0).toFixed(0)} ms`, `yields ${yields}`, `longest stretch ${maxGap.toFixed(1)} ms`);
  if (name === 'trace') console.log('same bytes as serializeTrace:', (await blob.text()) === ref);
}
