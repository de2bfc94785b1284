/**
 * The article's worked examples. The expected numbers come from the article and DESIGN.md
 * (§7 to 6 decimals, checked there numerically), never from running this code.
 */
import { describe, expect, it } from 'vitest';
import {
  absComplex,
  angleBetween,
  applyMatrix3,
  argComplex,
  axisAngleMatrix,
  degToRad,
  fromAxisAngle,
  fromPolar,
  fromVector,
  inv,
  length,
  type Matrix3,
  mul,
  neg,
  normalizeVec3,
  perpendicularPart,
  quat,
  rotate,
  specialFrame,
  splitTwoPlusTwo,
  toAxisAngle,
  toMatrix3,
  type Vec3,
  vec3,
  vectorPart,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
} from '../../src/quaternion';

const ONE = quat(1, 0, 0, 0);
const I = quat(0, 1, 0, 0);
const J = quat(0, 0, 1, 0);
const K = quat(0, 0, 0, 1);

/** "To 6 decimals": every component within half a unit of the sixth place. */
const SIX_DECIMALS = 5e-7;
/** The article prints two or three digits; those are good to half a unit of the second place. */
const TWO_DECIMALS = 5e-3;

describe('§4: Hamilton’s multiplication table', () => {
  it('ij = −ji = k, jk = −kj = i and ki = −ik = j (4.1)', () => {
    expect(mul(I, J)).toEqualQuat(K, 0);
    expect(mul(J, I)).toEqualQuat(neg(K), 0);
    expect(mul(J, K)).toEqualQuat(I, 0);
    expect(mul(K, J)).toEqualQuat(neg(I), 0);
    expect(mul(K, I)).toEqualQuat(J, 0);
    expect(mul(I, K)).toEqualQuat(neg(J), 0);
  });

  it('i² = j² = k² = −1 (4.1.1), and so ijk = −1 (4.1.4)', () => {
    for (const unit of [I, J, K]) expect(mul(unit, unit)).toEqualQuat(neg(ONE), 0);
    expect(mul(mul(I, J), K)).toEqualQuat(neg(ONE), 0);
  });
});

describe('§4.1: the rotated basis i′, j′, k′ (4.1.7–4.1.10)', () => {
  const iPrime = vec3(0.549697, -0.0336984, 0.834673);
  const jPrime = vec3(0.593344, 0.719079, -0.361731);
  const kPrime = vec3(-0.588012, 0.694097, 0.415274);
  /** The matrix whose columns are i′, j′ and k′ (Matrix3 is stored by rows). */
  const basis: Matrix3 = [
    [iPrime.x, jPrime.x, kPrime.x],
    [iPrime.y, jPrime.y, kPrime.y],
    [iPrime.z, jPrime.z, kPrime.z],
  ];

  it('i′j′ = k′ to 1e−5 (4.1.10), and likewise j′k′ = i′ and k′i′ = j′', () => {
    expect(mul(fromVector(iPrime), fromVector(jPrime))).toEqualQuat(fromVector(kPrime), 1e-5);
    expect(mul(fromVector(jPrime), fromVector(kPrime))).toEqualQuat(fromVector(iPrime), 1e-5);
    expect(mul(fromVector(kPrime), fromVector(iPrime))).toEqualQuat(fromVector(jPrime), 1e-5);
  });

  it('i′, j′ and k′ are orthonormal and right-handed: their matrix has det +1', () => {
    const columns = [iPrime, jPrime, kPrime];
    for (const [a, u] of columns.entries()) {
      for (const [b, v] of columns.entries()) {
        const gram = u.x * v.x + u.y * v.y + u.z * v.z;
        expect(Math.abs(gram - (a === b ? 1 : 0))).toBeLessThanOrEqual(1e-4);
      }
    }
    const [r0, r1, r2] = basis;
    const det =
      r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) -
      r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) +
      r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
    expect(Math.abs(det - 1)).toBeLessThanOrEqual(1e-4);
  });

  it('they are the images of i, j, k under one rotation of about 70° about (−0.562, −0.757, −0.334)', () => {
    const [r0, r1, r2] = basis;
    // For a rotation matrix, the antisymmetric part is sin α [n]× and the trace is 1 + 2 cos α.
    const twiceSinAxis = vec3(r2[1] - r1[2], r0[2] - r2[0], r1[0] - r0[1]);
    const cosAlpha = (r0[0] + r1[1] + r2[2] - 1) / 2;
    const alpha = Math.atan2(length(twiceSinAxis) / 2, cosAlpha);
    const axis = normalizeVec3(twiceSinAxis);
    expect(Math.abs(alpha - degToRad(70))).toBeLessThanOrEqual(degToRad(1));
    expect(axis).toBeVec3CloseTo(vec3(-0.562, -0.757, -0.334), 0.01);
    const rotation = fromAxisAngle(axis, alpha);
    expect(rotate(rotation, X_AXIS)).toBeVec3CloseTo(iPrime, 1e-4);
    expect(rotate(rotation, Y_AXIS)).toBeVec3CloseTo(jPrime, 1e-4);
    expect(rotate(rotation, Z_AXIS)).toBeVec3CloseTo(kPrime, 1e-4);
  });

  it('the design’s rounded rotation, 70° about (−0.562, −0.757, −0.334), gives the same basis to 1e−3', () => {
    const m = toMatrix3(fromAxisAngle(vec3(-0.562, -0.757, -0.334), degToRad(70)));
    expect(applyMatrix3(m, X_AXIS)).toBeVec3CloseTo(iPrime, 1e-3);
    expect(applyMatrix3(m, Y_AXIS)).toBeVec3CloseTo(jPrime, 1e-3);
    expect(applyMatrix3(m, Z_AXIS)).toBeVec3CloseTo(kPrime, 1e-3);
  });
});

