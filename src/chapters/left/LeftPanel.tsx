import { AngleSlider } from '../../components/AngleSlider';
import { AxisControl } from '../../components/AxisControl';
import { PlayButton } from '../../components/PlayButton';
import { SpeedControl } from '../../components/SpeedControl';
import { ToggleList } from '../../components/ToggleList';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { clearTrace, setAxis, setPhi, setPlaying, setTheta, useStore } from '../../state/store';

/** The controls of the left-multiplication chapter. */
export function LeftControls() {
  const t = useT();
  const { phi, theta, n, m, playing } = useStore();
  return (
    <>
      <AngleSlider
        value={phi}
        onChange={setPhi}
        label={t('control.phi')}
        symbol="φ"
        color={PALETTE.q}
      />
      <div className="button-row">
        <PlayButton
          playing={playing}
          onToggle={() => setPlaying(!playing)}
          playLabel={t('control.play', { name: 'φ' })}
          pauseLabel={t('control.pause', { name: 'φ' })}
        />
        <button type="button" onClick={clearTrace}>
          {t('control.clearTrace')}
        </button>
      </div>
      <SpeedControl />
      <AxisControl value={n} onChange={(v) => setAxis('n', v)} name="q" color={PALETTE.q} />
      <AngleSlider
        value={theta}
        onChange={setTheta}
        label={t('control.theta')}
        symbol="θ"
        color={PALETTE.p}
      />
      <AxisControl value={m} onChange={(v) => setAxis('m', v)} name="p" color={PALETTE.p} />
      <ToggleList
        items={[
          { id: 'cylinder', label: 'object.cylinder' },
          { id: 'trace', label: 'object.trace' },
          { id: 'path', label: 'object.path' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
