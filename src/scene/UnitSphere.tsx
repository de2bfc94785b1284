import { useEffect, useMemo } from 'react';
import { BufferGeometry, Float32BufferAttribute } from 'three';
import { PALETTE } from './palette';
import { useSceneColor } from './useSceneColor';

const SEGMENTS = 72;

/** Parallels and meridians of a sphere of the given radius, as one set of line segments. */
function sphereLines(radius: number): BufferGeometry {
  const positions: number[] = [];
  const push = (a: readonly number[], b: readonly number[]) => positions.push(...a, ...b);
  const point = (lat: number, lon: number) => [
    radius * Math.cos(lat) * Math.cos(lon),
    radius * Math.cos(lat) * Math.sin(lon),
    radius * Math.sin(lat),
  ];
  for (const latDeg of [-60, -30, 0, 30, 60]) {
    const lat = (latDeg * Math.PI) / 180;
    for (let i = 0; i < SEGMENTS; i++) {
      push(
        point(lat, (2 * Math.PI * i) / SEGMENTS),
        point(lat, (2 * Math.PI * (i + 1)) / SEGMENTS),
      );
    }
  }
  for (let k = 0; k < 6; k++) {
    const lon = (Math.PI * k) / 6;
    for (let i = 0; i < SEGMENTS; i++) {
      const a = (2 * Math.PI * i) / SEGMENTS;
      const b = (2 * Math.PI * (i + 1)) / SEGMENTS;
      push(point(a, lon), point(b, lon));
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  return geometry;
}

/**
 * The unit sphere as a light wire grid. Lines, not a translucent surface: in software WebGL a
 * double-sided translucent sphere costs more than everything else in the scene together.
 */
export function UnitSphere({
  visible = true,
  radius = 1,
}: {
  readonly visible?: boolean;
  readonly radius?: number;
}) {
  const geometry = useMemo(() => sphereLines(radius), [radius]);
  useEffect(() => () => geometry.dispose(), [geometry]);
  const grid = useSceneColor(PALETTE.sphere);
  return (
    <lineSegments geometry={geometry} visible={visible}>
      <lineBasicMaterial color={grid} transparent opacity={0.35} depthWrite={false} />
    </lineSegments>
  );
}
