import { useCallback } from 'react';
import { type MessageKey, translate } from '../i18n';
import { useStore } from '../state/store';

/** The translation function for the current language; components read every string through it. */
export function useT(): (
  key: MessageKey,
  vars?: Readonly<Record<string, string | number>>,
) => string {
  const lang = useStore((s) => s.lang);
  return useCallback((key, vars) => translate(lang, key, vars), [lang]);
}
