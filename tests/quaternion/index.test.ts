import { describe, expect, it } from 'vitest';
import * as core from '../../src/quaternion';
import * as actionsModule from '../../src/quaternion/actions';
import * as anglesModule from '../../src/quaternion/angles';
import * as arcsModule from '../../src/quaternion/arcs';
import * as complexModule from '../../src/quaternion/complex';
import * as deriveModule from '../../src/quaternion/derive';
import * as framesModule from '../../src/quaternion/frames';
import * as inFrameModule from '../../src/quaternion/inFrame';
import * as matricesModule from '../../src/quaternion/matrices';
import * as planesModule from '../../src/quaternion/planes';
import * as polarModule from '../../src/quaternion/polar';
import * as quatModule from '../../src/quaternion/quat';
import * as rotationModule from '../../src/quaternion/rotation';
import * as tolerancesModule from '../../src/quaternion/tolerances';
import * as tracesModule from '../../src/quaternion/traces';
import * as vec3Module from '../../src/quaternion/vec3';

/**
 * The runtime exports of each module, each tested in tests/quaternion/<module>.test.ts.
 * A module that gains an export fails here until the export is listed, and tested, too.
 */
const TESTED_MODULES: [string, Record<string, unknown>, string[]][] = [
  [
    'actions',
    actionsModule,
    ['leftActionTerms', 'leftDegeneracy', 'rightActionTerms', 'rightDegeneracy'],
  ],
  ['angles', anglesModule, ['degToRad', 'radToDeg', 'wrapAngle']],
  ['arcs', arcsModule, ['greatArcInto']],
  [
    'complex',
    complexModule,
    [
      'absComplex',
      'addComplex',
      'argComplex',
      'complex',
      'conjComplex',
      'fromPolarComplex',
      'mulComplex',
      'negComplex',
    ],
  ],
  ['derive', deriveModule, ['derive']],
  ['frames', framesModule, ['WORLD_FRAME', 'specialFrame', 'turnQuat']],
  ['inFrame', inFrameModule, ['inFrame']],
  [
    'matrices',
    matricesModule,
    ['mulComplexMatrix2', 'mulMatrix4', 'quatFromReal4', 'toComplex2', 'toReal4'],
  ],
  ['planes', planesModule, ['joinTwoPlusTwo', 'splitTwoPlusTwo']],
  [
    'polar',
    polarModule,
    [
      'axisFromSpherical',
      'fromAxisAngle',
      'fromPolar',
      'sphericalFromAxis',
      'toAxisAngle',
      'toPolar',
    ],
  ],
  [
    'quat',
    quatModule,
    [
      'IDENTITY',
      'conj',
      'dotQuat',
      'fromScalarVector',
      'fromVector',
      'inv',
      'mul',
      'neg',
      'norm',
      'normSquared',
      'normalize',
      'quat',
      'quatCloseTo',
      'sameRotation',
      'scaleQuat',
      'vectorPart',
    ],
  ],
  ['rotation', rotationModule, ['applyMatrix3', 'axisAngleMatrix', 'rotate', 'toMatrix3']],
  ['tolerances', tolerancesModule, ['ZERO_RADIUS']],
  [
    'traces',
    tracesModule,
    [
      'conjugationTraceInto',
      'extendRange',
      'leftActionTraceInto',
      'rightActionTraceInto',
      'startRange',
      'traceSampleCount',
    ],
  ],
  [
    'vec3',
    vec3Module,
    [
      'X_AXIS',
      'Y_AXIS',
      'ZERO3',
      'Z_AXIS',
      'add',
      'angleBetween',
      'anyPerpendicular',
      'cross',
      'distanceToAxis',
      'dot',
      'length',
      'normalizeVec3',
      'perpendicularPart',
      'scale',
      'sub',
      'vec3',
      'vec3CloseTo',
    ],
  ],
];

describe('src/quaternion/index.ts', () => {
  it.each(TESTED_MODULES)('re-exports every export of %s.ts', (_file, module, names) => {
    const reExported = new Map(Object.entries(core));
    for (const name of names) expect(reExported.get(name), name).toBe(module[name]);
  });

  it.each(TESTED_MODULES)('%s.ts exports exactly the tested names', (_file, module, names) => {
    expect(Object.keys(module).sort()).toEqual([...names].sort());
  });

  it('exports nothing undefined', () => {
    for (const [name, value] of Object.entries(core)) expect(value, name).toBeDefined();
  });
});
