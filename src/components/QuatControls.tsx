import { PALETTE } from '../scene/palette';
import { useLiveState } from '../state/live';
import { type AngleId, setAngle, setAxis, setPlaying, useStore } from '../state/store';
import { AngleSlider } from './AngleSlider';
import { AxisControl } from './AxisControl';
import { PlayButton } from './PlayButton';
import { useT } from './useT';
import './QuatControls.css';

const SPEC = {
  q: { angle: 'phi', axis: 'n', symbol: 'φ', label: 'control.phi', color: PALETTE.q },
  p: { angle: 'theta', axis: 'm', symbol: 'θ', label: 'control.theta', color: PALETTE.p },
} as const;

interface QuatControlsProps {
  /** Which factor: q = cos φ + n sin φ, or p = cos θ + m sin θ. */
  readonly which: 'q' | 'p';
  /** Hide the axis controls (when the chapter fixes the axis or does not need it). */
  readonly withAxis?: boolean;
  /** Name the rotation angle twice the quaternion's under its slider (conjugation chapters). */
  readonly rotationNote?: boolean;
}

/**
 * The angle (with play), and the axis, of one factor. Each part follows only its own slice of
 * the store, so a playing angle re-renders its slider and nothing else.
 */
export function QuatControls({ which, withAxis = true, rotationNote = false }: QuatControlsProps) {
  return (
    <div className="quat-controls">
      <FactorAngle which={which} rotationNote={rotationNote} />
      <FactorPlay which={which} />
      {withAxis && <FactorAxis which={which} />}
    </div>
  );
}

function FactorAngle(props: { readonly which: 'q' | 'p'; readonly rotationNote: boolean }) {
  const { which, rotationNote } = props;
  const t = useT();
  const spec = SPEC[which];
  // While its angle plays, a slider follows the live state at its calm rate (state/live.ts):
  // re-rendering it on every frame halved the scene's frame rate in software rendering. A drag
  // of θ while φ plays writes the store, and so is shown at once.
  const angle = useLiveState((s) => s[spec.angle]);
  return (
    <AngleSlider
      value={angle}
      onChange={(v) => setAngle(spec.angle, v)}
      label={t(spec.label)}
      symbol={spec.symbol}
      color={spec.color}
      rotationNote={rotationNote}
    />
  );
}

function FactorPlay({ which }: { readonly which: 'q' | 'p' }) {
  const t = useT();
  const spec = SPEC[which];
  const angleId: AngleId = spec.angle;
  const playing = useStore((s) => s.playing[angleId]);
  return (
    <PlayButton
      playing={playing}
      onToggle={() => setPlaying(angleId, !playing)}
      playLabel={t('control.play', { name: spec.symbol })}
      pauseLabel={t('control.pause', { name: spec.symbol })}
    />
  );
}

function FactorAxis({ which }: { readonly which: 'q' | 'p' }) {
  const spec = SPEC[which];
  const axis = useStore((s) => s[spec.axis]);
  return (
    <AxisControl
      value={axis}
      onChange={(v) => setAxis(spec.axis, v)}
      name={which}
      color={spec.color}
    />
  );
}
