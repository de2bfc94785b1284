import { useLayoutEffect } from 'react';
import { CommonControls } from '../../components/CommonControls';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { FramesSwitch } from './FramesSwitch';
import { normaliseFrameState } from './model';

/** The controls of the special-frames chapter (the steps themselves are below the 3D view). */
export function FramesControls() {
  // A link or another chapter may leave a frame without steps, or steps without a frame.
  useLayoutEffect(normaliseFrameState, []);
  return (
    <>
      <QuatControls which="q" />
      <QuatControls which="p" />
      <FramesSwitch />
      <CommonControls />
      <ToggleList
        items={[
          { id: 'trace', label: 'object.trace' },
          { id: 'sphere', label: 'frames.sphere' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
