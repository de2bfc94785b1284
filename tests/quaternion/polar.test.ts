import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  add,
  axisFromSpherical,
  cross,
  distanceToAxis,
  dot,
  fromAxisAngle,
  fromPolar,
  IDENTITY,
  length,
  mul,
  neg,
  norm,
  normalizeVec3,
  perpendicularPart,
  quat,
  scale,
  sphericalFromAxis,
  toAxisAngle,
  toPolar,
  type Vec3,
  vec3,
  vectorPart,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
  ZERO3,
} from '../../src/quaternion';
import {
  angle,
  anyQuat,
  nonZeroVec3,
  PROPERTY_RUNS,
  PROPERTY_TIMEOUT_MS,
  unitQuat,
  unitVec3,
} from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

/** The smallest positive normal double; below it a number has fewer than 53 significant bits. */
const SMALLEST_NORMAL = 2 ** -1022;

/** v turned by `a` about the unit axis n by the right-hand rule, for v perpendicular to n. */
function turnPerpendicular(v: Vec3, n: Vec3, a: number): Vec3 {
  return add(scale(v, Math.cos(a)), scale(cross(n, v), Math.sin(a)));
}

describe('fromPolar: cos φ + n sin φ (6.31)', () => {
  it('builds cos φ + k sin φ about z', () => {
    expect(fromPolar(Z_AXIS, 0.3)).toEqualQuat(quat(Math.cos(0.3), 0, 0, Math.sin(0.3)), 1e-16);
  });

  it('uses only the direction of the axis and gives a unit quaternion', () => {
    fc.assert(
      fc.property(nonZeroVec3, angle, (axis, phi) => {
        const q = fromPolar(axis, phi);
        expect(Math.abs(norm(q) - 1)).toBeLessThanOrEqual(1e-15);
        expect(q).toEqualQuat(fromPolar(normalizeVec3(axis), phi), 1e-15);
        expect(q.w).toBe(Math.cos(phi));
      }),
      PROPERTY_RUNS,
    );
  });

  it('φ + π gives −q: a different quaternion for the same rotation', () => {
    const q = fromPolar(vec3(1, 2, 3), 0.4);
    const other = fromPolar(vec3(1, 2, 3), 0.4 + Math.PI);
    expect(other).toEqualQuat(neg(q), 1e-15);
    expect(other).not.toEqualQuat(q);
    expect(other).toBeQuatCloseTo(q, 1e-15);
  });

  it('throws a RangeError for a zero axis', () => {
    expect(() => fromPolar(ZERO3, 1)).toThrow(RangeError);
    expect(() => fromPolar(ZERO3, 1)).toThrow('The axis has no direction');
    expect(() => fromPolar(vec3(Number.NaN, 0, 0), 1)).toThrow(RangeError);
  });
});

describe('fromAxisAngle: the rotation by α, that is φ = α/2', () => {
  it('equals fromPolar with half the angle', () => {
    fc.assert(
      fc.property(nonZeroVec3, angle, (axis, alpha) => {
        expect(fromAxisAngle(axis, alpha)).toEqualQuat(fromPolar(axis, alpha / 2), 0);
      }),
      PROPERTY_RUNS,
    );
  });

  it('a half turn about x is the quaternion i (up to rounding of cos π/2)', () => {
    expect(fromAxisAngle(X_AXIS, Math.PI)).toEqualQuat(quat(0, 1, 0, 0), 1e-16);
  });

  it('throws a RangeError for a zero axis', () => {
    expect(() => fromAxisAngle(ZERO3, 1)).toThrow(RangeError);
  });
});

