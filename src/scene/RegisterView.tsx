import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { type EventDispatcher, Vector3 } from 'three';
import type { Vec3 } from '../quaternion';
import { setCamera, useStore } from '../state/store';
import { registerView } from './view';

type Controls = { enabled: boolean; reset(): void; update(): void } & EventDispatcher<{
  end: object;
}>;

/**
 * Hands the controls and renderer to the view registry (reset view, export, drag handles), and
 * keeps the camera and the store in step: a finished orbit is written to the store (and so to the
 * link), and a camera from the link or a lecture step is applied.
 */
export function RegisterView() {
  const controls = useThree((s) => s.controls) as unknown as Controls | null;
  const { gl, scene, camera, invalidate } = useThree();
  useEffect(() => {
    registerView({ controls, gl, scene, camera, invalidate });
    if (!controls) return () => registerView(null);
    const apply = (c: Vec3 | null) => {
      if (!c || camera.position.distanceToSquared(new Vector3(c.x, c.y, c.z)) < 1e-10) return;
      camera.position.set(c.x, c.y, c.z);
      controls.update();
      invalidate();
    };
    apply(useStore.getState().camera);
    const unsubscribe = useStore.subscribe((s, prev) => {
      if (s.camera !== prev.camera) apply(s.camera);
    });
    const onEnd = () => {
      const { x, y, z } = camera.position;
      setCamera({ x, y, z });
    };
    controls.addEventListener('end', onEnd);
    return () => {
      unsubscribe();
      controls.removeEventListener('end', onEnd);
      registerView(null);
    };
  }, [controls, gl, scene, camera, invalidate]);
  return null;
}
