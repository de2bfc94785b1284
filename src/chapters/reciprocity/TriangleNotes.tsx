import { Prose } from '../../components/Prose';
import { vecTex } from '../../components/prose';
import { useT } from '../../components/useT';
import type { Derived } from '../../quaternion';
import { triangleOf } from './model';

/** Says in words what the drawing of a degenerate spherical triangle cannot. */
export function TriangleNotes({ d }: { readonly d: Derived }) {
  const t = useT();
  const { missing, sides } = triangleOf(d);
  const notes = [
    ...missing.map((name) => t('reciprocity.noDirection', { name, vec: vecTex(name) })),
    ...sides
      .filter((s) => s.kind === 'same' || s.kind === 'opposite')
      .map((s) =>
        t(s.kind === 'same' ? 'reciprocity.same' : 'reciprocity.opposite', {
          from: vecTex(s.from),
          to: vecTex(s.to),
        }),
      ),
  ];
  return (
    <>
      {notes.map((note) => (
        <p key={note} className="degenerate" role="note">
          <Prose text={note} />
        </p>
      ))}
    </>
  );
}
