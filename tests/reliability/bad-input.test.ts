import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, rmSync, truncateSync, writeFileSync, closeSync, openSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeEach, describe, expect, it } from 'vitest';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { cloneJson, defaultConfig } from '../../src/sim/config/defaults';
import { ConfigError, type ConfigIssue } from '../../src/sim/config/validate-config';
import { getScene, sceneNames } from '../../src/sim/scene/scene-registry';
import { loadScene, SceneError } from '../../src/sim/scene/scene-loader';
import { Simulation } from '../../src/sim/simulation';
import { parseConfigText } from '../../src/io/config-file';
import { MAX_CONFIG_BYTES, MAX_TRACE_BYTES, readTextLimited, type ReadableFile } from '../../src/io/file-limits';
import { decodeShareFragment, encodeShareFragment } from '../../src/io/share-link';
import { parseTraceText } from '../../src/trace/trace-io';
import { EventDigest, simDigest } from './state-snapshot';

/**
 * Bad input (issue 9): each kind of bad file, value, link or argument is refused through the real
 * import paths (src/io for the panel's files and links, src/sim/scene for scenes, the CLI in a
 * child process for --config), with a message that names the field, the value and what was
 * expected, and the running state is kept: the simulation's configuration and world are
 * byte-identical afterwards, and it goes on to produce exactly the events it would have produced
 * had the bad input never arrived.
 */

const ROOT = resolve(__dirname, '../..');
const SCENES = sceneNames();

/** The configuration the sessions run: the defaults with 3 subjects (to keep the file fast). */
function baseConfig(): SimConfig {
  const cfg = defaultConfig();
  cfg.crowd.subjects = 3;
  return cfg;
}

/**
 * A running simulation that receives imports the way the app does: text -> parseConfigText (with
 * the known scenes) -> Simulation.setConfig only when valid. A twin that never sees any import
 * runs alongside, so that "untouched" also covers the hidden state (rng streams, agents' memory).
 */
class Session {
  readonly sim: Simulation;
  private readonly twin: Simulation;
  private readonly simEvents: EventDigest;
  private readonly twinEvents: EventDigest;
  constructor() {
    const cfg = baseConfig();
    this.sim = new Simulation(cfg, getScene(cfg.scene));
    this.twin = new Simulation(cfg, getScene(cfg.scene));
    this.simEvents = new EventDigest(this.sim);
    this.twinEvents = new EventDigest(this.twin);
    this.sim.runFor(1);
    this.twin.runFor(1);
  }
  /** The import path of a configuration file's text. */
  importText(text: string): ReturnType<typeof parseConfigText> {
    const r = parseConfigText(text, { scenes: SCENES });
    if (r.ok) this.sim.setConfig(r.value);
    return r;
  }
  /** Asserts the state is what it was at `before`, and that both runs continue identically. */
  expectUntouched(before: string): void {
    expect(simDigest(this.sim)).toBe(before);
    this.sim.runFor(1);
    this.twin.runFor(1);
    expect(this.simEvents.digest()).toBe(this.twinEvents.digest());
    expect(simDigest(this.sim)).toBe(simDigest(this.twin));
  }
}

/** The defaults with one change, as the text of a configuration file. */
function fileWith(mutate: (c: SimConfig & Record<string, unknown>) => void): string {
  const c = baseConfig() as SimConfig & Record<string, unknown>;
  mutate(c);
  return JSON.stringify(c, null, 2);
}

/** Issues of a refused import; fails the test if it was accepted. */
function refused(r: { ok: true } | { ok: false; issues: ConfigIssue[] }): ConfigIssue[] {
  expect(r.ok, 'the bad input was accepted').toBe(false);
  return r.ok ? [] : r.issues;
}

/** The issue at `path`, asserting its message names the path, shows the value and says what was expected. */
function issueAt(issues: ConfigIssue[], path: string, shownValue: string): ConfigIssue {
  const i = issues.find((x) => x.path === path);
  expect(i, `no issue at ${path}; got ${issues.map((x) => x.message).join(' | ')}`).toBeDefined();
  expect(i!.message.startsWith(`${path}: got ${shownValue}`), i!.message).toBe(true);
  expect(i!.message).toMatch(/expected/);
  return i!;
}

