/**
 * The export dialog's choices, as pure functions: which pixel sizes it offers, the size each
 * choice means for a figure of a given size, and the downloaded file's name.
 */

/** A size in whole pixels. */
export interface PixelSize {
  readonly width: number;
  readonly height: number;
}

/** The sizes offered: two slide sizes, the figure as it is on screen, and twice that. */
export const EXPORT_SIZES = ['1920x1080', '1280x720', 'current', 'double'] as const;
export type ExportSizeKey = (typeof EXPORT_SIZES)[number];

/** The longest side an export may have: beyond it some GPUs refuse the drawing buffer. */
export const MAX_EXPORT_SIDE = 4096;

/** Is `value` one of the offered sizes (a `<select>`'s value)? */
export function isExportSizeKey(value: string): value is ExportSizeKey {
  return (EXPORT_SIZES as readonly string[]).includes(value);
}

/**
 * The pixel size that choice `key` means for a figure shown at `shown` CSS pixels: a slide size
 * as it is, "current" rounded to whole pixels (at least 1 × 1), "double" twice that. A size
 * longer than MAX_EXPORT_SIDE is scaled down to it, keeping its aspect.
 */
export function exportPixels(key: ExportSizeKey, shown: PixelSize): PixelSize {
  if (key === '1920x1080') return { width: 1920, height: 1080 };
  if (key === '1280x720') return { width: 1280, height: 720 };
  const factor = key === 'double' ? 2 : 1;
  const width = Math.max(1, Math.round(shown.width * factor));
  const height = Math.max(1, Math.round(shown.height * factor));
  const fit = Math.min(1, MAX_EXPORT_SIDE / Math.max(width, height));
  return {
    width: Math.max(1, Math.round(width * fit)),
    height: Math.max(1, Math.round(height * fit)),
  };
}

/**
 * The downloaded file's name: the chapter, the size (for a PNG) and whether it is transparent,
 * for example `quaternion-left-1920x1080.png` or `quaternion-planes-transparent-800x450.png`.
 */
export function exportFileName(
  chapter: string,
  format: 'png' | 'svg',
  size?: PixelSize,
  transparent = false,
): string {
  const parts = ['quaternion', chapter];
  if (transparent) parts.push('transparent');
  if (size) parts.push(`${size.width}x${size.height}`);
  return `${parts.join('-')}.${format}`;
}

/**
 * Where a drawing of `inner` size goes in a picture of `outer` size: scaled to fit whole and
 * centred (the rest is background), in pixels of the picture.
 */
export function fitInside(
  inner: PixelSize,
  outer: PixelSize,
): { x: number; y: number; scale: number } {
  const scale = Math.min(outer.width / inner.width, outer.height / inner.height);
  return {
    x: (outer.width - inner.width * scale) / 2,
    y: (outer.height - inner.height * scale) / 2,
    scale,
  };
}
