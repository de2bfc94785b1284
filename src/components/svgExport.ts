/**
 * A chapter's 2D figure (its SVG drawings) as a picture of its own: a PNG at a chosen pixel size,
 * or one standalone SVG file. Neither sees the page's style sheets or its custom properties (the
 * palette is `var(--qg-q)` and the like), so each element's computed presentation is written
 * onto a copy of it, with fonts as generic families.
 */
import { fitInside, type PixelSize } from './exportSizes';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** The properties that decide how an SVG element looks. */
export const PRESENTATION = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'stroke-dasharray',
  'stroke-linecap',
  'stroke-linejoin',
  'paint-order',
  'vector-effect',
  'opacity',
  'visibility',
  'display',
  'font-family',
  'font-size',
  'font-style',
  'font-weight',
  'letter-spacing',
  'text-anchor',
  'dominant-baseline',
] as const;

const GENERIC: Readonly<Record<string, string>> = {
  serif: 'serif',
  'sans-serif': 'sans-serif',
  monospace: 'monospace',
  'system-ui': 'sans-serif',
  'ui-sans-serif': 'sans-serif',
  'ui-serif': 'serif',
  'ui-monospace': 'monospace',
};

/**
 * The generic family that stands for a CSS font-family list in a file that has none of the
 * page's fonts: the list's first generic name, else a guess from its named fonts (KaTeX's and
 * Times-like ones are serif, code fonts monospace), else sans-serif.
 */
export function genericFamily(family: string): string {
  const names = family.split(',').map((name) => name.trim().replace(/^["']|["']$/g, ''));
  for (const name of names) {
    const generic = GENERIC[name.toLowerCase()];
    if (generic) return generic;
  }
  const all = names.join(' ').toLowerCase();
  if (/mono|courier|consolas|menlo/.test(all)) return 'monospace';
  if (/katex|times|georgia|cambria|serif/.test(all)) return 'serif';
  return 'sans-serif';
}

/**
 * An element's presentation as a style attribute that needs no style sheet: `read(name)` is its
 * computed value (colours resolved to rgb()), fonts become generic families, and an empty value
 * or one that still names a custom property is left out.
 */
export function presentationStyle(read: (name: string) => string): string {
  const rules: string[] = [];
  for (const name of PRESENTATION) {
    const raw = read(name).trim();
    if (!raw || raw.includes('var(')) continue;
    rules.push(`${name}: ${name === 'font-family' ? genericFamily(raw) : raw}`);
  }
  return rules.join('; ');
}

/** A copy of `svg` that draws the same without the page: inlined presentation, no classes. */
function styledCopy(svg: SVGSVGElement, box: DOMRect): SVGSVGElement {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const originals = [svg, ...svg.querySelectorAll('*')];
  const copies = [copy, ...copy.querySelectorAll('*')];
  originals.forEach((original, k) => {
    const target = copies[k];
    if (!(target instanceof SVGElement)) return;
    const computed = getComputedStyle(original);
    for (const attribute of [...target.attributes])
      if (attribute.value.includes('var(') || attribute.name === 'class')
        target.removeAttribute(attribute.name);
    target.setAttribute(
      'style',
      presentationStyle((name) => computed.getPropertyValue(name)),
    );
  });
  copy.setAttribute('width', String(box.width));
  copy.setAttribute('height', String(box.height));
  copy.setAttribute('xmlns', SVG_NS);
  return copy;
}

/** The SVG drawings inside `root` as they stand on screen, with their boxes. */
function drawingsIn(root: Element): { svg: SVGSVGElement; box: DOMRect }[] {
  // Not a formula's glyphs (KaTeX draws roots and arrows as small SVGs), nor a nested SVG.
  return [...root.querySelectorAll('svg')]
    .filter((svg) => !svg.parentElement?.closest('svg, .katex'))
    .map((svg) => ({ svg, box: svg.getBoundingClientRect() }))
    .filter(({ box }) => box.width > 0 && box.height > 0);
}

/** The box around every drawing inside `root`, in CSS pixels; null when it shows none. */
function unionBox(drawings: readonly { box: DOMRect }[]) {
  if (drawings.length === 0) return null;
  const left = Math.min(...drawings.map(({ box }) => box.left));
  const top = Math.min(...drawings.map(({ box }) => box.top));
  const width = Math.max(...drawings.map(({ box }) => box.right)) - left;
  const height = Math.max(...drawings.map(({ box }) => box.bottom)) - top;
  return { left, top, width, height };
}

/** The size of `root`'s drawings on screen, CSS pixels; null when it shows none (text only). */
export function figureSize(root: Element): PixelSize | null {
  const box = unionBox(drawingsIn(root));
  return box && { width: box.width, height: box.height };
}

/**
 * `root`'s drawings as one standalone SVG document (its own file), over `background` or, when
 * it is null, over nothing. Null when `root` shows no drawing.
 */
export function standaloneSvg(root: Element, background: string | null): string | null {
  const drawings = drawingsIn(root);
  const union = unionBox(drawings);
  if (!union) return null;
  const out = document.createElementNS(SVG_NS, 'svg');
  out.setAttribute('xmlns', SVG_NS);
  out.setAttribute('width', String(Math.round(union.width)));
  out.setAttribute('height', String(Math.round(union.height)));
  out.setAttribute('viewBox', `0 0 ${union.width} ${union.height}`);
  if (background) {
    const fill = document.createElementNS(SVG_NS, 'rect');
    fill.setAttribute('width', '100%');
    fill.setAttribute('height', '100%');
    fill.setAttribute('fill', background);
    out.append(fill);
  }
  for (const { svg, box } of drawings) {
    const copy = styledCopy(svg, box);
    copy.setAttribute('x', String(box.left - union.left));
    copy.setAttribute('y', String(box.top - union.top));
    out.append(copy);
  }
  return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(out)}\n`;
}

function loadImage(url: string): Promise<HTMLImageElement> {
  return new Promise((resolve, reject) => {
    const image = new Image();
    image.onload = () => resolve(image);
    image.onerror = () => reject(new Error('the figure could not be drawn as an image'));
    image.src = url;
  });
}

/**
 * `root`'s drawings as a PNG data URL of exactly `size` pixels: scaled to fit and centred, over
 * `background` (or transparent when it is null). Null when `root` shows no drawing.
 */
export async function exportSvgFigure(
  root: Element,
  size: PixelSize,
  background: string | null,
): Promise<string | null> {
  const source = standaloneSvg(root, null);
  const shown = figureSize(root);
  if (!source || !shown) return null;
  const out = document.createElement('canvas');
  out.width = size.width;
  out.height = size.height;
  const ctx = out.getContext('2d');
  if (!ctx) return null;
  if (background) {
    ctx.fillStyle = background;
    ctx.fillRect(0, 0, out.width, out.height);
  }
  const url = URL.createObjectURL(new Blob([source], { type: 'image/svg+xml' }));
  try {
    const image = await loadImage(url);
    const { x, y, scale } = fitInside(shown, size);
    ctx.drawImage(image, x, y, shown.width * scale, shown.height * scale);
  } finally {
    URL.revokeObjectURL(url);
  }
  return out.toDataURL('image/png');
}
