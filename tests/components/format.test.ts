import { describe, expect, it } from 'vitest';
import { formatDegrees, formatNumber, formatQuat } from '../../src/components/format';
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
