/**
 * Every text of the page in both languages: the common dictionaries and every registered
 * chapter's texts, loaded as the page loads them. For tests that compare the languages.
 */
import { CHAPTERS } from '../src/chapters/registry';
import {
  LANGS,
  type Lang,
  loadedMessages,
  loadLanguage,
  loadTexts,
  type Messages,
} from '../src/i18n';

export async function allMessages(): Promise<{ readonly [L in Lang]: Messages }> {
  for (const chapter of CHAPTERS) await loadTexts(chapter.id, chapter.texts, 'en');
  for (const lang of LANGS) await loadLanguage(lang);
  return {
    en: { ...loadedMessages('en') } as Messages,
    ru: { ...loadedMessages('ru') } as Messages,
  };
}
