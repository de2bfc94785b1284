import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  circumcircle,
  cross,
  dot,
  fibrePoint,
  inverseStereographic,
  length,
  linkingNumber,
  projectedFibre,
  quat,
  sampleFibre,
  stereographic,
  sub,
  type Vec3,
  vec3,
} from '../../src/quaternion';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat, unitVec3 } from '../arbitraries';

const circle = (center: Vec3, u: Vec3, v: Vec3, r: number, count = 400): Vec3[] =>
  Array.from({ length: count }, (_, i) => {
    const a = (2 * Math.PI * i) / count;
    const [c, s] = [r * Math.cos(a), r * Math.sin(a)];
    return vec3(
      center.x + u.x * c + v.x * s,
      center.y + u.y * c + v.y * s,
      center.z + u.z * c + v.z * s,
    );
  });

describe('stereographic projection from −1', () => {
  it('sends 1 to the origin, −1 to no point and pure unit quaternions to the unit sphere', () => {
    expect(stereographic(quat(1, 0, 0, 0))).toEqual(vec3(0, 0, 0));
    expect(stereographic(quat(-1, 0, 0, 0))).toBeNull();
    const onSphere = stereographic(quat(0, 0.6, 0, 0.8)) as Vec3;
    expect(length(onSphere)).toBeCloseTo(1, 12);
  });

  it('sends cos t + n sin t to tan(t/2) n', () => {
    fc.assert(
      fc.property(unitVec3, fc.double({ min: -3, max: 3, noNaN: true }), (n, t) => {
        const point = stereographic(fibrePoint('left', n, quat(1, 0, 0, 0), t)) as Vec3;
        const expected = Math.tan(t / 2);
        expect(
          length(sub(point, vec3(n.x * expected, n.y * expected, n.z * expected))),
        ).toBeLessThan(1e-9 * (1 + expected * expected));
      }),
      PROPERTY_RUNS,
    );
  });

  it('is undone by its inverse', () => {
    fc.assert(
      fc.property(
        unitQuat.filter((q) => q.w > -0.999),
        (q) => {
          const back = inverseStereographic(stereographic(q) as Vec3);
          expect(Math.hypot(back.w - q.w, back.x - q.x, back.y - q.y, back.z - q.z)).toBeLessThan(
            1e-9,
          );
        },
      ),
      PROPERTY_RUNS,
    );
  });
});

describe('Hopf fibres as σ draws them', () => {
  it(
    'a left or right fibre projects onto one circle (radius and plane to 1e−9), or a line',
    () => {
      fc.assert(
        fc.property(
          unitVec3,
          unitQuat,
          fc.constantFrom('left', 'right') as fc.Arbitrary<'left' | 'right'>,
          (n, p, side) => {
            const shape = projectedFibre(side, n, p);
            for (let i = 0; i < 24; i++) {
              const point = stereographic(fibrePoint(side, n, p, (2 * Math.PI * i) / 24 + 0.1));
              if (!point) continue;
              const scaleOf = 1 + dot(point, point);
              if (shape.kind === 'circle') {
                const r = sub(point, shape.center);
                expect(Math.abs(dot(r, shape.normal))).toBeLessThan(
                  1e-9 * scaleOf * (1 + shape.radius),
                );
                expect(Math.abs(length(r) - shape.radius)).toBeLessThan(
                  1e-9 * scaleOf * (1 + shape.radius),
                );
              } else {
                const r = sub(point, shape.point);
                expect(length(cross(r, shape.direction))).toBeLessThan(1e-7 * scaleOf);
              }
            }
          },
        ),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('the fibre through 1 about n is the line along n', () => {
    const n = vec3(0, 0.6, 0.8);
    const shape = projectedFibre('left', n, quat(1, 0, 0, 0));
    expect(shape.kind).toBe('line');
    if (shape.kind !== 'line') return;
    expect(length(shape.point)).toBeLessThan(1e-12);
    expect(Math.abs(dot(shape.direction, n))).toBeCloseTo(1, 12);
  });

  it('the circumcircle of three points passes through them, its normal by the right hand', () => {
    const c = circumcircle(vec3(1, 0, 0), vec3(0, 1, 0), vec3(-1, 0, 0));
    expect(length(c.center)).toBeLessThan(1e-15);
    expect(c.radius).toBeCloseTo(1, 15);
    expect(c.normal).toEqual(vec3(0, 0, 1));
  });
});

describe('linking numbers', () => {
  it('the Gauss integral gives ±1 for a Hopf link of round circles by the right-hand rule', () => {
    // The unit circle about +z, and a circle through its disc going up (+z) at the origin.
    const base = circle(vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), 1);
    const up = circle(vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 0, 1), 1);
    const down = circle(vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 0, -1), 1);
    expect(linkingNumber(base, up)).toBeCloseTo(1, 2);
    expect(linkingNumber(base, down)).toBeCloseTo(-1, 2);
    const apart = circle(vec3(5, 0, 0), vec3(1, 0, 0), vec3(0, 0, 1), 1);
    expect(linkingNumber(base, apart)).toBeCloseTo(0, 2);
  });

  it('two left fibres of one axis link with +1, two right fibres with −1', () => {
    const n = vec3(0, 0, 1);
    const ps = [
      quat(0, 1, 0, 0),
      quat(Math.SQRT1_2, 0, Math.SQRT1_2, 0),
      quat(0.5, 0.5, -0.5, 0.5),
    ];
    for (const [a, b] of [
      [ps[0], ps[1]],
      [ps[1], ps[2]],
      [ps[0], ps[2]],
    ] as const) {
      if (!a || !b) throw new Error('no points');
      const curve = (side: 'left' | 'right', p: typeof a) =>
        sampleFibre(side, n, p, 600).map((v) => {
          if (!v) throw new Error('a sampled fibre met −1');
          return v;
        });
      expect(linkingNumber(curve('left', a), curve('left', b))).toBeCloseTo(1, 1);
      expect(linkingNumber(curve('right', a), curve('right', b))).toBeCloseTo(-1, 1);
    }
  });
});
