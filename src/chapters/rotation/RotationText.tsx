import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { ZeroPartNote } from '../../components/ZeroPartNote';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import {
  frameFormulas,
  passiveFrameFormula,
  passiveWorldFormulas,
  stepFormulas,
  worldFormulas,
} from './formulas';
import { rotationView, stepIn } from './model';
import { useConjStep } from './state';

/** The texts that say something else when the frame turns (the passive sense, q⁻¹ p q). */
const PASSIVE = {
  try: 'rotation.passive.try',
  predict: 'rotation.passive.predict',
  answer: 'rotation.passive.answer',
  notice: 'rotation.passive.notice',
  why: 'rotation.passive.why',
  world: 'rotation.passive.formulas.world',
} as const;

const ACTIVE = {
  try: 'rotation.try',
  predict: 'rotation.predict',
  answer: 'rotation.answer',
  notice: 'rotation.notice',
  why: 'rotation.why',
  world: 'rotation.formulas.world',
} as const;

/**
 * What to try, a prediction to check, what to notice and why; then the live formulas. In the
 * passive sense a note first says what q⁻¹ p q means, and the texts and formulas follow it.
 */
export function RotationText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const sense = useStore((s) => s.sense);
  const passive = sense === 'passive';
  const step = stepIn(useConjStep(), sense);
  const view = rotationView(d, phi);
  const keys = passive ? PASSIVE : ACTIVE;
  const world = passive ? passiveWorldFormulas(d, phi) : worldFormulas(d, phi);
  const frame = frameFormulas(view, phi);
  // Passive: q and p in the frame as (6.16) and (6.29) give them, then q⁻¹ p q in place of (6.28).
  const inFrame = passive
    ? [...frame.filter((f) => f.cite !== '6.28'), passiveFrameFormula(view, phi)]
    : frame;
  return (
    <div className="explanation">
      {passive && (
        <p className="rotation-passive-note" data-testid="rotation-passive-note">
          <Prose text={t('rotation.passive.note')} />
        </p>
      )}
      <p>
        <Prose text={t(keys.try)} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t(keys.predict)} />
        </p>
        {revealed ? (
          <p className="answer" role="status">
            <Prose text={t(keys.answer)} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('rotation.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t(keys.notice)} />
      </p>
      <p>
        <Prose text={t(keys.why)} />
      </p>
      <div className="rotation-formulas">
        <p>
          <Prose text={t(keys.world)} />
        </p>
        {world.map((f) => (
          <Formula key={f.key} tex={f.tex} cite={f.cite} display />
        ))}
        <p>
          <Prose text={t('rotation.formulas.frame')} />
        </p>
        {inFrame.map((f) => (
          <Formula key={f.key} tex={f.tex} cite={f.cite} display />
        ))}
        {view.frame.theta03 === null && <ZeroPartNote name="p" />}
        {step > 0 && (
          <>
            <p>
              <Prose text={t('rotation.formulas.steps')} />
            </p>
            {stepFormulas(view, phi).map((f) => (
              <Formula key={f.key} tex={f.tex} cite={f.cite} display />
            ))}
          </>
        )}
      </div>
    </div>
  );
}
