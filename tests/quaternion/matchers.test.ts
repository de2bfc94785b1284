/** The test matchers themselves must be able to fail, with messages a person can read. */
import { describe, expect, it } from 'vitest';
import { neg, quat, vec3 } from '../../src/quaternion';

const q = quat(0.5, -0.5, 0.5, 0.5);

describe('toEqualQuat (sign-exact)', () => {
  it('accepts a quaternion within the tolerance', () => {
    expect(quat(1, 2, 3, 4)).toEqualQuat(quat(1, 2, 3, 4 + 1e-10));
    expect(quat(1, 2, 3, 4)).toEqualQuat(quat(1.05, 2, 3, 4), 0.1);
  });

  it('rejects a wrong value, and says what differs', () => {
    expect(() => expect(quat(1, 0, 0, 0)).toEqualQuat(quat(1, 0, 1e-6, 0))).toThrow(
      /expected quaternion \(w: 1, x: 0, y: 0, z: 0\)\nto equal \(sign included\) \(w: 1, x: 0, y: 0\.000001, z: 0\)\nwithin 1e-9; the largest component difference is 0\.000001/,
    );
  });

  it('rejects −q: the sign matters', () => {
    expect(() => expect(q).toEqualQuat(neg(q))).toThrow();
  });

  it('rejects just outside the tolerance', () => {
    expect(() => expect(quat(1, 0, 0, 0)).toEqualQuat(quat(1.25, 0, 0, 0), 0.125)).toThrow();
  });

  it('never accepts NaN', () => {
    const nan = quat(Number.NaN, 0, 0, 0);
    expect(() => expect(nan).toEqualQuat(nan, 1)).toThrow(/difference is NaN/);
  });

  it('works with .not, and says so when it fails', () => {
    expect(q).not.toEqualQuat(neg(q));
    expect(() => expect(q).not.toEqualQuat(q)).toThrow(/not to equal/);
  });

  it('rejects things that are not quaternions, and bad tolerances', () => {
    expect(() => expect(vec3(1, 2, 3)).toEqualQuat(q)).toThrow(/expected a quaternion/);
    expect(() => expect(q).toEqualQuat(q, -1)).toThrow(/tolerance must be a finite number/);
  });
});

describe('toBeQuatCloseTo (ignores the sign)', () => {
  it('accepts q and −q alike', () => {
    expect(q).toBeQuatCloseTo(q);
    expect(neg(q)).toBeQuatCloseTo(q);
  });

  it('rejects a different rotation, and reports both distances', () => {
    expect(() => expect(q).toBeQuatCloseTo(quat(0.5, 0.5, 0.5, 0.5))).toThrow(
      /to be the same rotation as ±\(w: 0\.5, x: 0\.5, y: 0\.5, z: 0\.5\)\nwithin 1e-9; the largest component difference is 1 from \+expected and 1 from −expected/,
    );
  });

  it('rejects a mix that agrees with +expected in w and with −expected in x', () => {
    expect(() => expect(quat(1, 1, 0, 0)).toBeQuatCloseTo(quat(1, -1, 0, 0))).toThrow();
  });
});

describe('toBeVec3CloseTo', () => {
  it('accepts a vector within the tolerance and rejects one outside it', () => {
    expect(vec3(1, 2, 3)).toBeVec3CloseTo(vec3(1, 2, 3 - 1e-12));
    expect(() => expect(vec3(1, 2, 3)).toBeVec3CloseTo(vec3(1, 2.5, 3), 0.1)).toThrow(
      /expected vector \(x: 1, y: 2, z: 3\)\nto be close to \(x: 1, y: 2\.5, z: 3\)\nwithin 0\.1; the largest component difference is 0\.5/,
    );
  });

  it('rejects things that are not vectors', () => {
    expect(() => expect({ x: 1, y: 2 }).toBeVec3CloseTo(vec3(1, 2, 0))).toThrow(
      /expected a vector/,
    );
  });
});
