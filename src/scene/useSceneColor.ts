import { useStore } from '../state/store';
import { resolveColor } from './palette';

/**
 * A colour for a three.js material: a role of the palette (PALETTE.q) as the chosen palette's
 * value, any other colour as it is. A component that calls it renders again when the reader
 * switches the palette, and R3F sets the material's colour in place (palette.ts).
 */
export function useSceneColor(color: string): string {
  const palette = useStore((s) => s.palette);
  return resolveColor(color, palette);
}
