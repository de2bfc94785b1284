/** Whether the reader asked for less motion (prefers-reduced-motion): animations then jump. */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}
