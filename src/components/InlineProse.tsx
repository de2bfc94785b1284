import { Formula } from './Formula';
import { type InlinePiece, texFallback } from './prose';

/** Words, inline math (`$…$`) and code (`` `…` ``), as parsed by `parseInline`. */
export function InlineProse({ pieces }: { readonly pieces: readonly InlinePiece[] }) {
  return (
    <>
      {pieces.map((piece, i) =>
        piece.kind === 'text' ? (
          piece.text
        ) : piece.kind === 'code' ? (
          // biome-ignore lint/suspicious/noArrayIndexKey: the pieces of one fixed text, in order
          <code key={i} className="prose-code">
            {piece.text}
          </code>
        ) : (
          // biome-ignore lint/suspicious/noArrayIndexKey: the pieces of one fixed text, in order
          <Formula key={i} tex={piece.tex} fallback={texFallback(piece.tex)} />
        ),
      )}
    </>
  );
}
