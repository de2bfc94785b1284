import type { Locator } from '@playwright/test';
import type { Quat } from '../src/quaternion';

/**
 * A quaternion from a readout's `data-quat` ("w,x,y,z", full precision). A missing or short value
 * gives NaN components, which no expectation accepts.
 */
function parseQuat(text: string | null): Quat {
  const [w = Number.NaN, x = Number.NaN, y = Number.NaN, z = Number.NaN] = (text ?? '')
    .split(',')
    .map(Number);
  return { w, x, y, z };
}

/** The quaternion a readout element carries in its `data-quat`. */
export async function readQuat(readout: Locator): Promise<Quat> {
  return parseQuat(await readout.getAttribute('data-quat'));
}
