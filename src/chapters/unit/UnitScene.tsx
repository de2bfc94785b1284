import { useT } from '../../components/useT';
import { vectorPart } from '../../quaternion';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { PALETTE } from '../../scene/palette';
import { ScalarBar } from '../../scene/ScalarBar';
import { UnitSphere } from '../../scene/UnitSphere';
import { useStore } from '../../state/store';
import { UNIT_COLORS } from './colors';
import { unitView } from './model';
import { useNegate } from './state';
import { TipMarker } from './TipMarker';

/**
 * The 3+1 view: vec q as a point of the unit ball (its boundary drawn as a wire sphere), on the
 * diameter through n where every cos φ + n sin φ lies. With −q shown: −q at the opposite
 * point, its rotation (−q) p (−q)⁻¹ marked on the tip of q p q⁻¹, and the products qp and
 * (−q) p = −qp pointing opposite ways.
 */
export function UnitScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  const negate = useNegate();
  return (
    <group>
      <CoordinateAxes visible={show.axes} />
      <UnitSphere visible={show.sphere} />
      <AxisLine
        color={PALETTE.q}
        label="n"
        visible={show.path}
        pick={(d) => ({ axis: d.n, halfLength: 1, emphasis: false })}
      />
      <Arrow color={UNIT_COLORS.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
      <Arrow
        color={UNIT_COLORS.negQ}
        label={t('unit.label.negQ')}
        visible={negate}
        pick={(d) => vectorPart(d.negQ)}
      />
      <ScalarBar color={UNIT_COLORS.q} pick={(d) => d.q} />
      <ScalarBar color={UNIT_COLORS.negQ} visible={negate} pick={(d) => d.negQ} />
      <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
      <Arrow
        color={UNIT_COLORS.conj}
        label={t('unit.label.conj')}
        pick={(d) => vectorPart(unitView(d).conj)}
      />
      <TipMarker
        color={UNIT_COLORS.negQ}
        label={t('unit.label.negConj')}
        visible={negate}
        pick={(d) => vectorPart(unitView(d).negConj)}
      />
      <Arrow
        color={UNIT_COLORS.qp}
        label={t('object.qp')}
        visible={negate}
        pick={(d) => vectorPart(d.qp)}
      />
      <Arrow
        color={UNIT_COLORS.negQp}
        label={t('unit.label.negQp')}
        visible={negate}
        pick={(d) => vectorPart(d.negQp)}
      />
      <AxisHandle which="n" color={PALETTE.q} label={t('object.axisN')} pick={(d) => d.n} />
      <AxisHandle which="m" color={PALETTE.p} label={t('object.axisM')} pick={(d) => d.m} />
    </group>
  );
}
