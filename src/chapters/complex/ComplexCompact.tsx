import { CompactSlider } from '../../components/CompactSlider';
import { angleDegrees, formatAngle } from '../../components/format';
import { useT } from '../../components/useT';
import { degToRad } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { complexState, setComplexAngle } from './state';

/** On a phone, beside the plane: the angle of z₂, the factor that turns z₁ into the product. */
export function ComplexCompact() {
  const t = useT();
  const angle = complexState.use((s) => s.z2Angle);
  return (
    <CompactSlider
      label={t('complex.angle', { name: 'z₂' })}
      symbol="φ₂"
      color={PALETTE.p}
      degrees={angleDegrees(angle, 0)}
      valueText={formatAngle(angle)}
      onChange={(deg) => setComplexAngle('z2', degToRad(deg))}
    />
  );
}
