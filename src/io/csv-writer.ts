/**
 * CSV for spreadsheets (RFC 4180): fields separated by commas, rows ended by CRLF, a field
 * quoted when it holds a comma, a quote, a line break or edge spaces (quotes doubled). Text
 * that a spreadsheet would run as a formula (starting with = + - @ tab or CR) is prefixed
 * with a single quote; numbers are written as numbers.
 */

export type CsvValue = string | number | boolean | null | undefined;

/** One field, quoted and escaped as needed; null/undefined give an empty field. */
export function csvField(v: CsvValue): string {
  if (v === null || v === undefined) return '';
  if (typeof v === 'number') return Number.isFinite(v) ? String(v) : '';
  if (typeof v === 'boolean') return v ? 'true' : 'false';
  let s = v;
  if (/^[=+\-@\t\r]/.test(s)) s = `'${s}`;
  if (/[",\r\n]/.test(s) || s !== s.trim()) return `"${s.replace(/"/g, '""')}"`;
  return s;
}

/** One row with its CRLF. */
export function csvRow(values: readonly CsvValue[]): string {
  return `${values.map(csvField).join(',')}\r\n`;
}
