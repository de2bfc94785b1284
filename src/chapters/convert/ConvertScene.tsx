import { useT } from '../../components/useT';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { PALETTE } from '../../scene/palette';
import { TurnedSolid } from '../../scene/TurnedSolid';
import type { AppState } from '../../state/store';
import { useStore } from '../../state/store';
import { convertModel, DIE } from './model';
import { convertState } from './state';

const ORIGIN = { x: 0, y: 0, z: 0 };
const IDENTITY = { w: 1, x: 0, y: 0, z: 0 };
/** The model in the reader's product and sense (the state carries both). */
const modelOf = (s: AppState) => convertModel(convertState.of(s), s);

/**
 * The die turned by the pasted rotation as the reader reads it (every vertex by the core's
 * q v q⁻¹, with q the model's Hamilton-active rotation), and its axis.
 */
export function ConvertScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <group>
      <CoordinateAxes visible={show.axes} />
      <AxisLine
        color={PALETTE.q}
        label={t('convert.label.axis')}
        pick={(_d, s) => ({
          axis: modelOf(s)?.forms.axisAngle.axis ?? { x: 0, y: 0, z: 1 },
          halfLength: 1.3,
          emphasis: false,
        })}
      />
      <TurnedSolid
        model={DIE}
        pick={(_d, s) => ({ rotation: modelOf(s)?.rotation ?? IDENTITY, at: ORIGIN })}
      />
    </group>
  );
}
