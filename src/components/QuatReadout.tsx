import type { Quat } from '../quaternion';
import { formatQuat } from './format';

interface QuatReadoutProps {
  readonly name: string;
  readonly value: Quat;
  readonly color: string;
  /** A stable id for tests and styling, e.g. "qp". */
  readonly id: string;
}

/**
 * A quaternion written w-first to 4 decimals. The full-precision components are also kept in
 * `data-quat` (w,x,y,z) so that tests can compare the screen with the core exactly.
 */
export function QuatReadout({ name, value, color, id }: QuatReadoutProps) {
  return (
    <div
      className="readout"
      data-testid={`readout-${id}`}
      data-quat={`${value.w},${value.x},${value.y},${value.z}`}
    >
      <dt style={{ color }}>{name}</dt>
      <dd className="mono">{formatQuat(value)}</dd>
    </div>
  );
}
