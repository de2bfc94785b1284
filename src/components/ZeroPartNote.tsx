import { useT } from './useT';

/**
 * Said under a polar form r e^{kθ} whose (w, z) part counts as 0 (ZERO_PART): it has no angle,
 * and the formula writes 0. `name` is the quaternion whose part it is, such as "p′".
 */
export function ZeroPartNote({ name }: { readonly name: string }) {
  const t = useT();
  return (
    <p className="degenerate" role="note" data-testid="zero-part-note">
      {t('readout.wzAngleUndefined', { name })}
    </p>
  );
}