describe('§5: the inverse of a product', () => {
  it('(uv)⁻¹ = v⁻¹u⁻¹ (5.9), here for u = 1 + 2i and v = 3j − k', () => {
    const u = quat(1, 2, 0, 0);
    const v = quat(0, 0, 3, -1);
    expect(inv(mul(u, v))).toEqualQuat(mul(inv(v), inv(u)), 1e-15);
  });
});

describe('§6: products in the special frame of q', () => {
  const q = fromPolar(vec3(1, -2, 2), 0.6);
  const p = fromPolar(vec3(3, 1, -1), 1.1);
  const { q: qf, p: pf } = specialFrame(q, p);
  const phi = 0.6;
  const p03 = splitTwoPlusTwo(pf).wz;
  const r = absComplex(p03);
  const theta03 = argComplex(p03);
  const p2 = pf.y;

  it('q becomes e^{kφ} (6.16) and p becomes |p₀₃| e^{kθ₀₃} + j p₂ (6.17)', () => {
    expect(qf).toEqualQuat(quat(Math.cos(phi), 0, 0, Math.sin(phi)), 1e-15);
    expect(pf).toEqualQuat(quat(r * Math.cos(theta03), 0, p2, r * Math.sin(theta03)), 1e-15);
  });

  it('qp = |p₀₃| e^{k(φ+θ₀₃)} + j p₂ e^{−kφ} (6.18)', () => {
    const expected = quat(
      r * Math.cos(phi + theta03),
      -p2 * Math.sin(phi),
      p2 * Math.cos(phi),
      r * Math.sin(phi + theta03),
    );
    expect(mul(qf, pf)).toEqualQuat(expected, 1e-15);
  });

  it('q⁻¹p = |p₀₃| e^{k(θ₀₃−φ)} + j p₂ e^{kφ}: the inverse turns both planes back', () => {
    const expected = quat(
      r * Math.cos(theta03 - phi),
      p2 * Math.sin(phi),
      p2 * Math.cos(phi),
      r * Math.sin(theta03 - phi),
    );
    expect(mul(inv(qf), pf)).toEqualQuat(expected, 1e-15);
  });

  it('q r q⁻¹ = |p₀₃| e^{kθ₀₃} + j p₂ e^{−2kφ} (6.28): the (w, z) part comes back, j p₂ turns by 2φ', () => {
    const expected = quat(pf.w, -p2 * Math.sin(2 * phi), p2 * Math.cos(2 * phi), pf.z);
    expect(mul(mul(qf, pf), inv(qf))).toEqualQuat(expected, 1e-15);
  });
});

