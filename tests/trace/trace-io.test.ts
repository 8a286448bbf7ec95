import { describe, expect, it } from 'vitest';
import { NdjsonTraceReader, parseTraceNdjson } from '../../src/trace/ndjson-reader';
import { writeTraceNdjson } from '../../src/trace/ndjson-writer';
import { parseTraceText, serializeTrace, writeTraceJsonChunks } from '../../src/trace/trace-io';
import { syntheticTrace } from './synthetic-trace';

function ndjsonOf(trace: ReturnType<typeof syntheticTrace>, chunk = 2): string {
  const parts: string[] = [];
  writeTraceNdjson(trace, (s) => parts.push(s), chunk);
  return parts.join('');
}

describe('trace serialisation', () => {
  it('round-trips trace -> JSON -> trace to an equal trace and the same bytes', () => {
    const t = syntheticTrace();
    const text = serializeTrace(t);
    const back = parseTraceText(text);
    expect(back).toEqual(t);
    expect(serializeTrace(back)).toBe(text);
  });

  it('writes canonical JSON: the key order of the input does not change the bytes', () => {
    const t = syntheticTrace();
    const reordered = { ...Object.fromEntries(Object.entries(t).reverse()) } as typeof t;
    expect(Object.keys(reordered)[0]).not.toBe(Object.keys(t)[0]);
    expect(serializeTrace(reordered)).toBe(serializeTrace(t));
    expect(serializeTrace(t).startsWith('{"blinks":[')).toBe(true);
  });

  it('chunked JSON writing gives exactly the serialised bytes', () => {
    const t = syntheticTrace();
    const parts: string[] = [];
    writeTraceJsonChunks(t, (s) => parts.push(s), 64);
    expect(parts.length).toBeGreaterThan(10);
    expect(parts.join('')).toBe(serializeTrace(t));
  });

  it('round-trips trace -> NDJSON -> trace, tracks split into chunks and reassembled', () => {
    const t = syntheticTrace();
    const text = ndjsonOf(t, 2);
    const lines = text.trimEnd().split('\n');
    expect(JSON.parse(lines[0]!).kind).toBe('header');
    expect(JSON.parse(lines.at(-1)!).kind).toBe('end');
    expect(lines.filter((l) => l.includes('"kind":"track"'))).toHaveLength(4);
    expect(parseTraceNdjson(text)).toEqual(t);
    expect(parseTraceText(text)).toEqual(t);
  });

  it('reads NDJSON fed in arbitrary pieces', () => {
    const t = syntheticTrace();
    const text = ndjsonOf(t);
    const r = new NdjsonTraceReader();
    for (let i = 0; i < text.length; i += 37) r.write(text.slice(i, i + 37));
    expect(r.finish()).toEqual(t);
  });

  it('refuses a cut NDJSON file (no end line) and names the problem', () => {
    const text = ndjsonOf(syntheticTrace());
    const cut = text.split('\n').slice(0, -2).join('\n');
    expect(() => parseTraceNdjson(cut)).toThrow(/no end line: the file is incomplete/);
  });

  it('refuses NDJSON with a lost record line (counts do not match)', () => {
    const lines = ndjsonOf(syntheticTrace()).split('\n');
    const i = lines.findIndex((l) => l.includes('"kind":"gaze"'));
    lines.splice(i, 1);
    expect(() => parseTraceNdjson(lines.join('\n'))).toThrow(/announces 5 gazes but the file holds 4/);
  });

  it('names the line and field of a bad NDJSON record', () => {
    const lines = ndjsonOf(syntheticTrace()).split('\n');
    const i = lines.findIndex((l) => l.includes('"kind":"blink"'));
    lines[i] = lines[i]!.replace('"cause":"gaze-shift"', '"cause":"sneeze"');
    expect(() => parseTraceNdjson(lines.join('\n'))).toThrow(new RegExp(`line ${i + 1} blink\\.cause`));
  });

  it('names malformed JSON', () => {
    expect(() => parseTraceText('{"format": "idle-gaze-trace",')).toThrow(/malformed JSON/);
  });
});
