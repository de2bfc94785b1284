import { useRef } from 'react';
import type { PlaneCurve } from '../../components/PlanePanel';
import {
  type Derived,
  leftActionPlaneTraceInto,
  PLANE_SAMPLE_STRIDE,
  type Quat,
  traceSampleCount,
} from '../../quaternion';
import type { AppState } from '../../state/store';

/** Samples of a whole turn of φ; the visited stretch uses as many per full turn. */
export const PATH_SAMPLES = 256;

export interface PlaneCurves {
  /** The stretch of φ visited since the trace was cleared. */
  readonly trace: { readonly wz: PlaneCurve; readonly xy: PlaneCurve };
  /** The whole turn φ ∈ [−π, π]: where qp's planes would go. */
  readonly path: { readonly wz: PlaneCurve; readonly xy: PlaneCurve };
}

function pair(buffer: Float64Array, count: number) {
  return {
    wz: { buffer, offset: 0, count },
    xy: { buffer, offset: 2, count },
  } as const;
}

/**
 * The trace and the whole path of qp's two planes as φ runs, sampled by the core into two
 * buffers allocated once per mounted figure (so a playing φ allocates no sample arrays).
 */
export function usePlaneCurves(d: Derived, s: AppState, rotation: Quat): PlaneCurves {
  const buffers = useRef<{ trace: Float64Array; path: Float64Array } | null>(null);
  buffers.current ??= {
    trace: new Float64Array(PLANE_SAMPLE_STRIDE * (PATH_SAMPLES + 1)),
    path: new Float64Array(PLANE_SAMPLE_STRIDE * (PATH_SAMPLES + 1)),
  };
  const { trace, path } = buffers.current;
  leftActionPlaneTraceInto(path, d.n, d.p, rotation, -Math.PI, Math.PI, PATH_SAMPLES + 1);
  const { from, to } = s.phiTrace;
  let count = 0;
  if (to - from > 1e-9) {
    count = traceSampleCount(from, to, PATH_SAMPLES);
    leftActionPlaneTraceInto(trace, d.n, d.p, rotation, from, to, count);
  }
  return { trace: pair(trace, count), path: pair(path, PATH_SAMPLES + 1) };
}
