import { CommonControls } from '../../components/CommonControls';
import { FrameSwitch } from '../../components/FrameSwitch';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { useStore } from '../../state/store';
import { StepControls } from './StepControls';

/** What the active sense shows: q p q⁻¹ with its cone, cylinder, traces and comparisons. */
const ACTIVE_ITEMS = [
  { id: 'compare', label: 'rotation.toggle.compare' },
  { id: 'cone', label: 'rotation.toggle.cone' },
  { id: 'cylinder', label: 'object.cylinder' },
  { id: 'trace', label: 'rotation.toggle.trace' },
  { id: 'path', label: 'rotation.toggle.circle' },
  { id: 'axes', label: 'object.axes' },
  { id: 'labels', label: 'object.labels' },
  { id: 'scalar', label: 'object.scalar' },
] as const;

/** The passive sense: p stays put and the frame turns, so no cone or traces; the active turns to compare. */
const PASSIVE_ITEMS = [
  { id: 'compare', label: 'rotation.toggle.comparePassive' },
  { id: 'axes', label: 'object.axes' },
  { id: 'labels', label: 'object.labels' },
  { id: 'scalar', label: 'object.scalar' },
] as const;

/** The controls of the rotation chapter: q, p, the two steps, the frame and what to show. */
export function RotationControls() {
  const passive = useStore((s) => s.sense === 'passive');
  return (
    <>
      <QuatControls which="q" rotationNote />
      <StepControls />
      <QuatControls which="p" />
      <FrameSwitch />
      <CommonControls />
      <ToggleList items={passive ? PASSIVE_ITEMS : ACTIVE_ITEMS} />
    </>
  );
}
