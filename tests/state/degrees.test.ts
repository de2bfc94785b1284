import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { degToRad, wrapDegrees } from '../../src/quaternion';
import { parseDegrees, parseDegreesText } from '../../src/state/inputs';
import { readAngle } from '../../src/state/params';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

/**
 * The reference: the exact rational P / 10^s, reduced by whole turns k = ⌈(v − 180) / 360⌉ into
 * (−180, 180], written as an exact decimal. It uses floor division, not the modulus the code uses.
 */
function referenceResidue(negative: boolean, mantissa: bigint, exponent: number): number {
  const s = Math.max(-exponent, 0);
  const q = 10n ** BigInt(s);
  const p = (negative ? -mantissa : mantissa) * 10n ** BigInt(Math.max(exponent, 0));
  const num = p - 180n * q;
  const den = 360n * q;
  // ⌈num / den⌉ for den > 0.
  const k = num > 0n ? (num + den - 1n) / den : -(-num / den);
  const r = p - 360n * k * q;
  const abs = (r < 0n ? -r : r).toString().padStart(s + 1, '0');
  const text = s > 0 ? `${abs.slice(0, -s)}.${abs.slice(-s)}` : abs;
  return Number(`${r < 0n ? '-' : ''}${text}`);
}

const degreesOf = (text: string) => {
  const parsed = parseDegreesText(text);
  if (!parsed.ok) throw new Error(`${text} was refused: ${parsed.error}`);
  return parsed.value;
};

describe('parseDegreesText: any typed angle is reduced exactly into (−180, 180]', () => {
  it.each([
    ['1e20', -80],
    ['-1e20', 80],
    ['360e12', 0],
    ['1e300', -80],
    ['1e309', -80],
    ['12345678901234567891', 91],
    ['180', 180],
    ['-180', 180],
    ['540', 180],
    ['-540', 180],
    ['360.5', 0.5],
    ['-0', 0],
    ['1e-400', 0],
    ['0.1', 0.1],
    ['\u2212190', 170],
    ['7,5', 7.5],
  ])('%s° is %s°', (text, expected) => {
    expect(degreesOf(text)).toBe(expected);
  });

  it('equals the exact residue of the decimal typed, for mantissas of 30 digits and exponents to 400', () => {
    fc.assert(
      fc.property(
        fc.boolean(),
        fc.bigInt({ min: 0n, max: 10n ** 30n }),
        fc.integer({ min: -25, max: 400 }),
        (negative, mantissa, exponent) => {
          const text = `${negative ? '-' : ''}${mantissa}e${exponent}`;
          expect(degreesOf(text)).toBe(referenceResidue(negative, mantissa, exponent));
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('agrees with the exact reduction of a double wherever the text is the double exactly', () => {
    // Every double of 2^53 or more is an integer, and BigInt writes it exactly.
    fc.assert(
      fc.property(fc.double({ min: 2 ** 53, max: 1e60, noNaN: true }), fc.boolean(), (x, neg) => {
        const v = neg ? -x : x;
        expect(degreesOf(BigInt(v).toString())).toBe(wrapDegrees(v));
      }),
      PROPERTY_RUNS,
    );
  });

  it('refuses text that is not a number, and text too long to be read', () => {
    expect(parseDegreesText('abc')).toMatchObject({ ok: false, error: 'error.notNumber' });
    expect(parseDegreesText('1'.repeat(65))).toMatchObject({
      ok: false,
      error: 'error.angleTooLong',
    });
  });
});

describe('wrapDegrees: the exact residue of a double', () => {
  it('equals the BigInt residue of the double’s exact value', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        // x = m · 2^e exactly; the residue is computed on that rational with BigInt.
        let m = x;
        let e = 0;
        while (!Number.isInteger(m)) {
          m *= 2;
          e += 1;
        }
        const scale = 2n ** BigInt(e);
        const turn = 360n * scale;
        let r = BigInt(m) % turn; // sign of m, |r| < 360·2^e
        if (r > 180n * scale) r -= turn;
        else if (r <= -180n * scale) r += turn;
        // r / 2^e is a double (the residue is exact), so halving in two exact steps reaches it.
        const first = Math.min(e, 1000);
        expect(wrapDegrees(x)).toBe(Number(r) / 2 ** first / 2 ** (e - first) || 0);
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps 180 and maps −180 to 180', () => {
    expect(wrapDegrees(180)).toBe(180);
    expect(wrapDegrees(-180)).toBe(180);
    expect(wrapDegrees(-0)).toBe(0);
  });
});

describe('angles typed or in a link', () => {
  it('reads 1e20 in the box and in a link as −80°', () => {
    const typed = parseDegrees('1e20');
    expect(typed.ok && typed.value).toBe(degToRad(-80));
    const link = readAngle('1e20');
    expect(link.ok && link.value).toBe(degToRad(-80));
    const big = readAngle('360e12');
    expect(big.ok && big.value).toBe(0);
  });
});
