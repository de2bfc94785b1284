import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cross, derive, length, rotate, vec3, Z_AXIS } from '../../src/quaternion';
import { chosenFrame } from '../../src/scene/framePick';
import { type FrameId, useStore } from '../../src/state/store';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const stateIn = (frame: FrameId) => ({ ...useStore.getState(), frame });
/** Axes this far from parallel: the p-frame's third turn is then fixed by the other axis. */
const apart = (n: { x: number; y: number; z: number }, m: typeof n) => length(cross(n, m)) > 1e-3;

describe('the frame a scene is drawn in (chosenFrame)', () => {
  it('stands n along +z in the q-frame, with m in the yz-plane (y ≥ 0)', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, angle, (n, m, phi, theta) => {
        fc.pre(apart(n, m));
        const r = chosenFrame(derive({ n, phi, m, theta }), stateIn('q'));
        expect(rotate(r, n)).toBeVec3CloseTo(Z_AXIS, 1e-9);
        const shownM = rotate(r, m);
        expect(shownM.x).toBeCloseTo(0, 9);
        expect(shownM.y).toBeGreaterThanOrEqual(-1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('stands m along +z in the p-frame, with n in the yz-plane (y ≥ 0)', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, angle, (n, m, phi, theta) => {
        fc.pre(apart(n, m));
        const r = chosenFrame(derive({ n, phi, m, theta }), stateIn('p'));
        expect(rotate(r, m)).toBeVec3CloseTo(Z_AXIS, 1e-9);
        const shownN = rotate(r, n);
        expect(shownN.x).toBeCloseTo(0, 9);
        expect(shownN.y).toBeGreaterThanOrEqual(-1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('leaves the world as it is', () => {
    const n = vec3(-1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3));
    const d = derive({ n, phi: 0.7, m: vec3(0, 0.6, 0.8), theta: 1 });
    expect(rotate(chosenFrame(d, stateIn('world')), n)).toBeVec3CloseTo(n, 1e-12);
  });
});
