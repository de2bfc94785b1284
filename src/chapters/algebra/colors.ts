/** Colours of the algebra chapter beyond q, p and the product (src/scene/palette.ts). */
export const ALGEBRA_COLORS = {
  /** u₀v is a stretched v: a lighter blue. */
  u0v: '#9cc7ff',
  /** v₀u is a stretched u: a lighter green. */
  v0u: '#9be8b1',
  /** [u, v]: amber, perpendicular to both. */
  cross: '#ffc24d',
  /** −(u, v), the scalar term from the two vector parts. */
  minusDot: '#e3e6ec',
  iPrime: '#ffa36b',
  jPrime: '#c79bff',
  kPrime: '#57d6e4',
} as const;
