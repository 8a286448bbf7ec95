import { leafPaths } from '../io/config-path';
import { getAt } from '../io/config-path';
import type { FieldDoc } from './config-docs';
import { fieldSpec, type FieldSpec } from './field-spec';

/** A group of plain fields under one heading (one parent object of the configuration). */
export interface FieldGroup {
  kind: 'group';
  title: string;
  fields: FieldSpec[];
}

/** A decision table: one row per target type, columns Choice, Look, Min s, Max s, Avg s. */
export interface TableLayout {
  kind: 'table';
  title: string;
  /** Path of the table object, e.g. `walking.table`. */
  path: string;
  columns: readonly { key: string; label: string }[];
  rows: { label: string; path: string; cells: FieldSpec[] }[];
}

export type LayoutItem = FieldGroup | TableLayout;

/** A collapsible section of the panel. */
export interface LayoutSection {
  id: string;
  title: string;
  items: LayoutItem[];
}

/** Columns of both decision tables (the paper's four values plus the observed average). */
export const TABLE_COLUMNS = [
  { key: 'choice', label: 'Choice' },
  { key: 'look', label: 'Look' },
  { key: 'minS', label: 'Min s' },
  { key: 'maxS', label: 'Max s' },
  { key: 'avgS', label: 'Avg s' },
] as const;

/** Paths of the configuration that are not parameters and are not shown (the format version). */
export const HIDDEN_PATHS: readonly string[] = ['version'];

/** Sections in order, each claiming the leaves under some path prefixes (first match wins). */
const SECTIONS: readonly { id: string; title: string; prefixes: readonly string[] }[] = [
  { id: 'run', title: 'Run', prefixes: ['scene', 'seed', 'behaviour', 'stepHz', 'crowd'] },
  { id: 'walking', title: 'Walking (street, Study 2)', prefixes: ['walking'] },
  { id: 'waiting', title: 'Waiting (bus stop, Study 1)', prefixes: ['waiting'] },
  { id: 'perception', title: 'Perception', prefixes: ['perception'] },
  { id: 'attention', title: 'Memory and watchfulness', prefixes: ['memory', 'watchfulness'] },
  { id: 'profiles', title: 'Profiles', prefixes: ['profiles'] },
  { id: 'directions', title: 'Relative directions and random baseline', prefixes: ['directions', 'randomGaze'] },
  { id: 'realisation', title: 'Gaze realisation', prefixes: ['realisation'] },
  { id: 'trace', title: 'Trace', prefixes: ['trace'] },
];

const TABLE_PREFIXES = ['waiting.table', 'walking.table'];

function under(path: string, prefix: string): boolean {
  return path === prefix || path.startsWith(`${prefix}.`);
}

function parentOf(path: string): string {
  const i = path.lastIndexOf('.');
  return i < 0 ? '' : path.slice(0, i);
}

function groupTitle(sectionId: string, parent: string): string {
  if (parent === '') return sectionId === 'run' ? 'simulation' : 'general';
  return parent.split('.').join(' / ');
}

/**
 * The panel's layout generated from the default configuration's structure and the docs, so
 * that every leaf gets a field: the decision tables as tables, everything else in groups by
 * parent object, in sections. A leaf no section claims lands in an "Other" section (new
 * configuration fields are never forgotten).
 */
export function buildLayout(defaults: unknown, docs: Readonly<Record<string, FieldDoc>>, scenes: readonly string[]): LayoutSection[] {
  const sections: LayoutSection[] = SECTIONS.map((s) => ({ id: s.id, title: s.title, items: [] }));
  const other: LayoutSection = { id: 'other', title: 'Other', items: [] };
  const tables = new Map<string, TableLayout>();
  const groups = new Map<string, FieldGroup>();
  for (const path of leafPaths(defaults)) {
    if (HIDDEN_PATHS.includes(path)) continue;
    const idx = SECTIONS.findIndex((s) => s.prefixes.some((p) => under(path, p)));
    const section = idx >= 0 ? sections[idx]! : other;
    const spec = fieldSpec(path, getAt(defaults, path), docs[path], scenes);
    const tablePrefix = TABLE_PREFIXES.find((p) => under(path, p));
    if (tablePrefix) {
      let table = tables.get(tablePrefix);
      if (!table) {
        table = { kind: 'table', title: 'decision table', path: tablePrefix, columns: TABLE_COLUMNS, rows: [] };
        tables.set(tablePrefix, table);
        section.items.push(table);
      }
      const rowPath = parentOf(path);
      let row = table.rows.find((r) => r.path === rowPath);
      if (!row) {
        row = { label: rowPath.slice(tablePrefix.length + 1).split('.').join(' / '), path: rowPath, cells: [] };
        table.rows.push(row);
      }
      row.cells.push(spec);
      continue;
    }
    const parent = parentOf(path);
    const gkey = `${section.id}|${parent}`;
    let group = groups.get(gkey);
    if (!group) {
      group = { kind: 'group', title: groupTitle(section.id, parent), fields: [] };
      groups.set(gkey, group);
      section.items.push(group);
    }
    group.fields.push(spec);
  }
  // Table cells in column order.
  for (const t of tables.values()) {
    for (const r of t.rows) r.cells.sort((a, b) => colIndex(a.path) - colIndex(b.path));
  }
  if (other.items.length > 0) sections.push(other);
  return sections.filter((s) => s.items.length > 0);
}

function colIndex(path: string): number {
  const key = path.slice(path.lastIndexOf('.') + 1);
  const i = TABLE_COLUMNS.findIndex((c) => c.key === key);
  return i < 0 ? TABLE_COLUMNS.length : i;
}

/** Every configuration path that the layout gives a field. */
export function layoutPaths(layout: readonly LayoutSection[]): string[] {
  const out: string[] = [];
  for (const s of layout) {
    for (const it of s.items) {
      if (it.kind === 'group') for (const f of it.fields) out.push(f.path);
      else for (const r of it.rows) for (const c of r.cells) out.push(c.path);
    }
  }
  return out;
}
