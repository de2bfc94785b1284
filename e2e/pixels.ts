import type { Page } from '@playwright/test';

/**
 * The fraction of pixels that differ between two PNG screenshots of the same size (1 when the
 * sizes differ). Decoded in the page itself (an <img> from a data: URL drawn on a 2D canvas),
 * so no image library is needed. `threshold` is the summed |ΔR| + |ΔG| + |ΔB| a pixel may
 * change by and still count as the same.
 */
export async function differingPixels(
  page: Page,
  a: Buffer,
  b: Buffer,
  threshold = 24,
): Promise<number> {
  return page.evaluate(
    async ([pngA, pngB, limit]) => {
      const load = (base64: string) =>
        new Promise<HTMLImageElement>((resolve, reject) => {
          const image = new Image();
          image.onload = () => resolve(image);
          image.onerror = () => reject(new Error('a screenshot could not be decoded'));
          image.src = `data:image/png;base64,${base64}`;
        });
      const [ia, ib] = await Promise.all([load(pngA), load(pngB)]);
      if (ia.width !== ib.width || ia.height !== ib.height) return 1;
      const pixels = (image: HTMLImageElement) => {
        const canvas = document.createElement('canvas');
        canvas.width = image.width;
        canvas.height = image.height;
        const context = canvas.getContext('2d');
        if (!context) throw new Error('no 2D canvas');
        context.drawImage(image, 0, 0);
        return context.getImageData(0, 0, image.width, image.height).data;
      };
      const da = pixels(ia);
      const db = pixels(ib);
      let differ = 0;
      for (let k = 0; k < da.length; k += 4) {
        const d =
          Math.abs((da[k] ?? 0) - (db[k] ?? 0)) +
          Math.abs((da[k + 1] ?? 0) - (db[k + 1] ?? 0)) +
          Math.abs((da[k + 2] ?? 0) - (db[k + 2] ?? 0));
        if (d > limit) differ++;
      }
      return differ / (da.length / 4);
    },
    [a.toString('base64'), b.toString('base64'), threshold] as const,
  );
}

/**
 * How many pixels of a PNG screenshot are each of `colours` ('#rrggbb'), give or take
 * `tolerance` (the summed |ΔR| + |ΔG| + |ΔB|). Decoded in the page, as in `differingPixels`.
 */
export async function pixelsOfColours(
  page: Page,
  png: Buffer,
  colours: readonly string[],
  tolerance = 24,
): Promise<number[]> {
  return page.evaluate(
    async ([base64, hexes, limit]) => {
      const image = await new Promise<HTMLImageElement>((resolve, reject) => {
        const img = new Image();
        img.onload = () => resolve(img);
        img.onerror = () => reject(new Error('a screenshot could not be decoded'));
        img.src = `data:image/png;base64,${base64}`;
      });
      const canvas = document.createElement('canvas');
      canvas.width = image.width;
      canvas.height = image.height;
      const context = canvas.getContext('2d');
      if (!context) throw new Error('no 2D canvas');
      context.drawImage(image, 0, 0);
      const data = context.getImageData(0, 0, image.width, image.height).data;
      const targets = hexes.map((hex) =>
        [1, 3, 5].map((at) => Number.parseInt(hex.slice(at, at + 2), 16)),
      );
      const counts = targets.map(() => 0);
      for (let k = 0; k < data.length; k += 4) {
        targets.forEach(([r = 0, g = 0, b = 0], t) => {
          const d =
            Math.abs((data[k] ?? 0) - r) +
            Math.abs((data[k + 1] ?? 0) - g) +
            Math.abs((data[k + 2] ?? 0) - b);
          if (d <= limit) counts[t] = (counts[t] ?? 0) + 1;
        });
      }
      return counts;
    },
    [png.toString('base64'), colours, tolerance] as const,
  );
}
