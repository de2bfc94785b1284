/** Angle helpers. Angles are stored in radians and shown in degrees. */

/** Degrees to radians. */
export function degToRad(deg: number): number {
  // Divide first: deg·π overflows to Infinity for |deg| above about 5.7e307.
  return (deg / 180) * Math.PI;
}

/** Radians to degrees. */
export function radToDeg(rad: number): number {
  return (rad / Math.PI) * 180;
}

/**
 * Wraps an angle into (−π, π]. Finite input only; a non-finite angle throws a RangeError,
 * because it cannot be wrapped to any meaningful value.
 */
export function wrapAngle(rad: number): number {
  if (!Number.isFinite(rad)) {
    throw new RangeError(`The angle ${rad} is not a finite number.`);
  }
  const twoPi = 2 * Math.PI;
  let a = rad % twoPi; // in (−2π, 2π)
  if (a > Math.PI) a -= twoPi;
  else if (a <= -Math.PI) a += twoPi;
  return a;
}

/**
 * Wraps an angle in degrees into (−180, 180], exactly: the result is the exact residue of the
 * double `deg` modulo 360 (JavaScript's % is exact on doubles, and the one correction by 360 is
 * exact too, by Sterbenz's lemma). Convert to radians only after this, so that a huge angle
 * keeps its true residue (1e20° is −80°) instead of the rounding noise of deg·π/180.
 * Finite input only; a non-finite angle throws a RangeError.
 */
export function wrapDegrees(deg: number): number {
  if (!Number.isFinite(deg)) {
    throw new RangeError(`The angle ${deg} is not a finite number.`);
  }
  const a = deg % 360; // exact, in (−360, 360)
  if (a > 180) return a - 360;
  if (a <= -180) return a + 360;
  return a === 0 ? 0 : a;
}
