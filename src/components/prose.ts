/**
 * The small markup that chapter texts may hold, and its parser. A text is plain words with:
 * - `$…$`: inline TeX, typeset by KaTeX (for symbols such as `$\vec p$`);
 * - `[[id|label]]`: a glossary term, shown as `label` with the definition `glossary.id` a tap,
 *   hover or focus away; the label may hold `$…$`.
 * Nothing else is special, so a text without `$` or `[[` reads as it is written. The parser is
 * total: an unclosed `$` or `[[` is kept as the characters it is.
 */

/** The terms that have a definition in the dictionaries (`glossary.<id>`). */
export const GLOSSARY_IDS = ['vec', 'qframe', 'pframe', 'p03', 'theta03', 'dot', 'cross'] as const;
export type GlossaryId = (typeof GLOSSARY_IDS)[number];

export type InlinePiece =
  | { readonly kind: 'text'; readonly text: string }
  | { readonly kind: 'math'; readonly tex: string };

export type ProsePiece =
  | InlinePiece
  | { readonly kind: 'term'; readonly id: GlossaryId; readonly label: readonly InlinePiece[] };

function isGlossaryId(id: string): id is GlossaryId {
  return (GLOSSARY_IDS as readonly string[]).includes(id);
}

/** Splits words and `$…$` math; an unpaired `$` stays text. */
export function parseInline(text: string): InlinePiece[] {
  const pieces: InlinePiece[] = [];
  let rest = text;
  let words = '';
  for (;;) {
    const open = rest.indexOf('$');
    const close = open < 0 ? -1 : rest.indexOf('$', open + 1);
    if (close < 0) break;
    words += rest.slice(0, open);
    if (words) pieces.push({ kind: 'text', text: words });
    words = '';
    pieces.push({ kind: 'math', tex: rest.slice(open + 1, close) });
    rest = rest.slice(close + 1);
  }
  words += rest;
  if (words) pieces.push({ kind: 'text', text: words });
  return pieces;
}

/** `[[id|label]]`; the label may end in `]`, as in `[[cross|[u, v]]]`. */
const TERM = /\[\[(\w+)\|(.+?)\]\](?!\])/g;

/** Splits a text into words, math and glossary terms; an unknown term id is kept as text. */
export function parseProse(text: string): ProsePiece[] {
  const pieces: ProsePiece[] = [];
  let last = 0;
  for (const match of text.matchAll(TERM)) {
    const [whole, id = '', label = ''] = match;
    if (!isGlossaryId(id)) continue;
    pieces.push(...parseInline(text.slice(last, match.index)));
    pieces.push({ kind: 'term', id, label: parseInline(label) });
    last = match.index + whole.length;
  }
  pieces.push(...parseInline(text.slice(last)));
  return pieces;
}

/** The text with its markup taken out, as words: for a label or a test, never for display. */
export function proseToPlain(text: string): string {
  return parseProse(text)
    .flatMap((piece) => (piece.kind === 'term' ? piece.label : [piece]))
    .map((piece) => (piece.kind === 'text' ? piece.text : piece.tex))
    .join('');
}

/** The words of a text outside its math: what a test reads to find a raw symbol in prose. */
export function proseWords(text: string): string {
  return parseProse(text)
    .flatMap((piece) => (piece.kind === 'term' ? piece.label : [piece]))
    .map((piece) => (piece.kind === 'text' ? piece.text : ' '))
    .join('');
}

/**
 * A readable stand-in for short TeX until KaTeX has loaded: `\vec p` becomes p with an arrow
 * above (U+20D7), `\perp` becomes ⊥, `\cos` cos, `^{-1}` ⁻¹, braces and `_` go. Only for the few
 * macros prose uses.
 */
export function texFallback(tex: string): string {
  return tex
    .replace(/\\overrightarrow\{(\w+)\}/g, (_, body: string) => `${body}\u20d7`)
    .replace(/\\vec\s*\{?(\w)\}?/g, (_, body: string) => `${body}\u20d7`)
    .replace(/\\perp\s*/g, '⊥')
    .replace(/\\cdot\s*/g, '·')
    .replace(/\\times\s*/g, '×')
    .replace(/\\theta/g, 'θ')
    .replace(/\\varphi|\\phi/g, 'φ')
    .replace(/\\(cos|sin)\s*/g, '$1 ')
    .replace(/\\mapsto\s*/g, '↦ ')
    .replace(/\^\{-1\}/g, '⁻¹')
    .replace(/\^2/g, '²')
    .replace(/\\,/g, ' ')
    .replace(/[_{}]/g, '');
}

/** The TeX of the vector part of a named quaternion: `\vec q`, or `\overrightarrow{qp}` for a product. */
export function vecTex(name: string): string {
  return name.length > 1 ? `\\overrightarrow{${name}}` : `\\vec ${name}`;
}
