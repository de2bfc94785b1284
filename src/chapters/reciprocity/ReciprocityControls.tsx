import { CommonControls } from '../../components/CommonControls';
import { FrameSwitch } from '../../components/FrameSwitch';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';

/** The controls of the reciprocity chapter: both factors, each with its own play button. */
export function ReciprocityControls() {
  return (
    <>
      <QuatControls which="q" />
      <QuatControls which="p" />
      <FrameSwitch />
      <CommonControls />
      <ToggleList
        items={[
          { id: 'cylinder', label: 'object.cylinder' },
          { id: 'cylinderM', label: 'object.cylinderM' },
          { id: 'trace', label: 'object.trace' },
          { id: 'sphere', label: 'reciprocity.object.sphere' },
          { id: 'arcs', label: 'reciprocity.object.arcs' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
          { id: 'scalar', label: 'object.scalar' },
        ]}
      />
    </>
  );
}
