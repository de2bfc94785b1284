import { Color, SRGBColorSpace } from 'three';
import { describe, expect, it } from 'vitest';
import { overBackground } from '../../src/scene/lineColor';
import { PALETTES } from '../../src/scene/palette';

const srgb = (c: Color) => c.getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);

describe('overBackground', () => {
  it('is the colour itself at full opacity and the background at none', () => {
    expect(overBackground('#e05a47', 1, new Color()).getHexString()).toBe('e05a47');
    expect(`#${overBackground('#e05a47', 0, new Color()).getHexString()}`).toBe(
      PALETTES.default.background,
    );
  });

  it('mixes in sRGB, as the canvas blends after the output encoding', () => {
    const mixed = srgb(overBackground('#ffffff', 0.6, new Color()));
    const bg = srgb(new Color(PALETTES.default.background));
    expect(mixed.r).toBeCloseTo(0.6 + 0.4 * bg.r, 4);
    expect(mixed.g).toBeCloseTo(0.6 + 0.4 * bg.g, 4);
    expect(mixed.b).toBeCloseTo(0.6 + 0.4 * bg.b, 4);
  });

  it('clamps an opacity outside 0…1 and writes into the target it returns', () => {
    const target = new Color();
    expect(overBackground('#336699', 2, target)).toBe(target);
    expect(target.getHexString()).toBe('336699');
  });
});
