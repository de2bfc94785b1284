import { angleDegrees } from '../../components/format';
import { InlineProse } from '../../components/InlineProse';
import { NumberSlider } from '../../components/NumberSlider';
import { parseInline } from '../../components/prose';
import { useT } from '../../components/useT';
import { absComplex, complex, degToRad, fromPolarComplex } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { parseDegreesText } from '../../state/inputs';
import { resetChoices } from '../../state/store';
import { complexState, MAX_MODULUS, setComplex, setComplexAngle, setComplexView } from './state';

type Which = 'z1' | 'z2';

/** r and φ of one factor. At r = 0 the factor has no angle; the slice keeps the last one. */
function FactorControls({ which, name, color }: { which: Which; name: string; color: string }) {
  const t = useT();
  const z = complexState.use((s) => s[which]);
  const angle = complexState.use((s) => s[`${which}Angle`]);
  const r = absComplex(z);
  return (
    <fieldset className="complex-factor">
      <legend className="control-label">
        <span className="swatch" style={{ background: color }} aria-hidden="true" />
        {t('complex.factor', { name })}
      </legend>
      <NumberSlider
        label={t('complex.modulus', { name })}
        inputLabel={t('complex.modulusInput', { name })}
        value={r}
        min={0}
        max={MAX_MODULUS}
        step={0.01}
        digits={2}
        onChange={(modulus) => setComplex(which, fromPolarComplex(modulus, angle))}
      />
      <NumberSlider
        label={t('complex.angle', { name })}
        inputLabel={t('complex.angleInput', { name })}
        value={angleDegrees(angle, 1)}
        min={-180}
        max={180}
        step={1}
        digits={1}
        unit="°"
        parse={parseDegreesText}
        onChange={(deg) => setComplexAngle(which, degToRad(deg))}
      />
    </fieldset>
  );
}

/** The two factors, a few telling choices of z₂, and what the plane shows. */
export function ComplexControls() {
  const t = useT();
  const showConjugates = complexState.use((s) => s.conjugates);
  const showEuler = complexState.use((s) => s.euler);
  return (
    <>
      <FactorControls which="z1" name="z₁" color={PALETTE.q} />
      <FactorControls which="z2" name="z₂" color={PALETTE.p} />
      <fieldset>
        <legend className="control-label">{t('complex.presets')}</legend>
        <div className="button-row wrap">
          <button type="button" onClick={() => setComplex('z2', complex(0, 1))}>
            {t('complex.presetI')}
          </button>
          <button type="button" onClick={() => setComplex('z2', complex(-1, 0))}>
            {t('complex.presetMinusOne')}
          </button>
          <button
            type="button"
            onClick={() => {
              const z1 = complexState.get().z1;
              setComplex('z2', complex(z1.re, -z1.im));
            }}
          >
            {t('complex.presetConjugate')}
          </button>
          <button type="button" onClick={resetChoices}>
            {t('control.reset')}
          </button>
        </div>
      </fieldset>
      <fieldset className="toggles">
        <legend className="control-label">{t('control.show')}</legend>
        <label className="toggle">
          <input
            type="checkbox"
            checked={showConjugates}
            onChange={(e) => setComplexView({ conjugates: e.currentTarget.checked })}
          />
          {t('complex.showConjugates')}
        </label>
        <label className="toggle">
          <input
            type="checkbox"
            checked={showEuler}
            onChange={(e) => setComplexView({ euler: e.currentTarget.checked })}
          />
          <InlineProse pieces={parseInline(t('complex.showEuler'))} />
        </label>
      </fieldset>
    </>
  );
}
