/**
 * Lines drawn opaque in the colour a translucent line would show over the background.
 *
 * Every thick line (LineMaterial) then shares one shader program: a transparent LineMaterial is a
 * second program, and each program costs SwiftShader 20–25 ms to compile before the first frame.
 * Over the background the two look the same; where a line crosses a translucent surface the
 * surface now tints the line instead of the line tinting the surface, a difference of a few
 * per cent in a line 1.5 px wide.
 */
import { Color, SRGBColorSpace } from 'three';
import { PALETTES } from './palette';

const background = new Color();
const line = new Color();
const a = { r: 0, g: 0, b: 0 };
const b = { r: 0, g: 0, b: 0 };

/**
 * Sets `target` to `color` ('#rrggbb', not a role: see useSceneColor) drawn with `opacity` over
 * the background `over` (the theme's, which both palettes share: palette.ts), mixed as the canvas
 * blends (in sRGB, after the shader's output encoding), and returns it.
 */
export function overBackground(
  color: string,
  opacity: number,
  target: Color,
  over: string = PALETTES.default.background,
): Color {
  const t = Math.min(1, Math.max(0, opacity));
  line.set(color).getRGB(a, SRGBColorSpace);
  background.set(over).getRGB(b, SRGBColorSpace);
  const mix = (x: number, y: number) => t * x + (1 - t) * y;
  return target.setRGB(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), SRGBColorSpace);
}
