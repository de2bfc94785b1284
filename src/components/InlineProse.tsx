import { Formula } from './Formula';
import { type InlinePiece, texFallback } from './prose';

/** Words and inline math (`$…$`), as parsed by `parseInline`. */
export function InlineProse({ pieces }: { readonly pieces: readonly InlinePiece[] }) {
  return (
    <>
      {pieces.map((piece, i) =>
        piece.kind === 'text' ? (
          piece.text
        ) : (
          // biome-ignore lint/suspicious/noArrayIndexKey: the pieces of one fixed text, in order
          <Formula key={i} tex={piece.tex} fallback={texFallback(piece.tex)} />
        ),
      )}
    </>
  );
}
