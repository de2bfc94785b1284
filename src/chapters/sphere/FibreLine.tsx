import { useThree } from '@react-three/fiber';
import { useEffect, useMemo, useRef } from 'react';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import type { Derived } from '../../quaternion';
import { FlatLine, FlatSegmentsGeometry } from '../../scene/flatSegments';
import { overBackground } from '../../scene/lineColor';
import { PALETTE } from '../../scene/palette';
import { useLineWidth, useSceneColor } from '../../scene/useSceneColor';
import { useSceneUpdate } from '../../scene/useSceneUpdate';
import type { AppState } from '../../state/store';
import { FIBRE_SAMPLES } from './model';

interface FibreLineProps {
  /** The fibre's clipped samples (xyz triplets), or null for none; the same array while unchanged. */
  readonly pick: (derived: Derived, state: AppState) => Float32Array | null;
  readonly color: string;
  readonly width: number;
  /** How much of the colour shows over the background (drawn opaque, see lineColor.ts). */
  readonly opacity?: number;
  /**
   * Drawn first and without writing depth: the faint run of a fibre lies under its bright run
   * (the same points nearer the origin), which then covers it without fighting for pixels.
   */
  readonly under?: boolean;
}

/**
 * One fibre as a thick polyline in one preallocated geometry. Its samples are rewritten only
 * when the picked array changes (the fibres do not move while φ plays), never rebuilt.
 */
export function FibreLine({ pick, color, width, opacity = 1, under = false }: FibreLineProps) {
  const shade = useSceneColor(color);
  const background = useSceneColor(PALETTE.background);
  const shownWidth = useLineWidth(width);
  const invalidate = useThree((s) => s.invalidate);
  const shown = useRef<Float32Array | null | undefined>(undefined);
  const line = useMemo(() => {
    const created = new FlatLine(
      new FlatSegmentsGeometry(FIBRE_SAMPLES, { caps: false }),
      new LineMaterial(),
    );
    created.frustumCulled = false; // its positions are quad corners, not the curve's extent
    if (under) {
      created.material.depthWrite = false;
      created.renderOrder = -1;
    }
    return created;
  }, [under]);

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
    const points = pick(derived, state);
    if (points === shown.current) return;
    shown.current = points;
    line.geometry.setPolyline(points ?? new Float32Array(0), points ? points.length / 3 : 0);
  });

  return <primitive object={line} />;
}
