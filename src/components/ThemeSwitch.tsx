import type { MessageKey } from '../i18n';
import { THEME_IDS, type ThemeId, useStore } from '../state/store';
import { chooseTheme } from '../state/theme';
import { useT } from './useT';
import './ThemeSwitch.css';

const NAMES: { readonly [T in ThemeId]: MessageKey } = {
  auto: 'theme.auto',
  dark: 'theme.dark',
  light: 'theme.light',
};

/** Each theme's picture: half a disc (as the system has it), a crescent, a sun. */
function ThemeIcon({ theme }: { readonly theme: ThemeId }) {
  return (
    <svg viewBox="0 0 16 16" width="16" height="16" aria-hidden="true" focusable="false">
      {theme === 'auto' && (
        <>
          <circle cx="8" cy="8" r="6" fill="none" stroke="currentColor" strokeWidth="1.5" />
          <path d="M8 2a6 6 0 0 0 0 12z" fill="currentColor" />
        </>
      )}
      {theme === 'dark' && (
        <path d="M10.5 2.2A6 6 0 1 0 13.8 10 4.8 4.8 0 0 1 10.5 2.2z" fill="currentColor" />
      )}
      {theme === 'light' && (
        <g stroke="currentColor" strokeWidth="1.5" strokeLinecap="round">
          <circle cx="8" cy="8" r="3" fill="currentColor" />
          <path d="M8 1v2M8 13v2M1 8h2M13 8h2M3 3l1.4 1.4M11.6 11.6 13 13M3 13l1.4-1.4M11.6 4.4 13 3" />
        </g>
      )}
    </svg>
  );
}

/**
 * Steps through the themes (auto, dark, light; the link's `theme=`). Its name says the theme
 * shown, its tooltip what the themes are for; the choice is remembered for the next visit.
 */
export function ThemeSwitch() {
  const t = useT();
  const theme = useStore((s) => s.theme);
  const next = THEME_IDS[(THEME_IDS.indexOf(theme) + 1) % THEME_IDS.length] ?? 'auto';
  return (
    <button
      type="button"
      className="theme-switch"
      title={t('theme.hint')}
      onClick={() => chooseTheme(next)}
    >
      <ThemeIcon theme={theme} />
      <span className="visually-hidden">{`${t('theme.label')}: ${t(NAMES[theme])}`}</span>
    </button>
  );
}
