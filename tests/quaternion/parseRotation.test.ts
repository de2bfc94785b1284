import fc from 'fast-check';
import * as glMatrix from 'gl-matrix';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  fromAxisAngle,
  fromEuler,
  INPUT_KINDS,
  ORTHONORMAL_MATRIX,
  type ParsedRotation,
  parseRotation,
  type Quat,
  quat,
  REFUSAL_CODES,
  type RefusalReason,
  rotate,
  rotationForms,
  vec3,
} from '../../src/quaternion';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

glMatrix.glMatrix.setMatrixArrayType(Array);

/** Components spread over [−1, 1] (fc.double would draw mostly tiny ones). */
const spread = fc.integer({ min: -1_000_000, max: 1_000_000 }).map((n) => n / 1_000_000);
const spreadUnitQuat = fc
  .tuple(spread, spread, spread, spread)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) >= 1e-3)
  .map(([w, x, y, z]) => {
    const n = Math.hypot(w, x, y, z);
    return quat(w / n, x / n, y / n, z / n);
  });
/** Four numbers as a program would print them, some in scientific notation. */
const printed = fc.tuple(
  fc.integer({ min: -99_999, max: 99_999 }),
  fc.integer({ min: -99_999, max: 99_999 }),
  fc.integer({ min: -99_999, max: 99_999 }),
  fc.integer({ min: -99_999, max: 99_999 }),
  fc.integer({ min: -6, max: 2 }),
);

function rotationOf(result: ParsedRotation): Quat {
  if (!result.ok) throw new Error(`Refused: ${JSON.stringify(result.reason)}`);
  return result.rotation;
}

function reasonOf(result: ParsedRotation): RefusalReason {
  if (result.ok) throw new Error(`Accepted as ${result.input.kind}, expected a refusal.`);
  return result.reason;
}

const list = (values: readonly number[]) => values.map(String).join(', ');

