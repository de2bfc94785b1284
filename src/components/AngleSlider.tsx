import { type FormEvent, useId, useState } from 'react';
import { radToDeg } from '../quaternion';
import { parseDegrees } from '../state/inputs';
import { formatDegrees, formatNumber } from './format';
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
}

/**
 * A controlled angle control: a slider from −180° to 180° (arrow keys step 1°, Page keys a tenth of the range, 36°)
 * and a box to type a value. Typed text that is not an angle shows why and changes nothing.
 */
export function AngleSlider({ value, onChange, label, symbol, color }: AngleSliderProps) {
  const t = useT();
  const id = useId();
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);
  const degrees = radToDeg(value);

  const submit = (event: FormEvent) => {
    event.preventDefault();
    if (draft === null) return;
    const parsed = parseDegrees(draft);
    if (parsed.ok) {
      setError(null);
      setDraft(null);
      onChange(parsed.value);
    } else {
      setError(t(parsed.error, parsed.vars));
    }
  };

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
          value={Math.round(degrees * 10) / 10}
          aria-valuetext={formatDegrees(value)}
          onChange={(e) => onChange((Number(e.currentTarget.value) * Math.PI) / 180)}
        />
        <form onSubmit={submit} className="angle-form">
          <input
            className="number-input"
            inputMode="decimal"
            aria-label={t('control.angleInput', { name: symbol })}
            aria-invalid={error !== null}
            aria-describedby={error ? `${id}-error` : undefined}
            value={draft ?? formatNumber(degrees, 1).replace('\u2212', '-')}
            onChange={(e) => setDraft(e.currentTarget.value)}
            onBlur={submit}
          />
          <span aria-hidden="true">°</span>
        </form>
      </div>
      <div className="hint">
        {t('control.rotationNote', { name: symbol, value: formatDegrees(2 * value) })}
      </div>
      {error && (
        <div id={`${id}-error`} role="alert" className="input-error">
          {error}
        </div>
      )}
    </div>
  );
}
