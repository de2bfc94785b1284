import { useEffect, useMemo, useRef, useState } from 'react';
import { useStore } from '../state/store';
import { firstFrame } from './firstFrame';

type Katex = typeof import('katex').default;

let katexPromise: Promise<Katex> | null = null;

/**
 * KaTeX and its stylesheet (with its fonts, bundled) load once, on the first formula shown,
 * after the first frame. Until then the formula's TeX source holds its place.
 */
function loadKatex(): Promise<Katex> {
  katexPromise ??= firstFrame()
    .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
    .then(([m]) => m.default);
  return katexPromise;
}

/** While an angle plays, a formula is typeset again at most this often. */
export const FORMULA_INTERVAL_MS = 500;

/**
 * The TeX to show: `tex` itself at rest, and while an angle plays its latest value at most every
 * FORMULA_INTERVAL_MS. Typesetting one formula costs KaTeX 1–5 ms plus a relayout of its DOM;
 * on every frame that would eat the scene's frame-rate budget.
 */
function useSteadyTex(tex: string): string {
  const playing = useStore((s) => s.playing.phi || s.playing.theta);
  const [shown, setShown] = useState(tex);
  const [wasPlaying, setWasPlaying] = useState(playing);
  const last = useRef(0);
  // At rest nothing is stored: the formula is the TeX it is given. When playback starts, the
  // TeX of that moment is taken during the render (React's pattern for state that follows a
  // prop), so no stale formula is ever shown and no effect updates state at rest.
  if (playing !== wasPlaying) {
    setWasPlaying(playing);
    if (playing) setShown(tex);
  }
  useEffect(() => {
    if (!playing || tex === shown) return;
    const wait = Math.max(0, FORMULA_INTERVAL_MS - (performance.now() - last.current));
    const id = setTimeout(() => {
      last.current = performance.now();
      setShown(tex);
    }, wait);
    return () => clearTimeout(id);
  }, [tex, shown, playing]);
  return playing ? shown : tex;
}

interface FormulaProps {
  /** TeX source; numbers may be coloured with \textcolor{#rrggbb}{…}. */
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
}

/**
 * A formula typeset by KaTeX. Until KaTeX has loaded (it is split from the first-load bundle),
 * the TeX source is shown, so nothing jumps into an empty space. KaTeX writes MathML beside the
 * HTML, which screen readers read.
 */
export function Formula({ tex, display = false, cite, wrap = false }: FormulaProps) {
  const [katex, setKatex] = useState<Katex | null>(null);
  useEffect(() => {
    let live = true;
    loadKatex().then((k) => live && setKatex(() => k));
    return () => {
      live = false;
    };
  }, []);
  const steady = useSteadyTex(tex);
  const breaks = display && wrap;
  // Typeset again only when the TeX changes, not whenever a parent renders.
  const html = useMemo(
    () =>
      katex?.renderToString(breaks ? `\\displaystyle ${steady}` : steady, {
        displayMode: display && !breaks,
        throwOnError: false,
        output: 'htmlAndMathml',
      }),
    [katex, steady, display, breaks],
  );
  const Tag = display ? 'div' : 'span';
  return (
    // A display formula may scroll sideways on a narrow screen: it takes focus so that the
    // keyboard can scroll it too.
    <Tag
      className={display ? (breaks ? 'formula display wrap' : 'formula display') : 'formula'}
      tabIndex={display ? 0 : undefined}
      data-testid={display ? 'display-formula' : undefined}
    >
      {html ? (
        // biome-ignore lint/security/noDangerouslySetInnerHtml: KaTeX output of our own TeX, with trust off
        <span dangerouslySetInnerHTML={{ __html: html }} />
      ) : (
        <code className="tex-source">{steady}</code>
      )}
      {cite && <span className="eq-number">({cite})</span>}
    </Tag>
  );
}
