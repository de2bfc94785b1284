import { CommonControls } from '../../components/CommonControls';
import { FrameSwitch } from '../../components/FrameSwitch';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { StepControls } from './StepControls';

/** The controls of the rotation chapter: q, p, the two steps, the frame and what to show. */
export function RotationControls() {
  return (
    <>
      <QuatControls which="q" rotationNote />
      <StepControls />
      <QuatControls which="p" />
      <FrameSwitch />
      <CommonControls />
      <ToggleList
        items={[
          { id: 'compare', label: 'rotation.toggle.compare' },
          { id: 'cone', label: 'rotation.toggle.cone' },
          { id: 'cylinder', label: 'object.cylinder' },
          { id: 'trace', label: 'rotation.toggle.trace' },
          { id: 'path', label: 'rotation.toggle.circle' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
          { id: 'scalar', label: 'object.scalar' },
        ]}
      />
    </>
  );
}
