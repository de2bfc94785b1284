/**
 * A 2D figure (its SVG drawings) as a PNG, for chapters whose figure is not the 3D canvas. An
 * SVG drawn as an image sees none of the page's style sheets, so each element's computed
 * presentation is written onto a copy of it first.
 */

/** The properties that decide how an SVG element looks. */
const PRESENTATION = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'stroke-dasharray',
  'stroke-linecap',
  'stroke-linejoin',
  'opacity',
  'visibility',
  'display',
  'font-family',
  'font-size',
  'font-style',
  'font-weight',
  'text-anchor',
  'dominant-baseline',
] as const;

/** A copy of `svg` with every element's computed presentation in its style attribute. */
function styledCopy(svg: SVGSVGElement): SVGSVGElement {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const originals = [svg, ...svg.querySelectorAll('*')];
  const copies = [copy, ...copy.querySelectorAll('*')];
  originals.forEach((original, k) => {
    const target = copies[k];
    if (!(target instanceof SVGElement)) return;
    const computed = getComputedStyle(original);
    for (const name of PRESENTATION)
      target.style.setProperty(name, computed.getPropertyValue(name));
  });
  const box = svg.getBoundingClientRect();
  copy.setAttribute('width', String(box.width));
  copy.setAttribute('height', String(box.height));
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  return copy;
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
 * The SVG drawings inside `root`, where they stand on screen, as a PNG data URL at `scale` ×
 * their CSS size, over `background`. Null when `root` shows no SVG (its figure is text).
 */
export async function exportSvgFigure(
  root: Element,
  scale: number,
  background: string,
): Promise<string | null> {
  // Not a formula's glyphs (KaTeX draws roots and arrows as small SVGs), nor a nested SVG.
  const drawings = [...root.querySelectorAll('svg')].filter(
    (svg) => !svg.parentElement?.closest('svg, .katex') && svg.getBoundingClientRect().width > 0,
  );
  if (drawings.length === 0) return null;
  const boxes = drawings.map((svg) => svg.getBoundingClientRect());
  const left = Math.min(...boxes.map((b) => b.left));
  const top = Math.min(...boxes.map((b) => b.top));
  const width = Math.max(...boxes.map((b) => b.right)) - left;
  const height = Math.max(...boxes.map((b) => b.bottom)) - top;
  const out = document.createElement('canvas');
  out.width = Math.round(width * scale);
  out.height = Math.round(height * scale);
  const ctx = out.getContext('2d');
  if (!ctx) return null;
  ctx.fillStyle = background;
  ctx.fillRect(0, 0, out.width, out.height);
  for (const [k, svg] of drawings.entries()) {
    const box = boxes[k];
    if (!box) continue;
    const source = new XMLSerializer().serializeToString(styledCopy(svg));
    const url = URL.createObjectURL(new Blob([source], { type: 'image/svg+xml' }));
    try {
      const image = await loadImage(url);
      ctx.drawImage(
        image,
        (box.left - left) * scale,
        (box.top - top) * scale,
        box.width * scale,
        box.height * scale,
      );
    } finally {
      URL.revokeObjectURL(url);
    }
  }
  return out.toDataURL('image/png');
}
