import { CommonControls } from '../../components/CommonControls';
import { FrameSwitch } from '../../components/FrameSwitch';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';

/** The controls of the right-multiplication chapter: p (whose θ plays) first, then q. */
export function RightControls() {
  return (
    <>
      <QuatControls which="p" />
      <QuatControls which="q" />
      <FrameSwitch />
      <CommonControls />
      <ToggleList
        items={[
          { id: 'cylinderM', label: 'object.cylinderM' },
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
