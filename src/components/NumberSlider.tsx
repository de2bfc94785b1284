import { useId } from 'react';
import { type Parsed, parseNumber } from '../state/inputs';
import { formatNumber } from './format';
import { useDraft } from './useDraft';
import { useT } from './useT';

interface NumberSliderProps {
  /** The accessible name of the slider; the typed box is named by `inputLabel`. */
  readonly label: string;
  readonly inputLabel: string;
  readonly value: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** Decimals shown in the box and the value text. */
  readonly digits: number;
  /** Shown after the number, e.g. "°". */
  readonly unit?: string;
  readonly color?: string;
  readonly onChange: (value: number) => void;
  /** How typed text is read (default parseNumber); an angle passes parseDegreesText. */
  readonly parse?: (text: string) => Parsed<number>;
}

/**
 * A controlled number: a slider and a box to type into. Typed values are read by `parse` and
 * clamped to [min, max]; text that is not a number shows why and changes nothing. The box and
 * its message follow the slider.
 */
export function NumberSlider(props: NumberSliderProps) {
  const { label, inputLabel, value, min, max, step, digits, unit = '', color, onChange } = props;
  const parse = props.parse ?? parseNumber;
  const t = useT();
  const id = useId();
  const clamp = (v: number) => Math.min(max, Math.max(min, v));
  const draft = useDraft(value, parse, (v: number) => onChange(clamp(v)));

  return (
    <div className="complex-number-slider">
      <label htmlFor={`${id}-range`} className="control-label">
        {color && <span className="swatch" style={{ background: color }} aria-hidden="true" />}
        {label}
      </label>
      <div className="angle-row">
        <input
          id={`${id}-range`}
          type="range"
          min={min}
          max={max}
          step={step}
          value={clamp(value)}
          aria-valuetext={`${formatNumber(value, digits)}${unit}`}
          onChange={(e) => onChange(Number(e.currentTarget.value))}
        />
        <form onSubmit={draft.submit} className="angle-form">
          <input
            ref={draft.inputRef}
            className="number-input"
            inputMode="decimal"
            aria-label={inputLabel}
            aria-invalid={draft.error !== null}
            aria-describedby={draft.error ? `${id}-error` : undefined}
            value={draft.text ?? formatNumber(value, digits).replace('\u2212', '-')}
            onChange={(e) => draft.edit(e.currentTarget.value)}
            onBlur={() => draft.submit()}
          />
          {unit && <span aria-hidden="true">{unit}</span>}
        </form>
      </div>
      {draft.error && (
        <div id={`${id}-error`} role="alert" className="input-error">
          {t(draft.error.key, draft.error.vars)}
        </div>
      )}
    </div>
  );
}
