import seedrandom from 'seedrandom';
import { describe, expect, it } from 'vitest';
import { RngStreams, SlotTychei, TycheiStream } from '../../../src/sim/random/rng-streams';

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

  it('a SlotTychei goes on, to the bit, from the state a TycheiStream saved in its slot, without touching the other slots, also after the array is replaced', () => {
    const holder = { words: new Int32Array(4 * 3) };
    const streams = new RngStreams(42);
    const ref = streams.stream('agent:7:blink');
    for (let i = 0; i < 13; i++) ref.next();
    const src = streams.stream('agent:7:blink');
    for (let i = 0; i < 13; i++) src.next();
    src.saveTo(holder.words, 4 * 1);
    holder.words[0] = 11; holder.words[8] = -5;
    const slot = new SlotTychei(holder, 1);
    for (let i = 0; i < 10000; i++) {
      if (i === 5000) {
        // The holder grows: a new array with the same contents.
        const bigger = new Int32Array(4 * 6);
        bigger.set(holder.words);
        holder.words = bigger;
      }
      const v = slot.next();
      const r = ref.next();
      if (v !== r) expect(v, `draw ${i}`).toBe(r);
    }
    expect(holder.words[0]).toBe(11);
    expect(holder.words[8]).toBe(-5);
    expect(Array.from(holder.words.subarray(12))).toEqual(new Array(12).fill(0));
  });
});
