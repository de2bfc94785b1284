import { useRef } from 'react';
import type { Mesh } from 'three';
import { useLabelObstacle } from './useLabelObstacle';
import { useSceneColor } from './useSceneColor';

/** Tells the e2e tests' debug hook (screenDiscs) which meshes are the dots of points. */
const MARKER_TAG = { kind: 'marker' } as const;
/** Labels keep this much further off a dot than its radius. */
const CLEARANCE = 1.3;

interface MarkerDotProps {
  /** What the dot marks, for the debug hook: the mesh is named `marker <name>`. */
  readonly name: string;
  readonly color: string;
  readonly radius: number;
  /** A cage instead of a solid dot: for an end or a point drawn round another. */
  readonly wireframe?: boolean;
}

/**
 * The dot of a point of the scene, at its parent's origin. The scene's labels keep off it (its
 * own label too, which stands beside it), as they keep off arrowheads and handles.
 */
export function MarkerDot({ name, color, radius, wireframe = false }: MarkerDotProps) {
  const mesh = useRef<Mesh>(null);
  const shade = useSceneColor(color);
  useLabelObstacle(mesh, CLEARANCE * radius);
  return (
    <mesh ref={mesh} name={`marker ${name}`} userData={MARKER_TAG}>
      <sphereGeometry args={[radius, 14, 10]} />
      <meshBasicMaterial color={shade} wireframe={wireframe} />
    </mesh>
  );
}
