import { ComponentTable } from './ComponentTable';
import { FramesStepper } from './FramesStepper';
import { TurnList } from './TurnList';

/** Below the 3D view: the step buttons, the three turns, and the table where the zeros appear. */
export function FramesFigure() {
  return (
    <div className="frames-figure">
      <FramesStepper />
      <TurnList />
      <ComponentTable />
    </div>
  );
}
