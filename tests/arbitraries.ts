/**
 * Shared fast-check arbitraries, built from bounded doubles (never NaN or infinite).
 * Vectors are drawn in a box and rejected when shorter than MIN_LENGTH before normalising,
 * so that a direction is always well defined.
 */
import fc from 'fast-check';
import { type Quat, quat, type Vec3, vec3 } from '../src/quaternion';

/** Every property runs at least this many cases. */
export const PROPERTY_RUNS = { numRuns: 1000 } as const;

/**
 * A thousand cases take well under a second alone, but several seconds on a loaded machine,
 * past vitest's default 5 s; files of property tests raise their timeout to this.
 */
export const PROPERTY_TIMEOUT_MS = 60_000;

/** Shorter vectors (and quaternions) are rejected before they are normalised. */
export const MIN_LENGTH = 1e-3;

/** The largest component of `anyQuat` and `nonZeroVec3`. */
export const MAX_COMPONENT = 10;

function component(bound: number): fc.Arbitrary<number> {
  return fc.double({ noNaN: true, min: -bound, max: bound });
}

const triple = (bound: number) => fc.tuple(component(bound), component(bound), component(bound));
const quadruple = (bound: number) =>
  fc.tuple(component(bound), component(bound), component(bound), component(bound));

/** A non-zero vector with components in [−10, 10] and length ≥ 1e−3. */
export const nonZeroVec3: fc.Arbitrary<Vec3> = triple(MAX_COMPONENT)
  .filter(([x, y, z]) => Math.hypot(x, y, z) >= MIN_LENGTH)
  .map(([x, y, z]) => vec3(x, y, z));

/** A unit vector: a box vector of length ≥ 1e−3, normalised. */
export const unitVec3: fc.Arbitrary<Vec3> = triple(1)
  .filter(([x, y, z]) => Math.hypot(x, y, z) >= MIN_LENGTH)
  .map(([x, y, z]) => {
    const len = Math.hypot(x, y, z);
    return vec3(x / len, y / len, z / len);
  });

/** A non-zero quaternion with components in [−10, 10] and norm ≥ 1e−3. */
export const anyQuat: fc.Arbitrary<Quat> = quadruple(MAX_COMPONENT)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) >= MIN_LENGTH)
  .map(([w, x, y, z]) => quat(w, x, y, z));

/** A unit quaternion (either sign of w): a box quaternion of norm ≥ 1e−3, normalised. */
export const unitQuat: fc.Arbitrary<Quat> = quadruple(1)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) >= MIN_LENGTH)
  .map(([w, x, y, z]) => {
    const len = Math.hypot(w, x, y, z);
    return quat(w / len, x / len, y / len, z / len);
  });

/** An angle in radians, in [−2π, 2π]: every quaternion angle twice over. */
export const angle: fc.Arbitrary<number> = fc.double({
  noNaN: true,
  min: -2 * Math.PI,
  max: 2 * Math.PI,
});
