import { describe, expect, it } from 'vitest';
import { MAX_CONFIG_BYTES, readTextLimited } from '../../src/io/file-limits';

describe('readTextLimited', () => {
  it('refuses a file above the limit BEFORE reading it', async () => {
    let read = false;
    const huge = { size: MAX_CONFIG_BYTES + 1, name: 'big.json', text: async () => { read = true; return ''; } };
    const r = await readTextLimited(huge, MAX_CONFIG_BYTES);
    expect(r.ok).toBe(false);
    expect(read).toBe(false);
    if (!r.ok) expect(r.message).toBe("'big.json' is 5.0 MB; expected at most 5.0 MB");
  });

  it('reads a file within the limit', async () => {
    const r = await readTextLimited(new Blob(['{"a":1}']), 100);
    expect(r).toEqual({ ok: true, text: '{"a":1}' });
  });

  it('refuses an empty file and reports read errors', async () => {
    expect((await readTextLimited(new Blob([]), 100)).ok).toBe(false);
    const failing = { size: 3, text: async () => { throw new Error('gone'); } };
    const r = await readTextLimited(failing, 100);
    expect(!r.ok && r.message).toMatch(/could not be read \(gone\)/);
  });
});
