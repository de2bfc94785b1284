import { useStore } from '../state/store';
import { useShownTheme } from '../state/theme';
import { resolveColor } from './palette';

/**
 * A colour for a three.js material: a role of the palette (PALETTE.q) as the chosen palette's
 * value, any other colour as it is. A component that calls it renders again when the reader
 * switches the palette or the theme, and R3F sets the material's colour in place (palette.ts).
 */
export function useSceneColor(color: string): string {
  const palette = useStore((s) => s.palette);
  return resolveColor(color, palette, useShownTheme());
}

/** A line's width in CSS pixels, `width` times the projection scale (`scale=`). */
export function useLineWidth(width: number): number {
  return width * useStore((s) => s.scale);
}
