import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';

/** The narrowest horizontal field of view, degrees: a tall phone screen still shows the figure. */
export const MIN_HORIZONTAL_FOV = 44;
/** The vertical field of view, degrees, where the canvas is wide enough for it. */
export const BASE_FOV = 38;

/** The vertical field of view, degrees, for a view of `aspect` (width / height). */
export function fovForAspect(aspect: number): number {
  const half = (MIN_HORIZONTAL_FOV * Math.PI) / 360;
  const needed = (2 * Math.atan(Math.tan(half) / aspect) * 180) / Math.PI;
  return Math.min(Math.max(BASE_FOV, needed), 100);
}

/** Widens the vertical field of view on narrow canvases, so nothing is cut at the sides. */
export function ResponsiveFov() {
  const camera = useThree((s) => s.camera);
  const aspect = useThree((s) => s.size.width / Math.max(s.size.height, 1));
  useEffect(() => {
    if (!('fov' in camera)) return;
    camera.fov = fovForAspect(aspect);
    camera.updateProjectionMatrix();
  }, [camera, aspect]);
  return null;
}
