import { describe, expect, it } from 'vitest';
import { translate } from '../../src/i18n';
import { parseAxis, parseDegrees, parseNumber } from '../../src/state/inputs';

describe('parseNumber', () => {
  it('reads plain, signed, exponent and Unicode-minus numbers', () => {
    expect(parseNumber('45')).toEqual({ ok: true, value: 45 });
    expect(parseNumber(' -12.5 ')).toEqual({ ok: true, value: -12.5 });
    expect(parseNumber('\u22123')).toEqual({ ok: true, value: -3 });
    expect(parseNumber('1e2')).toEqual({ ok: true, value: 100 });
    expect(parseNumber('.5')).toEqual({ ok: true, value: 0.5 });
    expect(parseNumber('2,5')).toEqual({ ok: true, value: 2.5 });
  });
  it('turns −0 into 0', () => {
    const parsed = parseNumber('-0');
    expect(parsed.ok && Object.is(parsed.value, 0)).toBe(true);
  });
  it.each(['', 'abc', 'NaN', '1.2.3', '12abc', 'Infinity', '0x10', '--1'])(
    'refuses %j as not a number',
    (text) => {
      expect(parseNumber(text)).toMatchObject({ ok: false, error: 'error.notNumber' });
    },
  );
  it('refuses overflowing and absurdly long numbers as not finite', () => {
    expect(parseNumber('1e999')).toMatchObject({ ok: false, error: 'error.notFinite' });
    expect(parseNumber('9'.repeat(1000))).toMatchObject({ ok: false, error: 'error.notFinite' });
  });
  it('shortens hostile text before echoing it', () => {
    const parsed = parseNumber(`<script>${'x'.repeat(500)}`);
    expect(parsed.ok).toBe(false);
    if (!parsed.ok) expect(parsed.vars?.value?.length).toBeLessThanOrEqual(25);
  });
});

describe('parseDegrees', () => {
  it('converts to radians and wraps into (−π, π]', () => {
    const parsed = parseDegrees('270');
    expect(parsed.ok).toBe(true);
    if (parsed.ok) expect(parsed.value).toBeCloseTo(-Math.PI / 2, 12);
    const half = parseDegrees('180');
    if (half.ok) expect(half.value).toBeCloseTo(Math.PI, 12);
    const minusHalf = parseDegrees('-180');
    if (minusHalf.ok) expect(minusHalf.value).toBeCloseTo(Math.PI, 12);
  });
});

describe('parseAxis', () => {
  it('reads three numbers separated by spaces, commas or semicolons, and normalises', () => {
    const parsed = parseAxis('3, 0; 4');
    expect(parsed.ok).toBe(true);
    if (parsed.ok) {
      expect(parsed.value.x).toBeCloseTo(0.6, 12);
      expect(parsed.value.y).toBe(0);
      expect(parsed.value.z).toBeCloseTo(0.8, 12);
    }
  });
  it('reads decimal commas or points in either language, when spaces separate the numbers', () => {
    for (const text of ['0,5 0 1', '0.5 0 1', '0,5; 0; 1', '0,5, 0, 1', '0.5,0,1', '0,5 ,0 ,1'])
      expect(parseAxis(text), text).toMatchObject({
        ok: true,
        value: { x: expect.closeTo(0.5 / Math.hypot(0.5, 1), 12), y: 0 },
      });
    expect(parseAxis('1 ,2 ,3')).toEqual(parseAxis('1 2 3'));
    expect(parseAxis('1,2,3')).toEqual(parseAxis('1 2 3'));
  });
  it('refuses commas that could be separators or decimal commas, and says what to type', () => {
    for (const text of ['0,5,0,5,1', '1,2 3', '0,5 0,5'])
      expect(parseAxis(text), text).toMatchObject({ ok: false, error: 'error.axisFormat' });
    expect(translate('en', 'error.axisFormat')).toMatch(/spaces.*0\.5/);
    expect(translate('ru', 'error.axisFormat')).toMatch(/пробел.*0,5/);
  });
  it('refuses the zero axis with its own message', () => {
    expect(parseAxis('0 0 0')).toMatchObject({ ok: false, error: 'error.axisZero' });
    expect(parseAxis('0 -0 0')).toMatchObject({ ok: false, error: 'error.axisZero' });
  });
  it('accepts axes that differ only at the 1e−15 level as proper directions', () => {
    const parsed = parseAxis('1e-15 0 0');
    expect(parsed).toMatchObject({ ok: true, value: { x: 1, y: 0, z: 0 } });
  });
  it('refuses the wrong count, words and overflow', () => {
    expect(parseAxis('1 2')).toMatchObject({ ok: false, error: 'error.axisFormat' });
    expect(parseAxis('1 2 3 4')).toMatchObject({ ok: false, error: 'error.axisFormat' });
    expect(parseAxis('a b c')).toMatchObject({ ok: false, error: 'error.axisFormat' });
    expect(parseAxis('1e999 0 0')).toMatchObject({ ok: false, error: 'error.axisNotFinite' });
  });
});
