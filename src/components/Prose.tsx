import { useMemo } from 'react';
import { GlossaryTerm } from './GlossaryTerm';
import { InlineProse } from './InlineProse';
import { parseProse } from './prose';

/**
 * A chapter's text with its markup (`prose.ts`): words, inline math and glossary terms. Put it
 * inside the element that holds the text, as in `<p><Prose text={t('left.why')} /></p>`.
 */
export function Prose({ text }: { readonly text: string }) {
  const pieces = useMemo(() => parseProse(text), [text]);
  return (
    <>
      {pieces.map((piece, i) =>
        piece.kind === 'term' ? (
          // biome-ignore lint/suspicious/noArrayIndexKey: the pieces of one fixed text, in order
          <GlossaryTerm key={i} id={piece.id}>
            <InlineProse pieces={piece.label} />
          </GlossaryTerm>
        ) : (
          // biome-ignore lint/suspicious/noArrayIndexKey: the pieces of one fixed text, in order
          <InlineProse key={i} pieces={[piece]} />
        ),
      )}
    </>
  );
}
