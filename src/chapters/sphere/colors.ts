import { PALETTE } from '../../scene/palette';

/** The field's fibres, one colour each, in the order of their starting points. */
export const FIELD_COLORS: readonly string[] = [
  PALETTE.arc,
  PALETTE.kPrime,
  PALETTE.jPrime,
  PALETTE.iPrime,
  PALETTE.negQ,
  PALETTE.qInvPq,
  PALETTE.u0v,
  PALETTE.pqInv,
  PALETTE.v0u,
];
