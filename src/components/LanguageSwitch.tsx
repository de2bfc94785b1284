import { LANGS, type Lang } from '../i18n';
import { chooseLanguage } from '../state/language';
import { useStore } from '../state/store';
import { useT } from './useT';
import './LanguageSwitch.css';

const NAMES: { readonly [L in Lang]: string } = { en: 'English', ru: 'Русский' };

/** Switches between English and Russian; each button is named in its own language. */
export function LanguageSwitch() {
  const t = useT();
  const lang = useStore((s) => s.lang);
  return (
    <fieldset className="lang-switch">
      <legend className="visually-hidden">{t('app.language')}</legend>
      {LANGS.map((code) => (
        <button
          key={code}
          type="button"
          lang={code}
          aria-pressed={code === lang}
          onClick={() => void chooseLanguage(code).catch(() => {})}
        >
          {NAMES[code]}
        </button>
      ))}
    </fieldset>
  );
}
