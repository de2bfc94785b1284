import { describe, expect, it } from 'vitest';
import {
  LIGHT_PALETTES,
  PALETTE,
  PALETTE_IDS,
  PALETTES,
  type PaletteRole,
  paletteProperties,
  resolveColor,
  resolveColors,
} from '../../src/scene/palette';

/**
 * Machado, Oliveira & Fernandes (2009), "A physiologically-based model for simulation of color
 * vision deficiency", the matrices for severity 1.0, applied to linear RGB.
 */
const MACHADO = {
  deuteranopia: [
    [0.367322, 0.860646, -0.227968],
    [0.280085, 0.672501, 0.047413],
    [-0.01182, 0.04294, 0.968881],
  ],
  protanopia: [
    [0.152286, 1.052583, -0.204868],
    [0.114503, 0.786281, 0.099216],
    [-0.003882, -0.048116, 1.051998],
  ],
} as const;

type Rgb = readonly [number, number, number];

const linear = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const fromHex = (hex: string): Rgb => {
  const [r = 0, g = 0, b = 0] = [1, 3, 5].map((at) =>
    linear(Number.parseInt(hex.slice(at, at + 2), 16) / 255),
  );
  return [r, g, b];
};
const simulate = (m: readonly (readonly number[])[], c: Rgb): Rgb => {
  const [r = 0, g = 0, b = 0] = m.map((row) =>
    Math.min(1, Math.max(0, (row[0] ?? 0) * c[0] + (row[1] ?? 0) * c[1] + (row[2] ?? 0) * c[2])),
  );
  return [r, g, b];
};
/** CIE L*a*b* (D65) of a linear RGB colour. */
const lab = ([r, g, b]: Rgb): Rgb => {
  const f = (t: number) => (t > 216 / 24389 ? Math.cbrt(t) : ((24389 / 27) * t + 16) / 116);
  const x = f((0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047);
  const y = f(0.2126 * r + 0.7152 * g + 0.0722 * b);
  const z = f((0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883);
  return [116 * y - 16, 500 * (x - y), 200 * (y - z)];
};
/** CIE76 ΔE between two colours as a person with `deficiency` sees them. */
const seenApart = (deficiency: keyof typeof MACHADO, a: string, b: string) => {
  const [la, lb] = [a, b].map((hex) => lab(simulate(MACHADO[deficiency], fromHex(hex))));
  return Math.hypot(...(la ?? [0, 0, 0]).map((v, k) => v - (lb?.[k] ?? 0)));
};

/** A ΔE this large is a plain difference at a glance (2.3 is the least one can notice). */
const APART = 30;
const MAIN: readonly (readonly [PaletteRole, PaletteRole])[] = [
  ['q', 'p'],
  ['q', 'product'],
  ['p', 'product'],
];

describe('the colour-blind-safe palette', () => {
  it('keeps q green and the product red apart for a deuteranope, as the default palette does not', () => {
    expect(seenApart('deuteranopia', PALETTES.default.q, PALETTES.default.product)).toBeLessThan(
      APART,
    );
    expect(seenApart('deuteranopia', PALETTES.cb.q, PALETTES.cb.product)).toBeGreaterThan(APART);
  });

  it('keeps q, p and the product apart from each other with deuteranopia and protanopia', () => {
    for (const deficiency of ['deuteranopia', 'protanopia'] as const)
      for (const [a, b] of MAIN)
        expect(
          seenApart(deficiency, PALETTES.cb[a], PALETTES.cb[b]),
          `${a} against ${b}, ${deficiency}`,
        ).toBeGreaterThan(APART);
  });

  it('keeps the main colours bright enough to read on the dark background', () => {
    for (const role of ['q', 'p', 'product'] as const)
      expect(
        lab(fromHex(PALETTES.cb[role]))[0] - lab(fromHex(PALETTES.cb.background))[0],
      ).toBeGreaterThan(40);
  });
});

describe('one source of the colours', () => {
  it('names every colour by its role, as a CSS custom property that both palettes define', () => {
    for (const role of Object.keys(PALETTE) as PaletteRole[]) {
      expect(PALETTE[role]).toBe(`var(--qg-${role})`);
      for (const id of PALETTE_IDS) expect(PALETTES[id][role]).toMatch(/^#[0-9a-f]{6}$/);
    }
  });

  it('shares the background, which the lines are mixed over (lineColor.ts)', () => {
    expect(PALETTES.cb.background).toBe(PALETTES.default.background);
  });

  it('writes the custom properties of a palette from its values', () => {
    expect(paletteProperties('cb')).toContainEqual(['--qg-q', PALETTES.cb.q]);
    expect(paletteProperties('default')).toContainEqual(['--qg-product', PALETTES.default.product]);
    expect(paletteProperties('cb')).toHaveLength(Object.keys(PALETTE).length);
  });

  it('resolves a role to the chosen palette’s value for three.js and KaTeX, and leaves any other colour', () => {
    expect(resolveColor(PALETTE.q, 'cb')).toBe(PALETTES.cb.q);
    expect(resolveColor(PALETTE.q, 'default')).toBe(PALETTES.default.q);
    expect(resolveColor('#123456', 'cb')).toBe('#123456');
    expect(
      resolveColors(`\\textcolor{${PALETTE.p}}{1} + \\textcolor{${PALETTE.product}}{2}`, 'cb'),
    ).toBe(`\\textcolor{${PALETTES.cb.p}}{1} + \\textcolor{${PALETTES.cb.product}}{2}`);
  });
});

/** WCAG 2's contrast ratio of two '#rrggbb' colours: (L1 + 0.05) / (L2 + 0.05), lighter first. */
const contrast = (a: string, b: string) => {
  const luminance = (hex: string) => {
    const [r, g, bl] = fromHex(hex);
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [high, low] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return ((high ?? 0) + 0.05) / ((low ?? 0) + 0.05);
};

describe('the light theme', () => {
  /**
   * Every role may colour text (labels, formulas, legends), for which WCAG 1.4.3 asks 4.5:1;
   * that is more than the 3:1 that WCAG 1.4.11 asks of lines and surfaces.
   */
  const TEXT_RATIO = 4.5;
  const roles = (Object.keys(PALETTE) as PaletteRole[]).filter((role) => role !== 'background');

  it('has a white background in both palettes, which the lines are mixed over', () => {
    for (const id of PALETTE_IDS) expect(LIGHT_PALETTES[id].background).toBe('#ffffff');
  });

  it('gives every colour of both palettes a contrast of 4.5:1 or more on its background', () => {
    for (const id of PALETTE_IDS)
      for (const role of roles) {
        const ratio = contrast(LIGHT_PALETTES[id][role], LIGHT_PALETTES[id].background);
        expect(ratio, `${id} ${role}`).toBeGreaterThanOrEqual(TEXT_RATIO);
      }
  });

  it('keeps q, p and the product apart in its colour-blind-safe palette, with deuteranopia and protanopia', () => {
    for (const deficiency of ['deuteranopia', 'protanopia'] as const)
      for (const [a, b] of MAIN)
        expect(
          seenApart(deficiency, LIGHT_PALETTES.cb[a], LIGHT_PALETTES.cb[b]),
          `${a} against ${b}, ${deficiency}`,
        ).toBeGreaterThan(APART);
  });

  it('is what the custom properties and resolved colours of the light theme carry', () => {
    expect(paletteProperties('cb', 'light')).toContainEqual(['--qg-q', LIGHT_PALETTES.cb.q]);
    expect(resolveColor(PALETTE.product, 'default', 'light')).toBe(LIGHT_PALETTES.default.product);
    expect(resolveColors(`\\textcolor{${PALETTE.p}}{1}`, 'cb', 'light')).toBe(
      `\\textcolor{${LIGHT_PALETTES.cb.p}}{1}`,
    );
    expect(resolveColor(PALETTE.q, 'default', 'dark')).toBe(PALETTES.default.q);
  });
});
