import { useSyncExternalStore } from 'react';
import { AngleSlider } from '../../components/AngleSlider';
import { ChoiceButtons } from '../../components/ChoiceButtons';
import { PlayButton } from '../../components/PlayButton';
import { SpeedControl } from '../../components/SpeedControl';
import { ToggleList } from '../../components/ToggleList';
import { useT } from '../../components/useT';
import type { EulerFrame, EulerOrder } from '../../quaternion';
import { resetView } from '../../scene/view';
import { prefersReducedMotion } from '../../state/motion';
import { startSweep, stopSweep, subscribeSweep, sweeping } from '../../state/playhead';
import { resetChoices } from '../../state/store';
import { ANGLE_SYMBOLS, AXIS_COLORS } from './colors';
import type { AxisLetter } from './model';
import {
  anglesOf,
  EULER_FRAMES,
  eulerState,
  lockAngle,
  MAIN_ORDERS,
  OTHER_ORDERS,
  setAngle,
  setFrame,
  setOrder,
  sweepPlace,
  sweptMiddle,
  useEuler,
} from './state';

const SWEEP = 'euler.sweep';
/** The sweep runs from one end to the other (120° of the middle angle) in 6 s at speed 1. */
const SWEEP_RATE = 1 / 6;

const ORDER_LABELS = {
  ZYX: 'euler.order.ZYX',
  XYZ: 'euler.order.XYZ',
  ZXZ: 'euler.order.ZXZ',
} as const;
const ORDINALS = ['euler.angle.first', 'euler.angle.second', 'euler.angle.third'] as const;
const AEROSPACE = ['euler.angle.yaw', 'euler.angle.pitch', 'euler.angle.roll'] as const;

/** Plays the middle angle through the lock and back, in the render loop; reduced motion jumps. */
function toggleSweep(running: boolean): void {
  if (running) {
    stopSweep();
    return;
  }
  const s = eulerState.get();
  if (prefersReducedMotion()) {
    setAngle(1, lockAngle(s.order));
    return;
  }
  startSweep({
    slice: eulerState.id,
    key: 'sweep',
    defaults: eulerState.defaults,
    from: sweepPlace(s.order, s.a1),
    rate: SWEEP_RATE,
    commit: (t) => {
      const order = eulerState.get().order;
      // Whole hundredths of a degree, so that the link reads back what was shown.
      const deg = Math.round((sweptMiddle(order, t) * 180 * 100) / Math.PI) / 100;
      eulerState.patch({ a1: (deg * Math.PI) / 180, sweep: null });
    },
  });
}

/** The name of one angle: its place in the sequence and the axis it turns about. */
export function angleLabel(
  t: ReturnType<typeof useT>,
  order: EulerOrder,
  frame: EulerFrame,
  index: 0 | 1 | 2,
): string {
  const named = order === 'ZYX' && frame === 'intrinsic';
  return t(ORDINALS[index], {
    symbol: ANGLE_SYMBOLS[index],
    axis: (order[index] ?? 'x').toLowerCase(),
    name: named ? t(AEROSPACE[index]) : '',
  });
}

/** One angle as it is now: the sweep's middle angle while the sweep runs. */
export function useAngle(index: 0 | 1 | 2): number {
  return eulerState.useLive((s) => anglesOf(s)[index]);
}

/** Sets one angle from a control; moving the middle one stops its sweep. */
export function chooseAngle(index: 0 | 1 | 2, rad: number): void {
  if (index === 1) stopSweep();
  setAngle(index, rad);
}

/** The slider of one angle, with its box to type a value. */
function EulerAngle({ index }: { readonly index: 0 | 1 | 2 }) {
  const t = useT();
  const order = useEuler((s) => s.order);
  const frame = useEuler((s) => s.frame);
  const value = useAngle(index);
  const letter = order[index] as AxisLetter;
  return (
    <AngleSlider
      value={value}
      onChange={(v) => chooseAngle(index, v)}
      label={angleLabel(t, order, frame, index)}
      symbol={ANGLE_SYMBOLS[index]}
      color={AXIS_COLORS[letter]}
    />
  );
}

/**
 * The order of the axes (the three named ones first, then the other nine), intrinsic or
 * extrinsic, the three angles, a sweep of the middle angle through the lock, and reset.
 */
export function EulerControls() {
  const t = useT();
  const order = useEuler((s) => s.order);
  const frame = useEuler((s) => s.frame);
  const running = useSyncExternalStore(subscribeSweep, sweeping) === SWEEP;
  const choose = (o: EulerOrder) => {
    stopSweep();
    setOrder(o);
  };
  return (
    <>
      <ChoiceButtons
        className="euler-orders"
        legend={t('euler.order.legend')}
        choices={MAIN_ORDERS}
        chosen={MAIN_ORDERS.includes(order) ? order : null}
        onChoose={choose}
        label={(o) => t(ORDER_LABELS[o as keyof typeof ORDER_LABELS])}
      />
      <ChoiceButtons
        className="euler-more-orders"
        legend={t('euler.order.more')}
        choices={OTHER_ORDERS}
        chosen={OTHER_ORDERS.includes(order) ? order : null}
        onChoose={choose}
        label={(o) => o}
      />
      <ChoiceButtons
        className="euler-frames"
        legend={t('euler.frame.legend')}
        choices={EULER_FRAMES}
        chosen={frame}
        onChoose={setFrame}
        label={(f) => t(f === 'intrinsic' ? 'euler.frame.intrinsic' : 'euler.frame.extrinsic')}
      >
        <p className="hint">
          {t(frame === 'intrinsic' ? 'euler.frame.intrinsicHint' : 'euler.frame.extrinsicHint')}
        </p>
      </ChoiceButtons>
      <EulerAngle index={0} />
      <EulerAngle index={1} />
      <EulerAngle index={2} />
      <div className="button-row wrap">
        <PlayButton
          playing={running}
          onToggle={() => toggleSweep(running)}
          playLabel={t('euler.sweep.play')}
          pauseLabel={t('euler.sweep.pause')}
        />
        <button
          type="button"
          onClick={() => {
            stopSweep();
            setAngle(1, lockAngle(order));
          }}
        >
          {t('euler.toLock', { value: order[0] === order[2] ? '0°' : '90°' })}
        </button>
      </div>
      <SpeedControl />
      <div className="button-row wrap">
        <button type="button" onClick={resetView}>
          {t('control.resetView')}
        </button>
        <button
          type="button"
          onClick={() => {
            stopSweep();
            resetChoices();
          }}
        >
          {t('control.reset')}
        </button>
      </div>
      <ToggleList
        items={[
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
