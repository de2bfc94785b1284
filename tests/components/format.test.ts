import { describe, expect, it } from 'vitest';
import {
  angleDegrees,
  formatAngle,
  formatDegrees,
  formatNumber,
  formatQuat,
} from '../../src/components/format';
import { formatSci, texSci } from '../../src/components/scientificNotation';
import { localizeTex, texDegrees, texNumber, texQuat } from '../../src/components/tex';
import { quat } from '../../src/quaternion';
import { setLang } from '../../src/state/store';

describe('format', () => {
  it('writes a true minus sign and never −0', () => {
    expect(formatNumber(-0.5)).toBe('\u22120.5000');
    expect(formatNumber(-0.00001)).toBe('0.0000');
    expect(formatNumber(-0)).toBe('0.0000');
  });
  it('never shows NaN', () => {
    expect(formatNumber(Number.NaN)).toBe('—');
    expect(formatNumber(Number.POSITIVE_INFINITY)).toBe('—');
  });
  it('writes a quaternion w-first with signed terms', () => {
    expect(formatQuat(quat(0.5, -0.25, 0, 1))).toBe('0.5000 \u2212 0.2500i + 0.0000j + 1.0000k');
  });
  it('writes degrees from radians', () => {
    expect(formatDegrees(Math.PI / 2)).toBe('90.0°');
  });
});

describe('formatAngle: a wrapped angle in (−180°, 180°]', () => {
  it('shows a half turn as 180.0°, also just above −π and at −π', () => {
    expect(formatAngle(Math.PI)).toBe('180.0°');
    expect(formatAngle(-Math.PI)).toBe('180.0°');
    expect(formatAngle(-Math.PI + 1e-9)).toBe('180.0°');
    expect(angleDegrees(-Math.PI + 1e-9)).toBe(180);
  });
  it('keeps other angles and their sign', () => {
    expect(formatAngle(-Math.PI / 2)).toBe('\u221290.0°');
    expect(angleDegrees(-Math.PI + 0.01)).toBe(-179.4);
    expect(formatAngle(Number.NaN)).toBe('—');
  });
});

describe('one decimal separator per language', () => {
  it('writes a decimal comma in Russian and a point in English', () => {
    expect(formatNumber(0.766, 4, 'ru')).toBe('0,7660');
    expect(formatNumber(-0.5, 2, 'ru')).toBe('\u22120,50');
    expect(formatNumber(0.766, 4, 'en')).toBe('0.7660');
    expect(formatNumber(12, 0, 'ru')).toBe('12');
    expect(formatDegrees(Math.PI / 2, 1, 'ru')).toBe('90,0°');
    expect(formatAngle(-Math.PI / 4, 1, 'ru')).toBe('\u221245,0°');
    expect(formatQuat(quat(0.5, -0.25, 0, 1), 4, 'ru')).toBe(
      '0,5000 \u2212 0,2500i + 0,0000j + 1,0000k',
    );
    expect(formatSci(2.2e-16, 1, 'ru')).toBe('2,2 × 10⁻¹⁶');
    expect(formatSci(-2.2e-16, 1, 'en')).toBe('\u22122.2 × 10⁻¹⁶');
  });

  it('follows the page’s language when none is named', () => {
    setLang('ru');
    try {
      expect(formatNumber(0.5)).toBe('0,5000');
      expect(formatQuat(quat(1, 0, 0, 0), 1)).toBe('1,0 + 0,0i + 0,0j + 0,0k');
    } finally {
      setLang('en');
    }
    expect(formatNumber(0.5)).toBe('0.5000');
  });

  it('writes TeX with a point, and a Russian formula with {,}, so that no space follows the comma', () => {
    setLang('ru');
    try {
      expect(texNumber(0.766)).toBe('0.7660');
      expect(texSci(2.2e-16)).toBe('2.2 \\times 10^{-16}');
    } finally {
      setLang('en');
    }
    const tex = `${texQuat(quat(0.766, -0.1, 0, 0.5))} \\quad ${texDegrees(Math.PI / 3)}`;
    expect(localizeTex(tex, 'ru')).toBe(
      '0{,}7660 - 0{,}1000\\,i + 0{,}0000\\,j + 0{,}5000\\,k \\quad 60{,}0^\\circ',
    );
    expect(localizeTex(tex, 'en')).toBe(tex);
    // A comma that separates (a vector, a list) is not a decimal one and stays as it is.
    expect(localizeTex('(1,\\ 2{,}5,\\ 0.5)', 'ru')).toBe('(1,\\ 2{,}5,\\ 0{,}5)');
  });
});
