import { CommonControls } from '../../components/CommonControls';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { NegateControls } from './NegateControls';

/** The controls of the unit chapter: q (with play), q and −q, p, and what to show. */
export function UnitControls() {
  return (
    <>
      <QuatControls which="q" rotationNote />
      <NegateControls />
      <QuatControls which="p" />
      <CommonControls traces={false} />
      <ToggleList
        items={[
          { id: 'sphere', label: 'unit.toggle.sphere' },
          { id: 'path', label: 'unit.toggle.diameter' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
          { id: 'scalar', label: 'object.scalar' },
        ]}
      />
    </>
  );
}
