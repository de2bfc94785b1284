import { describe, expect, it } from 'vitest';
import { FlatSegmentsGeometry } from '../../src/scene/flatSegments';

const attribute = (g: FlatSegmentsGeometry, name: string) =>
  Array.from(g.getAttribute(name).array as Float32Array);

describe('FlatSegmentsGeometry', () => {
  it('draws a segment with round caps as 8 corners and 6 triangles, as Line2 does', () => {
    const g = new FlatSegmentsGeometry(4);
    g.setPolyline(new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0]), 3);
    expect(g.getAttribute('position').count).toBe(32);
    expect(g.drawRange.count).toBe(2 * 18);
  });

  it('draws a segment without caps as one quad: its start and end rows, 2 triangles', () => {
    const g = new FlatSegmentsGeometry(4, { caps: false });
    g.setPolyline(new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0]), 3);
    expect(g.getAttribute('position').count).toBe(16);
    expect(g.drawRange.count).toBe(2 * 6);
    // LineMaterial puts a corner with y < 0.5 at the segment's start, the others at its end.
    const corners = attribute(g, 'position').slice(0, 12);
    expect(corners).toEqual([-1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0]);
    // Each triangle has a corner at both ends, and the two cover the quad once.
    const index = Array.from(g.getIndex()?.array ?? []).slice(0, 6);
    expect(index).toEqual([0, 2, 1, 2, 3, 1]);
    // The second segment runs from (1, 0, 0) to (1, 1, 0), at all four of its corners.
    expect(attribute(g, 'instanceStart').slice(12, 24)).toEqual([
      1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0,
    ]);
    expect(attribute(g, 'instanceEnd').slice(12, 24)).toEqual([1, 1, 0, 1, 1, 0, 1, 1, 0, 1, 1, 0]);
  });
});
