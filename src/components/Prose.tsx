import { useMemo } from 'react';
import { GlossaryTerm } from './GlossaryTerm';
import { InlineProse } from './InlineProse';
import { type InlinePiece, parseProse, texFallback } from './prose';

/** A term's accessible name when its label holds math (typeset math names no button). */
function termName(label: readonly InlinePiece[]): string | undefined {
  if (!label.some((p) => p.kind === 'math')) return undefined;
  return label.map((p) => (p.kind === 'math' ? texFallback(p.tex) : p.text)).join('');
}

/**
 * A chapter's text with its markup (`prose.ts`): words, inline math and glossary terms. Put it
 * inside the element that holds the text, as in `<p><Prose text={t('left.why')} /></p>`.
 */
export function Prose({ text }: { readonly text: string }) {
  // The pieces of one text never move, so their place in it is their key.
  const pieces = useMemo(() => parseProse(text).map((piece, at) => ({ piece, at })), [text]);
  return (
    <>
      {pieces.map(({ piece, at }) =>
        piece.kind === 'term' ? (
          <GlossaryTerm key={at} id={piece.id} name={termName(piece.label)}>
            <InlineProse pieces={piece.label} />
          </GlossaryTerm>
        ) : (
          <InlineProse key={at} pieces={[piece]} />
        ),
      )}
    </>
  );
}
