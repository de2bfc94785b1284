import { formatAngle } from '../../components/format';
import { useT } from '../../components/useT';
import { useLiveState } from '../../state/live';
import { stepAngle } from '../../state/store';
import { setNegate, useNegate } from './state';

/** Show −q beside q, and turn q into −q by adding 180° to φ (the button says where φ goes). */
export function NegateControls() {
  const t = useT();
  const negate = useNegate();
  // Where the button takes φ, wrapped as the slider shows it.
  const result = formatAngle(useLiveState((s) => s.phi) + Math.PI);
  return (
    <fieldset className="unit-negate">
      <legend className="control-label">{t('unit.negate.legend')}</legend>
      <div className="button-row wrap">
        <button type="button" aria-pressed={negate} onClick={() => setNegate(!negate)}>
          {t('unit.negate.show')}
        </button>
        <button type="button" onClick={() => stepAngle('phi', Math.PI)}>
          {t('unit.negate.halfTurn', { result })}
        </button>
      </div>
      <p className="hint">{t('unit.negate.hint')}</p>
    </fieldset>
  );
}
