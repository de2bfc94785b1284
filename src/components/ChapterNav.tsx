import { CHAPTER_LIST, loadChapter } from '../chapters/registry';
import { setChapter, useStore } from '../state/store';
import { useT } from './useT';
import './ChapterNav.css';

/** The chapters in the article's order. */
export function ChapterNav() {
  const t = useT();
  const current = useStore((s) => s.chapter);
  return (
    <nav aria-label={t('app.chapters')} className="chapter-nav">
      <ol>
        {CHAPTER_LIST.map((c) => (
          <li key={c.id}>
            <button
              type="button"
              aria-current={c.id === current ? 'page' : undefined}
              onClick={() => setChapter(c.id)}
              onPointerEnter={() => void loadChapter(c.id).catch(() => {})}
            >
              {t(c.title)}
            </button>
          </li>
        ))}
      </ol>
    </nav>
  );
}
