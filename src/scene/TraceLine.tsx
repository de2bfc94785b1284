import { useThree } from '@react-three/fiber';
import { useEffect, useMemo, useRef } from 'react';
import type { InstancedInterleavedBuffer, InterleavedBufferAttribute } from 'three';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import type { Derived } from '../quaternion';
import type { AppState } from '../state/store';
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
  /** Width in CSS pixels (WebGL ignores lineWidth, so this is a Line2). */
  readonly width: number;
  readonly opacity?: number;
  readonly visible?: boolean;
}

/**
 * A thick polyline whose vertices are rewritten in place: one preallocated sample buffer and
 * one preallocated segment buffer, never rebuilt, so a playing angle allocates nothing.
 */
export function TraceLine({
  capacity,
  fill,
  color,
  width,
  opacity = 1,
  visible = true,
}: TraceLineProps) {
  const invalidate = useThree((s) => s.invalidate);
  const latestFill = useRef(fill);
  latestFill.current = fill;
  const { line, points, segments } = useMemo(() => {
    const geometry = new LineGeometry();
    geometry.setPositions(new Float32Array(capacity * 3));
    const material = new LineMaterial({
      linewidth: width,
      transparent: opacity < 1,
      opacity,
      depthWrite: opacity >= 1,
    });
    const created = new Line2(geometry, material);
    created.frustumCulled = false; // the bounding sphere was computed for the empty buffer
    const start = geometry.attributes.instanceStart as InterleavedBufferAttribute;
    return {
      line: created,
      points: new Float32Array(capacity * 3),
      segments: start.data as InstancedInterleavedBuffer,
    };
  }, [capacity, width, opacity]);

  useEffect(() => {
    line.material.color.set(color);
    invalidate();
  }, [line, color, invalidate]);

  useEffect(
    () => () => {
      line.geometry.dispose();
      line.material.dispose();
    },
    [line],
  );

  useSceneUpdate((derived, state) => {
    const count = Math.min(latestFill.current(points, derived, state), capacity);
    const array = segments.array as Float32Array;
    // Segment i runs from sample i to sample i + 1: six floats per segment.
    for (let i = 0; i + 1 < count; i++) {
      array.set(points.subarray(3 * i, 3 * i + 6), 6 * i);
    }
    line.geometry.instanceCount = Math.max(count - 1, 0);
    segments.needsUpdate = true;
  });

  return <primitive object={line} visible={visible} />;
}
