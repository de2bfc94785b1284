import { type FormEvent, useId, useState } from 'react';
import { parseNumber } from '../state/inputs';
import { formatNumber } from './format';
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
}

/**
 * A controlled number: a slider and a box to type into. Typed values are clamped to
 * [min, max]; text that is not a number shows why and changes nothing.
 */
export function NumberSlider(props: NumberSliderProps) {
  const { label, inputLabel, value, min, max, step, digits, unit = '', color, onChange } = props;
  const t = useT();
  const id = useId();
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);
  const clamp = (v: number) => Math.min(max, Math.max(min, v));

  const submit = (event: FormEvent) => {
    event.preventDefault();
    if (draft === null) return;
    const parsed = parseNumber(draft);
    if (parsed.ok) {
      setError(null);
      setDraft(null);
      onChange(clamp(parsed.value));
    } else {
      setError(t(parsed.error, parsed.vars));
    }
  };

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
        <form onSubmit={submit} className="angle-form">
          <input
            className="number-input"
            inputMode="decimal"
            aria-label={inputLabel}
            aria-invalid={error !== null}
            aria-describedby={error ? `${id}-error` : undefined}
            value={draft ?? formatNumber(value, digits).replace('\u2212', '-')}
            onChange={(e) => setDraft(e.currentTarget.value)}
            onBlur={submit}
          />
          {unit && <span aria-hidden="true">{unit}</span>}
        </form>
      </div>
      {error && (
        <div id={`${id}-error`} role="alert" className="input-error">
          {error}
        </div>
      )}
    </div>
  );
}
