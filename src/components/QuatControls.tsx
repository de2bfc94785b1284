import { PALETTE } from '../scene/palette';
import { type AngleId, setAngle, setAxis, setPlaying, useStore } from '../state/store';
import { AngleSlider } from './AngleSlider';
import { AxisControl } from './AxisControl';
import { PlayButton } from './PlayButton';
import { useT } from './useT';

const SPEC = {
  q: { angle: 'phi', axis: 'n', symbol: 'φ', label: 'control.phi', color: PALETTE.q },
  p: { angle: 'theta', axis: 'm', symbol: 'θ', label: 'control.theta', color: PALETTE.p },
} as const;

interface QuatControlsProps {
  /** Which factor: q = cos φ + n sin φ, or p = cos θ + m sin θ. */
  readonly which: 'q' | 'p';
  /** Hide the axis controls (when the chapter fixes the axis or does not need it). */
  readonly withAxis?: boolean;
}

/** The angle (with play), and the axis, of one factor. */
export function QuatControls({ which, withAxis = true }: QuatControlsProps) {
  const t = useT();
  const spec = SPEC[which];
  const angleId: AngleId = spec.angle;
  const angle = useStore((s) => s[spec.angle]);
  const axis = useStore((s) => s[spec.axis]);
  const playing = useStore((s) => s.playing[angleId]);
  return (
    <div className="quat-controls">
      <AngleSlider
        value={angle}
        onChange={(v) => setAngle(angleId, v)}
        label={t(spec.label)}
        symbol={spec.symbol}
        color={spec.color}
      />
      <PlayButton
        playing={playing}
        onToggle={() => setPlaying(angleId, !playing)}
        playLabel={t('control.play', { name: spec.symbol })}
        pauseLabel={t('control.pause', { name: spec.symbol })}
      />
      {withAxis && (
        <AxisControl
          value={axis}
          onChange={(v) => setAxis(spec.axis, v)}
          name={which}
          color={spec.color}
        />
      )}
    </div>
  );
}
