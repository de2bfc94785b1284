import { useLayoutEffect, useRef } from 'react';
import type { MessageKey } from '../i18n';
import type { ChapterId } from '../state/chapters';
import { setChapter, useStore } from '../state/store';
import { useT } from './useT';
import './ChapterNav.css';

/** A chapter as the navigation and the pager name it. */
export interface ChapterLink {
  readonly id: ChapterId;
  readonly title: MessageKey;
  /** The label of its tab, where it is not the title. */
  readonly tab?: MessageKey;
}

interface ChapterNavProps {
  /** The chapters in reading order. */
  readonly chapters: readonly ChapterLink[];
  /** Starts loading a chapter's code before it is chosen (pointer over its button). */
  readonly preload: (id: ChapterId) => void;
}

/**
 * Marks the sides of a sideways-scrolling row that have more beyond them (the CSS fades them).
 * A row that wraps, and so does not scroll, gets no mark.
 */
function markHidden(row: HTMLElement): void {
  const before = row.scrollLeft > 1;
  const after = row.scrollLeft + row.clientWidth < row.scrollWidth - 1;
  row.toggleAttribute('data-more-before', before);
  row.toggleAttribute('data-more-after', after);
}

/**
 * Scrolls the row itself, and nothing around it, so that the tab is in view, centred when the
 * row is narrower than the list. (Element.scrollIntoView would scroll the page too.)
 */
function bringIntoView(row: HTMLElement, tab: HTMLElement): void {
  const rowBox = row.getBoundingClientRect();
  const tabBox = tab.getBoundingClientRect();
  const offset = tabBox.left - rowBox.left + row.scrollLeft;
  row.scrollLeft = offset - (row.clientWidth - tabBox.width) / 2;
  markHidden(row);
}

/** The chapters in the article's order; the current one is kept in view. */
export function ChapterNav({ chapters, preload }: ChapterNavProps) {
  const t = useT();
  // On the welcome page no chapter is the current one.
  const current = useStore((s) => (s.welcome ? null : s.chapter));
  const row = useRef<HTMLElement>(null);
  const index = chapters.findIndex((c) => c.id === current);

  // On a new chapter, and whenever the row or its list changes size (the window, the language).
  useLayoutEffect(() => {
    const el = row.current;
    const list = el?.firstElementChild;
    if (!el || !list) return;
    const update = () => {
      const tab = list.children[index]?.firstElementChild;
      if (tab instanceof HTMLElement) bringIntoView(el, tab);
      else markHidden(el);
    };
    update();
    const observer = new ResizeObserver(update);
    observer.observe(el);
    observer.observe(list);
    return () => observer.disconnect();
  }, [index]);

  return (
    <nav
      ref={row}
      aria-label={t('app.chapters')}
      className="chapter-nav"
      onScroll={(e) => markHidden(e.currentTarget)}
    >
      <ol>
        {chapters.map((c) => (
          <li key={c.id}>
            <button
              type="button"
              aria-current={c.id === current ? 'page' : undefined}
              onClick={() => setChapter(c.id)}
              onPointerEnter={() => preload(c.id)}
              title={c.tab && t(c.tab) !== t(c.title) ? t(c.title) : undefined}
            >
              {t(c.tab ?? c.title)}
            </button>
          </li>
        ))}
      </ol>
    </nav>
  );
}
