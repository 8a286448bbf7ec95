import { describe, expect, it } from 'vitest';
import { fieldSpec, labelOf, parseFieldInput } from '../../src/ui/field-spec';

const spec = (path: string, value: unknown) => fieldSpec(path, value, undefined, ['busstop', 'street']);

describe('field input parsing', () => {
  it('numbers: decimals, a comma as decimal point, exponents; junk refused with the path', () => {
    const s = spec('walking.table.cars.look', 0.8);
    expect(parseFieldInput(s, ' 0.25 ')).toEqual({ ok: true, value: 0.25 });
    expect(parseFieldInput(s, '0,5')).toEqual({ ok: true, value: 0.5 });
    expect(parseFieldInput(s, '1e-1')).toEqual({ ok: true, value: 0.1 });
    for (const bad of ['', 'abc', '0.5x', '1/2', 'Infinity', 'NaN']) {
      const r = parseFieldInput(s, bad);
      expect(r.ok, bad).toBe(false);
      if (!r.ok) expect(r.message).toMatch(/^walking\.table\.cars\.look: got .*; expected a (finite )?number/);
    }
  });

  it('integers must be whole; an empty nullable integer means the scene default (null)', () => {
    expect(parseFieldInput(spec('seed', 1), '2.5').ok).toBe(false);
    expect(parseFieldInput(spec('seed', 1), '7')).toEqual({ ok: true, value: 7 });
    expect(parseFieldInput(spec('crowd.subjects', null), '')).toEqual({ ok: true, value: null });
    expect(parseFieldInput(spec('seed', 1), '').ok).toBe(false);
  });

  it('enums only take their options; booleans true/false', () => {
    expect(parseFieldInput(spec('scene', 'street'), 'busstop')).toEqual({ ok: true, value: 'busstop' });
    expect(parseFieldInput(spec('scene', 'street'), 'harbour').ok).toBe(false);
    expect(parseFieldInput(spec('watchfulness.enabled', true), 'false')).toEqual({ ok: true, value: false });
    expect(parseFieldInput(spec('watchfulness.enabled', true), 'yes').ok).toBe(false);
  });

  it('labels drop unit suffixes (the unit is shown apart)', () => {
    expect(labelOf('intimateM')).toBe('intimate');
    expect(labelOf('personLookScale')).toBe('person look scale');
    expect(labelOf('minGazeS')).toBe('min gaze');
    expect(labelOf('updateHz')).toBe('update frequency');
  });
});
