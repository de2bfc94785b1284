/**
 * Which theme is shown: the reader's choice (`theme=` in the link, the switch in the header),
 * where `auto` follows the system's `prefers-color-scheme` as it changes, and presenter mode's
 * projector theme, which is light. The choice is remembered across visits where storage allows.
 */
import { useSyncExternalStore } from 'react';
import { isOneOf } from './params';
import { usePresenter } from './presenter';
import { noteStorageBlocked } from './status';
import { type ShownTheme, setTheme, THEME_IDS, type ThemeId, useStore } from './store';

const THEME_KEY = 'quaternion-geometry.theme';
const PREFERS_LIGHT = '(prefers-color-scheme: light)';

/** The theme shown for choice `theme`, with the system asking for light or not, and presenting. */
export function shownTheme(theme: ThemeId, systemLight: boolean, presenting: boolean): ShownTheme {
  if (presenting) return 'light';
  if (theme === 'auto') return systemLight ? 'light' : 'dark';
  return theme;
}

function prefersLightQuery(): MediaQueryList | null {
  return typeof matchMedia === 'function' ? matchMedia(PREFERS_LIGHT) : null;
}

function subscribeSystemTheme(onChange: () => void): () => void {
  const query = prefersLightQuery();
  query?.addEventListener('change', onChange);
  return () => query?.removeEventListener('change', onChange);
}

/** Whether the system asks for a light page now. */
export function systemPrefersLight(): boolean {
  return prefersLightQuery()?.matches ?? false;
}

/** The theme shown now; a component that calls it renders again when it changes. */
export function useShownTheme(): ShownTheme {
  const theme = useStore((s) => s.theme);
  const presenting = usePresenter((s) => s.active);
  const systemLight = useSyncExternalStore(subscribeSystemTheme, systemPrefersLight, () => false);
  return shownTheme(theme, systemLight, presenting);
}

/** The theme the reader chose on an earlier visit, if storage allows it to be read. */
export function rememberedTheme(): ThemeId | undefined {
  try {
    const value = window.localStorage.getItem(THEME_KEY);
    return value !== null && isOneOf(THEME_IDS, value) ? value : undefined;
  } catch {
    return undefined; // storage can be blocked (private mode, sandboxed iframes)
  }
}

/** The reader chooses a theme: it is shown, and remembered for the next visit where it can be. */
export function chooseTheme(theme: ThemeId): void {
  setTheme(theme);
  try {
    window.localStorage.setItem(THEME_KEY, theme);
  } catch {
    noteStorageBlocked(); // the theme is used, only not remembered
  }
}
