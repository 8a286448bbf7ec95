import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { xmlEscape } from '../../src/io/xml-escape';
import { attr, attrEntries, childElements, parseXml, textContent, XmlError } from '../../src/io/xml-reader';

describe('parseXml: what it reads', () => {
  it('reads elements, attributes in order, text, CDATA, comments and processing instructions', () => {
    const doc = parseXml('\uFEFF<?xml version="1.0" encoding="UTF-8"?>\n<!-- c --><A x="1" y=\'2\'><B/>t&lt;&amp;&#65;&#x42;<![CDATA[<raw>&]]><?pi x?><C z="a&quot;b"></C></A>\n');
    expect(doc.root.name).toBe('A');
    expect(attrEntries(doc.root)).toEqual([['x', '1'], ['y', '2']]);
    expect(childElements(doc.root).map((e) => e.name)).toEqual(['B', 'C']);
    expect(textContent(doc.root)).toBe('t<&AB<raw>&');
    expect(attr(childElements(doc.root, 'C')[0]!, 'z')).toBe('a"b');
  });
  it('normalises white space in attribute values (XML 1.0, 3.3.3) but keeps it in text', () => {
    const doc = parseXml('<A v="a\tb\nc">x\n y</A>');
    expect(attr(doc.root, 'v')).toBe('a b c');
    expect(textContent(doc.root)).toBe('x\n y');
  });
  it('reads names beyond ASCII (XML 1.0 names)', () => {
    expect(parseXml('<café naïve="1"><日本/></café>').root.name).toBe('café');
  });
  it('keeps names with prefixes as written', () => {
    const doc = parseXml('<ANNOTATION_DOCUMENT xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="x.xsd"/>');
    expect(attr(doc.root, 'xsi:noNamespaceSchemaLocation')).toBe('x.xsd');
  });
  it('reads back any text and attribute value written with xmlEscape', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'grapheme', maxLength: 40 }), fc.string({ unit: 'grapheme', maxLength: 40 }), (t, a) => {
        const doc = parseXml(`<r a="${xmlEscape(a)}">${xmlEscape(t)}</r>`);
        // xmlEscape drops what XML cannot hold; literal tabs and newlines in attributes are normalised.
        expect(textContent(doc.root)).toBe(xmlEscape(t).replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&apos;/g, "'").replace(/&amp;/g, '&'));
        expect(attr(doc.root, 'a')).toBe(xmlEscape(a).replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&apos;/g, "'").replace(/&amp;/g, '&').replace(/[\t\n\r]/g, ' '));
      }),
      { numRuns: 200 },
    );
  });
});

describe('parseXml: what it refuses, with the line and column', () => {
  const cases: [string, string, RegExp][] = [
    ['mismatched tags', '<A>\n  <B></C></A>', /line 2, column 6: closing tag <\/C> does not match the open element <B>/],
    ['an element never closed', '<A><B>', /line 1, column 4: element <B> is never closed/],
    ['a duplicate attribute', '<A x="1" x="2"/>', /attribute x appears twice/],
    ['an unquoted attribute', '<A x=1/>', /must be quoted/],
    ['an unknown entity', '<A>&nbsp;</A>', /unknown entity &nbsp;/],
    ['a bare ampersand', '<A>a & b</A>', /must start an entity reference/],
    ['a DOCTYPE (no entity expansion)', '<!DOCTYPE A [<!ENTITY x "y">]><A/>', /DOCTYPE declarations are not accepted/],
    ['a non-UTF-8 encoding', '<?xml version="1.0" encoding="ISO-8859-1"?><A/>', /encoding "ISO-8859-1" is not supported; expected UTF-8/],
    ['text after the root', '<A/>x', /text after the root element/],
    ['two roots', '<A/><B/>', /a second root element/],
    ['no root', '  ', /no root element/],
    ['a control character', '<A>\u0001</A>', /character U\+0001 is not allowed/],
    ['a character reference XML forbids', '<A>&#0;</A>', /is not a character XML allows/],
    ['"<" in an attribute value', '<A x="<"/>', /"<" is not allowed in the value/],
  ];
  it.each(cases)('%s', (_what, text, message) => {
    let err: unknown = null;
    try {
      parseXml(text);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(XmlError);
    expect((err as Error).message).toMatch(message);
  });
  it('refuses nesting deeper than the limit', () => {
    expect(() => parseXml('<a>'.repeat(10) + '</a>'.repeat(10), { maxDepth: 5 })).toThrow(/nested deeper than 5/);
  });
  it('reads a flat document of 20,000 elements (an hour of annotation)', () => {
    const n = 20_000;
    const body = Array.from({ length: n }, (_, k) => `<S ID="ts${k}" V="${k * 10}"/>`).join('\n');
    const doc = parseXml(`<R>${body}</R>`);
    expect(childElements(doc.root).length).toBe(n);
  });
});
