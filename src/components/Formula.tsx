import { type RefObject, useEffect, useRef, useState } from 'react';
import { loadRetrying } from '../state/retry';
import { useStore } from '../state/store';
import { useShownTheme } from '../state/theme';
import { firstFrame } from './firstFrame';
import { recordFormula } from './shownFormulas';
import { pageTex } from './tex';
import { texToText } from './texToText';
import { useOnScreen } from './useOnScreen';
import './Formula.css';

type Katex = typeof import('katex').default;

let katexPromise: Promise<Katex> | null = null;

/**
 * KaTeX and its stylesheet (with its fonts, bundled) load once, on the first formula shown,
 * after the first frame; a failed load is tried again until it comes (state/retry.ts). Until
 * then the formula is shown as plain text.
 */
function loadKatex(): Promise<Katex> {
  katexPromise ??= firstFrame()
    .then(
      () =>
        loadRetrying(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
          .loaded,
    )
    .then(([m]) => m.default);
  return katexPromise;
}

/**
 * KaTeX's HTML for the TeX sources typeset last, by layout and source: a formula rendered
 * again with the same TeX, shown in two places or mounted again costs no typesetting
 * (1–5 ms each). A few dozen, oldest dropped first, so that a playing angle's ever new
 * numbers do not pile up.
 */
const typeset = new Map<string, string>();
const TYPESET_KEPT = 64;

function typesetHtml(katex: Katex, tex: string, display: boolean, breaks: boolean): string {
  const key = `${breaks ? 'wrap' : display ? 'display' : 'inline'}:${tex}`;
  let html = typeset.get(key);
  if (html === undefined) {
    html = katex.renderToString(breaks ? `\\displaystyle ${tex}` : tex, {
      displayMode: display && !breaks,
      throwOnError: false,
      output: 'htmlAndMathml',
    });
    if (typeset.size >= TYPESET_KEPT) typeset.delete(typeset.keys().next().value ?? '');
  } else typeset.delete(key);
  typeset.set(key, html);
  return html;
}

interface FormulaProps {
  /**
   * TeX source, with decimal points; numbers may be coloured with \textcolor{PALETTE.q}{…} (a
   * role of the palette) or \textcolor{#rrggbb}{…}. It is typeset in the chosen palette's
   * colours and with the page's decimal separator (pageTex).
   */
  readonly tex: string;
  /** Display (block) style rather than inline. */
  readonly display?: boolean;
  /** An equation number of the article, shown beside the formula, e.g. "6.18". */
  readonly cite?: string;
  /**
   * A display formula that breaks after =, + and − like a line of text when it is wider than
   * its place (on a phone), instead of scrolling sideways. For a chain of terms, not for a
   * matrix or an aligned block, which cannot break. Typeset in text mode with \displaystyle,
   * where KaTeX allows such breaks; it looks the same as display mode when it fits.
   */
  readonly wrap?: boolean;
  /**
   * Plain text shown until KaTeX has loaded, instead of the TeX source: for a symbol inside a
   * sentence, where TeX source would read as noise.
   */
  readonly fallback?: string;
}

/**
 * A formula typeset by KaTeX. Until KaTeX has loaded (it is split from the first-load bundle,
 * and its load may fail and be tried again), the formula is shown as readable plain text
 * (texToText), so nothing jumps into an empty space and no raw TeX is shown. KaTeX writes MathML beside the
 * HTML, which screen readers read. A formula scrolled out of view while an angle plays keeps
 * what it shows, and catches up when it comes into view or the angles stop: no one reads it
 * there, and typesetting it would take time from the scene's frames.
 */
export function Formula({ tex, display = false, cite, wrap = false, fallback }: FormulaProps) {
  const [katex, setKatex] = useState<Katex | null>(null);
  useEffect(() => {
    let live = true;
    loadKatex().then((k) => live && setKatex(() => k));
    return () => {
      live = false;
    };
  }, []);
  const box = useRef<HTMLElement>(null);
  const onScreen = useOnScreen(box);
  const playing = useStore((s) => s.playing.phi || s.playing.theta);
  const palette = useStore((s) => s.palette);
  const lang = useStore((s) => s.lang);
  const theme = useShownTheme();
  // The TeX held while out of view in play (React's pattern for state that follows a prop:
  // set during the render, so nothing stale is ever shown and no effect runs at rest).
  const hold = playing && !onScreen;
  const [held, setHeld] = useState<string | null>(null);
  if (hold && held === null) setHeld(tex);
  if (!hold && held !== null) setHeld(null);
  const shown = pageTex(hold ? (held ?? tex) : tex, palette, lang, theme);
  const breaks = display && wrap;
  const html = katex ? typesetHtml(katex, shown, display, breaks) : null;
  // What the LaTeX export reads: the formula as shown, after each render.
  useEffect(() => {
    if (box.current) recordFormula(box.current, { tex: shown, display, cite });
  });
  const Tag = display ? 'div' : 'span';
  return (
    // A display formula may scroll sideways on a narrow screen: it takes focus so that the
    // keyboard can scroll it too.
    <Tag
      ref={box as RefObject<HTMLDivElement>}
      className={display ? (breaks ? 'formula display wrap' : 'formula display') : 'formula'}
      tabIndex={display ? 0 : undefined}
      data-testid={display ? 'display-formula' : undefined}
    >
      {html ? (
        // biome-ignore lint/security/noDangerouslySetInnerHtml: KaTeX output of our own TeX, with trust off
        <span dangerouslySetInnerHTML={{ __html: html }} />
      ) : fallback !== undefined ? (
        fallback
      ) : (
        <span className="formula-text" data-testid="formula-text">
          {texToText(shown)}
        </span>
      )}
      {cite && <span className="eq-number">({cite})</span>}
    </Tag>
  );
}
