import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { cylinderFor } from '../../src/chapters/rotation/model';
import { type CylinderShape, derive } from '../../src/quaternion';
import { CAMERA_NEAR, MAX_CAMERA_DISTANCE, MIN_CAMERA_DISTANCE } from '../../src/state/url';
import { angle, nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

/** How far from the origin a drawn cylinder reaches: the rim of one of its ends. */
const reach = (c: CylinderShape) => Math.hypot(c.halfHeight, c.radius);
/** The coordinate axes' half-length (scene/CoordinateAxes.tsx), the figure's farthest part. */
const AXES_REACH = 1.35;

describe('the camera’s distance bounds', () => {
  it('keep the nearest camera outside every cylinder and the axes, the near plane clear', () => {
    expect(AXES_REACH + CAMERA_NEAR).toBeLessThan(MIN_CAMERA_DISTANCE);
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, angle, angle, (n, m, phi, theta) => {
        const d = derive({ n, m, phi, theta });
        for (const cylinder of [d.leftCylinder, d.rightCylinder, cylinderFor(d, 0)])
          expect(reach(cylinder) + CAMERA_NEAR).toBeLessThan(MIN_CAMERA_DISTANCE);
      }),
      PROPERTY_RUNS,
    );
  });

  it('keep the unit ball at least a fifth of the view’s height at the farthest camera', () => {
    // The narrowest vertical field of view is BASE_FOV = 38° (scene/ResponsiveFov.tsx).
    const halfHeight = MAX_CAMERA_DISTANCE * Math.tan((19 * Math.PI) / 180);
    expect(1 / halfHeight).toBeGreaterThan(0.2);
  });
});
