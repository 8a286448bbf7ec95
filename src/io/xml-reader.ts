/**
 * A small, strict, non-validating XML 1.0 reader for the annotation files the sandbox imports
 * (ELAN's EAF): elements, attributes, character data, CDATA, comments and processing
 * instructions; the five predefined entities and numeric character references. DOCTYPE
 * declarations are refused (no entity expansion, so no entity bombs), and so are encodings other
 * than UTF-8 (ELAN and the common libraries write UTF-8). The text is only read into plain
 * records: nothing of it is ever evaluated or turned into markup. Runs in node and in the browser.
 */

/**
 * An element: its name (with any prefix, as written), its attributes in file order as a flat list
 * of name, value, name, value, ... (read them with `attr` and `attrEntries`; a flat list costs a
 * third of a Map per element on large files), children, and where it starts.
 */
export interface XmlElement {
  readonly kind: 'element';
  readonly name: string;
  readonly attrs: readonly string[];
  readonly children: readonly XmlNode[];
  /** Offset of its `<` in the text, for error positions (see XmlDocument.position). */
  readonly offset: number;
}

/** Character data (entities and CDATA already resolved). */
export interface XmlText {
  readonly kind: 'text';
  readonly text: string;
}

export type XmlNode = XmlElement | XmlText;

/** A parsed document: the root element and a way to turn offsets into line and column. */
export interface XmlDocument {
  readonly root: XmlElement;
  position(offset: number): { line: number; column: number };
}

/** A text that is not well-formed XML (or uses what this reader refuses), with the line and column. */
export class XmlError extends Error {
  constructor(message: string, readonly line: number, readonly column: number) {
    super(`line ${line}, column ${column}: ${message}`);
    this.name = 'XmlError';
  }
}

/** Limits that keep a hostile file from exhausting memory or time. */
export interface XmlReadOptions {
  /** Deepest element nesting accepted (EAF needs 5). */
  maxDepth?: number;
}

/** An XML Name (XML 1.0, production 5), matched at a position (sticky). */
const NAME = /[A-Za-z_:\u00C0-\u00D6\u00D8-\u00F6\u00F8-\u02FF\u0370-\u037D\u037F-\u1FFF\u200C-\u200D\u2070-\u218F\u2C00-\u2FEF\u3001-\uD7FF\uF900-\uFDCF\uFDF0-\uFFFD\u{10000}-\u{EFFFF}][\u0300-\u036F\u00B7\u203F-\u2040.0-9-A-Za-z_:\u00C0-\u00D6\u00D8-\u00F6\u00F8-\u02FF\u0370-\u037D\u037F-\u1FFF\u200C-\u200D\u2070-\u218F\u2C00-\u2FEF\u3001-\uD7FF\uF900-\uFDCF\uFDF0-\uFFFD\u{10000}-\u{EFFFF}]*/uy;
// eslint-disable-next-line no-control-regex
const FORBIDDEN_CHAR = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]/;
const PREDEFINED: Record<string, string> = { lt: '<', gt: '>', amp: '&', quot: '"', apos: "'" };

interface OpenElement {
  name: string;
  attrs: string[];
  children: XmlNode[];
  offset: number;
}

/** Line and column (1-based) of an offset, by a binary search over the line starts. */
function lineIndex(text: string): (offset: number) => { line: number; column: number } {
  const starts: number[] = [0];
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) starts.push(i + 1);
  return (offset) => {
    let lo = 0;
    let hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid]! <= offset) lo = mid;
      else hi = mid - 1;
    }
    return { line: lo + 1, column: offset - starts[lo]! + 1 };
  };
}

/**
 * Parses an XML text. Throws XmlError naming the line, the column and what was expected for a
 * text that is not well-formed (unclosed or mismatched tags, duplicate attributes, unknown
 * entities, text outside the root, ...), a DOCTYPE, or a declared encoding other than UTF-8.
 */
