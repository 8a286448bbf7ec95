import { describe, expect, it } from 'vitest';
import { buildChunkedBlob } from '../../src/io/chunked-blob';
import { traceJsonParts } from '../../src/io/trace-json-parts';
import { parseTraceText, serializeTrace } from '../../src/trace/trace-io';
import { fixtureTrace } from './trace-fixture';

describe('trace export in chunks', () => {
  it('the pieces join to exactly the canonical trace JSON', () => {
    const t = fixtureTrace();
    const pieces = [...traceJsonParts(t)];
    expect(pieces.length).toBeGreaterThan(10);
    expect(pieces.join('')).toBe(serializeTrace(t));
  });

  it('round trip: the exported Blob parses back to the same trace', async () => {
    const t = fixtureTrace();
    const blob = await buildChunkedBlob(traceJsonParts(t), { type: 'application/json', partChars: 64 });
    expect(parseTraceText(await blob.text())).toEqual(t);
  });

  it('yields to the event loop while building a large file', async () => {
    let clock = 0;
    let yields = 0;
    const pieces = (function* () {
      for (let i = 0; i < 1000; i++) {
        clock += 1; // each piece "costs" 1 ms
        yield `${i},`;
      }
    })();
    const blob = await buildChunkedBlob(pieces, { type: 'text/plain', partChars: 100, now: () => clock, yieldFn: async () => { yields++; } });
    expect(yields).toBeGreaterThanOrEqual(1000 / 12 - 1);
    const text = await blob.text();
    expect(text.startsWith('0,1,2,')).toBe(true);
    expect(text.endsWith('999,')).toBe(true);
  });
});

describe('trace export pieces stay small', () => {
  it('long track columns are split into runs, and the bytes are still canonical', () => {
    const t = fixtureTrace();
    const n = 10_000;
    t.tracks.subjects[0] = { agent: 1, t: Array.from({ length: n }, (_, i) => i / 10), x: Array(n).fill(1.5), y: Array(n).fill(0), bodyYaw: Array(n).fill(0.25), torsoYaw: Array(n).fill(0), headYaw: Array(n).fill(0), headPitch: Array(n).fill(0), eyeYaw: Array(n).fill(0), eyePitch: Array(n).fill(0), lid: Array(n).fill(0) };
    const pieces = [...traceJsonParts(t)];
    expect(pieces.join('')).toBe(serializeTrace(t));
    expect(Math.max(...pieces.map((p) => p.length))).toBeLessThan(4096 * 8);
  });
});
