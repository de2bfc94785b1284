import { useId } from 'react';
import { axisFromSpherical, radToDeg, sphericalFromAxis, type Vec3 } from '../quaternion';
import { parseAxis } from '../state/inputs';
import { formatNumber } from './format';
import { useDraft } from './useDraft';
import { useT } from './useT';
import './AxisControl.css';

interface AxisControlProps {
  /** A unit vector. */
  readonly value: Vec3;
  readonly onChange: (axis: Vec3) => void;
  /** The name of the quaternion whose axis this is, e.g. "q". */
  readonly name: string;
  readonly color: string;
}

function plain(v: Vec3): string {
  return [v.x, v.y, v.z].map((c) => formatNumber(c, 3).replace('\u2212', '-')).join(' ');
}

/**
 * An axis set three ways: azimuth and elevation sliders, or typed "x y z", applied with Enter,
 * the button or on leaving the box. A zero or malformed axis is refused with a message, and
 * the axis stays as it was. The box and its message follow the sliders.
 */
export function AxisControl({ value, onChange, name, color }: AxisControlProps) {
  const t = useT();
  const id = useId();
  const { azimuth, elevation } = sphericalFromAxis(value);
  const draft = useDraft(value, parseAxis, onChange);

  return (
    <fieldset className="axis-control">
      <legend className="control-label">
        <span className="swatch" style={{ background: color }} aria-hidden="true" />
        {t('control.axisOf', { name })}
      </legend>
      <label className="axis-slider">
        <span>{t('control.azimuthShort')}</span>
        <input
          type="range"
          min={-180}
          max={180}
          step={1}
          value={Math.round(radToDeg(azimuth))}
          aria-label={t('control.azimuth', { name })}
          aria-valuetext={`${Math.round(radToDeg(azimuth))}°`}
          onChange={(e) =>
            onChange(axisFromSpherical((Number(e.currentTarget.value) * Math.PI) / 180, elevation))
          }
        />
      </label>
      <label className="axis-slider">
        <span>{t('control.elevationShort')}</span>
        <input
          type="range"
          min={-90}
          max={90}
          step={1}
          value={Math.round(radToDeg(elevation))}
          aria-label={t('control.elevation', { name })}
          aria-valuetext={`${Math.round(radToDeg(elevation))}°`}
          onChange={(e) =>
            onChange(axisFromSpherical(azimuth, (Number(e.currentTarget.value) * Math.PI) / 180))
          }
        />
      </label>
      <form className="axis-form" onSubmit={draft.submit}>
        <input
          ref={draft.inputRef}
          id={`${id}-xyz`}
          className="number-input wide"
          aria-label={t('control.axisTyped', { name })}
          aria-invalid={draft.error !== null}
          aria-describedby={draft.error ? `${id}-error` : undefined}
          value={draft.text ?? plain(value)}
          onChange={(e) => draft.edit(e.currentTarget.value)}
          onBlur={() => draft.submit()}
        />
        <button type="submit">{t('control.apply')}</button>
      </form>
      {draft.error && (
        <div id={`${id}-error`} role="alert" className="input-error">
          {t(draft.error.key, draft.error.vars)}
        </div>
      )}
    </fieldset>
  );
}
