import { useEffect, useMemo } from 'react';
import { BufferGeometry, Float32BufferAttribute } from 'three';
import { useT } from '../../components/useT';
import { vectorPart } from '../../quaternion';
import { LEFT_ACTION, VisitedTrace, WholePath } from '../../scene/ActionTraces';
import { Arrow } from '../../scene/Arrow';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { FrameGroup } from '../../scene/FrameGroup';
import { chosenFrame } from '../../scene/framePick';
import { PALETTE } from '../../scene/palette';
import { useSceneColor } from '../../scene/useSceneColor';
import { useStore } from '../../state/store';

const CIRCLE_SEGMENTS = 96;

/** The unit circle of the (x, y) plane: the plane of the right-hand panel, seen in 3D. */
function XyCircle({ visible }: { readonly visible: boolean }) {
  const geometry = useMemo(() => {
    const positions: number[] = [];
    for (let i = 0; i < CIRCLE_SEGMENTS; i++) {
      const a = (2 * Math.PI * i) / CIRCLE_SEGMENTS;
      positions.push(Math.cos(a), Math.sin(a), 0);
    }
    const g = new BufferGeometry();
    g.setAttribute('position', new Float32BufferAttribute(positions, 3));
    return g;
  }, []);
  useEffect(() => () => geometry.dispose(), [geometry]);
  const axis = useSceneColor(PALETTE.axis);
  return (
    <lineLoop geometry={geometry} visible={visible}>
      <lineBasicMaterial color={axis} transparent opacity={0.6} />
    </lineLoop>
  );
}

/**
 * The 3D view of the 2+2 chapter: q, p and qp in the chosen frame (the q-frame when the chapter
 * opens). The coordinate axes and the (x, y) unit circle stay still, because the panels show
 * components along them; q and p turn into the frame with everything that belongs to them.
 */
export function PlanesScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <>
      <CoordinateAxes visible={show.axes} />
      <XyCircle visible={show.axes} />
      <FrameGroup pick={chosenFrame}>
        <AxisLine
          color={PALETTE.q}
          label="n"
          pick={(d) => ({ axis: d.n, halfLength: 1.25, emphasis: false })}
        />
        <WholePath sample={LEFT_ACTION} visible={show.path} />
        <VisitedTrace sample={LEFT_ACTION} range={(s) => s.phiTrace} visible={show.trace} />
        <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
        <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
        <Arrow color={PALETTE.product} label={t('object.qp')} pick={(d) => vectorPart(d.qp)} />
      </FrameGroup>
    </>
  );
}
