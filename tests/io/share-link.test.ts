import { describe, expect, it } from 'vitest';
import { configWith, defaultConfig } from '../../src/sim/config/defaults';
import { decodeShareFragment, encodeShareFragment } from '../../src/io/share-link';
import { decodeBase64Url, encodeBase64Url } from '../../src/io/base64url';

const D = defaultConfig();

describe('share link (#config=<base64url of the diff from the defaults>)', () => {
  it('round trip of a changed configuration', () => {
    const cfg = configWith({ seed: 99, walking: { table: { shops: { look: 0.25 } } }, perception: { view: { centralDeg: 50 } } });
    const frag = encodeShareFragment(cfg, D);
    expect(frag).toMatch(/^config=[A-Za-z0-9_-]+$/);
    const r = decodeShareFragment(`#${frag}`, D);
    expect(r.kind).toBe('config');
    if (r.kind === 'config' && r.ok) expect(r.value).toEqual(cfg);
    else throw new Error('expected a valid configuration');
  });

  it('holds only the difference (compact)', () => {
    const cfg = configWith({ seed: 5 });
    const frag = encodeShareFragment(cfg, D);
    expect(JSON.parse(decodeBase64Url(frag.slice('config='.length)))).toEqual({ seed: 5 });
    expect(encodeShareFragment(D, D)).toBe(`config=${encodeBase64Url('{}')}`);
  });

  it('no config parameter: none; other parameters are ignored', () => {
    expect(decodeShareFragment('', D).kind).toBe('none');
    expect(decodeShareFragment('#view=top', D).kind).toBe('none');
    const r = decodeShareFragment(`#view=top&${encodeShareFragment(configWith({ seed: 3 }), D)}`, D);
    expect(r.kind === 'config' && r.ok && r.value.seed).toBe(3);
  });

  it.each([
    ['characters outside base64url', '#config=abc$%', /base64url/],
    ['not JSON', `#config=${encodeBase64Url('{"seed":')}`, /not valid JSON/],
    ['not an object', `#config=${encodeBase64Url('[1]')}`, /expected a JSON object/],
    ['a bad value', `#config=${encodeBase64Url('{"walking":{"table":{"cars":{"look":7}}}}')}`, /walking\.table\.cars\.look: got 7/],
    ['an unknown key', `#config=${encodeBase64Url('{"hack":1}')}`, /hack: got 1; unknown field/],
    ['an impossible length', '#config=a', /impossible length/],
  ])('a tampered link (%s) gives a clear message and no configuration', (_name, hash, re) => {
    const r = decodeShareFragment(hash, D);
    expect(r.kind).toBe('config');
    if (r.kind !== 'config' || r.ok) throw new Error('expected a rejection');
    expect(r.issues[0]!.message).toMatch(/^shared link: /);
    expect(r.issues.map((i) => i.message).join('\n')).toMatch(re);
  });

  it('an unknown scene in a link is refused when the scenes are known', () => {
    const r = decodeShareFragment(`#config=${encodeBase64Url('{"scene":"harbour"}')}`, D, { scenes: ['busstop', 'street'] });
    expect(r.kind === 'config' && !r.ok && r.issues[0]!.path).toBe('scene');
  });

  it('base64url round trips non-ASCII text', () => {
    const s = 'Vilhjálmsson → ✓';
    expect(decodeBase64Url(encodeBase64Url(s))).toBe(s);
  });
});
