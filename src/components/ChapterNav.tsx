import type { MessageKey } from '../i18n';
import type { ChapterId } from '../state/chapters';
import { setChapter, useStore } from '../state/store';
import { useT } from './useT';
import './ChapterNav.css';

/** A chapter as the navigation and the pager name it. */
export interface ChapterLink {
  readonly id: ChapterId;
  readonly title: MessageKey;
}

interface ChapterNavProps {
  /** The chapters in reading order. */
  readonly chapters: readonly ChapterLink[];
  /** Starts loading a chapter's code before it is chosen (pointer over its button). */
  readonly preload: (id: ChapterId) => void;
}

/** The chapters in the article's order. */
export function ChapterNav({ chapters, preload }: ChapterNavProps) {
  const t = useT();
  // On the welcome page no chapter is the current one.
  const current = useStore((s) => (s.welcome ? null : s.chapter));
  return (
    <nav aria-label={t('app.chapters')} className="chapter-nav">
      <ol>
        {chapters.map((c) => (
          <li key={c.id}>
            <button
              type="button"
              aria-current={c.id === current ? 'page' : undefined}
              onClick={() => setChapter(c.id)}
              onPointerEnter={() => preload(c.id)}
            >
              {t(c.title)}
            </button>
          </li>
        ))}
      </ol>
    </nav>
  );
}
