/**
 * A small, strict command-line parser for the headless tools: `--name value` and `--flag`
 * options from a spec, positional arguments counted, and a UsageError naming the problem for an
 * unknown option, a missing value, a value that is not a number, or a value outside its range.
 */

export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}

export type OptionSpec =
  | { type: 'string'; choices?: readonly string[]; describe: string }
  | { type: 'number'; min?: number; max?: number; integer?: boolean; describe: string }
  | { type: 'boolean'; describe: string };

export interface ParsedArgs {
  options: Record<string, string | number | boolean>;
  positionals: string[];
}

/** Parses `argv` (without node and script) against `spec`; throws UsageError. */
export function parseArgs(argv: readonly string[], spec: Readonly<Record<string, OptionSpec>>, maxPositionals = 0): ParsedArgs {
  const options: Record<string, string | number | boolean> = {};
  const positionals: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    if (!a.startsWith('--')) {
      if (positionals.length >= maxPositionals) throw new UsageError(`unexpected argument "${a}"; options start with --`);
      positionals.push(a);
      continue;
    }
    let name = a.slice(2);
    let inline: string | undefined;
    const eq = name.indexOf('=');
    if (eq >= 0) {
      inline = name.slice(eq + 1);
      name = name.slice(0, eq);
    }
    const s = Object.prototype.hasOwnProperty.call(spec, name) ? spec[name] : undefined;
    if (!s) throw new UsageError(`unknown option --${name}; expected one of ${Object.keys(spec).map((k) => `--${k}`).join(', ')}`);
    if (Object.prototype.hasOwnProperty.call(options, name)) throw new UsageError(`option --${name} given twice`);
    if (s.type === 'boolean') {
      if (inline !== undefined) throw new UsageError(`option --${name} takes no value`);
      options[name] = true;
      continue;
    }
    let raw = inline;
    if (raw === undefined) {
      const next = argv[i + 1];
      if (next === undefined || (next.startsWith('--') && next.length > 2)) throw new UsageError(`option --${name} needs a value (${s.describe})`);
      raw = next;
      i++;
    }
    if (s.type === 'string') {
      if (raw === '') throw new UsageError(`option --${name} needs a non-empty value (${s.describe})`);
      if (s.choices && !s.choices.includes(raw)) throw new UsageError(`--${name} "${raw}" is not known; expected one of ${s.choices.join(', ')}`);
      options[name] = raw;
    } else {
      const n = raw.trim() === '' ? NaN : Number(raw);
      if (!Number.isFinite(n)) throw new UsageError(`--${name} "${raw}" is not a number; expected ${s.describe}`);
      if (s.integer && !Number.isInteger(n)) throw new UsageError(`--${name} ${raw} is not a whole number; expected ${s.describe}`);
      if (s.min !== undefined && n < s.min) throw new UsageError(`--${name} ${raw} is below ${s.min}; expected ${s.describe}`);
      if (s.max !== undefined && n > s.max) throw new UsageError(`--${name} ${raw} is above ${s.max}; expected ${s.describe}`);
      options[name] = n;
    }
  }
  return { options, positionals };
}

/** Usage text listing the options of a spec. */
export function usageText(command: string, spec: Readonly<Record<string, OptionSpec>>): string {
  const lines = [`usage: ${command}`];
  for (const [k, s] of Object.entries(spec)) {
    const v = s.type === 'boolean' ? '' : s.type === 'string' && s.choices ? ` ${s.choices.join('|')}` : ` <${s.type}>`;
    lines.push(`  --${k}${v}  ${s.describe}`);
  }
  return lines.join('\n');
}
