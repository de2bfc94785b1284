import { useT } from '../../components/useT';
import { stepAngle } from '../../state/store';
import { setNegate, useNegate } from './state';

/** Show −q beside q, and turn q into −q by adding 180° to φ. */
export function NegateControls() {
  const t = useT();
  const negate = useNegate();
  return (
    <fieldset className="unit-negate">
      <legend className="control-label">{t('unit.negate.legend')}</legend>
      <div className="button-row wrap">
        <button type="button" aria-pressed={negate} onClick={() => setNegate(!negate)}>
          {t('unit.negate.show')}
        </button>
        <button type="button" onClick={() => stepAngle('phi', Math.PI)}>
          {t('unit.negate.halfTurn')}
        </button>
      </div>
      <p className="hint">{t('unit.negate.hint')}</p>
    </fieldset>
  );
}
