import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  add,
  cross,
  degToRad,
  derive,
  distanceToAxis,
  leftActionTerms,
  leftDegeneracy,
  rightActionTerms,
  rightDegeneracy,
  scale,
  vec3,
  vectorPart,
  wrapAngle,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const state = fc.record({ n: unitVec3, phi: angle, m: unitVec3, theta: angle });
const DEFAULT = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

describe('leftActionTerms: vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n (6.19)', () => {
  it('its three terms add up to the vector part of the product, for every q and p', () => {
    fc.assert(
      fc.property(state, (s) => {
        const t = leftActionTerms(derive(s));
        const sum = add(
          add(scale(t.vp, t.cosPhi), scale(t.nCrossVp, t.sinPhi)),
          scale(t.n, t.p0SinPhi),
        );
        expect(sum).toBeVec3CloseTo(t.vqp, 1e-12);
        expect(t.cosPhi).toBeCloseTo(Math.cos(s.phi), 12);
        expect(t.sinPhi).toBeCloseTo(Math.sin(s.phi), 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('reads φ back from q, wrapped into (−π, π]', () => {
    fc.assert(
      fc.property(state, (s) => {
        const { phi } = leftActionTerms(derive(s));
        expect(Math.abs(wrapAngle(phi - s.phi))).toBeLessThan(1e-12);
        expect(phi).toBeGreaterThanOrEqual(-Math.PI);
        expect(phi).toBeLessThanOrEqual(Math.PI);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('rightActionTerms: vec(qp) = cos θ·vec q + sin θ·(vec q × m) + q₀ sin θ·m (6.20)', () => {
  it('its three terms add up to the vector part of the product, for every q and p', () => {
    fc.assert(
      fc.property(state, (s) => {
        const t = rightActionTerms(derive(s));
        const sum = add(
          add(scale(t.vq, t.cosTheta), scale(t.vqCrossM, t.sinTheta)),
          scale(t.m, t.q0SinTheta),
        );
        expect(sum).toBeVec3CloseTo(t.vqp, 1e-12);
        expect(t.cosTheta).toBeCloseTo(Math.cos(s.theta), 12);
        expect(t.sinTheta).toBeCloseTo(Math.sin(s.theta), 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('has a cross term that is perpendicular to both vec q and m', () => {
    const t = rightActionTerms(derive(DEFAULT));
    expect(
      Math.abs(t.vqCrossM.x * t.m.x + t.vqCrossM.y * t.m.y + t.vqCrossM.z * t.m.z),
    ).toBeLessThan(1e-15);
    expect(t.vqCrossM).toBeVec3CloseTo(cross(t.vq, t.m), 0);
  });
});

describe('one product, two readings (6.19) and (6.20)', () => {
  it('the left and the right readings build the same arrow from different terms', () => {
    fc.assert(
      fc.property(state, (s) => {
        const d = derive(s);
        const l = leftActionTerms(d);
        const r = rightActionTerms(d);
        const left = add(
          add(scale(l.vp, l.cosPhi), scale(l.nCrossVp, l.sinPhi)),
          scale(l.n, l.p0SinPhi),
        );
        const right = add(
          add(scale(r.vq, r.cosTheta), scale(r.vqCrossM, r.sinTheta)),
          scale(r.m, r.q0SinTheta),
        );
        expect(left).toBeVec3CloseTo(right, 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the product lies on both cylinders: its distances to n and m are the two radii', () => {
    fc.assert(
      fc.property(state, (s) => {
        const d = derive(s);
        const vqp = vectorPart(d.qp);
        expect(distanceToAxis(vqp, d.n)).toBeCloseTo(distanceToAxis(vectorPart(d.p), d.n), 12);
        expect(distanceToAxis(vqp, d.m)).toBeCloseTo(distanceToAxis(vectorPart(d.q), d.m), 12);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('leftDegeneracy: when the cylinder about n is only its axis line', () => {
  it('is none in general, pIsScalar for p = ±1 and pAlongN for parallel or antiparallel axes', () => {
    expect(leftDegeneracy(derive(DEFAULT))).toBe('none');
    expect(leftDegeneracy(derive({ ...DEFAULT, theta: 0 }))).toBe('pIsScalar');
    expect(leftDegeneracy(derive({ ...DEFAULT, theta: Math.PI }))).toBe('pIsScalar');
    expect(leftDegeneracy(derive({ ...DEFAULT, m: DEFAULT.n }))).toBe('pAlongN');
    expect(leftDegeneracy(derive({ ...DEFAULT, m: scale(DEFAULT.n, -3) }))).toBe('pAlongN');
    expect(leftDegeneracy(derive({ ...DEFAULT, phi: 0 }))).toBe('none');
  });
});

describe('rightDegeneracy: when the cylinder about m is only its axis line', () => {
  it('is none in general, qIsScalar for q = ±1 and qAlongM for parallel or antiparallel axes', () => {
    expect(rightDegeneracy(derive(DEFAULT))).toBe('none');
    expect(rightDegeneracy(derive({ ...DEFAULT, phi: 0 }))).toBe('qIsScalar');
    expect(rightDegeneracy(derive({ ...DEFAULT, phi: Math.PI }))).toBe('qIsScalar');
    expect(rightDegeneracy(derive({ ...DEFAULT, n: DEFAULT.m }))).toBe('qAlongM');
    expect(rightDegeneracy(derive({ ...DEFAULT, n: scale(DEFAULT.m, -1) }))).toBe('qAlongM');
  });

  it('ignores θ: p = ±1 leaves the cylinder about m as it was', () => {
    expect(rightDegeneracy(derive({ ...DEFAULT, theta: 0 }))).toBe('none');
    expect(rightDegeneracy(derive({ ...DEFAULT, theta: Math.PI }))).toBe('none');
  });
});
