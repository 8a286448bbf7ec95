import { describe, expect, it } from 'vitest';
import { csvField, csvRow } from '../../src/io/csv-writer';
import { GAZE_CSV_COLUMNS, gazesCsv } from '../../src/io/gazes-csv';
import { fixtureTrace, gazeRecord } from './trace-fixture';

/** A small RFC 4180 reader for checking the writer (quoted fields, doubled quotes, CRLF). */
function parseCsv(text: string): string[][] {
  const rows: string[][] = [];
  let row: string[] = [];
  let f = '';
  let q = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i]!;
    if (q) {
      if (c === '"' && text[i + 1] === '"') { f += '"'; i++; }
      else if (c === '"') q = false;
      else f += c;
    } else if (c === '"') q = true;
    else if (c === ',') { row.push(f); f = ''; }
    else if (c === '\r' && text[i + 1] === '\n') { row.push(f); rows.push(row); row = []; f = ''; i++; }
    else f += c;
  }
  return rows;
}

describe('gazes CSV', () => {
  it('has the header and one row per gaze, with durations', () => {
    const t = fixtureTrace();
    const rows = parseCsv(gazesCsv(t.gazes));
    expect(rows[0]).toEqual([...GAZE_CSV_COLUMNS]);
    expect(rows).toHaveLength(1 + t.gazes.length);
    const col = (name: string) => GAZE_CSV_COLUMNS.indexOf(name as (typeof GAZE_CSV_COLUMNS)[number]);
    const r1 = rows[2]!;
    expect(r1[col('agent')]).toBe('1');
    expect(r1[col('start')]).toBe('1.5');
    expect(r1[col('end')]).toBe('2.25');
    expect(r1[col('duration')]).toBe('0.75');
    expect(r1[col('targetType')]).toBe('oppositeGender');
    expect(r1[col('targetKind')]).toBe('person');
    expect(r1[col('zone')]).toBe('public');
    expect(r1[col('distanceM')]).toBe('5');
    expect(r1[col('bearingDeg')]).toBe('10');
    expect(rows[1]![col('targetId')]).toBe('');
    expect(rows[1]![col('endCause')]).toBe('elapsed');
  });

  it('quotes commas, quotes and line breaks, and defuses formulas', () => {
    expect(csvField('a,b')).toBe('"a,b"');
    expect(csvField('say "hi"')).toBe('"say ""hi"""');
    expect(csvField('two\nlines')).toBe('"two\nlines"');
    expect(csvField(' pad')).toBe('" pad"');
    expect(csvField('=HYPERLINK("x")')).toBe(`"'=HYPERLINK(""x"")"`);
    expect(csvField(-2.5)).toBe('-2.5');
    expect(csvField(null)).toBe('');
    expect(csvField(Number.NaN)).toBe('');
    expect(csvRow(['a', 1, true])).toBe('a,1,true\r\n');
  });

  it('a hostile target type survives a round trip through a CSV reader', () => {
    const g = gazeRecord({ id: 1, agent: 1, start: 0, end: 1, targetType: 'x","y\r\nz' });
    const rows = parseCsv(gazesCsv([g]));
    expect(rows).toHaveLength(2);
    expect(rows[1]![GAZE_CSV_COLUMNS.indexOf('targetType')]).toBe('x","y\r\nz');
  });
});
