import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { renderPng } from './exportFrame';
import { registerView } from './view';

/**
 * Hands the controls and renderer to the view registry (reset view, export, drag handles). The
 * camera itself is placed by FramedCamera.
 */
export function RegisterView() {
  const controls = useThree((s) => s.controls) as unknown as { enabled: boolean } | null;
  const { gl, scene, camera, invalidate } = useThree();
  useEffect(() => {
    const frame = { gl, scene, camera, invalidate };
    registerView({
      ...frame,
      controls,
      exportPng: (width, height, transparent) => renderPng(frame, width, height, transparent),
    });
    return () => registerView(null);
  }, [controls, gl, scene, camera, invalidate]);
  return null;
}
