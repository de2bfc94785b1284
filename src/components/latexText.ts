/**
 * Text and TeX as pdfLaTeX reads them: the page's prose (with its Unicode symbols) as LaTeX text,
 * and KaTeX's TeX with its colours in xcolor's syntax. Pure: used by latexExport.ts.
 */

/** Characters that LaTeX text reserves, escaped. */
const RESERVED: Readonly<Record<string, string>> = {
  '\\': '\\textbackslash{}',
  '{': '\\{',
  '}': '\\}',
  $: '\\$',
  '&': '\\&',
  '%': '\\%',
  '#': '\\#',
  _: '\\_',
  '^': '\\textasciicircum{}',
  '~': '\\textasciitilde{}',
};

/** Typography that LaTeX text sets with its own ligatures and commands. */
const TYPOGRAPHY: Readonly<Record<string, string>> = {
  '\u00a0': '~',
  '\u2009': '\\,',
  '\u202f': '\\,',
  '…': '\\dots{}',
  '§': '\\S{}',
  '«': '\\guillemotleft{}',
  '»': '\\guillemotright{}',
  '“': '``',
  '”': "''",
  '„': ',,',
  '‘': '`',
  '’': "'",
  '—': '---',
  '–': '--',
};

/** Symbols of the prose that are maths in LaTeX (set between $…$). */
const SYMBOLS: Readonly<Record<string, string>> = {
  α: '\\alpha',
  β: '\\beta',
  γ: '\\gamma',
  δ: '\\delta',
  ε: '\\varepsilon',
  θ: '\\theta',
  λ: '\\lambda',
  μ: '\\mu',
  π: '\\pi',
  σ: '\\sigma',
  φ: '\\varphi',
  ψ: '\\psi',
  ω: '\\omega',
  Δ: '\\Delta',
  Ω: '\\Omega',
  '−': '-',
  '×': '\\times',
  '⊗': '\\otimes',
  '·': '\\cdot',
  '⋅': '\\cdot',
  '≈': '\\approx',
  '≠': '\\neq',
  '≤': '\\leq',
  '≥': '\\geq',
  '±': '\\pm',
  '∥': '\\parallel',
  '⊥': '\\perp',
  '→': '\\to',
  '↦': '\\mapsto',
  '∈': '\\in',
  '√': '\\surd',
  '∞': '\\infty',
  '°': '^\\circ',
  '′': "'",
  '⟂': '\\perp',
  '∘': '\\circ',
  '≡': '\\equiv',
  '✓': '\\checkmark',
  ℝ: '\\mathbb{R}',
};

const SUB = '₀₁₂₃₄₅₆₇₈₉';
const SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const SCRIPT_RUN = /[₀-₉₊₋]+|[⁰¹²³⁴-⁹⁺⁻]+/gu;
const SCRIPT_CHAR = /[₀-₉₊₋⁰¹²³⁴-⁹⁺⁻]/u;

/** A run of Unicode sub- or superscripts as one TeX script: ₀₃ is _{03}, ⁻¹ is ^{-1}. */
function script(run: string): string {
  const sub = SUB.includes(run[0] ?? '') || run[0] === '₊' || run[0] === '₋';
  const digits = [...run]
    .map((c) => {
      if (c === '₋' || c === '⁻') return '-';
      if (c === '₊' || c === '⁺') return '+';
      return String(sub ? SUB.indexOf(c) : SUP.indexOf(c));
    })
    .join('');
  return `${sub ? '_' : '^'}{${digits}}`;
}

const CYRILLIC = /[\u0400-\u04ff]/u;
/** Cyrillic words and the spaces and punctuation between them. */
const CYRILLIC_RUN = /[\u0400-\u04ff](?:[\u0400-\u04ff ,.-]*[\u0400-\u04ff])?/gu;

/** True when pdfLaTeX with T2A and T1 (both loaded, latexExport.ts) sets the character as text. */
export function isTextChar(c: string): boolean {
  return (c >= ' ' && c <= '~') || c in TYPOGRAPHY || CYRILLIC.test(c);
}

/** True for every character latexText converts (to text or to maths). */
export function isKnownChar(c: string): boolean {
  return isTextChar(c) || c in SYMBOLS || SCRIPT_CHAR.test(c) || c === '\n' || c === '\u0304';
}

/**
 * Page text as LaTeX text: reserved characters escaped, symbols (φ, ⁻¹, ×, …) as inline maths.
 * `cyrillic` says the document is Russian; in another, Cyrillic words (an article's title) are
 * set in \foreignlanguage{russian}. A character that pdfLaTeX could not set becomes a visible `?`
 * rather than an error, which the tests keep from happening.
 */
export function latexText(text: string, cyrillic: boolean): string {
  const out: string[] = [];
  let math: string[] = [];
  const flush = () => {
    if (math.length > 0) out.push(`$${math.join(' ')}$`);
    math = [];
  };
  const pieces = text.replace(/\s+/g, ' ').split(/([₀-₉₊₋]+|[⁰¹²³⁴-⁹⁺⁻]+|[A-Za-z]\u0304)/u);
  pieces.forEach((piece, i) => {
    if (i % 2 === 1) {
      math.push(piece.endsWith('\u0304') ? `\\bar{${piece[0]}}` : script(piece));
      return;
    }
    for (const c of piece) {
      const symbol = SYMBOLS[c];
      if (symbol !== undefined) {
        math.push(symbol);
        continue;
      }
      flush();
      out.push(RESERVED[c] ?? TYPOGRAPHY[c] ?? (isTextChar(c) ? c : '?'));
    }
  });
  flush();
  const latex = out.join('');
  return cyrillic
    ? latex
    : latex.replace(CYRILLIC_RUN, (run) => `\\foreignlanguage{russian}{${run}}`);
}

/**
 * KaTeX's TeX as LaTeX's: `\textcolor{#3fcf6a}{…}` becomes xcolor's `\textcolor[HTML]{3FCF6A}{…}`,
 * and a symbol written as Unicode outside `\text{…}` becomes its command. The colours must already
 * be the palette's values (pageTex), not roles.
 */
export function latexMath(tex: string, cyrillic: boolean): string {
  const colored = tex.replace(
    /\\textcolor\{#([0-9a-fA-F]{6})\}/g,
    (_, hex: string) => `\\textcolor[HTML]{${hex.toUpperCase()}}`,
  );
  // Unicode symbols become commands outside \text{…}, whose body is text, set as text.
  return colored
    .split(/(\\text\{[^{}]*\})/)
    .map((part, i) =>
      i % 2 === 1
        ? `\\text{${latexText(part.slice(6, -1), cyrillic)}}`
        : part
            .replace(SCRIPT_RUN, script)
            .replace(/[^ -~\s]/gu, (c) => (SYMBOLS[c] ? `${SYMBOLS[c]} ` : c)),
    )
    .join('');
}
