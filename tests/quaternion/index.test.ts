import { describe, expect, it } from 'vitest';
import * as core from '../../src/quaternion';

/**
 * Every runtime export of the core, each tested in the file named after its module. A new
 * export makes this test fail until it is added here, as a reminder to test it too.
 */
const TESTED_EXPORTS = [
  'IDENTITY',
  'WORLD_FRAME',
  'X_AXIS',
  'Y_AXIS',
  'ZERO3',
  'Z_AXIS',
  'absComplex',
  'add',
  'addComplex',
  'angleBetween',
  'anyPerpendicular',
  'applyMatrix3',
  'argComplex',
  'axisAngleMatrix',
  'axisFromSpherical',
  'complex',
  'conj',
  'conjComplex',
  'conjugationTraceInto',
  'cross',
  'degToRad',
  'derive',
  'distanceToAxis',
  'dot',
  'dotQuat',
  'extendRange',
  'fromAxisAngle',
  'fromPolar',
  'fromPolarComplex',
  'fromScalarVector',
  'fromVector',
  'greatArcInto',
  'inv',
  'joinTwoPlusTwo',
  'leftActionTraceInto',
  'length',
  'mul',
  'mulComplex',
  'mulComplexMatrix2',
  'mulMatrix4',
  'neg',
  'negComplex',
  'norm',
  'normSquared',
  'normalize',
  'normalizeVec3',
  'perpendicularPart',
  'quat',
  'quatCloseTo',
  'quatFromReal4',
  'radToDeg',
  'rightActionTraceInto',
  'rotate',
  'sameRotation',
  'scale',
  'scaleQuat',
  'specialFrame',
  'sphericalFromAxis',
  'splitTwoPlusTwo',
  'startRange',
  'sub',
  'toAxisAngle',
  'toComplex2',
  'toMatrix3',
  'toPolar',
  'toReal4',
  'turnQuat',
  'vec3',
  'vec3CloseTo',
  'vectorPart',
  'wrapAngle',
];

describe('src/quaternion/index.ts', () => {
  it('exports exactly the tested functions and constants', () => {
    expect(Object.keys(core).sort()).toEqual([...TESTED_EXPORTS].sort());
  });

  it('exports nothing undefined', () => {
    for (const [name, value] of Object.entries(core)) expect(value, name).toBeDefined();
  });
});