/** Also hands the parsed bad object straight to the core: it must throw ConfigError naming the path and keep its state. */
function coreRefuses(s: Session, text: string, path: string): void {
  const before = simDigest(s.sim);
  let err: unknown;
  try {
    s.sim.setConfig(JSON.parse(text) as SimConfig);
  } catch (e) {
    err = e;
  }
  expect(err).toBeInstanceOf(ConfigError);
  expect((err as ConfigError).issues.map((i) => i.path)).toContain(path);
  expect(simDigest(s.sim)).toBe(before);
}

describe('bad configuration files are refused with a message and the running state kept', () => {
  let s: Session;
  let before: string;
  beforeEach(() => {
    s = new Session();
    before = simDigest(s.sim);
  });

  it('malformed JSON', () => {
    const issues = refused(s.importText('{"version": 1, "seed": 3,, }'));
    expect(issues).toHaveLength(1);
    expect(issues[0]!.path).toBe('(root)');
    expect(issues[0]!.message).toMatch(/^\(root\): not valid JSON \(.+\); expected a JSON object holding a configuration$/);
    s.expectUntouched(before);
  });

  it('truncated JSON (a file cut short)', () => {
    const text = fileWith(() => {});
    const issues = refused(s.importText(text.slice(0, Math.floor(text.length / 2))));
    expect(issues[0]!.message).toMatch(/not valid JSON/);
    s.expectUntouched(before);
  });

  it('JSON that is not an object', () => {
    for (const text of ['[1,2,3]', '42', '"config"', 'null']) {
      const issues = refused(s.importText(text));
      expect(issues[0]!.path).toBe('(root)');
      expect(issues[0]!.message).toMatch(/expected a JSON object holding a configuration/);
    }
    s.expectUntouched(before);
  });

  it('wrong types: a string for a number, a fraction for an integer, a number for an enum', () => {
    const text = fileWith((c) => {
      (c.memory as Record<string, unknown>).spanS = 'ten';
      c.seed = 1.5;
      (c as Record<string, unknown>).behaviour = 42;
    });
    const issues = refused(s.importText(text));
    issueAt(issues, 'memory.spanS', '"ten"');
    issueAt(issues, 'seed', '1.5');
    issueAt(issues, 'behaviour', '42');
    coreRefuses(s, text, 'memory.spanS');
    s.expectUntouched(before);
  });

  it('missing fields', () => {
    const text = fileWith((c) => {
      delete (c.perception as Record<string, unknown>).view;
      delete (c.walking.table.cars as Record<string, unknown>).look;
    });
    const issues = refused(s.importText(text));
    issueAt(issues, 'perception.view', 'missing');
    issueAt(issues, 'walking.table.cars.look', 'missing');
    coreRefuses(s, text, 'perception.view');
    s.expectUntouched(before);
  });

  it('unknown scene', () => {
    const text = fileWith((c) => { c.scene = 'moon'; });
    const issues = refused(s.importText(text));
    const i = issueAt(issues, 'scene', '"moon"');
    for (const name of SCENES) expect(i.message).toContain(name);
    expect(() => getScene('moon')).toThrow(/Unknown scene "moon"; expected one of: busstop, street, metro/);
    s.expectUntouched(before);
  });

  it('probabilities outside [0, 1]', () => {
    const text = fileWith((c) => {
      c.walking.table.cars.look = 1.5;
      c.waiting.table.social.person.choice = -0.1;
      c.walking.fallback.groundOnDecline = 2;
      c.profiles.femaleShare = -1;
    });
    const issues = refused(s.importText(text));
    issueAt(issues, 'walking.table.cars.look', '1.5');
    issueAt(issues, 'waiting.table.social.person.choice', '-0.1');
    issueAt(issues, 'walking.fallback.groundOnDecline', '2');
    issueAt(issues, 'profiles.femaleShare', '-1');
    coreRefuses(s, text, 'walking.table.cars.look');
    s.expectUntouched(before);
  });

  it('all choice weights zero (walking table, waiting table, fallback weights)', () => {
    const walking = fileWith((c) => {
      for (const k of ['sameGender', 'oppositeGender', 'shops', 'cars', 'other'] as const) c.walking.table[k].choice = 0;
    });
    const wi = refused(s.importText(walking));
    expect(wi.map((i) => i.path)).toEqual(['walking.table']);
    expect(wi[0]!.message).toMatch(/^walking\.table: got .*all choice probabilities are zero; expected at least one above 0/);
    coreRefuses(s, walking, 'walking.table');
    const waiting = fileWith((c) => {
      for (const z of ['intimate', 'personal', 'social', 'public', 'extra'] as const) {
        c.waiting.table[z].object.choice = 0;
        c.waiting.table[z].person.choice = 0;
      }
    });
    expect(refused(s.importText(waiting)).map((i) => i.path)).toEqual(['waiting.table']);
    const fallback = fileWith((c) => { c.waiting.fallback.weights = { ground: 0, ahead: 0, left: 0, right: 0, otherSide: 0 }; });
    const fi = refused(s.importText(fallback));
    expect(fi.map((i) => i.path)).toEqual(['waiting.fallback.weights']);
    expect(fi[0]!.message).toMatch(/all fallback weights are zero; expected at least one weight above 0/);
    s.expectUntouched(before);
  });

  it('minimum above maximum', () => {
    const text = fileWith((c) => {
      c.walking.table.shops.minS = 2; // max 1.34
      c.realisation.blinks.minDurationS = 0.5; // max 0.4
    });
    const issues = refused(s.importText(text));
    const i = issueAt(issues, 'walking.table.shops.minS', '2');
    expect(i.message).toContain('above maximum 1.34 s; expected minS <= maxS');
    expect(issueAt(issues, 'realisation.blinks.minDurationS', '0.5').message).toContain('expected minDurationS <= maxDurationS');
    coreRefuses(s, text, 'walking.table.shops.minS');
    s.expectUntouched(before);
  });

  it('negative radii', () => {
    const text = fileWith((c) => {
      c.perception.zones.intimateM = -1;
      c.perception.view.rangeM = -5;
    });
    const issues = refused(s.importText(text));
    issueAt(issues, 'perception.zones.intimateM', '-1');
    issueAt(issues, 'perception.view.rangeM', '-5');
    coreRefuses(s, text, 'perception.zones.intimateM');
    s.expectUntouched(before);
  });

  it('angles above 360 degrees', () => {
    const text = fileWith((c) => {
      c.perception.blindCones.publicDeg = 400;
      c.perception.view.peripheralDeg = 361;
      c.realisation.eyes.yawRangeDeg = 720;
    });
    const issues = refused(s.importText(text));
    issueAt(issues, 'perception.blindCones.publicDeg', '400');
    issueAt(issues, 'perception.view.peripheralDeg', '361');
    issueAt(issues, 'realisation.eyes.yawRangeDeg', '720');
    coreRefuses(s, text, 'perception.blindCones.publicDeg');
    s.expectUntouched(before);
  });

  it('an unknown field (a typo) is named, not silently ignored', () => {
    const text = fileWith((c) => { (c.memory as Record<string, unknown>).spanSeconds = 5; });
    const issues = refused(s.importText(text));
    const i = issues.find((x) => x.path === 'memory.spanSeconds');
    expect(i, issues.map((x) => x.message).join(' | ')).toBeDefined();
    expect(i!.message).toMatch(/unknown field/);
    s.expectUntouched(before);
  });

  it('a trace given as a configuration is recognised and refused', () => {
    const issues = refused(s.importText(JSON.stringify({ format: 'idle-gaze-trace', version: 1 })));
    expect(issues[0]!.message).toMatch(/this file is a trace, expected a configuration/);
    s.expectUntouched(before);
  });

  it('a valid file is applied (control: the import path can change the state)', () => {
    const r = s.importText(fileWith((c) => { c.walking.table.cars.look = 0.25; }));
    expect(r.ok).toBe(true);
    expect(s.sim.config.walking.table.cars.look).toBe(0.25);
    expect(simDigest(s.sim)).not.toBe(before);
  });
});

