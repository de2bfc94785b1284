import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { STEP_PLANE_IDS, twoStepPlanes } from '../../src/chapters/rotation/steps';
import {
  degToRad,
  derive,
  fromPolar,
  fromVector,
  type GeometryParams,
  inv,
  mul,
  normalizeVec3,
  type Quat,
  specialFrame,
  turnQuat,
  vec3,
  wrapAngle,
} from '../../src/quaternion';
import { angle, nonZeroVec3, PROPERTY_RUNS } from '../arbitraries';

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: angle,
  m: nonZeroVec3,
  theta: angle,
});

/** The distance between two angles on the circle, in [0, π]. */
function apart(a: number, b: number): number {
  return Math.abs(wrapAngle(a - b));
}

/** p, p q⁻¹ and q (p q⁻¹) in q's special frame, from the core's products alone. */
function stepsByCore(s: GeometryParams) {
  const n = normalizeVec3(s.n);
  const q = fromPolar(n, s.phi);
  const p = fromPolar(s.m, s.theta);
  const frame = specialFrame(fromVector(n), fromVector(normalizeVec3(s.m))).rotation;
  const half = mul(p, inv(q));
  return {
    q: turnQuat(frame, q),
    p: turnQuat(frame, p),
    pqInv: turnQuat(frame, half),
    qpqInv: turnQuat(frame, mul(q, half)),
  };
}

const wz = (a: Quat) => ({ re: a.w, im: a.z });
const xy = (a: Quat) => ({ re: a.x, im: a.y });

describe('the two steps on the 2+2 planes, in q’s frame (6.25)–(6.26)', () => {
  const GENERIC = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

  it('turn (w, z) by −40° and back by +40°, and (x, y) by +40° twice, at φ = 40°', () => {
    const view = twoStepPlanes(derive(GENERIC));
    expect(view.wz.one).toBeCloseTo(degToRad(-40), 12);
    expect(view.wz.two).toBeCloseTo(degToRad(40), 12);
    expect(view.xy.one).toBeCloseTo(degToRad(40), 12);
    expect(view.xy.two).toBeCloseTo(degToRad(40), 12);
    expect(view.wz.backOnP).toBe(true);
    expect(view.xy.backOnP).toBe(false);
  });

  it('are the projections of the core’s products onto the planes of q’s frame', () => {
    fc.assert(
      fc.property(params, (s) => {
        const core = stepsByCore(s);
        const view = twoStepPlanes(derive(s));
        // In that frame q is e^{kφ}: it has no (x, y) part.
        expect(Math.hypot(core.q.x, core.q.y)).toBeLessThan(1e-12);
        let largest = 0;
        for (const id of ['p', 'pqInv', 'qpqInv'] as const) {
          for (const [plane, split] of [
            ['wz', wz],
            ['xy', xy],
          ] as const) {
            const { re, im } = split(core[id]);
            const shown = view[plane][id].value;
            largest = Math.max(largest, Math.abs(shown.re - re), Math.abs(shown.im - im));
          }
        }
        expect(largest).toBeLessThan(1e-12);
      }),
      // Each run builds the special frame twice (derive's and this test's): fewer runs suffice.
      { numRuns: 200 },
    );
  });

  it('turn (w, z) by −φ then +φ, and (x, y) by +φ then +φ: 2φ across n, 0 in (w, z)', () => {
    fc.assert(
      fc.property(params, (s) => {
        const view = twoStepPlanes(derive(s));
        const turns = [
          [view.wz.one, -s.phi],
          [view.wz.two, s.phi],
          [view.xy.one, s.phi],
          [view.xy.two, s.phi],
        ] as const;
        for (const [turn, expected] of turns)
          if (turn !== null) expect(apart(turn, expected)).toBeLessThan(1e-6);
      }),
      PROPERTY_RUNS,
    );
  });

  it('keep the size of each part, and bring the (w, z) part of p back exactly', () => {
    fc.assert(
      fc.property(params, (s) => {
        const view = twoStepPlanes(derive(s));
        for (const id of STEP_PLANE_IDS) {
          expect(view[id].pqInv.radius).toBeCloseTo(view[id].p.radius, 12);
          expect(view[id].qpqInv.radius).toBeCloseTo(view[id].p.radius, 12);
        }
        expect(view.wz.qpqInv.value.re).toBeCloseTo(view.wz.p.value.re, 12);
        expect(view.wz.qpqInv.value.im).toBeCloseTo(view.wz.p.value.im, 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('have no (w, z) turn for a pure p across n, and no (x, y) turn for p along n', () => {
    const across = twoStepPlanes(
      derive({ n: vec3(0, 0, 1), phi: degToRad(40), m: vec3(1, 0, 0), theta: Math.PI / 2 }),
    );
    expect(across.wz.one).toBeNull();
    expect(across.wz.two).toBeNull();
    expect(across.xy.one).toBeCloseTo(degToRad(40), 12);
    const along = twoStepPlanes(
      derive({ n: vec3(0, 0, 1), phi: degToRad(40), m: vec3(0, 0, 1), theta: degToRad(60) }),
    );
    expect(along.xy.one).toBeNull();
    expect(along.xy.backOnP).toBe(true);
    expect(along.wz.one).toBeCloseTo(degToRad(-40), 12);
  });
});
