import { type Quat, toComponents } from '../quaternion';
import { useStore } from '../state/store';
import { formatQuat, formatTuple } from './format';

interface QuatReadoutProps {
  readonly name: string;
  readonly value: Quat;
  readonly color: string;
  /** A stable id for tests and styling, e.g. "qp". */
  readonly id: string;
  /**
   * The name under JPL's product, where Hamilton's `ab` is written `b ⊗ a` (jplProduct), for a
   * readout that is a product; without it the name is the same in both conventions.
   */
  readonly jplName?: string;
}

/**
 * A product of factors as JPL writes it: Hamilton's `q p q⁻¹` is `q⁻¹ ⊗ p ⊗ q`, since JPL's
 * `a ⊗ b` is Hamilton's `b a` (DESIGN.md, item 14).
 */
export function jplProduct(...hamiltonFactors: readonly string[]): string {
  return [...hamiltonFactors].reverse().join(' ⊗ ');
}

/**
 * A quaternion to 4 decimals in the reader's order: w-first as a sum, "0.7660 + 0.1234i −
 * 0.5000j + 0.0000k", or w-last as a labelled tuple, "(x, y, z, w) = (0.1234, −0.5000, 0.0000,
 * 0.7660)". Under JPL's product a product is named as JPL writes it. The full-precision
 * components are also kept in `data-quat` (always w,x,y,z) so that tests can compare the screen
 * with the core exactly.
 */
export function QuatReadout({ name, value, color, id, jplName }: QuatReadoutProps) {
  const order = useStore((s) => s.order);
  const jpl = useStore((s) => s.product === 'jpl');
  return (
    <div
      className="readout"
      data-testid={`readout-${id}`}
      data-quat={`${value.w},${value.x},${value.y},${value.z}`}
      data-order={order}
    >
      <dt style={{ color }}>{jpl && jplName ? jplName : name}</dt>
      <dd className="mono">{formatQuatIn(value, order)}</dd>
    </div>
  );
}

/** q in the reader's order (QuatReadout): the sum w-first, the labelled tuple w-last. */
export function formatQuatIn(q: Quat, order: 'wxyz' | 'xyzw', digits = 4): string {
  if (order === 'wxyz') return formatQuat(q, digits);
  return `(x, y, z, w) = ${formatTuple(toComponents(q, order), digits)}`;
}
