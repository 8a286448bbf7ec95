import { describe, expect, it } from 'vitest';
import { configWith, defaultConfig } from '../../src/sim/config/defaults';
import { clearStoredConfig, loadStoredConfig, saveStoredConfig, STORAGE_KEY, type KeyValueStore } from '../../src/io/config-storage';

class MemoryStore implements KeyValueStore {
  readonly map = new Map<string, string>();
  getItem(k: string) {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    this.map.set(k, v);
  }
  removeItem(k: string) {
    this.map.delete(k);
  }
}

const D = defaultConfig();

describe('panel state in local storage', () => {
  it('save then load gives the same configuration', () => {
    const s = new MemoryStore();
    const cfg = configWith({ memory: { spanS: 4 }, crowd: { scale: 2 } });
    expect(saveStoredConfig(s, cfg, D)).toBe(true);
    const r = loadStoredConfig(s, D);
    expect(r).toEqual({ status: 'ok', config: cfg });
  });

  it('nothing stored: none; cleared: none', () => {
    const s = new MemoryStore();
    expect(loadStoredConfig(s, D).status).toBe('none');
    saveStoredConfig(s, D, D);
    clearStoredConfig(s);
    expect(loadStoredConfig(s, D).status).toBe('none');
  });

  it.each([
    ['not JSON', '{oops', /not valid JSON/],
    ['another format', '{"format":"x","version":1,"diff":{}}', /format/],
    ['another version', '{"format":"idle-gaze-panel","version":9,"diff":{}}', /version 9/],
    ['a bad value', '{"format":"idle-gaze-panel","version":1,"diff":{"perception":{"zones":{"intimateM":-1}}}}', /perception\.zones\.intimateM: got -1/],
  ])('a tampered entry (%s) is ignored with issues', (_n, raw, re) => {
    const s = new MemoryStore();
    s.setItem(STORAGE_KEY, raw);
    const r = loadStoredConfig(s, D);
    expect(r.status).toBe('invalid');
    if (r.status === 'invalid') expect(r.issues.map((i) => i.message).join('\n')).toMatch(re);
  });

  it('a storage that throws never breaks saving or loading', () => {
    const broken: KeyValueStore = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('quota');
      },
      removeItem: () => {
        throw new Error('denied');
      },
    };
    expect(saveStoredConfig(broken, D, D)).toBe(false);
    expect(loadStoredConfig(broken, D).status).toBe('none');
    expect(() => clearStoredConfig(broken)).not.toThrow();
  });
});
