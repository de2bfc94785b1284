import { describe, expect, it } from 'vitest';
import {
  parseInline,
  parseProse,
  proseToPlain,
  proseWords,
  texFallback,
} from '../../src/components/prose';

describe('parseProse', () => {
  it('leaves a text without markup as one piece of words', () => {
    expect(parseProse('q acts on p, by φ.')).toEqual([
      { kind: 'text', text: 'q acts on p, by φ.' },
    ]);
  });

  it('splits inline math from the words around it', () => {
    expect(parseProse('the radius $|\\vec p_{\\perp n}|$ stays')).toEqual([
      { kind: 'text', text: 'the radius ' },
      { kind: 'math', tex: '|\\vec p_{\\perp n}|' },
      { kind: 'text', text: ' stays' },
    ]);
  });

  it('reads a glossary term with math in its label', () => {
    expect(parseProse('where [[vec|$\\vec p$]] = 0')).toEqual([
      { kind: 'text', text: 'where ' },
      { kind: 'term', id: 'vec', label: [{ kind: 'math', tex: '\\vec p' }] },
      { kind: 'text', text: ' = 0' },
    ]);
  });

  it('keeps an unpaired $ and an unknown term as the characters they are', () => {
    expect(parseInline('costs $5')).toEqual([{ kind: 'text', text: 'costs $5' }]);
    expect(proseToPlain('a [[nonsense|word]] here')).toBe('a [[nonsense|word]] here');
  });
});

describe('code in prose', () => {
  it('is a piece of its own, with a $ inside kept as code', () => {
    expect(parseInline('paste `new Quaternion(0.1, $x)` here, for $q$')).toEqual([
      { kind: 'text', text: 'paste ' },
      { kind: 'code', text: 'new Quaternion(0.1, $x)' },
      { kind: 'text', text: ' here, for ' },
      { kind: 'math', tex: 'q' },
    ]);
  });

  it('keeps an unpaired backquote as text, and counts as no words', () => {
    expect(parseInline('it`s')).toEqual([{ kind: 'text', text: 'it`s' }]);
    expect(proseToPlain('call `f(1.5)` now')).toBe('call f(1.5) now');
    expect(proseWords('call `f(1.5)` now')).toBe('call   now');
  });
});

describe('proseToPlain and proseWords', () => {
  const text = 'in the [[qframe|q-frame]], $\\vec p$ turns';
  it('give the text without its markup, and the words without their math', () => {
    expect(proseToPlain(text)).toBe('in the q-frame, \\vec p turns');
    expect(proseWords(text)).toBe('in the q-frame,   turns');
  });
});

describe('texFallback', () => {
  it('writes the symbols of prose as readable text', () => {
    expect(texFallback('\\vec p')).toBe('p\u20d7');
    expect(texFallback('|\\vec q_{\\perp m}|')).toBe('|q\u20d7⊥m|');
    expect(texFallback('\\overrightarrow{qp}')).toBe('qp\u20d7');
  });

  it('writes the welcome page’s formulas without a backslash, caret or brace', () => {
    expect(texFallback('q = \\cos\\varphi + n \\sin\\varphi')).toBe('q = cos φ + n sin φ');
    expect(texFallback('q = q_0 + i\\,q_1')).toBe('q = q0 + i q1');
    expect(texFallback('i^2 = -1')).toBe('i² = -1');
    expect(texFallback('p \\mapsto q\\,p\\,q^{-1}')).toBe('p ↦ q p q⁻¹');
  });
});

describe('a glossary term whose label ends in a bracket', () => {
  it('keeps the bracket in its label', () => {
    expect(parseProse('the [[cross|[u, v]]] here')).toEqual([
      { kind: 'text', text: 'the ' },
      { kind: 'term', id: 'cross', label: [{ kind: 'text', text: '[u, v]' }] },
      { kind: 'text', text: ' here' },
    ]);
  });
});
