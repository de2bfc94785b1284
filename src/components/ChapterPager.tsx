import { type ReactNode, useEffect } from 'react';
import type { MessageKey } from '../i18n';
import type { ChapterId } from '../state/chapters';
import { arrivedAt, openChapter, openWelcome } from './arrival';
import type { ChapterLink } from './ChapterNav';
import { useT } from './useT';
import './ChapterPager.css';

/**
 * "Previous" and "Next" at the end of a chapter's text, in the article's order, so that a reader
 * goes from complex numbers to q p q⁻¹ and on without hunting in the navigation; before the
 * first chapter, "Previous" leads back to the welcome page. After the step
 * the panel is back at its top and the new chapter's title has the focus, so a keyboard or
 * screen-reader user starts reading there.
 */
interface ChapterPagerProps {
  /** The chapter this pager ends. */
  readonly chapter: ChapterId;
  readonly previous?: ChapterLink | undefined;
  readonly next?: ChapterLink | undefined;
  /** The article's recap (§8) comes first: this chapter ends the reading path. */
  readonly recap: boolean;
  readonly titleOf: (id: ChapterId) => MessageKey;
  readonly preload: (id: ChapterId) => void;
}

export function ChapterPager({
  chapter,
  previous,
  next,
  recap,
  titleOf,
  preload,
}: ChapterPagerProps) {
  const t = useT();
  // Runs whenever this pager is drawn, title and all: after a step to its chapter, and when the
  // chapter is shown again (the welcome's Start leads to a chapter already drawn but hidden).
  useEffect(() => {
    if (!arrivedAt(chapter)) return;
    const title = document.getElementById('chapter-title');
    title?.closest('.panel')?.scrollTo({ top: 0 });
    title?.focus({ preventScroll: true });
  });
  return (
    <>
      {recap && <ArticleRecap onGo={openChapter} titleOf={titleOf} />}
      <nav className="chapter-pager" aria-label={t('app.pager')}>
        {previous && (
          <PagerButton way="previous" to={previous.id} onGo={openChapter} preload={preload}>
            <span className="pager-direction">{t('app.previousChapter')}</span>
            <span className="pager-title">← {t(previous.title)}</span>
          </PagerButton>
        )}
        {!previous && (
          <button type="button" className="pager-previous" onClick={openWelcome}>
            <span className="pager-direction">{t('welcome.backDirection')}</span>
            <span className="pager-title">← {t('welcome.name')}</span>
          </button>
        )}
        {next && (
          <PagerButton way="next" to={next.id} onGo={openChapter} preload={preload}>
            <span className="pager-direction">{t('app.nextChapter')}</span>
            <span className="pager-title">{t(next.title)} →</span>
          </PagerButton>
        )}
      </nav>
    </>
  );
}

/** The article's four ideas (§8), each with the chapter where it is seen, in our own words. */
const RECAP: readonly { readonly id: ChapterId; readonly text: MessageKey }[] = [
  { id: 'frames', text: 'recap.frames' },
  { id: 'unit', text: 'recap.unit' },
  { id: 'planes', text: 'recap.planes' },
  { id: 'reciprocity', text: 'recap.reciprocity' },
];

/** At the end of the last chapter: what to take away, and the way back to each idea. */
function ArticleRecap({
  onGo,
  titleOf,
}: {
  readonly onGo: (id: ChapterId) => void;
  readonly titleOf: (id: ChapterId) => MessageKey;
}) {
  const t = useT();
  return (
    <section className="recap" aria-labelledby="recap-title">
      <h3 id="recap-title">
        {t('recap.title')} <span className="cite">§8</span>
      </h3>
      <p>{t('recap.intro')}</p>
      <ol>
        {RECAP.map(({ id, text }) => (
          <li key={id}>
            <p>{t(text)}</p>
            <button type="button" onClick={() => onGo(id)}>
              {t(titleOf(id))} →
            </button>
          </li>
        ))}
      </ol>
    </section>
  );
}

interface PagerButtonProps {
  readonly way: 'previous' | 'next';
  readonly to: ChapterId;
  readonly onGo: (id: ChapterId) => void;
  readonly preload: (id: ChapterId) => void;
  readonly children: ReactNode;
}

/** One way on; its chapter starts loading when the pointer or the focus reaches it. */
function PagerButton({ way, to, onGo, preload, children }: PagerButtonProps) {
  return (
    <button
      type="button"
      className={`pager-${way}`}
      onClick={() => onGo(to)}
      onPointerEnter={() => preload(to)}
      onFocus={() => preload(to)}
    >
      {children}
    </button>
  );
}
