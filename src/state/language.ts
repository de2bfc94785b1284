import { type Lang, loadLanguage } from '../i18n';
import { setLang } from './store';

/**
 * Switches the page to `lang` once its texts (the common ones and those of every loaded chapter)
 * are there, so the page never shows a mix of languages. If they cannot be loaded (offline
 * before they were cached), the page stays in its language and the promise rejects.
 */
export function chooseLanguage(lang: Lang): Promise<void> {
  return loadLanguage(lang).then(() => setLang(lang));
}
