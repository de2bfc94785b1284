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
