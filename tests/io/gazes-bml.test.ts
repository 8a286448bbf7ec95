import { describe, expect, it } from 'vitest';
import { BML_NAMESPACE, bmlGazeAttrs, gazesBml } from '../../src/io/gazes-bml';
import { xmlEscape } from '../../src/io/xml-escape';
import { fixtureTrace, gazeRecord } from './trace-fixture';

/** Attributes of every <gaze> element, as maps (values unescaped). */
function gazeElements(xml: string): Record<string, string>[] {
  const out: Record<string, string>[] = [];
  for (const m of xml.matchAll(/<gaze ([^>]*)\/>/g)) {
    const attrs: Record<string, string> = {};
    for (const a of m[1]!.matchAll(/(\w+)="([^"]*)"/g)) attrs[a[1]!] = a[2]!.replace(/&quot;/g, '"').replace(/&apos;/g, "'").replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
    out.push(attrs);
  }
  return out;
}

/** A minimal well-formedness check: tags balance and no raw '<' or '&' in text. */
function balanced(xml: string): boolean {
  const stack: string[] = [];
  for (const m of xml.replace(/<\?xml[^>]*\?>/, '').replace(/<!--[\s\S]*?-->/g, '').matchAll(/<(\/?)([\w:]+)[^>]*?(\/?)>/g)) {
    if (m[3] === '/') continue;
    if (m[1] === '/') {
      if (stack.pop() !== m[2]) return false;
    } else stack.push(m[2]!);
  }
  return stack.length === 0 && !/&(?!amp;|lt;|gt;|quot;|apos;)/.test(xml);
}

describe('gazes as BML 1.0', () => {
  const t = fixtureTrace();
  const xml = gazesBml(t.gazes, { tracks: t.tracks.subjects, scene: t.scene, seed: t.seed });

  it('one <bml> block per subject in the BML 1.0 namespace, one <gaze> per gaze', () => {
    expect(xml.startsWith('<?xml version="1.0" encoding="UTF-8"?>')).toBe(true);
    const blocks = [...xml.matchAll(/<bml xmlns="([^"]+)" id="([^"]+)" characterId="([^"]+)">/g)];
    expect(blocks.map((b) => b[1])).toEqual([BML_NAMESPACE, BML_NAMESPACE]);
    expect(blocks.map((b) => b[3])).toEqual(['agent-1', 'agent-2']);
    expect(gazeElements(xml)).toHaveLength(t.gazes.length);
    expect(balanced(xml)).toBe(true);
  });

  it('entities are targets by name, with sync points in order', () => {
    const g = gazeElements(xml).find((e) => e.id === 'gaze-1')!;
    expect(g.target).toBe('person-3');
    expect(g.offsetDirection).toBeUndefined();
    expect(Number(g.start)).toBe(1.5);
    expect(Number(g.end)).toBe(2.25);
    expect(Number(g.start) <= Number(g.ready) && Number(g.ready) <= Number(g.relax) && Number(g.relax) <= Number(g.end)).toBe(true);
    expect(g.influence).toBe('EYES'); // 10 degrees: within the eyes' 35
    expect(gazeElements(xml).find((e) => e.id === 'gaze-4')!.influence).toBe('HEAD'); // 90 degrees
  });

  it('relative directions become offsetDirection DOWN / LEFT / RIGHT with angles from the pose', () => {
    const els = gazeElements(xml);
    const ground = els.find((e) => e.id === 'gaze-0')!;
    expect(ground.target).toBe('agent-1-ahead');
    expect(ground.offsetDirection).toBe('DOWN');
    // eye height 1.62 m, point on the ground 2.5 m ahead: atan(1.62 / 2.5) = 32.9 degrees
    expect(Number(ground.offsetAngle)).toBeCloseTo((Math.atan2(1.62, 2.5) * 180) / Math.PI, 1);
    // subject 2 faces -y from (0, 5); (10, 5) lies to its left at 90 degrees
    const left = els.find((e) => e.id === 'gaze-2')!;
    expect(left.offsetDirection).toBe('LEFT');
    expect(Number(left.offsetAngle)).toBeCloseTo(90, 0);
    // (-12, 5) lies to its right
    const other = els.find((e) => e.id === 'gaze-3')!;
    expect(other.offsetDirection).toBe('RIGHT');
    expect(Number(other.offsetAngle)).toBeCloseTo(90, 0);
  });

  it('without tracks, directions fall back to the documented default offsets', () => {
    const a = bmlGazeAttrs(gazeRecord({ id: 9, agent: 4, start: 0, end: 1, direction: 'right', targetType: 'right' }), undefined);
    expect(a.offsetDirection).toBe('RIGHT');
    expect(a.offsetAngle).toBe(45);
    const ahead = bmlGazeAttrs(gazeRecord({ id: 10, agent: 4, start: 0, end: 1, direction: 'ahead', targetType: 'ahead' }), undefined);
    expect(ahead.offsetDirection).toBeNull();
  });

  it('one block per gaze on request', () => {
    const per = gazesBml(t.gazes, { blocks: 'gaze' });
    expect([...per.matchAll(/<bml /g)]).toHaveLength(t.gazes.length);
    expect(balanced(per)).toBe(true);
  });

  it('XML-escapes everything', () => {
    expect(xmlEscape(`<a href="x">&'\u0001`)).toBe('&lt;a href=&quot;x&quot;&gt;&amp;&apos;');
    const hostile = gazeRecord({ id: 1, agent: 1, start: 0, end: 1, direction: 'entity', targetId: 2, targetKind: '"><x/>' as never });
    const out = gazesBml([hostile], { scene: '<&>' });
    expect(out).not.toContain('<x/>');
    expect(balanced(out)).toBe(true);
    expect(gazeElements(out)[0]!.target).toBe('"><x/>-2');
  });
});
