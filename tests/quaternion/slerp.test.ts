import fc from 'fast-check';
import { glMatrix, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  dotQuat,
  mul,
  neg,
  nlerp,
  type Quat,
  quat,
  rotate,
  rotationDistance,
  shortEnd,
  slerpArc,
  slerpShort,
  vec3,
} from '../../src/quaternion';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat, unitVec3 } from '../arbitraries';

// gl-matrix in doubles (its default is Float32Array), so that it can agree to 1e−12.
glMatrix.setMatrixArrayType(Array);

const distance = (a: Quat, b: Quat) => Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
/** Pairs far enough from q₁ = ±q₀ that the libraries' own near-equal shortcuts do not apply. */
const pair = fc
  .tuple(unitQuat, unitQuat)
  .filter(([a, b]) => Math.abs(dotQuat(a, b)) < 0.999 && Math.abs(dotQuat(a, b)) > 1e-3);
const t01 = fc.double({ min: 0, max: 1, noNaN: true });

describe('slerp', () => {
  it(
    'matches three.js slerpQuaternions and gl-matrix quat.slerp to 1e−12 (the short way)',
    () => {
      fc.assert(
        fc.property(pair, t01, ([a, b], t) => {
          const ours = slerpShort(a, b, t);
          const three = new Quaternion().slerpQuaternions(
            new Quaternion(a.x, a.y, a.z, a.w),
            new Quaternion(b.x, b.y, b.z, b.w),
            t,
          );
          const gl = glQuat.slerp(
            glQuat.create(),
            glQuat.fromValues(a.x, a.y, a.z, a.w),
            glQuat.fromValues(b.x, b.y, b.z, b.w),
            t,
          );
          expect(distance(ours, quat(three.w, three.x, three.y, three.z))).toBeLessThan(1e-12);
          expect(distance(ours, quat(gl[3] ?? 0, gl[0] ?? 0, gl[1] ?? 0, gl[2] ?? 0))).toBeLessThan(
            1e-12,
          );
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'runs at constant angular speed along its great circle, and q₁ and −q₁ give the two ways',
    () => {
      fc.assert(
        fc.property(pair, ([a, b]) => {
          const omega = Math.acos(dotQuat(a, b));
          const steps = 16;
          const points = Array.from(
            { length: steps + 1 },
            (_, i) => slerpArc(a, b, i / steps) as Quat,
          );
          for (let i = 0; i < steps; i++) {
            const step = Math.acos(Math.min(1, dotQuat(points[i] as Quat, points[i + 1] as Quat)));
            expect(step).toBeCloseTo(omega / steps, 9);
          }
          // The other end, −q₁, is the same rotation by the other way round the circle.
          const other = slerpArc(a, neg(b), 0.5) as Quat;
          const mid = slerpArc(a, b, 0.5) as Quat;
          expect(Math.acos(dotQuat(a, other)) + Math.acos(dotQuat(a, mid))).toBeCloseTo(
            Math.PI / 2,
            9,
          );
          expect(distance(slerpShort(a, b, 1), shortEnd(a, b))).toBeLessThan(1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('is q₀ for q₁ = q₀ and has no single path for q₁ = −q₀', () => {
    const q = quat(0.5, 0.5, 0.5, 0.5);
    expect(slerpArc(q, q, 0.3)).toEqual(q);
    expect(slerpArc(q, neg(q), 0.3)).toBeNull();
    expect(slerpShort(q, neg(q), 0.3)).toEqual(q);
  });

  it('nlerp keeps the great circle but not the speed', () => {
    const a = quat(1, 0, 0, 0);
    const b = quat(0, 0, 0, 1);
    const quarter = nlerp(a, b, 0.25) as Quat;
    // On the circle, but short of a quarter of the way (22.5°).
    expect(Math.hypot(quarter.w, quarter.x, quarter.y, quarter.z)).toBeCloseTo(1, 12);
    expect(Math.acos(quarter.w)).toBeLessThan(Math.PI / 8 - 0.05);
    expect(nlerp(a, neg(a), 0.5)).toBeNull();
  });

  it('measures the rotation between two orientations the same for q and −q', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        expect(rotationDistance(a, b)).toBeCloseTo(rotationDistance(a, neg(b)), 12);
        expect(rotationDistance(a, b)).toBeLessThanOrEqual(Math.PI + 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('the conventions of other software agree with the core (DESIGN.md, item 14)', () => {
  it('three.js: w last, a.multiply(b) = ab, premultiply = ba, applyQuaternion = q v q⁻¹', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVec3, (a, b, v) => {
        const ta = new Quaternion(a.x, a.y, a.z, a.w);
        const tb = new Quaternion(b.x, b.y, b.z, b.w);
        const ab = mul(a, b);
        const ba = mul(b, a);
        const m = ta.clone().multiply(tb);
        const pm = ta.clone().premultiply(tb);
        expect(distance(quat(m.w, m.x, m.y, m.z), ab)).toBeLessThan(1e-12);
        expect(distance(quat(pm.w, pm.x, pm.y, pm.z), ba)).toBeLessThan(1e-12);
        const turned = new Vector3(v.x, v.y, v.z).applyQuaternion(ta);
        const ours = rotate(a, v);
        expect(Math.hypot(turned.x - ours.x, turned.y - ours.y, turned.z - ours.z)).toBeLessThan(
          1e-12,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('gl-matrix: [x, y, z, w], quat.multiply(out, a, b) = ab, vec3.transformQuat = q v q⁻¹', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitVec3, (a, b, v) => {
        const ga = glQuat.fromValues(a.x, a.y, a.z, a.w);
        const gb = glQuat.fromValues(b.x, b.y, b.z, b.w);
        const gm = glQuat.multiply(glQuat.create(), ga, gb);
        const ab = mul(a, b);
        expect(distance(quat(gm[3] ?? 0, gm[0] ?? 0, gm[1] ?? 0, gm[2] ?? 0), ab)).toBeLessThan(
          1e-12,
        );
        const gv = glVec3.transformQuat(glVec3.create(), glVec3.fromValues(v.x, v.y, v.z), ga);
        const ours = rotate(a, vec3(v.x, v.y, v.z));
        expect(
          Math.hypot((gv[0] ?? 0) - ours.x, (gv[1] ?? 0) - ours.y, (gv[2] ?? 0) - ours.z),
        ).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});
