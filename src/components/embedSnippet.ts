/**
 * The <iframe> snippet of the Embed dialog: the address of an embedded copy and its size, either
 * responsive (the host's width, at an aspect ratio) or fixed in pixels.
 */
import type { ThemeId } from '../state/choices';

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

/** How the embedded copy is shown, beyond its state: the Embed dialog's options. */
export interface EmbedLook {
  readonly controls: boolean;
  readonly lock: boolean;
  readonly theme: ThemeId;
  readonly transparent: boolean;
  /** The projection scale, 1 to 2 (`scale=`). */
  readonly scale: number;
  /** A lecture's states, or none. */
  readonly sequence: readonly string[];
}

/** The embed's own parameters, to follow its state's query: `&embed=1` and what differs from the defaults. */
export function embedParams(look: EmbedLook): string {
  return [
    '&embed=1',
    look.controls ? '' : '&controls=0',
    look.lock ? '&lock=1' : '',
    look.theme === 'auto' ? '' : `&theme=${look.theme}`,
    look.transparent ? '&bg=transparent' : '',
    look.scale === 1 ? '' : `&scale=${look.scale}`,
    look.sequence.length ? `&seq=${encodeURIComponent(look.sequence.join('|'))}` : '',
  ].join('');
}

/** The scales the dialog offers for projection. */
export const EMBED_SCALES: readonly number[] = [1, 1.25, 1.5, 2];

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