describe('toPolar and toAxisAngle', () => {
  it('read the axis and angle back from cos 0.3 + j sin 0.3', () => {
    const polar = toPolar(fromPolar(Y_AXIS, 0.3));
    expect(polar.axis).toBeVec3CloseTo(Y_AXIS, 1e-15);
    expect(polar.phi).toBeCloseTo(0.3, 15);
    expect(toAxisAngle(fromPolar(Y_AXIS, 0.3)).angle).toBeCloseTo(0.6, 15);
  });

  it('return +z and angle 0 for the identity, and +z and φ = π for −1', () => {
    expect(toPolar(IDENTITY)).toEqual({ axis: Z_AXIS, phi: 0 });
    expect(toAxisAngle(IDENTITY)).toEqual({ axis: Z_AXIS, angle: 0 });
    expect(toPolar(quat(-1, 0, 0, 0))).toEqual({ axis: Z_AXIS, phi: Math.PI });
  });

  it('are accurate near the identity: a 1e−9 rotation comes back as 1e−9', () => {
    const tiny = 1e-9;
    const { axis, angle: back } = toAxisAngle(fromAxisAngle(vec3(1, -2, 2), tiny));
    expect(Math.abs(back - tiny) / tiny).toBeLessThanOrEqual(1e-6);
    expect(axis).toBeVec3CloseTo(vec3(1 / 3, -2 / 3, 2 / 3), 1e-9);
  });

  it('are accurate near a full turn too', () => {
    const short = 1e-7;
    const back = toAxisAngle(fromAxisAngle(X_AXIS, 2 * Math.PI - short)).angle;
    expect(Math.abs(2 * Math.PI - back - short) / short).toBeLessThanOrEqual(1e-6);
  });

  it('give a finite unit axis even when |vec q| is subnormal', () => {
    const { axis, phi } = toPolar(quat(-1, 0, 0, -4.94e-321));
    expect(axis).toBeVec3CloseTo(vec3(0, 0, -1), 0);
    expect(phi).toBe(Math.PI);
  });

  it('give back q itself, not −q, when w < 0', () => {
    const q = fromPolar(vec3(1, 1, 0), 2.5);
    expect(q.w).toBeLessThan(0);
    const { axis, angle: alpha } = toAxisAngle(q);
    expect(alpha).toBeCloseTo(5, 14);
    expect(fromAxisAngle(axis, alpha)).toEqualQuat(q, 1e-15);
  });

  it('round-trip every unit quaternion with φ in [0, π], angle in [0, 2π] and a unit axis', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const { axis, phi } = toPolar(q);
        expect(phi).toBeGreaterThanOrEqual(0);
        expect(phi).toBeLessThanOrEqual(Math.PI);
        // A subnormal vec q carries only a few significant bits, and so does its direction,
        // which must still be finite.
        if (length(vectorPart(q)) >= SMALLEST_NORMAL) {
          expect(Math.abs(length(axis) - 1)).toBeLessThanOrEqual(1e-15);
        } else {
          expect([axis.x, axis.y, axis.z].every(Number.isFinite)).toBe(true);
        }
        expect(fromPolar(axis, phi)).toEqualQuat(q, 1e-15);
        const rotation = toAxisAngle(q);
        expect(rotation.angle).toBeGreaterThanOrEqual(0);
        expect(rotation.angle).toBeLessThanOrEqual(2 * Math.PI);
        expect(fromAxisAngle(rotation.axis, rotation.angle)).toEqualQuat(q, 1e-15);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('axisFromSpherical and sphericalFromAxis', () => {
  it('azimuth turns from +x towards +y, and elevation lifts towards +z', () => {
    expect(axisFromSpherical(0, 0)).toBeVec3CloseTo(X_AXIS, 0);
    expect(axisFromSpherical(Math.PI / 2, 0)).toBeVec3CloseTo(Y_AXIS, 1e-16);
    expect(axisFromSpherical(1.234, Math.PI / 2)).toBeVec3CloseTo(Z_AXIS, 1e-16);
    expect(axisFromSpherical(Math.PI, -Math.PI / 4)).toBeVec3CloseTo(
      vec3(-Math.SQRT1_2, 0, -Math.SQRT1_2),
      1e-15,
    );
  });

  it('read azimuth and elevation of (0, 2, 0), (−1, −1, 0) and z', () => {
    expect(sphericalFromAxis(vec3(0, 2, 0))).toEqual({ azimuth: Math.PI / 2, elevation: 0 });
    const back = sphericalFromAxis(vec3(-1, -1, 0));
    expect(back.azimuth).toBeCloseTo((-3 * Math.PI) / 4, 15);
    expect(sphericalFromAxis(Z_AXIS)).toEqual({ azimuth: 0, elevation: Math.PI / 2 });
  });

  it('give azimuth π, not −π, for −x written with y = −0', () => {
    expect(sphericalFromAxis(vec3(-1, -0, 0)).azimuth).toBe(Math.PI);
  });

  it('undo each other, with azimuth in (−π, π] and elevation in [−π/2, π/2]', () => {
    fc.assert(
      fc.property(nonZeroVec3, (v) => {
        const { azimuth, elevation } = sphericalFromAxis(v);
        expect(azimuth).toBeGreaterThan(-Math.PI);
        expect(azimuth).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(elevation)).toBeLessThanOrEqual(Math.PI / 2);
        expect(axisFromSpherical(azimuth, elevation)).toBeVec3CloseTo(normalizeVec3(v), 1e-14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('sphericalFromAxis throws a RangeError for the zero vector', () => {
    expect(() => sphericalFromAxis(ZERO3)).toThrow(RangeError);
  });
});

describe('the left action: q = cos φ + n sin φ acting on p (DESIGN geometry 1)', () => {
  it('vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n', () => {
    fc.assert(
      fc.property(unitQuat, unitVec3, angle, (p, n, phi) => {
        const vp = vectorPart(p);
        const expected = add(
          add(scale(vp, Math.cos(phi)), scale(cross(n, vp), Math.sin(phi))),
          scale(n, p.w * Math.sin(phi)),
        );
        expect(vectorPart(mul(fromPolar(n, phi), p))).toBeVec3CloseTo(expected, 1e-14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps the tip of vec(qp) on the cylinder about n, turning vec p⊥n by +φ', () => {
    fc.assert(
      fc.property(unitQuat, unitVec3, angle, (p, n, phi) => {
        const vp = vectorPart(p);
        const vqp = vectorPart(mul(fromPolar(n, phi), p));
        expect(Math.abs(distanceToAxis(vqp, n) - distanceToAxis(vp, n))).toBeLessThanOrEqual(1e-14);
        const turned = turnPerpendicular(perpendicularPart(vp, n), n, phi);
        expect(perpendicularPart(vqp, n)).toBeVec3CloseTo(turned, 1e-14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns counter-clockwise: φ = 90° about z takes vec p = x to y', () => {
    const qp = mul(fromPolar(Z_AXIS, Math.PI / 2), quat(0, 1, 0, 0));
    expect(vectorPart(qp)).toBeVec3CloseTo(Y_AXIS, 1e-16);
  });
});

describe('the right action: p = cos θ + m sin θ acting on q (DESIGN geometry 2)', () => {
  it('keeps the tip of vec(qp) on the cylinder about m, turning vec q⊥m by −θ', () => {
    fc.assert(
      fc.property(anyQuat, unitVec3, angle, (q, m, theta) => {
        const vq = vectorPart(q);
        const vqp = vectorPart(mul(q, fromPolar(m, theta)));
        const tolerance = 1e-14 * norm(q);
        expect(Math.abs(distanceToAxis(vqp, m) - distanceToAxis(vq, m))).toBeLessThanOrEqual(
          tolerance,
        );
        const turned = turnPerpendicular(perpendicularPart(vq, m), m, -theta);
        expect(perpendicularPart(vqp, m)).toBeVec3CloseTo(turned, tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns clockwise: θ = 90° about z takes vec q = x to −y', () => {
    const qp = mul(quat(0, 1, 0, 0), fromPolar(Z_AXIS, Math.PI / 2));
    expect(vectorPart(qp)).toBeVec3CloseTo(vec3(0, -1, 0), 1e-16);
  });

  it('moves the along-m component as cos θ (vec q·m) + q₀ sin θ', () => {
    fc.assert(
      fc.property(anyQuat, unitVec3, angle, (q, m, theta) => {
        const along = dot(vectorPart(mul(q, fromPolar(m, theta))), m);
        const expected = Math.cos(theta) * dot(vectorPart(q), m) + q.w * Math.sin(theta);
        expect(Math.abs(along - expected)).toBeLessThanOrEqual(1e-14 * norm(q));
      }),
      PROPERTY_RUNS,
    );
  });
});