describe('every form the converter shows, pasted back, is the same rotation', () => {
  it(
    'the quaternion in both orders, ±q, labelled and as each library constructs it',
    () => {
      fc.assert(
        fc.property(spreadUnitQuat, (q) => {
          const forms = rotationForms(q);
          const { wxyz, xyzw, negatedWxyz, negatedXyzw } = forms.components;
          const texts = [
            `new THREE.Quaternion(${list(xyzw)})`,
            `new Quaternion(${xyzw.map((v) => `${v}f`).join(', ')});`,
            `Eigen::Quaterniond q(${list(negatedWxyz)});`,
            `quat.fromValues(${list(negatedXyzw)})`,
            `Rotation.from_quat([${list(xyzw)}])`,
            `Rotation.from_quat([${list(wxyz)}], scalar_first=True)`,
            `w: ${wxyz[0]}, x: ${wxyz[1]}, y: ${wxyz[2]}, z: ${wxyz[3]}`,
            `{"x": ${xyzw[0]}, "y": ${xyzw[1]}, "z": ${xyzw[2]}, "w": ${xyzw[3]}}`,
          ];
          for (const text of texts)
            expect(rotationOf(parseRotation(text))).toBeQuatCloseTo(q, 1e-9);
          for (const [values, order] of [
            [wxyz, 'wxyz'],
            [negatedXyzw, 'xyzw'],
          ] as const) {
            const read = parseRotation(`[${list(values)}]`);
            if (!read.ok || read.input.kind !== 'quaternion') throw new Error('not a quaternion');
            expect(read.input.readings[order]).toBeQuatCloseTo(q, 1e-9);
          }
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'axis-angle in degrees, the rotation vector in radians, the matrix flat and nested',
    () => {
      fc.assert(
        fc.property(spreadUnitQuat, (q) => {
          const { axisAngle, matrix } = rotationForms(q);
          const { axis, angle, degrees } = axisAngle;
          const texts = [
            `axis ${axis.x} ${axis.y} ${axis.z} angle ${degrees}`,
            `(${axis.x}, ${axis.y}, ${axis.z}), ${degrees}°`,
            `axis (${axis.x}, ${axis.y}, ${axis.z}) angle ${angle} rad`,
            `rotvec ${axis.x * angle} ${axis.y * angle} ${axis.z * angle}`,
            `[${matrix.map((row) => `[${list(row)}]`).join(', ')}]`,
            matrix.map((row) => row.join(' ')).join('\n'),
          ];
          for (const text of texts)
            expect(rotationOf(parseRotation(text))).toBeQuatCloseTo(q, 1e-9);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'the Euler angles in all 24 conventions, in degrees',
    () => {
      fc.assert(
        fc.property(spreadUnitQuat, (q) => {
          const { euler } = rotationForms(q);
          expect(euler).toHaveLength(24);
          for (const form of euler) {
            const text = `euler ${form.order} ${form.frame} ${form.degrees.join(' ')}`;
            expect(rotationOf(parseRotation(text))).toBeQuatCloseTo(q, 1e-9);
          }
        }),
        { numRuns: 200 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'numbers in scientific notation, with f suffixes and typographic minus signs',
    () => {
      fc.assert(
        fc.property(printed, ([a, b, c, d, exponent]) => {
          // What JavaScript itself reads from the same literal, without the suffix.
          const values = [a, b, c, d].map((n) => Number(`${n}e${exponent}`));
          fc.pre(values.some((v) => v !== 0));
          const text = [a, b, c, d].map((n) => `${n}e${exponent}f`.replace('-', '−')).join(' ');
          const read = parseRotation(`[${text}]`);
          if (!read.ok || read.input.kind !== 'quaternion') throw new Error(text);
          expect(read.input.values).toEqual(values);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('a constructor call fixes the component order and names the library', () => {
  const q = quat(0.927, 0.1, 0.2, 0.3);
  it.each([
    ['new THREE.Quaternion(0.1, 0.2, 0.3, 0.927)', 'three', 'xyzw'],
    ['const q = new Quaternion(0.1, 0.2, 0.3, 0.927);', 'threeOrUnity', 'xyzw'],
    ['var q = new Quaternion(0.1f, 0.2f, 0.3f, 0.927f);', 'unity', 'xyzw'],
    ['Eigen::Quaterniond q(0.927, 0.1, 0.2, 0.3);', 'eigen', 'wxyz'],
    ['Quaternionf(0.927f, 0.1f, 0.2f, 0.3f)', 'eigen', 'wxyz'],
    ['quat.fromValues(0.1, 0.2, 0.3, 0.927)', 'glMatrix', 'xyzw'],
    ['r = R.from_quat([0.1, 0.2, 0.3, 0.927])', 'scipy', 'xyzw'],
    ['R.from_quat(np.array([0.1, 0.2, 0.3, 0.927]))', 'scipy', 'xyzw'],
    ['Rotation.from_quat([0.927, 0.1, 0.2, 0.3], scalar_first=True)', 'scipyScalarFirst', 'wxyz'],
  ])('%s is read as %s, %s', (text, library, order) => {
    const read = parseRotation(text);
    if (!read.ok || read.input.kind !== 'quaternion') throw new Error('not a quaternion');
    expect(read.input.basis).toEqual({ code: 'library', library });
    expect(read.input.order).toBe(order);
    expect(read.rotation).toEqualQuat(quat(0.927, 0.1, 0.2, 0.3), 1e-3);
    expect(read.rotation.w).toBeCloseTo(q.w / read.input.norm, 15);
  });

  it(
    "three.js's Quaternion(x, y, z, w) gives the same rotation and turns vectors alike",
    () => {
      fc.assert(
        fc.property(spreadUnitQuat, spread, spread, spread, (q, vx, vy, vz) => {
          const [x, y, z, w] = [q.x, q.y, q.z, q.w].map((c) => c * 3);
          const theirs = new Quaternion(x, y, z, w).normalize();
          const ours = rotationOf(parseRotation(`new THREE.Quaternion(${x}, ${y}, ${z}, ${w})`));
          expect(ours).toEqualQuat(quat(theirs.w, theirs.x, theirs.y, theirs.z), 1e-12);
          const turned = new Vector3(vx, vy, vz).applyQuaternion(theirs);
          expect(rotate(ours, vec3(vx, vy, vz))).toBeVec3CloseTo(turned, 1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    "gl-matrix's quat.fromValues(x, y, z, w) gives the same rotation and turns vectors alike",
    () => {
      fc.assert(
        fc.property(spreadUnitQuat, spread, spread, spread, (q, vx, vy, vz) => {
          const values = [q.x, q.y, q.z, q.w].map((c) => c * 0.5) as [
            number,
            number,
            number,
            number,
          ];
          const theirs = glMatrix.quat.normalize(
            glMatrix.quat.create(),
            glMatrix.quat.fromValues(...values),
          );
          const ours = rotationOf(parseRotation(`quat.fromValues(${values.join(', ')})`));
          const [tx = 0, ty = 0, tz = 0, tw = 0] = theirs;
          expect(ours).toEqualQuat(quat(tw, tx, ty, tz), 1e-12);
          const turned = glMatrix.vec3.transformQuat(glMatrix.vec3.create(), [vx, vy, vz], theirs);
          expect(rotate(ours, vec3(vx, vy, vz))).toBeVec3CloseTo(
            vec3(turned[0] ?? 0, turned[1] ?? 0, turned[2] ?? 0),
            1e-12,
          );
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('bare numbers: both readings, and which one is used', () => {
  it('returns both readings and uses w-first when the numbers cannot tell', () => {
    const read = parseRotation('0.1, 0.2, 0.3, 0.927');
    if (!read.ok || read.input.kind !== 'quaternion') throw new Error('not a quaternion');
    expect(read.input.basis).toEqual({ code: 'ambiguous' });
    expect(read.input.order).toBe('wxyz');
    const n = read.input.norm;
    expect(read.input.readings.wxyz).toEqualQuat(quat(0.1 / n, 0.2 / n, 0.3 / n, 0.927 / n), 1e-15);
    expect(read.input.readings.xyzw).toEqualQuat(quat(0.927 / n, 0.1 / n, 0.2 / n, 0.3 / n), 1e-15);
    expect(read.rotation).toEqual(read.input.readings.wxyz);
  });

  it('guesses the identity when one end is the only non-zero number', () => {
    for (const [text, order] of [
      ['0 0 0 1', 'xyzw'],
      ['[1, 0, 0, 0]', 'wxyz'],
      ['(0, 0, 0, -2)', 'xyzw'],
    ] as const) {
      const read = parseRotation(text);
      if (!read.ok || read.input.kind !== 'quaternion') throw new Error(text);
      expect(read.input.basis).toEqual({ code: 'identity' });
      expect(read.input.order).toBe(order);
      expect(read.rotation).toBeQuatCloseTo(quat(1, 0, 0, 0), 0);
    }
  });

  it('a half turn about y, 0 0 1 0, is ambiguous: neither reading is the identity', () => {
    const read = parseRotation('0 0 1 0');
    expect(read.ok && read.input.kind === 'quaternion' && read.input.basis.code).toBe('ambiguous');
  });

  it('reads commas without spaces as separators: 0,0,0.6,0.8 is four numbers', () => {
    const read = parseRotation('0,0,0.6,0.8');
    expect(read.ok && read.input.kind === 'quaternion' && read.input.values).toEqual([
      0, 0, 0.6, 0.8,
    ]);
    expect(parseRotation('[[1,0,0],[0,1,0],[0,0,1]]').ok).toBe(true);
  });

  it('labelled components fix the order, in any order of the labels', () => {
    const read = parseRotation('x=0.1 y=0.2 z=0.3 w=0.927');
    expect(read.ok && read.input.kind === 'quaternion' && read.input.basis.code).toBe('labelled');
    expect(rotationOf(read).w).toBeGreaterThan(0.9);
  });

  it('normalises a non-unit quaternion and reports the norm it had', () => {
    const read = parseRotation('2 0 0 0');
    expect(read.ok && read.input.kind === 'quaternion' && read.input.norm).toBe(2);
    expect(rotationOf(read)).toEqualQuat(quat(1, 0, 0, 0), 0);
  });
});

describe('axis-angle, rotation vector, matrix and Euler angles as a person types them', () => {
  const quarterZ = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
  it.each([
    'axis 0 0 1 angle 90',
    '(0,0,1), 90°',
    'angle 90 axis 0 0 2',
    '0 0 1 1.5707963267948966 rad',
    'rotvec 0 0 1.5707963267948966',
    'rotation vector (0, 0, 90°)',
    'R.from_rotvec([0, 0, 1.5707963267948966])',
    '[[0, -1, 0], [1, 0, 0], [0, 0, 1]]',
    'np.array([[0., -1., 0.], [1., 0., 0.], [0., 0., 1.]])',
    'euler XYZ 0 0 90',
    'zyx 90 0 0',
    'ZXZ extrinsic 30 0 60',
  ])('%s is the quarter turn about z', (text) => {
    expect(rotationOf(parseRotation(text))).toBeQuatCloseTo(quarterZ, 1e-15);
  });

  it('reads Euler orders intrinsic unless the text says extrinsic', () => {
    const intrinsic = fromEuler({ order: 'ZYX', frame: 'intrinsic', angles: [0.5, 0.3, 0.1] });
    const extrinsic = fromEuler({ order: 'ZYX', frame: 'extrinsic', angles: [0.5, 0.3, 0.1] });
    expect(rotationOf(parseRotation('ZYX 0.5 0.3 0.1 rad'))).toEqualQuat(intrinsic, 1e-15);
    expect(rotationOf(parseRotation('ZYX extrinsic 0.5 0.3 0.1 rad'))).toEqualQuat(
      extrinsic,
      1e-15,
    );
  });

  it('reads angles in radians when the options say so, unless the text names a unit', () => {
    const rad = { angleUnit: 'rad' } as const;
    expect(rotationOf(parseRotation('euler XYZ 0 0 1.5707963267948966', rad))).toBeQuatCloseTo(
      quarterZ,
      1e-15,
    );
    expect(rotationOf(parseRotation('axis 0 0 1 angle 90 deg', rad))).toBeQuatCloseTo(
      quarterZ,
      1e-15,
    );
  });

  it('accepts a rotation matrix rounded to 3 decimals, and reads its rotation', () => {
    const read = parseRotation('0.707 -0.707 0\n0.707 0.707 0\n0 0 1');
    expect(rotationOf(read)).toBeQuatCloseTo(fromAxisAngle(vec3(0, 0, 1), Math.PI / 4), 1e-3);
  });

  it('gives every Euler form at gimbal lock a flag, and the forms still rebuild the rotation', () => {
    const locked = fromEuler({ order: 'ZYX', frame: 'intrinsic', angles: [0.4, Math.PI / 2, 0.1] });
    const forms = rotationForms(locked);
    const zyx = forms.euler.find((f) => f.order === 'ZYX' && f.frame === 'intrinsic');
    expect(zyx?.lockedAngle).toBe(2);
    for (const form of forms.euler) {
      const text = `euler ${form.order} ${form.frame} ${form.degrees.join(' ')}`;
      expect(rotationOf(parseRotation(text))).toBeQuatCloseTo(locked, 1e-9);
    }
  });
});

describe('refusals: what is wrong, with the values to say it, never NaN', () => {
  it.each<[string, RefusalReason]>([
    ['', { code: 'empty' }],
    ['   \n', { code: 'empty' }],
    ['hello world', { code: 'notNumbers', fragment: 'hello' }],
    ['1 2 3 apples', { code: 'notNumbers', fragment: 'apples' }],
    ['new THREE.Quaternion(a, 0, 0, 1)', { code: 'notNumbers', fragment: 'a' }],
    ['NaN 0 0 1', { code: 'nonFinite', fragment: 'NaN' }],
    ['0 0 0 -Infinity', { code: 'nonFinite', fragment: '-Infinity' }],
    ['1e999 0 0 0', { code: 'nonFinite', fragment: '1e999' }],
    ['1e308 1e308 1e308 1e308', { code: 'nonFinite', fragment: 'norm' }],
    ['rotvec 1.5e308 1.5e308 1.5e308', { code: 'nonFinite', fragment: '1.5e308' }],
    ['1 2', { code: 'wrongCount', kind: null, count: 2, expected: [4, 9] }],
    ['1 2 3 4 5 6', { code: 'wrongCount', kind: null, count: 6, expected: [4, 9] }],
    [
      'new THREE.Quaternion(0, 0, 1)',
      { code: 'wrongCount', kind: 'quaternion', count: 3, expected: [4] },
    ],
    ['matrix 1 0 0 0 1 0', { code: 'wrongCount', kind: 'matrix', count: 6, expected: [9] }],
    ['euler XYZ 1 2', { code: 'wrongCount', kind: 'euler', count: 2, expected: [3] }],
    ['axis 0 0 1', { code: 'wrongCount', kind: 'axisAngle', count: 3, expected: [4] }],
    ['rotvec 1 2', { code: 'wrongCount', kind: 'rotationVector', count: 2, expected: [3] }],
    ['10 20 30', { code: 'bareTriple' }],
    ['quaternion 0 0 1', { code: 'wrongCount', kind: 'quaternion', count: 3, expected: [4] }],
    ['1,5 2,5', { code: 'ambiguousComma' }],
    ['axis 0 0 1 angle 90° 1 rad', { code: 'mixedUnits' }],
    ['0 0 0 0', { code: 'zeroQuaternion' }],
    ['Quaterniond(0, 0, 0, 0)', { code: 'zeroQuaternion' }],
    ['axis 0 0 0 angle 90', { code: 'zeroAxis' }],
    ['euler XXY 1 2 3', { code: 'unknownOrder', given: 'XXY', known: EULER_ORDERS }],
    ['euler 1 2 3', { code: 'unknownOrder', given: null, known: EULER_ORDERS }],
    ['1 0 0 0 1 0 0 0 -1', { code: 'reflection', determinant: -1 }],
  ])('%j is refused', (text, reason) => {
    expect(reasonOf(parseRotation(text))).toEqual(reason);
  });

  it('refuses a non-orthonormal matrix, saying by how much and against which tolerance', () => {
    const reason = reasonOf(parseRotation('1.01 0 0 0 1 0 0 0 1'));
    expect(reason).toEqual({
      code: 'notOrthonormal',
      error: expect.any(Number),
      tolerance: ORTHONORMAL_MATRIX,
    });
    // Column 0 has length² 1.01² = 1.0201.
    expect(reason.code === 'notOrthonormal' && reason.error).toBeCloseTo(0.0201, 12);
    const huge = reasonOf(parseRotation('1e200 0 0 0 1 0 0 0 1'));
    expect(huge.code === 'notOrthonormal' && Number.isFinite(huge.error)).toBe(true);
  });

  it(
    'any text at all gives a rotation of finite unit numbers or a refusal, never a throw',
    () => {
      const pieces = fc.constantFrom(
        ...['0', '1', '-2.5', '1e308', '1e-320', ',', ' ', '[', ']', '(', ')', 'axis', 'angle'],
        ...['°', 'rad', 'euler', 'XYZ', 'ZXZ', 'extrinsic', 'rotvec', 'w', 'x', 'matrix', 'f', '.'],
        ...['new Quaternion(', 'quat.fromValues(', 'scalar_first=True', 'NaN', '−', 'e5'],
      );
      fc.assert(
        fc.property(
          fc.array(pieces, { maxLength: 14 }),
          fc.string({ maxLength: 6 }),
          (parts, noise) => {
            const read = parseRotation(parts.join('') + noise);
            if (!read.ok) return;
            const { w, x, y, z } = read.rotation;
            expect([w, x, y, z].every(Number.isFinite)).toBe(true);
            expect(Math.hypot(w, x, y, z)).toBeCloseTo(1, 12);
          },
        ),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('the lists a UI builds its messages from', () => {
  it('REFUSAL_CODES lists exactly the codes that some text is refused with', () => {
    const seen = new Set(
      [
        '',
        'hello',
        'NaN 1 1 1',
        '1 2',
        '1 2 3',
        '1,5 2,5',
        '1° 1 rad 1',
        '0 0 0 0',
        'axis 0 0 0 angle 1',
      ]
        .concat(['euler 1 2 3', '2 0 0 0 1 0 0 0 1', '1 0 0 0 1 0 0 0 -1'])
        .map((text) => reasonOf(parseRotation(text)).code),
    );
    expect([...seen].sort()).toEqual([...REFUSAL_CODES].sort());
  });

  it('names every input kind once', () => {
    expect(new Set(INPUT_KINDS).size).toBe(5);
    const kinds = [
      '0 0 0 1',
      'axis 0 0 1 angle 1',
      'rotvec 0 0 1',
      '1 0 0 0 1 0 0 0 1',
      'XYZ 1 2 3',
    ];
    expect(kinds.map((text) => parseRotation(text)).map((r) => r.ok && r.input.kind)).toEqual(
      INPUT_KINDS,
    );
  });
});