export function parseXml(input: string, options: XmlReadOptions = {}): XmlDocument {
  const maxDepth = options.maxDepth ?? 64;
  const text = input.charCodeAt(0) === 0xfeff ? input.slice(1) : input;
  let where: ((offset: number) => { line: number; column: number }) | null = null;
  const position = (offset: number) => (where ??= lineIndex(text))(offset);
  const fail = (offset: number, message: string): never => {
    const p = position(offset);
    throw new XmlError(message, p.line, p.column);
  };
  const bad = FORBIDDEN_CHAR.exec(text);
  if (bad) fail(bad.index, `character U+${bad[0].charCodeAt(0).toString(16).toUpperCase().padStart(4, '0')} is not allowed in XML`);

  const decode = (raw: string, at: number): string => {
    if (raw.indexOf('&') < 0) return raw;
    return raw.replace(/&([^;&\s]*);?/g, (m, ref: string, k: number) => {
      if (!m.endsWith(';')) fail(at + k, `"&" must start an entity reference ending in ";" (write &amp; for a literal ampersand)`);
      if (ref.startsWith('#')) {
        const hex = ref[1] === 'x';
        const digits = ref.slice(hex ? 2 : 1);
        const code = digits !== '' && (hex ? /^[0-9a-fA-F]+$/ : /^[0-9]+$/).test(digits) ? parseInt(digits, hex ? 16 : 10) : NaN;
        const allowed = code === 0x9 || code === 0xa || code === 0xd || (code >= 0x20 && code <= 0xd7ff) || (code >= 0xe000 && code <= 0xfffd) || (code >= 0x10000 && code <= 0x10ffff);
        if (!allowed) fail(at + k, `character reference &${ref}; is not a character XML allows`);
        return String.fromCodePoint(code);
      }
      const v = PREDEFINED[ref];
      if (v === undefined) fail(at + k, `unknown entity &${ref}; (only &lt; &gt; &amp; &quot; &apos; and numeric references are defined without a DOCTYPE)`);
      return v!;
    });
  };

  const readName = (i: number): number => {
    NAME.lastIndex = i;
    const m = NAME.exec(text);
    if (!m) fail(i, `expected a name, found ${i >= text.length ? 'the end of the file' : JSON.stringify(text[i])}`);
    return i + m![0].length;
  };
  const skipSpace = (i: number): number => {
    while (i < text.length) {
      const c = text.charCodeAt(i);
      if (c !== 0x20 && c !== 0x09 && c !== 0x0a && c !== 0x0d) break;
      i++;
    }
    return i;
  };

  const stack: OpenElement[] = [];
  let root: XmlElement | null = null;
  let i = 0;
  let sawDecl = false;
  const addText = (s: string, at: number) => {
    if (s === '') return;
    const top = stack[stack.length - 1];
    if (!top) {
      if (/\S/.test(s)) fail(at, root ? 'text after the root element; expected the end of the file' : 'text before the root element; expected "<"');
      return;
    }
    const last = top.children[top.children.length - 1];
    if (last && last.kind === 'text') top.children[top.children.length - 1] = { kind: 'text', text: last.text + s };
    else top.children.push({ kind: 'text', text: s });
  };

  while (i < text.length) {
    const lt = text.indexOf('<', i);
    if (lt < 0) {
      addText(decode(text.slice(i), i), i);
      break;
    }
    if (lt > i) {
      const raw = text.slice(i, lt);
      if (raw.includes(']]>')) fail(i + raw.indexOf(']]>'), '"]]>" is not allowed in character data');
      addText(decode(raw, i), i);
    }
    i = lt;
    if (text.startsWith('<?', i)) {
      const end = text.indexOf('?>', i + 2);
      if (end < 0) fail(i, 'unclosed processing instruction; expected "?>"');
      const body = text.slice(i + 2, end);
      const target = /^[^\s?]+/.exec(body)?.[0] ?? '';
      if (target.toLowerCase() === 'xml') {
        if (i !== 0 || sawDecl) fail(i, 'the XML declaration must come first in the file');
        sawDecl = true;
        const enc = /encoding\s*=\s*(["'])([^"']*)\1/.exec(body)?.[2];
        if (enc !== undefined && !/^(utf-?8|us-ascii)$/i.test(enc)) fail(i, `encoding "${enc}" is not supported; expected UTF-8 (save the file as UTF-8)`);
      }
      i = end + 2;
      continue;
    }
    if (text.startsWith('<!--', i)) {
      const end = text.indexOf('-->', i + 4);
      if (end < 0) fail(i, 'unclosed comment; expected "-->"');
      i = end + 3;
      continue;
    }
    if (text.startsWith('<![CDATA[', i)) {
      const end = text.indexOf(']]>', i + 9);
      if (end < 0) fail(i, 'unclosed CDATA section; expected "]]>"');
      if (stack.length === 0) fail(i, 'CDATA outside the root element');
      addText(text.slice(i + 9, end), i);
      i = end + 3;
      continue;
    }
    if (text.startsWith('<!DOCTYPE', i) || text.startsWith('<!doctype', i)) fail(i, 'DOCTYPE declarations are not accepted (an EAF file has none)');
    if (text.startsWith('<!', i)) fail(i, `unexpected "${text.slice(i, i + 9)}"; expected an element, a comment or CDATA`);
    if (text.startsWith('</', i)) {
      const nameEnd = readName(i + 2);
      const name = text.slice(i + 2, nameEnd);
      const close = skipSpace(nameEnd);
      if (text[close] !== '>') fail(close, `expected ">" to end the closing tag </${name}>`);
      const top = stack.pop();
      if (!top) fail(i, `closing tag </${name}> without an open element`);
      if (top!.name !== name) fail(i, `closing tag </${name}> does not match the open element <${top!.name}>`);
      const el: XmlElement = { kind: 'element', name: top!.name, attrs: top!.attrs, children: top!.children, offset: top!.offset };
      const parent = stack[stack.length - 1];
      if (parent) parent.children.push(el);
      else root = el;
      i = close + 1;
      continue;
    }
    // A start tag.
    if (root !== null && stack.length === 0) fail(i, 'a second root element; expected one root element only');
    const nameEnd = readName(i + 1);
    const name = text.slice(i + 1, nameEnd);
    const attrs: string[] = [];
    let j = nameEnd;
    let selfClosing = false;
    for (;;) {
      const k = skipSpace(j);
      if (k >= text.length) fail(i, `unclosed start tag <${name}>; expected ">"`);
      if (text[k] === '>') {
        j = k + 1;
        break;
      }
      if (text.startsWith('/>', k)) {
        selfClosing = true;
        j = k + 2;
        break;
      }
      if (k === j) fail(k, `expected white space, ">" or "/>" in <${name}>`);
      const an = readName(k);
      const attr = text.slice(k, an);
      let e = skipSpace(an);
      if (text[e] !== '=') fail(e, `attribute ${attr} of <${name}> has no value; expected ="..."`);
      e = skipSpace(e + 1);
      const q = text[e];
      if (q !== '"' && q !== "'") fail(e, `the value of attribute ${attr} of <${name}> must be quoted`);
      const vEnd = text.indexOf(q!, e + 1);
      if (vEnd < 0) fail(e, `unclosed value of attribute ${attr} of <${name}>`);
      const raw = text.slice(e + 1, vEnd);
      if (raw.includes('<')) fail(e + 1 + raw.indexOf('<'), `"<" is not allowed in the value of attribute ${attr}`);
      for (let a = 0; a < attrs.length; a += 2) if (attrs[a] === attr) fail(k, `attribute ${attr} appears twice in <${name}>`);
      // Attribute-value normalisation (XML 1.0, 3.3.3): literal white space becomes a space.
      attrs.push(attr, decode(raw.replace(/[\t\n\r]/g, ' '), e + 1));
      j = vEnd + 1;
    }
    if (selfClosing) {
      const el: XmlElement = { kind: 'element', name, attrs, children: [], offset: i };
      const parent = stack[stack.length - 1];
      if (parent) parent.children.push(el);
      else root = el;
    } else {
      if (stack.length >= maxDepth) fail(i, `elements nested deeper than ${maxDepth}; expected a flatter document`);
      stack.push({ name, attrs, children: [], offset: i });
    }
    i = j;
  }
  if (stack.length > 0) fail(stack[stack.length - 1]!.offset, `element <${stack[stack.length - 1]!.name}> is never closed (the file may be cut short)`);
  if (!root) fail(text.length, 'no root element; expected an XML document');
  return { root: root!, position };
}

/** The value of attribute `name` of `el`, or undefined. */
export function attr(el: XmlElement, name: string): string | undefined {
  const a = el.attrs;
  for (let i = 0; i < a.length; i += 2) if (a[i] === name) return a[i + 1];
  return undefined;
}

/** The attributes of `el` as [name, value] pairs, in file order. */
export function attrEntries(el: XmlElement): [string, string][] {
  const out: [string, string][] = [];
  for (let i = 0; i < el.attrs.length; i += 2) out.push([el.attrs[i]!, el.attrs[i + 1]!]);
  return out;
}

/** The child elements of `el`, optionally only those named `name`. */
export function childElements(el: XmlElement, name?: string): XmlElement[] {
  const out: XmlElement[] = [];
  for (const c of el.children) if (c.kind === 'element' && (name === undefined || c.name === name)) out.push(c);
  return out;
}

/** The concatenated character data directly inside `el`. */
export function textContent(el: XmlElement): string {
  let s = '';
  for (const c of el.children) if (c.kind === 'text') s += c.text;
  return s;
}
