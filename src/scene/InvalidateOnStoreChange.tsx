import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { useStore } from '../state/store';

/** Redraws on any store change: the canvas renders on demand, not in a busy loop. */
export function InvalidateOnStoreChange() {
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => useStore.subscribe(() => invalidate()), [invalidate]);
  return null;
}
