/** Great-circle arcs on the unit sphere, for the spherical triangle of DESIGN.md geometry 7. */
import { anyPerpendicular, cross, dot, length, normalizeVec3, type Vec3 } from './vec3';

/**
 * Writes `count` samples of the shorter great-circle arc from the direction of `a` to the
 * direction of `b` on the sphere of radius `radius` (xyz triplets), and returns `count`.
 * Degenerate cases, chosen to be stable: equal directions give a point (all samples equal);
 * opposite directions give a half circle through the stable perpendicular of `a`
 * (`anyPerpendicular`). Returns 0 and writes nothing when either vector is zero or not finite.
 */
export function greatArcInto(
  out: Float32Array | Float64Array,
  a: Vec3,
  b: Vec3,
  count: number,
  radius = 1,
): number {
  if (!Number.isInteger(count) || count < 2 || out.length < 3 * count) {
    throw new RangeError(
      `An arc needs at least 2 samples and room for 3 numbers each (count ${count}, buffer ${out.length}).`,
    );
  }
  const la = length(a);
  const lb = length(b);
  if (!(la > 0) || !(lb > 0) || !Number.isFinite(la) || !Number.isFinite(lb)) return 0;
  const u = normalizeVec3(a);
  const v = normalizeVec3(b);
  const sinAngle = length(cross(u, v));
  const angle = Math.atan2(sinAngle, dot(u, v));
  // The unit vector w ⊥ u in the plane of the arc, so that the arc is u cos t + w sin t.
  let w: Vec3;
  if (sinAngle > 1e-12) {
    const along = dot(u, v);
    w = normalizeVec3({ x: v.x - along * u.x, y: v.y - along * u.y, z: v.z - along * u.z });
  } else {
    w = anyPerpendicular(u);
  }
  for (let i = 0; i < count; i++) {
    const t = (angle * i) / (count - 1);
    const c = Math.cos(t) * radius;
    const s = Math.sin(t) * radius;
    out[3 * i] = u.x * c + w.x * s;
    out[3 * i + 1] = u.y * c + w.y * s;
    out[3 * i + 2] = u.z * c + w.z * s;
  }
  return count;
}
