import { type Derived, greatArcInto, type Vec3 } from '../quaternion';
import type { AppState } from '../state/store';
import { TraceLine } from './TraceLine';

const SAMPLES = 64;

interface GreatArcProps {
  /** The two vectors whose directions the arc joins on the unit sphere. */
  readonly pick: (derived: Derived, state: AppState) => readonly [Vec3, Vec3];
  readonly color: string;
  readonly visible?: boolean;
}

/** The shorter great-circle arc between two directions (DESIGN.md geometry 7). */
export function GreatArc({ pick, color, visible = true }: GreatArcProps) {
  return (
    <TraceLine
      capacity={SAMPLES}
      color={color}
      width={2}
      visible={visible}
      fill={(points, d, s) => {
        const [a, b] = pick(d, s);
        return greatArcInto(points, a, b, SAMPLES);
      }}
    />
  );
}
