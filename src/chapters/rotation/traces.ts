/**
 * The curves of the rotation chapter, written into the scene's preallocated buffers. The scene
 * and the tests call the same functions. Each returns how many samples it wrote (0: nothing).
 */
import {
  type AngleRange,
  conjugationTraceInto,
  type Derived,
  leftActionTraceInto,
  rightActionTraceInto,
} from '../../quaternion';
import { SAMPLES_PER_TURN, samplesFor } from './model';

/** Room for the circle trace: φ may span a full turn, so 2φ spans two. */
export const CIRCLE_CAPACITY = 2 * SAMPLES_PER_TURN + 2;
/** Room for a step's trace: its angle runs over |φ| ≤ π, half a turn. */
export const STEP_CAPACITY = SAMPLES_PER_TURN / 2 + 2;
/** Samples of the whole circle (φ over half a turn is 2φ over a whole one). */
export const WHOLE_CIRCLE_SAMPLES = SAMPLES_PER_TURN / 2 + 1;

type Buffer = Float32Array | Float64Array;

/** The whole circle that the tip of q p q⁻¹ runs on. */
export function fillWholeCircle(out: Buffer, d: Derived): number {
  conjugationTraceInto(out, d.n, d.p, 0, Math.PI, WHOLE_CIRCLE_SAMPLES);
  return WHOLE_CIRCLE_SAMPLES;
}

/** The arc of that circle visited while φ ran over `range` (the store's phiTrace). */
export function fillCircleTrace(out: Buffer, d: Derived, range: AngleRange): number {
  const count = Math.min(samplesFor(2 * (range.to - range.from)), CIRCLE_CAPACITY);
  if (count === 0) return 0;
  conjugationTraceInto(out, d.n, d.p, range.from, range.to, count);
  return count;
}

/**
 * Step 1, p → p q⁻¹: p (cos t + n sin t) for t from 0 to −φ, the right action of q⁻¹, which
 * turns the perpendicular part by +φ while the tip slides along the cylinder.
 */
export function fillStepOne(out: Buffer, d: Derived, phi: number): number {
  const count = Math.min(samplesFor(phi), STEP_CAPACITY);
  if (count === 0) return 0;
  rightActionTraceInto(out, d.p, d.n, 0, -phi, count);
  return count;
}

/** Step 2, p q⁻¹ → q (p q⁻¹): (cos t + n sin t) p q⁻¹ for t from 0 to φ, another +φ. */
export function fillStepTwo(out: Buffer, d: Derived, phi: number): number {
  const count = Math.min(samplesFor(phi), STEP_CAPACITY);
  if (count === 0) return 0;
  leftActionTraceInto(out, d.n, d.pqInv, 0, phi, count);
  return count;
}
