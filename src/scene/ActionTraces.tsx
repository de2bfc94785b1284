import {
  type AngleRange,
  type Derived,
  leftActionTraceInto,
  rightActionTraceInto,
  traceSampleCount,
} from '../quaternion';
import type { AppState } from '../state/store';
import { PALETTE } from './palette';
import { TraceLine } from './TraceLine';

/** Samples per full turn of the angle. */
const PER_TURN = 256;

/** Writes `count` samples of a curve over [from, to] of its angle into `out`. */
export type CurveSampler = (
  out: Float32Array,
  d: Derived,
  from: number,
  to: number,
  count: number,
) => void;

/** vec(qp) as φ runs: the left action, on the cylinder about n (DESIGN.md geometry 1). */
export const LEFT_ACTION: CurveSampler = (out, d, from, to, count) =>
  leftActionTraceInto(out, d.n, d.p, from, to, count);

/** vec(qp) as θ runs: the right action, on the cylinder about m (geometry 2). */
export const RIGHT_ACTION: CurveSampler = (out, d, from, to, count) =>
  rightActionTraceInto(out, d.q, d.m, from, to, count);

/** The whole curve over a full turn of its angle, drawn faint: where the tip will go. */
export function WholePath({
  sample,
  visible,
}: {
  readonly sample: CurveSampler;
  readonly visible: boolean;
}) {
  return (
    <TraceLine
      capacity={PER_TURN + 1}
      color={PALETTE.path}
      width={1.5}
      opacity={0.6}
      visible={visible}
      fill={(points, d) => {
        sample(points, d, -Math.PI, Math.PI, PER_TURN + 1);
        return PER_TURN + 1;
      }}
    />
  );
}

interface VisitedTraceProps {
  readonly sample: CurveSampler;
  /** The angles visited since the trace was cleared (state.phiTrace or state.thetaTrace). */
  readonly range: (state: AppState) => AngleRange;
  readonly visible: boolean;
  readonly width?: number;
}

/** The part of the curve the angle has actually visited: the trace the tip leaves. */
export function VisitedTrace({ sample, range, visible, width = 3 }: VisitedTraceProps) {
  return (
    <TraceLine
      capacity={PER_TURN + 1}
      color={PALETTE.trace}
      width={width}
      visible={visible}
      fill={(points, d, s) => {
        const { from, to } = range(s);
        if (to - from < 1e-9) return 0;
        const count = traceSampleCount(from, to, PER_TURN);
        sample(points, d, from, to, count);
        return count;
      }}
    />
  );
}
