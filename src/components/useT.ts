import { useCallback } from 'react';
import { type MessageKey, translate } from '../i18n';
import { useStore } from '../state/store';

/**
 * The names of products as JPL writes them, where Hamilton's `ab` is `b ⊗ a` (DESIGN.md, item
 * 14): under JPL's product every label, legend and readout that names qp or pq says this instead.
 */
const JPL_NAMES: Partial<Record<MessageKey, string>> = {
  'object.qp': 'p ⊗ q',
  'object.pq': 'q ⊗ p',
  'readout.qp': 'p ⊗ q',
};

/**
 * The translation function for the current language, with products named in the reader's
 * product convention; components read every string through it.
 */
export function useT(): (
  key: MessageKey,
  vars?: Readonly<Record<string, string | number>>,
) => string {
  const lang = useStore((s) => s.lang);
  const jpl = useStore((s) => s.product === 'jpl');
  return useCallback(
    (key, vars) => (jpl && JPL_NAMES[key]) || translate(lang, key, vars),
    [lang, jpl],
  );
}
