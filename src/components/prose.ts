/**
 * The small markup that chapter texts may hold, and its parser. A text is plain words with:
 * - `$…$`: inline TeX, typeset by KaTeX (for symbols such as `$\vec p$`);
 * - `` `…` ``: code, shown as written in a monospace font (for a call such as `` `q.invert()` ``);
 * - `[[id|label]]`: a glossary term, shown as `label` with the definition `glossary.id` a tap,
 *   hover or focus away; the label may hold `$…$`.
 * Nothing else is special, so a text without `$`, `` ` `` or `[[` reads as it is written. The
 * parser is total: an unclosed `$`, `` ` `` or `[[` is kept as the characters it is.
 */

/** The terms that have a definition in the dictionaries (`glossary.<id>`). */
export const GLOSSARY_IDS = ['vec', 'qframe', 'pframe', 'p03', 'theta03', 'dot', 'cross'] as const;
export type GlossaryId = (typeof GLOSSARY_IDS)[number];

export type InlinePiece =
  | { readonly kind: 'text'; readonly text: string }
  | { readonly kind: 'math'; readonly tex: string }
  | { readonly kind: 'code'; readonly text: string };

export type ProsePiece =
  | InlinePiece
  | { readonly kind: 'term'; readonly id: GlossaryId; readonly label: readonly InlinePiece[] };

function isGlossaryId(id: string): id is GlossaryId {
  return (GLOSSARY_IDS as readonly string[]).includes(id);
}

/** The first place in `text` from `from` where a `$…$` or `` `…` `` span opens and closes. */
function nextSpan(text: string, from: number) {
  for (let at = from; at < text.length; at++) {
    const mark = text[at];
    if (mark !== '$' && mark !== '`') continue;
    const close = text.indexOf(mark, at + 1);
    if (close >= 0) return { open: at, close, mark };
  }
  return null;
}

/** Splits words, `$…$` math and `` `…` `` code; an unpaired `$` or `` ` `` stays text. */
export function parseInline(text: string): InlinePiece[] {
  const pieces: InlinePiece[] = [];
  let last = 0;
  for (let span = nextSpan(text, 0); span; span = nextSpan(text, last)) {
    if (span.open > last) pieces.push({ kind: 'text', text: text.slice(last, span.open) });
    const body = text.slice(span.open + 1, span.close);
    pieces.push(span.mark === '$' ? { kind: 'math', tex: body } : { kind: 'code', text: body });
    last = span.close + 1;
  }
  if (last < text.length) pieces.push({ kind: 'text', text: text.slice(last) });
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
    .map((piece) => (piece.kind === 'math' ? piece.tex : piece.text))
    .join('');
}

/** The words of a text outside its math and code: what a test reads to find a raw symbol in prose. */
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
