import { type RefObject, useLayoutEffect } from 'react';
import type { Object3D } from 'three';
import { addLabelObstacle } from './labelManager';

/**
 * Keeps the scene's labels off a disc of `radius` (in the object's own units, scaled with it)
 * about the object's origin, while the object is shown: an arrowhead, a handle.
 */
export function useLabelObstacle(object: RefObject<Object3D | null>, radius: number): void {
  useLayoutEffect(() => {
    const o = object.current;
    return o ? addLabelObstacle(o, radius) : undefined;
  }, [object, radius]);
}
