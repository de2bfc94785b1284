import { addAfterEffect, useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { useStore } from '../state/store';
import { layoutSceneLabels } from './labelManager';

/**
 * Runs the label layout after every drawn frame (R3F's after-effect: the world matrices and
 * the camera are then those just drawn, whatever order the scene's useFrame callbacks ran in).
 */
export function LabelLayer() {
  const camera = useThree((s) => s.camera);
  const width = useThree((s) => s.size.width);
  const height = useThree((s) => s.size.height);
  useEffect(
    () =>
      addAfterEffect(() =>
        layoutSceneLabels(camera, width, height, useStore.getState().show.labels),
      ),
    [camera, width, height],
  );
  return null;
}
