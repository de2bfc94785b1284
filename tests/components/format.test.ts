import { describe, expect, it } from 'vitest';
import {
  angleDegrees,
  formatAngle,
  formatDegrees,
  formatNumber,
  formatQuat,
} from '../../src/components/format';
import { quat } from '../../src/quaternion';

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
