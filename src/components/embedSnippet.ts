/**
 * The <iframe> snippet of the Embed dialog: the address of an embedded copy and its size, either
 * responsive (the host's width, at an aspect ratio) or fixed in pixels.
 */

export type EmbedSize =
  | { readonly kind: 'responsive'; readonly ratio: '16/9' | '4/3' }
  | { readonly kind: 'fixed'; readonly width: number; readonly height: number };

/** The sizes offered, the first being the default: slides are 16:9 now, and a deck scales them. */
export const EMBED_SIZES: readonly EmbedSize[] = [
  { kind: 'responsive', ratio: '16/9' },
  { kind: 'responsive', ratio: '4/3' },
  { kind: 'fixed', width: 960, height: 540 },
  { kind: 'fixed', width: 800, height: 450 },
  { kind: 'fixed', width: 1280, height: 720 },
];

/** A size's key in a <select>, and back. */
export function sizeKey(size: EmbedSize): string {
  return size.kind === 'responsive' ? `r${size.ratio}` : `${size.width}x${size.height}`;
}

export function sizeFromKey(key: string): EmbedSize {
  return EMBED_SIZES.find((size) => sizeKey(size) === key) ?? (EMBED_SIZES[0] as EmbedSize);
}

/** Width over height. */
export function sizeAspect(size: EmbedSize): number {
  if (size.kind === 'fixed') return size.width / size.height;
  const [w, h] = size.ratio.split('/').map(Number);
  return (w ?? 16) / (h ?? 9);
}

/** Escapes text for an HTML attribute value in double quotes. */
function attribute(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/"/g, '&quot;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;');
}

/** The HTML to paste: `src` the embedded copy's address, `title` its accessible name. */
export function iframeSnippet(src: string, title: string, size: EmbedSize): string {
  const box =
    size.kind === 'responsive'
      ? `style="display:block;width:100%;aspect-ratio:${size.ratio};border:0"`
      : `width="${size.width}" height="${size.height}" style="border:0"`;
  return `<iframe src="${attribute(src)}" ${box} title="${attribute(title)}" loading="lazy" allow="fullscreen"></iframe>`;
}
