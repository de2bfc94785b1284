import { useEffect, useState } from 'react';

type Katex = typeof import('katex').default;

let katexPromise: Promise<Katex> | null = null;

/** KaTeX and its stylesheet (with its fonts, bundled) load once, on the first formula shown. */
function loadKatex(): Promise<Katex> {
  katexPromise ??= Promise.all([import('katex'), import('katex/dist/katex.min.css')]).then(
    ([m]) => m.default,
  );
  return katexPromise;
}

interface FormulaProps {
  /** TeX source; numbers may be coloured with \textcolor{#rrggbb}{…}. */
  readonly tex: string;
  /** Display (block) style rather than inline. */
  readonly display?: boolean;
  /** An equation number of the article, shown beside the formula, e.g. "6.18". */
  readonly cite?: string;
}

/**
 * A formula typeset by KaTeX. Until KaTeX has loaded (it is split from the first-load bundle),
 * the TeX source is shown, so nothing jumps into an empty space. KaTeX writes MathML beside the
 * HTML, which screen readers read.
 */
export function Formula({ tex, display = false, cite }: FormulaProps) {
  const [katex, setKatex] = useState<Katex | null>(null);
  useEffect(() => {
    let live = true;
    loadKatex().then((k) => live && setKatex(() => k));
    return () => {
      live = false;
    };
  }, []);
  const html = katex?.renderToString(tex, {
    displayMode: display,
    throwOnError: false,
    output: 'htmlAndMathml',
  });
  const Tag = display ? 'div' : 'span';
  return (
    // A display formula may scroll sideways on a narrow screen: it takes focus so that the
    // keyboard can scroll it too.
    <Tag className={display ? 'formula display' : 'formula'} tabIndex={display ? 0 : undefined}>
      {html ? (
        // biome-ignore lint/security/noDangerouslySetInnerHtml: KaTeX output of our own TeX, with trust off
        <span dangerouslySetInnerHTML={{ __html: html }} />
      ) : (
        <code className="tex-source">{tex}</code>
      )}
      {cite && <span className="eq-number">({cite})</span>}
    </Tag>
  );
}
