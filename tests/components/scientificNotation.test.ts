import { describe, expect, it } from 'vitest';
import { formatSci, texSci } from '../../src/components/scientificNotation';

const MINUS = '\u2212';

describe('formatSci', () => {
  it('writes rounding errors as powers of ten, and exact zero as 0', () => {
    expect(formatSci(2.220446049250313e-16)).toBe('2.2 × 10⁻¹⁶');
    expect(formatSci(-5.54e-17)).toBe(`${MINUS}5.5 × 10⁻¹⁷`);
    expect(formatSci(0)).toBe('0');
    expect(formatSci(Number.NaN)).toBe('—');
    expect(texSci(1.5e-5)).toBe('1.5 \\times 10^{-5}');
  });
});
