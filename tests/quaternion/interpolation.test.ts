import fc from 'fast-check';
import { glMatrix, quat as glQuat } from 'gl-matrix';
import { Euler, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import {
  angularSpeed,
  dotQuat,
  fromEulerXYZ,
  fromPolar,
  interpolation,
  neg,
  type Quat,
  quat,
  rotationDistance,
  sameRotation,
  slerpSteps,
  toEulerXYZ,
  toMatrix3,
  vec3,
} from '../../src/quaternion';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';

// gl-matrix in doubles (its default is Float32Array), so that it can agree to 1e−12.
glMatrix.setMatrixArrayType(Array);

const distance = (a: Quat, b: Quat) => Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
/** Pairs away from q₁ = ±q₀, where the libraries switch to their own near-equal shortcuts. */
const pair = fc
  .tuple(unitQuat, unitQuat)
  .filter(([a, b]) => Math.abs(dotQuat(a, b)) < 0.999 && Math.abs(dotQuat(a, b)) > 1e-3);
const t01 = fc.double({ min: 0, max: 1, noNaN: true });
/** Away from gimbal lock (Euler y = ±90°), where x and z are not determined one by one. */
const awayFromLock = (q: Quat) => Math.abs(toMatrix3(q)[0][2]) < 0.999;
const angle = fc.double({ min: -Math.PI + 1e-3, max: Math.PI - 1e-3, noNaN: true });

describe('slerp as q₀ (q₀⁻¹ q₁)^t', () => {
  it(
    'equals three.js slerpQuaternions and gl-matrix quat.slerp to 1e−12 on random pairs',
    () => {
      fc.assert(
        fc.property(pair, t01, ([a, b], t) => {
          const way = interpolation(a, b);
          const ours = slerpSteps(a, way.shortEnd, t).result;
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
          const glq = quat(
            gl[3] ?? Number.NaN,
            gl[0] ?? Number.NaN,
            gl[1] ?? Number.NaN,
            gl[2] ?? 0,
          );
          expect(distance(ours, glq)).toBeLessThan(1e-12);
          // The chapter's drawn short path is the same point.
          expect(distance(way.paths.short(t), ours)).toBeLessThan(1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('the libraries flip q₁ when q₀ · q₁ < 0: their path is the short one', () => {
    const a = fromPolar(vec3(0, 0, 1), 0.2);
    const b = neg(fromPolar(vec3(1, 0, 0), 0.9));
    const way = interpolation(a, b);
    expect(way.flipped).toBe(true);
    const three = new Quaternion().slerpQuaternions(
      new Quaternion(a.x, a.y, a.z, a.w),
      new Quaternion(b.x, b.y, b.z, b.w),
      0.5,
    );
    const mid = quat(three.w, three.x, three.y, three.z);
    expect(distance(mid, way.paths.short(0.5))).toBeLessThan(1e-12);
    expect(distance(mid, way.paths.long(0.5))).toBeGreaterThan(0.1);
  });

  it(
    'turns at a constant angular speed: 2Ω the short way, 2π − 2Ω the long way',
    () => {
      fc.assert(
        fc.property(pair, t01, ([a, b], t) => {
          const way = interpolation(a, b);
          expect(way.shortTurn).toBeCloseTo(rotationDistance(a, b), 12);
          expect(angularSpeed(way.paths.short, t)).toBeCloseTo(way.shortTurn, 5);
          expect(angularSpeed(way.paths.long, t)).toBeCloseTo(way.longTurn, 5);
          // The long way ends at −(short end): the same rotation by the other way round.
          expect(sameRotation(way.paths.long(1), b)).toBe(true);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('nlerp is faster in the middle than at the ends of a wide turn', () => {
    const way = interpolation(fromPolar(vec3(0, 0, 1), 0), fromPolar(vec3(0, 0, 1), 1.4));
    const ends = angularSpeed(way.paths.nlerp, 0);
    const middle = angularSpeed(way.paths.nlerp, 0.5);
    expect(middle).toBeGreaterThan(ends * 1.3);
    // Both go the same way: the average speed is the turn 2Ω.
    expect(sameRotation(way.paths.nlerp(1), way.shortEnd)).toBe(true);
  });
});

/** The distance of an angle difference from a whole turn, in radians. */
function onCircle(d: number): number {
  return Math.abs(Math.atan2(Math.sin(d), Math.cos(d)));
}

describe('Euler angles XYZ, as three.js reads and writes them', () => {
  it('fromEulerXYZ equals three.js Quaternion.setFromEuler (order XYZ)', () => {
    fc.assert(
      fc.property(angle, angle, angle, (x, y, z) => {
        const three = new Quaternion().setFromEuler(new Euler(x, y, z, 'XYZ'));
        const ours = fromEulerXYZ({ x, y, z });
        expect(distance(ours, quat(three.w, three.x, three.y, three.z))).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('toEulerXYZ equals three.js Euler.setFromQuaternion, and gives the rotation back', () => {
    fc.assert(
      fc.property(unitQuat.filter(awayFromLock), (q) => {
        const three = new Euler().setFromQuaternion(new Quaternion(q.x, q.y, q.z, q.w), 'XYZ');
        const ours = toEulerXYZ(q);
        // Angles are compared on the circle: at ±π both libraries may pick either end.
        expect(onCircle(ours.x - three.x)).toBeLessThan(1e-9);
        expect(onCircle(ours.y - three.y)).toBeLessThan(1e-9);
        expect(onCircle(ours.z - three.z)).toBeLessThan(1e-9);
        expect(sameRotation(fromEulerXYZ(ours), q, 1e-9)).toBe(true);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the Euler path starts at q₀ and ends at q₁ as rotations', () => {
    fc.assert(
      fc.property(
        pair.filter(([a, b]) => awayFromLock(a) && awayFromLock(b)),
        ([a, b]) => {
          const way = interpolation(a, b);
          expect(sameRotation(way.paths.euler(0), a, 1e-9)).toBe(true);
          expect(sameRotation(way.paths.euler(1), b, 1e-9)).toBe(true);
        },
      ),
      PROPERTY_RUNS,
    );
  });
});

describe('the degenerate pairs', () => {
  const q0 = fromPolar(vec3(1, 2, 2), 0.6);

  it('q₀ = q₁: nothing to interpolate, the short path stands still', () => {
    const way = interpolation(q0, q0);
    expect(way.kind).toBe('same');
    expect(angularSpeed(way.paths.short, 0.3)).toBe(0);
    expect(way.longTurn).toBeCloseTo(2 * Math.PI, 12);
  });

  it('q₀ = −q₁: one rotation; the short path is a point, the long one a full turn', () => {
    const way = interpolation(q0, neg(q0));
    expect(way.kind).toBe('opposite');
    expect(way.flipped).toBe(true);
    expect(distance(way.paths.short(0.7), q0)).toBe(0);
    expect(angularSpeed(way.paths.long, 0.5)).toBeCloseTo(2 * Math.PI, 5);
    expect(distance(way.paths.long(1), neg(q0))).toBeLessThan(1e-12);
    // The product form turns the same way.
    const steps = slerpSteps(q0, neg(q0), 0.4);
    expect(distance(steps.result, way.paths.long(0.4))).toBeLessThan(1e-12);
  });
});
