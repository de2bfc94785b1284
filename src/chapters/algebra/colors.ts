import { PALETTE } from '../../scene/palette';

/** Colours of the algebra chapter beyond q, p and the product (their values: src/scene/palette.ts). */
export const ALGEBRA_COLORS = {
  /** u₀v is a stretched v. */
  u0v: PALETTE.u0v,
  /** v₀u is a stretched u. */
  v0u: PALETTE.v0u,
  /** [u, v], perpendicular to both. */
  cross: PALETTE.cross,
  /** −(u, v), the scalar term from the two vector parts. */
  minusDot: PALETTE.minusDot,
  iPrime: PALETTE.iPrime,
  jPrime: PALETTE.jPrime,
  kPrime: PALETTE.kPrime,
} as const;
