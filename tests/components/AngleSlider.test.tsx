import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { AngleSlider } from '../../src/components/AngleSlider';
import { degToRad } from '../../src/quaternion';

const slider = (phiDeg: number, rotationNote?: boolean) =>
  renderToStaticMarkup(
    <AngleSlider
      value={degToRad(phiDeg)}
      onChange={() => {}}
      label="Quaternion angle φ of q"
      symbol="φ"
      color="green"
      rotationNote={rotationNote}
    />,
  );

describe('AngleSlider', () => {
  it('says nothing of a rotation by 2φ unless the chapter conjugates', () => {
    expect(slider(40)).not.toContain('rotation angle');
    expect(slider(40, false)).not.toContain('rotation angle');
  });

  it('names the rotation angle 2φ where q acts by conjugation', () => {
    expect(slider(40, true)).toContain('rotation angle 2φ = 80.0°');
  });

  it('wraps the rotation angle into (−180°, 180°]', () => {
    expect(slider(100, true)).toContain('rotation angle 2φ = \u2212160.0°');
    expect(slider(90, true)).toContain('rotation angle 2φ = 180.0°');
    expect(slider(-90, true)).toContain('rotation angle 2φ = 180.0°');
    expect(slider(180, true)).toContain('rotation angle 2φ = 0.0°');
  });

  // The range steps by 1°: it must sit at the whole degree nearest the angle itself. Rounding to
  // 0.1° first would carry 26.4997° to 26.5° and the browser on to 27°.
  it('puts the range at the whole degree nearest the angle, rounded once', () => {
    expect(slider(26.4997)).toMatch(/type="range"[^>]*value="26"/);
    expect(slider(-26.4997)).toMatch(/type="range"[^>]*value="-26"/);
    expect(slider(179.6)).toMatch(/type="range"[^>]*value="180"/);
    expect(slider(-179.6)).toMatch(/type="range"[^>]*value="180"/);
  });
});
