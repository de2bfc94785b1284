import { useId } from 'react';
import { formatNumber } from './format';

interface CompactSliderProps {
  /** The accessible name: the same as the full control's, which is hidden meanwhile. */
  readonly label: string;
  /** What the bar shows of the name, e.g. "φ". */
  readonly symbol: string;
  readonly color: string;
  /** In degrees, in [−180, 180]. */
  readonly degrees: number;
  /** Said by assistive technology for the value, e.g. "40.0°". */
  readonly valueText: string;
  readonly onChange: (degrees: number) => void;
}

/**
 * One angle slider for the phone's bar below the figure: the symbol, the slider and its value on
 * one line, at a finger's height. The box to type a value is in the full controls.
 */
export function CompactSlider({
  label,
  symbol,
  color,
  degrees,
  valueText,
  onChange,
}: CompactSliderProps) {
  const id = useId();
  return (
    <div className="compact-slider">
      <label htmlFor={id} className="compact-symbol">
        <span className="swatch" style={{ background: color }} aria-hidden="true" />
        <span aria-hidden="true">{symbol}</span>
        <span className="visually-hidden">{label}</span>
      </label>
      <input
        id={id}
        type="range"
        min={-180}
        max={180}
        step={1}
        value={degrees}
        aria-valuetext={valueText}
        onChange={(e) => onChange(Number(e.currentTarget.value))}
      />
      <output htmlFor={id} className="compact-value mono" aria-hidden="true">
        {formatNumber(degrees, 1)}°
      </output>
    </div>
  );
}
