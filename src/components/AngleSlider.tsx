import { useId } from 'react';
import { parseDegrees } from '../state/inputs';
import { angleDegrees, formatAngle, formatNumber } from './format';
import { useDraft } from './useDraft';
import { useT } from './useT';

interface AngleSliderProps {
  /** The quaternion angle in radians, in (−π, π]. */
  readonly value: number;
  readonly onChange: (rad: number) => void;
  /** The accessible name, e.g. "Quaternion angle φ of q". */
  readonly label: string;
  /** The symbol, e.g. "φ". */
  readonly symbol: string;
  readonly color: string;
  /**
   * Show "rotation angle 2φ" under the slider: only where this quaternion acts by conjugation
   * (q p q⁻¹ turns by 2φ). Left and right multiplication turn by the angle itself.
   */
  readonly rotationNote?: boolean;
}

/**
 * A controlled angle control: a slider from −180° to 180° (arrow keys step 1°, Page keys a tenth of the range, 36°)
 * and a box to type a value of any size, reduced exactly (parseDegrees). Typed text that is not
 * an angle shows why and changes nothing; the box and its message follow the slider.
 */
export function AngleSlider(props: AngleSliderProps) {
  const { value, onChange, label, symbol, color, rotationNote = false } = props;
  const t = useT();
  const id = useId();
  const draft = useDraft(value, parseDegrees, onChange);
  // Rounded as shown, and a half turn always at +180 (the link's wrap is (−180, 180]).
  const degrees = angleDegrees(value, 1);

  return (
    <div className="angle-control">
      <label htmlFor={`${id}-range`} className="control-label">
        <span className="swatch" style={{ background: color }} aria-hidden="true" />
        {label}
      </label>
      <div className="angle-row">
        <input
          id={`${id}-range`}
          type="range"
          min={-180}
          max={180}
          step={1}
          value={angleDegrees(value, 0)}
          aria-valuetext={formatAngle(value)}
          onChange={(e) => onChange((Number(e.currentTarget.value) * Math.PI) / 180)}
        />
        <form onSubmit={draft.submit} className="angle-form">
          <input
            ref={draft.inputRef}
            className="number-input"
            inputMode="decimal"
            aria-label={t('control.angleInput', { name: symbol })}
            aria-invalid={draft.error !== null}
            aria-describedby={draft.error ? `${id}-error` : undefined}
            value={draft.text ?? formatNumber(degrees, 1).replace('\u2212', '-')}
            onChange={(e) => draft.edit(e.currentTarget.value)}
            onBlur={() => draft.submit()}
          />
          <span aria-hidden="true">°</span>
        </form>
      </div>
      {rotationNote && (
        <div className="hint">
          {t('control.rotationNote', { name: symbol, value: formatAngle(2 * value) })}
        </div>
      )}
      {draft.error && (
        <div id={`${id}-error`} role="alert" className="input-error">
          {t(draft.error.key, draft.error.vars)}
        </div>
      )}
    </div>
  );
}
