import { CHAPTERS } from '../chapters/registry';
import { setChapter, useStore } from '../state/store';
import { useT } from './useT';

/** The chapters in the article's order. */
export function ChapterNav() {
  const t = useT();
  const current = useStore((s) => s.chapter);
  return (
    <nav aria-label={t('app.chapters')} className="chapter-nav">
      <ol>
        {CHAPTERS.map((c) => (
          <li key={c.id}>
            <button
              type="button"
              aria-current={c.id === current ? 'page' : undefined}
              onClick={() => setChapter(c.id)}
            >
              {t(c.title)}
            </button>
          </li>
        ))}
      </ol>
    </nav>
  );
}
