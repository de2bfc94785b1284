import { useEffect } from 'react';
import { CHAPTER_LIST, loadChapter } from '../chapters/registry';
import { type ChapterId, setChapter } from '../state/store';
import { useT } from './useT';

/** The chapter a pager button was pressed for, until that chapter has been drawn. */
let arriving: ChapterId | null = null;

/**
 * "Previous" and "Next" at the end of a chapter's text, in the article's order, so that a reader
 * goes from complex numbers to q p q⁻¹ and on without hunting in the navigation. A chapter starts
 * loading when the pointer or the focus reaches its button. After the step the panel is back at
 * its top and the new chapter's title has the focus, so a keyboard or screen-reader user starts
 * reading there.
 */
export function ChapterPager({ chapter }: { readonly chapter: ChapterId }) {
  const t = useT();
  const i = CHAPTER_LIST.findIndex((c) => c.id === chapter);
  const previous = i > 0 ? CHAPTER_LIST[i - 1] : undefined;
  const next = i >= 0 && i < CHAPTER_LIST.length - 1 ? CHAPTER_LIST[i + 1] : undefined;
  // Runs when the chapter this pager belongs to is drawn, title and all.
  useEffect(() => {
    if (arriving !== chapter) return;
    arriving = null;
    const title = document.getElementById('chapter-title');
    title?.closest('.panel')?.scrollTo({ top: 0 });
    title?.focus({ preventScroll: true });
  }, [chapter]);
  const go = (id: ChapterId) => {
    arriving = id;
    setChapter(id);
  };
  const preload = (id: ChapterId) => () => void loadChapter(id).catch(() => {});
  return (
    <nav className="chapter-pager" aria-label={t('app.pager')}>
      {previous && (
        <button
          type="button"
          className="pager-previous"
          data-testid="pager-previous"
          onClick={() => go(previous.id)}
          onPointerEnter={preload(previous.id)}
          onFocus={preload(previous.id)}
        >
          <span className="pager-direction">{t('app.previousChapter')}</span>
          <span className="pager-title">← {t(previous.title)}</span>
        </button>
      )}
      {next && (
        <button
          type="button"
          className="pager-next"
          data-testid="pager-next"
          onClick={() => go(next.id)}
          onPointerEnter={preload(next.id)}
          onFocus={preload(next.id)}
        >
          <span className="pager-direction">{t('app.nextChapter')}</span>
          <span className="pager-title">{t(next.title)} →</span>
        </button>
      )}
    </nav>
  );
}