/** A file of `size` bytes whose contents are made only if someone reads it (it counts the reads). */
function lazyHugeFile(size: number, name: string): ReadableFile & { reads: number } {
  const f = {
    size,
    name,
    reads: 0,
    text(): Promise<string> {
      f.reads++;
      return Promise.resolve('x'.repeat(size));
    },
  };
  return f;
}

describe('a file of 100 MB is refused by its size before anything is read or parsed', () => {
  const MB100 = 100 * 1024 * 1024;

  it('configuration import: 100 MB refused, nothing read, state kept', async () => {
    const s = new Session();
    const before = simDigest(s.sim);
    const f = lazyHugeFile(MB100, 'huge.json');
    const r = await readTextLimited(f, MAX_CONFIG_BYTES);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toBe(`'huge.json' is 100.0 MB; expected at most ${MAX_CONFIG_BYTES / 1024 / 1024}.0 MB`);
    expect(f.reads).toBe(0);
    s.expectUntouched(before);
  });

  it('configuration import: a real 100 MB Blob is refused the same way', async () => {
    // A Blob of zeros: the bytes exist once, in the Blob; the importer must not turn them into a string.
    const blob = new Blob([new Uint8Array(MB100)]);
    let reads = 0;
    const file: ReadableFile = { size: blob.size, name: 'zeros.json', text: () => { reads++; return blob.text(); } };
    const r = await readTextLimited(file, MAX_CONFIG_BYTES);
    expect(r.ok).toBe(false);
    expect(reads).toBe(0);
  });

  it('trace import: a file above the trace limit is refused unread', async () => {
    const f = lazyHugeFile(MAX_TRACE_BYTES + 1, 'huge-trace.json');
    const r = await readTextLimited(f, MAX_TRACE_BYTES);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^'huge-trace\.json' is 512\.0 MB; expected at most 512\.0 MB$/);
    expect(f.reads).toBe(0);
  });

  it('an empty file is refused with a message', async () => {
    const r = await readTextLimited({ size: 0, name: 'empty.json', text: () => Promise.resolve('') }, MAX_CONFIG_BYTES);
    expect(r).toEqual({ ok: false, message: "'empty.json' is empty; expected a JSON file" });
  });
});

