import { CommonControls } from '../../components/CommonControls';
import { FrameSwitch } from '../../components/FrameSwitch';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';

/** The controls of the left-multiplication chapter. */
export function LeftControls() {
  return (
    <>
      <QuatControls which="q" />
      <QuatControls which="p" />
      <FrameSwitch />
      <CommonControls />
      <ToggleList
        items={[
          { id: 'cylinder', label: 'object.cylinder' },
          { id: 'trace', label: 'object.trace' },
          { id: 'path', label: 'object.path' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
          { id: 'scalar', label: 'object.scalar' },
        ]}
      />
    </>
  );
}
