import seedrandom from 'seedrandom';
import { describe, expect, it } from 'vitest';
import { RngStreams, TycheiStream } from '../../../src/sim/random/rng-streams';

describe('RngStreams', () => {
  it('each named stream draws exactly what seedrandom\'s tychei double() draws for "<seed>|<name>"', () => {
    for (const seed of [1, 0, 4294967295, 'a string seed']) {
      const streams = new RngStreams(seed);
      for (const name of ['agent:uid:1:decide', 'realisation:ambient:blink', '']) {
        const ours = streams.stream(name);
        const ref = seedrandom.tychei(`${seed}|${name}`);
        let same = 0;
        for (let i = 0; i < 20000; i++) {
          const v = ours.next();
          const r = ref.double();
          if (v === r) same++;
          else expect(v, `${seed} ${name} draw ${i}`).toBe(r);
        }
        expect(same).toBe(20000);
      }
    }
  });

  it('streams are independent: drawing from one does not move another, and a name always gives the same sequence', () => {
    const s = new RngStreams(7);
    const a = s.stream('a');
    const b1 = s.stream('b');
    for (let i = 0; i < 100; i++) a.next();
    const b2 = s.stream('b');
    const xs = Array.from({ length: 50 }, () => b1.next());
    const ys = Array.from({ length: 50 }, () => b2.next());
    expect(xs).toEqual(ys);
    expect(new Set(xs).size).toBe(50);
  });

  it('draws lie in (0, 1) and a state taken from seedrandom continues its sequence', () => {
    const prng = seedrandom.tychei('x', { state: true });
    for (let i = 0; i < 10; i++) prng.double();
    const ours = new TycheiStream(prng.state());
    for (let i = 0; i < 5000; i++) {
      const v = ours.next();
      expect(v).toBe(prng.double());
      expect(v > 0 && v < 1).toBe(true);
    }
  });
});
