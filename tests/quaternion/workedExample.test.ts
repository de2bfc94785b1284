/**
 * The worked example of §7. Expected numbers come from DESIGN.md geometry 8 (to 6 decimals)
 * and the article, never from running this code.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  degToRad,
  quat,
  signedTurnAbout,
  vec3,
  WORKED_EXAMPLE,
  workedExample,
} from '../../src/quaternion';
import { PROPERTY_RUNS } from '../arbitraries';

const SIX_DECIMALS = 5e-7;

describe('workedExample at the article’s φ = 70°', () => {
  const e = workedExample(WORKED_EXAMPLE.phi);

  it('normalises by √14 and √3', () => {
    expect(e.pointLength).toBeCloseTo(Math.sqrt(14), 15);
    expect(e.axisLength).toBeCloseTo(Math.sqrt(3), 15);
    expect(e.pointUnit).toBeVec3CloseTo(vec3(0.267261, 0.534522, 0.801784), SIX_DECIMALS);
    expect(e.n).toBeVec3CloseTo(vec3(-0.57735, 0.57735, 0.57735), SIX_DECIMALS);
  });

  it('p is the pure quaternion 0.267261i + 0.534522j + 0.801784k', () => {
    expect(e.p).toEqualQuat(quat(0, 0.267261, 0.534522, 0.801784), SIX_DECIMALS);
  });

  it('q = 0.342020 − 0.542532i + 0.542532j + 0.542532k and q⁻¹ is its conjugate', () => {
    expect(e.q).toEqualQuat(quat(0.34202, -0.542532, 0.542532, 0.542532), SIX_DECIMALS);
    expect(e.qInv).toEqualQuat(quat(0.34202, 0.542532, -0.542532, -0.542532), SIX_DECIMALS);
  });

  it('pq = −0.579991 − 0.053589i − 0.397173j + 0.709219k', () => {
    expect(e.pq).toEqualQuat(quat(-0.579991, -0.053589, -0.397173, 0.709219), SIX_DECIMALS);
  });

  it('q⁻¹(pq) = −0.933245i − 0.176878j + 0.312678k, with no scalar part', () => {
    expect(e.result).toEqualQuat(quat(0, -0.933245, -0.176878, 0.312678), SIX_DECIMALS);
    expect(Math.abs(e.result.w)).toBeLessThan(1e-15);
  });

  it('q⁻¹ p q turns p by −140° about n, and q p q⁻¹ = −0.734877i + 0.616596j − 0.282428k by +140°', () => {
    expect(e.resultTurn).toBeCloseTo(degToRad(-140), 12);
    expect(e.conjugated).toEqualQuat(quat(0, -0.734877, 0.616596, -0.282428), SIX_DECIMALS);
    expect(e.conjugatedTurn).toBeCloseTo(degToRad(140), 12);
  });
});

describe('workedExample at the meant φ = 35°', () => {
  const e = workedExample(WORKED_EXAMPLE.meantPhi);

  it('turns by exactly 70°, one way or the other', () => {
    expect(e.conjugatedTurn).toBeCloseTo(degToRad(70), 12);
    expect(e.resultTurn).toBeCloseTo(degToRad(-70), 12);
  });

  it('keeps the point on the unit sphere and the scalar part zero', () => {
    expect(Math.hypot(e.result.x, e.result.y, e.result.z)).toBeCloseTo(1, 14);
    expect(Math.abs(e.result.w)).toBeLessThan(1e-15);
  });
});

describe('signedTurnAbout', () => {
  it('is +90° from x to y about z and −90° about −z', () => {
    expect(signedTurnAbout(vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1))).toBeCloseTo(
      Math.PI / 2,
      15,
    );
    expect(signedTurnAbout(vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, -1))).toBeCloseTo(
      -Math.PI / 2,
      15,
    );
  });

  it('is 0 for a point on the axis, and π (not −π) for a half turn', () => {
    expect(signedTurnAbout(vec3(0, 0, 2), vec3(1, 0, 0), vec3(0, 0, 1))).toBe(0);
    expect(signedTurnAbout(vec3(1, 0, 0), vec3(-1, -0, 0), vec3(0, 0, 1))).toBe(Math.PI);
  });

  it('recovers the turn made by the example’s conjugation for any quaternion angle', () => {
    fc.assert(
      fc.property(fc.double({ min: -3.1, max: 3.1, noNaN: true }), (phi) => {
        const e = workedExample(phi / 2);
        // The conjugation turns by 2·(φ/2) = φ; its perpendicular part is far from zero here.
        expect(e.conjugatedTurn).toBeCloseTo(phi, 9);
      }),
      PROPERTY_RUNS,
    );
  });
});
