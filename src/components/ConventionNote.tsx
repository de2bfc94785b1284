import { useStore } from '../state/store';
import { useT } from './useT';

/**
 * Over a chapter's readouts, when the reader has chosen JPL's product or the passive sense and
 * the chapter does not follow it (its manifest's `follows`): products are named in JPL's way
 * while the formulas stay Hamilton's, or the picture stays active. A chapter that follows a
 * convention explains it in its own words.
 */
export function ConventionNote({
  follows = [],
}: {
  readonly follows?: readonly ('product' | 'sense')[] | undefined;
}) {
  const t = useT();
  const jpl = useStore((s) => s.product === 'jpl');
  const passive = useStore((s) => s.sense === 'passive');
  // A chapter that follows a convention says itself what it changes there.
  const jplHere = jpl && !follows.includes('product');
  const passiveHere = passive && !follows.includes('sense');
  if (!jplHere && !passiveHere) return null;
  return (
    <div className="convention-note" role="note" data-testid="convention-note">
      {jplHere && <p>{`${t('conv.note.jpl')} ${t('conv.note.jplHamiltonFormulas')}`}</p>}
      {passiveHere && <p>{t('conv.note.passive')}</p>}
    </div>
  );
}
