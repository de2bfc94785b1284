import { CompactSlider } from '../../components/CompactSlider';
import { angleDegrees, formatAngle } from '../../components/format';
import { useT } from '../../components/useT';
import { ANGLE_SYMBOLS, AXIS_COLORS } from './colors';
import { angleLabel, chooseAngle, useAngle } from './EulerControls';
import type { AxisLetter } from './model';
import { useEuler } from './state';

/** On a phone, beside the picture: the middle angle, the one that brings the lock. */
export function EulerCompact() {
  const t = useT();
  const order = useEuler((s) => s.order);
  const frame = useEuler((s) => s.frame);
  const value = useAngle(1);
  return (
    <CompactSlider
      label={angleLabel(t, order, frame, 1)}
      symbol={ANGLE_SYMBOLS[1]}
      color={AXIS_COLORS[order[1] as AxisLetter]}
      degrees={angleDegrees(value, 0)}
      valueText={formatAngle(value)}
      onChange={(deg) => chooseAngle(1, (deg * Math.PI) / 180)}
    />
  );
}
