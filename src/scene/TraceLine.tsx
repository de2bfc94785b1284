import { useThree } from '@react-three/fiber';
import { useEffect, useMemo, useRef } from 'react';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import type { Derived } from '../quaternion';
import type { AppState } from '../state/store';
import { FlatLine, FlatSegmentsGeometry } from './flatSegments';
import { overBackground } from './lineColor';
import { PALETTE } from './palette';
import { useLineWidth, useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

interface TraceLineProps {
  /** Most samples the curve can hold; the buffers are allocated once for this many. */
  readonly capacity: number;
  /**
   * Writes the curve's samples (xyz triplets) into `points` and returns how many it wrote,
   * or 0 for nothing to draw. Called only when the store changed.
   */
  readonly fill: (points: Float32Array, derived: Derived, state: AppState) => number;
  readonly color: string;
  /** Width in CSS pixels (WebGL ignores lineWidth, so this is drawn with LineMaterial). */
  readonly width: number;
  /** How much of the colour shows over the background; drawn opaque (see lineColor.ts). */
  readonly opacity?: number;
  readonly visible?: boolean;
}

/**
 * A thick polyline whose vertices are rewritten in place: one preallocated sample buffer and
 * one preallocated segment geometry, never rebuilt, so a playing angle allocates nothing. It is
 * one plain draw (see flatSegments.ts: Line2's instancing is slow in software WebGL).
 */
export function TraceLine({
  capacity,
  fill,
  color,
  width,
  opacity = 1,
  visible = true,
}: TraceLineProps) {
  const shade = useSceneColor(color);
  const background = useSceneColor(PALETTE.background);
  const shownWidth = useLineWidth(width);
  const invalidate = useThree((s) => s.invalidate);
  const latestFill = useRef(fill);
  latestFill.current = fill;
  const { line, points } = useMemo(() => {
    const geometry = new FlatSegmentsGeometry(Math.max(capacity - 1, 0));
    // Opaque, in the colour it would show over the background (lineColor.ts).
    const material = new LineMaterial();
    const created = new FlatLine(geometry, material);
    created.frustumCulled = false; // its positions are quad corners, not the curve's extent
    return { line: created, points: new Float32Array(capacity * 3) };
  }, [capacity]);

  useEffect(() => {
    overBackground(shade, opacity, line.material.color, background);
    line.material.linewidth = shownWidth;
    invalidate();
  }, [line, shade, opacity, background, shownWidth, invalidate]);

  useEffect(
    () => () => {
      line.geometry.dispose();
      line.material.dispose();
    },
    [line],
  );

  useSceneUpdate((derived, state) => {
    const count = Math.min(latestFill.current(points, derived, state), capacity);
    line.geometry.setPolyline(points, count);
  });

  return <primitive object={line} visible={visible} />;
}
