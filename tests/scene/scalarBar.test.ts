import { describe, expect, it } from 'vitest';
import { BAR_SCALE, scalarBarSpan } from '../../src/scene/ScalarBar';

describe('scalarBarSpan: the bar beside an arrow from 0 to its scalar part', () => {
  it('runs up for a positive scalar part and down for a negative one', () => {
    expect(scalarBarSpan(0.5)).toEqual({ center: BAR_SCALE / 4, length: BAR_SCALE / 2 });
    expect(scalarBarSpan(-0.5)).toEqual({ center: -BAR_SCALE / 4, length: BAR_SCALE / 2 });
  });

  it('reaches the end of the track at ±1, and has no length at 0', () => {
    expect(scalarBarSpan(1).length).toBeCloseTo(BAR_SCALE, 15);
    expect(scalarBarSpan(-1).center).toBeCloseTo(-BAR_SCALE / 2, 15);
    expect(scalarBarSpan(0).length).toBe(0);
  });

  it('stays on its track for any input, NaN included', () => {
    expect(scalarBarSpan(3).length).toBeCloseTo(BAR_SCALE, 15);
    expect(scalarBarSpan(Number.NaN)).toEqual({ center: 0, length: 0 });
  });
});
