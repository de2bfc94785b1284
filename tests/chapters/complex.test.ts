import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatComplex, texComplex } from '../../src/chapters/complex/formulas';
import { clampModulus, complexPicture, EXTENTS } from '../../src/chapters/complex/model';
import {
  arcPath,
  fromPx,
  insideView,
  planeFrame,
  toPx,
} from '../../src/chapters/complex/planeGeometry';
import { MAX_MODULUS } from '../../src/chapters/complex/state';
import { complex, degToRad, fromPolarComplex, wrapAngle } from '../../src/quaternion';
import { PROPERTY_RUNS } from '../arbitraries';

const modulus = fc.double({ min: 0.01, max: MAX_MODULUS, noNaN: true });
const angle = fc.double({ min: -Math.PI + 1e-9, max: Math.PI, noNaN: true });

describe('complexPicture: the product is (r₁r₂, φ₁ + φ₂) (2.7)', () => {
  it('multiplies moduli and adds angles for any two factors', () => {
    fc.assert(
      fc.property(modulus, angle, modulus, angle, (r1, a1, r2, a2) => {
        const c = complexPicture(fromPolarComplex(r1, a1), fromPolarComplex(r2, a2));
        expect(c.rProduct).toBeCloseTo(r1 * r2, 12);
        expect(c.r1r2).toBeCloseTo(c.rProduct, 12);
        expect(c.phiSum).toBeCloseTo(c.phi1 + c.phi2, 15);
        // The product's own angle is the sum, up to whole turns.
        expect(Math.abs(wrapAngle(c.phiProduct - c.phiSum))).toBeLessThan(1e-9);
      }),
      PROPERTY_RUNS,
    );
  });

  it('gives z z̄ = |z|², a real number (2.15), and e^{iφ} on the unit circle (2.13)', () => {
    const c = complexPicture(fromPolarComplex(1.2, degToRad(30)), complex(0, 1));
    expect(c.norm1.re).toBeCloseTo(1.44, 14);
    expect(c.norm1.im).toBe(0);
    expect(c.euler1.re).toBeCloseTo(Math.sqrt(3) / 2, 15);
    expect(c.euler1.im).toBeCloseTo(0.5, 15);
    expect(c.conj1.im).toBeCloseTo(-0.6, 15);
  });

  it('multiplying by i turns by a quarter turn and keeps the distance', () => {
    const c = complexPicture(fromPolarComplex(1.2, degToRad(30)), complex(0, 1));
    expect(c.rProduct).toBeCloseTo(1.2, 14);
    expect(c.phiProduct).toBeCloseTo(degToRad(120), 14);
  });

  it('has a defined answer for a zero factor: angle 0 and a zero product', () => {
    const c = complexPicture(complex(0, 0), fromPolarComplex(2, 1));
    expect(c.phi1).toBe(0);
    expect(c.rProduct).toBe(0);
    expect(Number.isNaN(c.phiProduct)).toBe(false);
  });

  it('returns the same object while the factors are unchanged', () => {
    const z1 = complex(1, 2);
    const z2 = complex(-1, 0.5);
    expect(complexPicture(z1, z2)).toBe(complexPicture(z1, z2));
  });
});

describe('clampModulus', () => {
  it('keeps a factor within MAX_MODULUS, in the same direction', () => {
    const z = clampModulus(complex(30, 40));
    expect(Math.hypot(z.re, z.im)).toBeCloseTo(MAX_MODULUS, 14);
    expect(z.im / z.re).toBeCloseTo(4 / 3, 14);
    const inside = complex(1, -1);
    expect(clampModulus(inside)).toBe(inside);
  });
});

describe('the plane’s pixel frame', () => {
  const frame = planeFrame(800, 600, EXTENTS[1]);

  it('shows ±extent in the shorter direction, y up', () => {
    expect(toPx(frame, complex(0, EXTENTS[1]))).toEqual({ x: 400, y: 0 });
    expect(toPx(frame, complex(0, 0))).toEqual({ x: 400, y: 300 });
  });

  it('maps pixels back to the same point', () => {
    fc.assert(
      fc.property(modulus, angle, (r, a) => {
        const z = fromPolarComplex(r, a);
        const p = toPx(frame, z);
        const back = fromPx(frame, p.x, p.y);
        expect(back.re).toBeCloseTo(z.re, 12);
        expect(back.im).toBeCloseTo(z.im, 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('knows what is outside the view', () => {
    expect(insideView(frame, complex(1, 1))).toBe(true);
    expect(insideView(frame, complex(9, 0))).toBe(false);
  });

  it('draws arcs of any sweep, and nothing for no sweep', () => {
    expect(arcPath(frame, 50, 0, 0)).toBe('');
    const quarter = arcPath(frame, 50, 0, Math.PI / 2);
    expect(quarter.startsWith('M450.00 300.00')).toBe(true);
    expect(quarter.endsWith('L400.00 250.00')).toBe(true);
    const whole = arcPath(frame, 50, 0, 2 * Math.PI).split('L').length;
    expect(whole).toBeGreaterThan(100);
  });
});

describe('formatComplex', () => {
  it('writes a true minus and never −0', () => {
    expect(formatComplex(complex(-0.09411, 1.07594))).toBe('\u22120.0941 + 1.0759i');
    expect(formatComplex(complex(1, -2))).toBe('1.0000 \u2212 2.0000i');
    expect(formatComplex(complex(-1e-9, -1e-9))).toBe('0.0000 + 0.0000i');
    expect(texComplex(complex(0.5, -0.25), 2)).toBe('0.50 - 0.25\\,i');
  });
});
