import { useSyncExternalStore } from 'react';

/**
 * The width at and below which the page takes its phone layout: the figure above, a bar with the
 * main slider below it, and the chapter's panel as a sheet over the bar (styles/layout.css uses
 * the same width).
 */
export const PHONE_QUERY = '(max-width: 720px)';

function subscribe(listener: () => void): () => void {
  if (typeof matchMedia !== 'function') return () => {};
  const query = matchMedia(PHONE_QUERY);
  query.addEventListener('change', listener);
  return () => query.removeEventListener('change', listener);
}

const isPhone = () => typeof matchMedia === 'function' && matchMedia(PHONE_QUERY).matches;

/** Whether the page is laid out for a phone now; follows the window as it is resized. */
export function usePhoneLayout(): boolean {
  return useSyncExternalStore(subscribe, isPhone, () => false);
}
