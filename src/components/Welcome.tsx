import { Fragment, type ReactNode, useEffect, useRef } from 'react';
import type { MessageKey } from '../i18n';
import { PALETTE } from '../scene/palette';
import type { ChapterId } from '../state/chapters';
import { arrivedAt, openChapter } from './arrival';
import { Formula } from './Formula';
import { Prose } from './Prose';
import { useT } from './useT';
import './Welcome.css';

/**
 * The companion program of the article, by its author: the one address the article gives for
 * its work (the article's own address is not known to us, so it is named, not linked).
 */
const PROGRAM_URL = 'https://vivkvv.github.io/QuaternionsGeometry/';

/** A quaternion, w-first, and a unit quaternion as an angle and an axis (the article's 6.31). */
const QUATERNION_TEX = 'q = q_0 + i\\,q_1 + j\\,q_2 + k\\,q_3';
const UNIT_TEX = 'q = \\cos\\varphi + n \\sin\\varphi';

interface WelcomeProps {
  /** The chapters in reading order; the first is where Start leads. */
  readonly chapters: readonly {
    readonly id: ChapterId;
    readonly title: MessageKey;
    readonly short: MessageKey;
  }[];
  /** Starts loading a chapter's code before it is chosen. */
  readonly preload: (id: ChapterId) => void;
  /** The article's last chapter: those after it go beyond the article, and are listed apart. */
  readonly pathEnd?: ChapterId;
}

/** `text` with each `{name}` replaced by the node `parts[name]`. */
function fill(text: string, parts: Readonly<Record<string, ReactNode>>): ReactNode {
  return text.split(/\{(\w+)\}/).map((piece, i) => (
    // biome-ignore lint/suspicious/noArrayIndexKey: the pieces of one fixed text, in order
    <Fragment key={i}>{i % 2 === 1 ? (parts[piece] ?? `{${piece}}`) : piece}</Fragment>
  ));
}

/**
 * What a link without `ch=` opens, before the first chapter: what a quaternion is, what the
 * pictures show and in which colours (the scenes' own palette), where the explorer comes from,
 * and where to start. Text and a few SVG marks: it needs no WebGL.
 */
export function Welcome({ chapters, preload, pathEnd }: WelcomeProps) {
  const t = useT();
  const heading = useRef<HTMLHeadingElement>(null);
  useEffect(() => {
    if (arrivedAt('welcome')) heading.current?.focus();
    // Painted: the page is ready (tests and screenshots wait for it; KaTeX loads after it).
    const id = requestAnimationFrame(() => {
      document.documentElement.dataset.ready = 'true';
    });
    return () => cancelAnimationFrame(id);
  }, []);
  const [first] = chapters;
  const split = pathEnd === undefined ? -1 : chapters.findIndex((c) => c.id === pathEnd);
  const article = split < 0 ? chapters : chapters.slice(0, split + 1);
  const beyond = split < 0 ? [] : chapters.slice(split + 1);
  const item = (c: WelcomeProps['chapters'][number]) => (
    <li key={c.id}>
      <button type="button" onClick={() => openChapter(c.id)} onPointerEnter={() => preload(c.id)}>
        <span className="welcome-chapter-title">{t(c.title)}</span>
        <span className="welcome-chapter-short">{t(c.short)}</span>
      </button>
    </li>
  );
  const source = fill(t('welcome.source'), {
    article: <cite lang="ru">{t('welcome.articleTitle')}</cite>,
    program: <a href={PROGRAM_URL}>QuaternionsGeometry</a>,
  });
  return (
    <main className="welcome" aria-labelledby="welcome-title">
      <div className="welcome-columns">
        <div className="welcome-intro">
          <h2 id="welcome-title" ref={heading} tabIndex={-1}>
            {t('welcome.title')}
          </h2>
          <p>{source}</p>
          {first && (
            <button
              type="button"
              className="welcome-start"
              onClick={() => openChapter(first.id)}
              onPointerEnter={() => preload(first.id)}
            >
              {t('welcome.start', { chapter: t(first.title) })} →
            </button>
          )}
          <h3>{t('welcome.whatTitle')}</h3>
          <p>{t('welcome.what')}</p>
          <Formula display tex={QUATERNION_TEX} />
          <p>
            <Prose text={t('welcome.whatParts')} />
          </p>
          <p>
            <Prose text={t('welcome.unit')} />
          </p>
          <Formula display tex={UNIT_TEX} cite="6.31" />
          <p>
            <Prose text={t('welcome.unitAngle')} />
          </p>
        </div>
        <section aria-labelledby="welcome-see">
          <h3 id="welcome-see">{t('welcome.seeTitle')}</h3>
          <WelcomeLegend />
          <p className="welcome-help">{t('welcome.help')}</p>
        </section>
        <nav className="welcome-chapters" aria-labelledby="welcome-chapters">
          <h3 id="welcome-chapters">{t('welcome.chapters')}</h3>
          <ol>{article.map((c) => item(c))}</ol>
          {beyond.length > 0 && (
            <>
              <h3 id="welcome-beyond">{t('welcome.beyond')}</h3>
              <ol className="welcome-beyond" aria-labelledby="welcome-beyond">
                {beyond.map((c) => item(c))}
              </ol>
            </>
          )}
          <p className="welcome-note">{t('welcome.chaptersNote')}</p>
        </nav>
      </div>
    </main>
  );
}

/** An arrow from the left, in `color`, as the scenes draw one (a shaft and a head). */
function ArrowMark({ color }: { readonly color: string }) {
  return (
    <svg viewBox="0 0 40 16" width="40" height="16" aria-hidden="true">
      <line x1="2" y1="8" x2="30" y2="8" stroke={color} strokeWidth="2.5" />
      <path d="M29 3 L38 8 L29 13 Z" fill={color} />
    </svg>
  );
}

/** The objects of the pictures, each drawn in the colour the scenes use for it. */
function WelcomeLegend() {
  const t = useT();
  const rows: readonly { readonly mark: ReactNode; readonly text: MessageKey }[] = [
    { mark: <ArrowMark color={PALETTE.q} />, text: 'welcome.seeQ' },
    { mark: <ArrowMark color={PALETTE.p} />, text: 'welcome.seeP' },
    { mark: <ArrowMark color={PALETTE.product} />, text: 'welcome.seeProduct' },
    {
      mark: (
        <svg viewBox="0 0 40 16" width="40" height="16" aria-hidden="true">
          <path d="M2 13 Q20 -2 38 9" fill="none" stroke={PALETTE.trace} strokeWidth="2" />
        </svg>
      ),
      text: 'welcome.seeTrace',
    },
    {
      mark: (
        <svg viewBox="0 0 40 16" width="40" height="16" aria-hidden="true">
          <line x1="2" y1="8" x2="30" y2="8" stroke={PALETTE.axis} strokeWidth="1.5" />
          <circle cx="32" cy="8" r="5.5" fill={PALETTE.q} />
        </svg>
      ),
      text: 'welcome.seeHandle',
    },
  ];
  return (
    <ul className="welcome-legend">
      {rows.map((row) => (
        <li key={row.text}>
          {row.mark}
          <span>{t(row.text)}</span>
        </li>
      ))}
      <li>
        <span className="welcome-label-mark" aria-hidden="true">
          qp
        </span>
        <span>{t('welcome.seeLabels')}</span>
      </li>
    </ul>
  );
}