describe('§7: the worked example', () => {
  const pVector = normalizeVec3(vec3(1, 2, 3));
  const p = fromVector(pVector);
  const n = normalizeVec3(vec3(-1, 1, 1));
  const q = fromPolar(vec3(-1, 1, 1), degToRad(70));

  it('p = (1, 2, 3)/√14 is the pure quaternion 0.27i + 0.53j + 0.80k', () => {
    expect(p).toEqualQuat(quat(0, 0.27, 0.53, 0.8), TWO_DECIMALS);
  });

  it('q = cos 70° + n sin 70° is 0.34 − 0.54i + 0.54j + 0.54k, and q⁻¹ = 0.34 + 0.54i − 0.54j − 0.54k', () => {
    expect(q).toEqualQuat(quat(0.34, -0.54, 0.54, 0.54), TWO_DECIMALS);
    expect(inv(q)).toEqualQuat(quat(0.34, 0.54, -0.54, -0.54), TWO_DECIMALS);
  });

  it('pq = −0.579991 − 0.053589i − 0.397173j + 0.709219k, which the article rounds to −0.58 − 0.05i − 0.4j + 0.71k', () => {
    const pq = mul(p, q);
    expect(pq).toEqualQuat(quat(-0.579991, -0.053589, -0.397173, 0.709219), SIX_DECIMALS);
    expect(pq).toEqualQuat(quat(-0.58, -0.05, -0.4, 0.71), TWO_DECIMALS);
  });

  it('q⁻¹(pq) = −0.933245i − 0.176878j + 0.312678k, a pure quaternion (the article: −0.93i − 0.179j + 0.312k)', () => {
    const result = mul(inv(q), mul(p, q));
    expect(result).toEqualQuat(quat(0, -0.933245, -0.176878, 0.312678), SIX_DECIMALS);
    expect(result).toEqualQuat(quat(0, -0.93, -0.179, 0.312), TWO_DECIMALS);
    expect(Math.abs(result.w)).toBeLessThanOrEqual(1e-15);
  });

  it('q p q⁻¹ = −0.734877i + 0.616596j − 0.282428k turns the other way from q⁻¹ p q', () => {
    const forward = mul(mul(q, p), inv(q));
    expect(forward).toEqualQuat(quat(0, -0.734877, 0.616596, -0.282428), SIX_DECIMALS);
    const backward = mul(mul(inv(q), p), q);
    expect(vectorPart(forward)).toBeVec3CloseTo(
      applyMatrix3(axisAngleMatrix(n, degToRad(140)), pVector),
      1e-15,
    );
    expect(vectorPart(backward)).toBeVec3CloseTo(
      applyMatrix3(axisAngleMatrix(n, degToRad(-140)), pVector),
      1e-15,
    );
  });

  it('the rotation made by φ = 70° is 140°, not 70°', () => {
    const { axis, angle } = toAxisAngle(q);
    expect(angle).toBeCloseTo(degToRad(140), 14);
    expect(axis).toBeVec3CloseTo(n, 1e-15);
  });

  it('a true 70° rotation uses φ = 35°', () => {
    const seventy = fromAxisAngle(n, degToRad(70));
    expect(seventy).toEqualQuat(fromPolar(n, degToRad(35)), 1e-16);
    const turned = rotate(seventy, pVector);
    const swept = angleBetween(perpendicularPart(pVector, n), perpendicularPart(turned, n));
    expect(swept).toBeCloseTo(degToRad(70), 14);
  });

  it('the rotated point stays on the unit sphere, at the same angle from the axis (on its cone)', () => {
    const image: Vec3 = vectorPart(mul(mul(q, p), inv(q)));
    expect(length(image)).toBeCloseTo(1, 15);
    expect(angleBetween(image, n)).toBeCloseTo(angleBetween(pVector, n), 14);
  });
});
