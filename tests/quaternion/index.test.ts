import { describe, expect, it } from 'vitest';
import * as core from '../../src/quaternion';

/** Every module of the core but the index itself, by file name. */
const MODULES = Object.entries(
  import.meta.glob<Record<string, unknown>>(['../../src/quaternion/*.ts', '!**/index.ts'], {
    eager: true,
  }),
).map(([path, module]) => [path.replace(/^.*\//, ''), module] as const);

describe('src/quaternion/index.ts', () => {
  it('finds the core’s modules (so the checks below are not vacuous)', () => {
    const files = MODULES.map(([file]) => file);
    for (const file of ['quat.ts', 'vec3.ts', 'polar.ts', 'rotation.ts', 'matrices.ts'])
      expect(files).toContain(file);
  });

  it.each(MODULES)('re-exports everything %s exports, as the same value', (_file, module) => {
    const reExported = new Map(Object.entries(core));
    const names = Object.keys(module);
    expect(names.length).toBeGreaterThan(0);
    for (const name of names) expect(reExported.get(name), name).toBe(module[name]);
  });

  it('exports nothing that no module defines, and nothing undefined', () => {
    for (const [name, value] of Object.entries(core)) {
      expect(value, name).toBeDefined();
      const owners = MODULES.filter(([, module]) => module[name] === value);
      expect(
        owners.map(([file]) => file),
        name,
      ).toHaveLength(1);
    }
  });
});

// A few known values computed through the index, so that a re-export bound to the wrong
// function (or an index that shadows one module's export with another's) is caught.
describe('the core, used through its index', () => {
  const { quat, vec3, mul } = core;
  const i = quat(0, 1, 0, 0);
  const j = quat(0, 0, 1, 0);
  const k = quat(0, 0, 0, 1);

  it('multiplies as Hamilton did: ij = k, ji = −k, i² = −1', () => {
    expect(mul(i, j)).toEqualQuat(k);
    expect(mul(j, i)).toEqualQuat(core.neg(k));
    expect(mul(i, i)).toEqualQuat(quat(-1, 0, 0, 0));
  });

  it('has |1 + 2i + 3j + 4k| = √30 and q q⁻¹ = 1', () => {
    const q = quat(1, 2, 3, 4);
    expect(core.norm(q)).toBeCloseTo(Math.sqrt(30), 12);
    expect(core.conj(q)).toEqualQuat(quat(1, -2, -3, -4));
    expect(mul(q, core.inv(q))).toEqualQuat(core.IDENTITY);
  });

  it('writes cos 90° + k sin 90° as k, and a quarter turn about z takes x to y', () => {
    expect(core.fromPolar(core.Z_AXIS, Math.PI / 2)).toEqualQuat(k);
    const quarter = core.fromAxisAngle(vec3(0, 0, 2), Math.PI / 2);
    expect(core.rotate(quarter, core.X_AXIS)).toBeVec3CloseTo(core.Y_AXIS);
    expect(core.applyMatrix3(core.toMatrix3(quarter), core.X_AXIS)).toBeVec3CloseTo(core.Y_AXIS);
    const polar = core.toPolar(k);
    expect(polar.axis).toBeVec3CloseTo(core.Z_AXIS);
    expect(polar.phi).toBeCloseTo(Math.PI / 2, 12);
  });

  it('converts and wraps angles: 180° = π, 3π/2 wraps to −π/2', () => {
    expect(core.degToRad(180)).toBeCloseTo(Math.PI, 15);
    expect(core.radToDeg(Math.PI / 2)).toBeCloseTo(90, 12);
    expect(core.wrapAngle((3 * Math.PI) / 2)).toBeCloseTo(-Math.PI / 2, 12);
  });

  it('does vector algebra: x × y = z, and (3, 4, 5) lies 5 from the z axis', () => {
    expect(core.cross(core.X_AXIS, core.Y_AXIS)).toBeVec3CloseTo(core.Z_AXIS);
    expect(core.dot(vec3(1, 2, 3), vec3(4, -5, 6))).toBe(12);
    expect(core.distanceToAxis(vec3(3, 4, 5), core.Z_AXIS)).toBeCloseTo(5, 12);
    expect(core.normalizeVec3(vec3(0, 3, 4))).toBeVec3CloseTo(vec3(0, 0.6, 0.8));
  });

  it('multiplies complex numbers: i·i = −1, |3 + 4i| = 5, arg i = π/2', () => {
    const iz = core.complex(0, 1);
    expect(core.mulComplex(iz, iz)).toEqual(core.complex(-1, 0));
    expect(core.absComplex(core.complex(3, 4))).toBe(5);
    expect(core.argComplex(iz)).toBeCloseTo(Math.PI / 2, 15);
  });

  it('gives the product as a product of 4×4 matrices, and splits q into its two planes', () => {
    const a = quat(1, 2, 3, 4);
    const b = quat(-2, 0.5, 1, -1);
    const product = core.mulMatrix4(core.toReal4(a), core.toReal4(b));
    expect(core.quatFromReal4(product)).toEqualQuat(mul(a, b));
    const planes = core.splitTwoPlusTwo(a);
    expect(planes).toEqual({ wz: core.complex(1, 4), xy: core.complex(2, 3) });
    expect(core.joinTwoPlusTwo(planes)).toEqualQuat(a);
  });
});