describe('a URL whose configuration was tampered with is refused, the defaults kept', () => {
  const defaults = defaultConfig();
  const shared = cloneJson(defaults);
  shared.walking.table.cars.look = 0.3;
  const fragment = encodeShareFragment(shared, defaults);
  const payload = fragment.slice('config='.length);

  function decode(hash: string) {
    const d = cloneJson(defaults);
    const r = decodeShareFragment(hash, d, { scenes: SCENES });
    expect(d).toEqual(defaults); // the defaults handed in are not modified
    return r;
  }

  it('control: the untampered link reproduces the configuration', () => {
    const r = decode(`#${fragment}`);
    expect(r.kind).toBe('config');
    if (r.kind === 'config' && r.ok) expect(r.value).toEqual(shared);
    else throw new Error('the untampered link was refused');
  });

  it('a value changed in the link to one out of range', () => {
    const evil = Buffer.from(JSON.stringify({ walking: { table: { cars: { look: 7 } } } })).toString('base64url');
    const r = decode(`#config=${evil}`);
    if (r.kind !== 'config' || r.ok) throw new Error('accepted');
    expect(r.issues[0]!.path).toBe('walking.table.cars.look');
    expect(r.issues[0]!.message).toMatch(/^shared link: walking\.table\.cars\.look: got 7; .*expected/);
  });

  it('characters flipped in the payload', () => {
    // Flip one character in each position class until the decoded text is no longer the same valid JSON.
    const flipped = `${payload.slice(0, 5)}${payload[5] === 'A' ? 'B' : 'A'}${payload.slice(6)}`;
    const r = decode(`#config=${flipped}`);
    if (r.kind !== 'config') throw new Error('the link was ignored');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0]!.message).toMatch(/^shared link: /);
  });

  it('a truncated link', () => {
    const r = decode(`#config=${payload.slice(0, Math.floor(payload.length / 2))}`);
    if (r.kind !== 'config' || r.ok) throw new Error('accepted');
    expect(r.issues[0]!.message).toMatch(/^shared link: the configuration (is not valid JSON|has an impossible length|contains)/);
  });

  it('characters outside base64url', () => {
    const r = decode('#config=<script>alert(1)</script>');
    if (r.kind !== 'config' || r.ok) throw new Error('accepted');
    expect(r.issues[0]!.message).toBe('shared link: the configuration contains characters outside the base64url alphabet (A-Z a-z 0-9 - _); expected base64url of JSON');
  });

  it('a link that is not an object, or names an unknown scene, or injects __proto__', () => {
    const arr = decode(`#config=${Buffer.from('[1]').toString('base64url')}`);
    expect(arr.kind === 'config' && !arr.ok && arr.issues[0]!.message).toMatch(/expected a JSON object/);
    const moon = decode(`#config=${Buffer.from('{"scene":"moon"}').toString('base64url')}`);
    expect(moon.kind === 'config' && !moon.ok && moon.issues.map((i) => i.path)).toEqual(['scene']);
    const proto = decode(`#config=${Buffer.from('{"__proto__":{"polluted":1},"walking":{"table":{"cars":{"look":0.5}}}}').toString('base64url')}`);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    if (proto.kind === 'config' && proto.ok) expect((proto.value as unknown as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('an over-long link is refused by its length before decoding', () => {
    const r = decode(`#config=${'A'.repeat(200_000)}`);
    if (r.kind !== 'config' || r.ok) throw new Error('accepted');
    expect(r.issues[0]!.message).toMatch(/^shared link: the configuration is 200000 characters long; expected at most \d+/);
  });
});

describe('bad scenes are refused by the scene loader with a message naming the field', () => {
  it('unknown scene name', () => {
    expect(() => getScene('moon')).toThrow('Unknown scene "moon"; expected one of: busstop, street, metro');
  });

  it('a scene file with a negative size, a wrong type and a missing field', () => {
    const bad = getScene('street') as unknown as Record<string, unknown>;
    const before = JSON.stringify(bad);
    delete bad.label;
    (bad as Record<string, unknown>).defaultSubjects = 'many';
    const lanes = ((bad.layout as Record<string, unknown>).road as { lanes: { halfWidthM: number }[] }).lanes;
    lanes[0]!.halfWidthM = -2;
    let err: unknown;
    try {
      loadScene(bad);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(SceneError);
    const paths = (err as SceneError).issues.map((i) => i.path);
    expect(paths).toContain('label');
    expect(paths).toContain('defaultSubjects');
    expect(paths).toContain('layout.road.lanes[0].halfWidthM');
    expect((err as SceneError).issues.find((i) => i.path === 'layout.road.lanes[0].halfWidthM')!.message).toMatch(/^layout\.road\.lanes\[0\]\.halfWidthM: got -2; .*expected/);
    const m = (err as SceneError).issues.find((i) => i.path === 'defaultSubjects')!.message;
    expect(m).toMatch(/^defaultSubjects: got "many"; .*expected/);
    // The registry's copy is untouched.
    expect(JSON.stringify(getScene('street'))).toBe(before);
  });

  it('malformed scene JSON fed to the loader is refused, not half-loaded', () => {
    expect(() => loadScene(null)).toThrow(SceneError);
    expect(() => loadScene('street')).toThrow(SceneError);
  });
});

describe('bad traces are refused with a message naming the field', () => {
  it('malformed trace JSON', () => {
    expect(() => parseTraceText('{"format": "idle-gaze-trace", ')).toThrow(/\(root\): malformed JSON \(.+\); expected a trace JSON object/);
  });
  it('a configuration given as a trace', () => {
    expect(() => parseTraceText(JSON.stringify(defaultConfig()))).toThrow(/format/);
  });
});

describe('the CLI refuses a bad --config or bad arguments: message, non-zero exit, no output file', () => {
  const dir = mkdtempSync(join(tmpdir(), 'idle-gaze-bad-input-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  /** Runs `npm run sim` (src/cli/sim.ts through tsx) with `args` plus --out; returns exit code, stderr and whether the output exists. */
  function sim(args: string[], outName = 'out.json') {
    const out = join(dir, outName);
    rmSync(out, { force: true });
    const r = spawnSync(process.execPath, ['--import', 'tsx', join(ROOT, 'src/cli/sim.ts'), ...args, '--out', out], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
    const leftovers = readdirSync(dir).filter((f) => f.startsWith(`.${outName}`));
    return { status: r.status, stderr: r.stderr, stdout: r.stdout, wrote: existsSync(out), leftovers };
  }
  function configFile(name: string, text: string): string {
    const p = join(dir, name);
    writeFileSync(p, text);
    return p;
  }
  const base = ['--scenario', 'street', '--seconds', '1', '--seed', '1', '--subjects', '1'];

  it('control: a valid --config runs and writes the trace', () => {
    const cfg = configFile('good.json', JSON.stringify(defaultConfig()));
    const r = sim([...base, '--config', cfg]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.wrote).toBe(true);
  });

  it('--config with malformed JSON', () => {
    const r = sim([...base, '--config', configFile('malformed.json', '{"version": 1,,')]);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/malformed\.json/);
    expect(r.stderr).toMatch(/not valid JSON|malformed JSON/i);
    expect(r.wrote).toBe(false);
    expect(r.leftovers).toEqual([]);
  });

  it('--config with a probability outside [0, 1] and a wrong type', () => {
    const text = fileWith((c) => { c.walking.table.cars.look = 1.5; (c.memory as Record<string, unknown>).spanS = 'ten'; });
    const r = sim([...base, '--config', configFile('bad-values.json', text)]);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toContain('walking.table.cars.look: got 1.5');
    expect(r.stderr).toContain('memory.spanS: got "ten"');
    expect(r.wrote).toBe(false);
  });

  it('--config naming an unknown scene', () => {
    const r = sim([...base, '--config', configFile('moon.json', fileWith((c) => { c.scene = 'moon'; }))]);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/moon/);
    expect(r.wrote).toBe(false);
  });

  it('--config of 100 MB is refused by its size', () => {
    // A sparse file: 100 MB long, no disk blocks and no memory used to make it.
    const p = join(dir, 'huge.json');
    closeSync(openSync(p, 'w'));
    truncateSync(p, 100 * 1024 * 1024);
    const r = sim([...base, '--config', p]);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/100(\.0)? ?MB|104857600/);
    expect(r.stderr).toMatch(/at most|too large|limit/i);
    expect(r.wrote).toBe(false);
  });

  it('--config that does not exist', () => {
    const r = sim([...base, '--config', join(dir, 'nope.json')]);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/nope\.json/);
    expect(r.wrote).toBe(false);
  });

  it('an unknown --scenario, a negative --seconds and an unknown option', () => {
    for (const args of [
      ['--scenario', 'moon', '--seconds', '1', '--seed', '1'],
      ['--scenario', 'street', '--seconds', '-1', '--seed', '1'],
      ['--scenario', 'street', '--seconds', '1', '--seed', '1', '--bogus'],
    ]) {
      const r = sim(args);
      expect(r.status, args.join(' ')).not.toBe(0);
      expect(r.stderr).toMatch(/moon|seconds|bogus/);
      expect(r.wrote).toBe(false);
    }
  });
});
