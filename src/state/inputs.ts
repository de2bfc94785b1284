/**
 * Parsing what a person types. Every parser returns either a value or the key of a message
 * that says what is wrong; nothing here throws, and bad input changes nothing.
 */
import type { MessageKey } from '../i18n';
import { degToRad, type Vec3, vec3, wrapAngle } from '../quaternion';

export type Parsed<T> =
  | { readonly ok: true; readonly value: T }
  | {
      readonly ok: false;
      readonly error: MessageKey;
      readonly vars?: Readonly<Record<string, string>>;
    };

/** Longest text we try to read as a number; a thousand digits is not a value anyone means. */
const MAX_NUMBER_TEXT = 64;

/** Shortens hostile text before it is echoed back in a message. */
export function quoteInput(text: string): string {
  const flat = text.replace(/\s+/g, ' ').trim();
  return flat.length > 24 ? `${flat.slice(0, 24)}…` : flat;
}

/** Plain decimal or exponent notation, after a Unicode minus and a decimal comma are replaced. */
const NUMBER_PATTERN = /^([+-]?)(\d+\.?\d*|\.\d+)(?:e([+-]?\d+))?$/i;

function normalise(text: string): string {
  return text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(',', '.');
}

/** A finite number written in plain decimal or exponent notation (a Unicode minus is accepted). */
export function parseNumber(text: string): Parsed<number> {
  const trimmed = normalise(text);
  if (!NUMBER_PATTERN.test(trimmed)) {
    return { ok: false, error: 'error.notNumber', vars: { value: quoteInput(text) } };
  }
  const value = trimmed.length > MAX_NUMBER_TEXT ? Number.POSITIVE_INFINITY : Number(trimmed);
  if (!Number.isFinite(value))
    return { ok: false, error: 'error.notFinite', vars: { value: quoteInput(text) } };
  return { ok: true, value: Object.is(value, -0) ? 0 : value };
}

/** b^e mod m for e ≥ 0. */
function powMod(base: bigint, exponent: bigint, modulus: bigint): bigint {
  let result = 1n % modulus;
  let b = base % modulus;
  let e = exponent;
  while (e > 0n) {
    if (e & 1n) result = (result * b) % modulus;
    b = (b * b) % modulus;
    e >>= 1n;
  }
  return result;
}

/**
 * An angle typed in degrees, reduced into (−180, 180] exactly: the residue of the decimal as
 * typed, not of its nearest double, so 1e20 is −80 and 12345678901234567891 is 91. Any size
 * is read (1e309 too); only text longer than 64 characters is refused, as no one means it.
 * The one rounding is the last step, from the exact residue to the nearest double.
 */
export function parseDegreesText(text: string): Parsed<number> {
  const trimmed = normalise(text);
  const match = NUMBER_PATTERN.exec(trimmed);
  if (!match) return { ok: false, error: 'error.notNumber', vars: { value: quoteInput(text) } };
  if (trimmed.length > MAX_NUMBER_TEXT)
    return {
      ok: false,
      error: 'error.angleTooLong',
      vars: { value: quoteInput(text), max: String(MAX_NUMBER_TEXT) },
    };
  const [, sign = '', body = '', exponentText = '0'] = match;
  const plain = Number(trimmed);
  // Up to 180 in size nothing needs reducing, and Number() rounds the typed decimal correctly.
  if (Math.abs(plain) < 180) return { ok: true, value: plain === 0 ? 0 : plain };
  const [whole = '', fraction = ''] = body.split('.');
  const digits = BigInt(`${whole}${fraction}` || '0');
  // The value is digits · 10^−scale; at |value| ≥ 180 the scale is below the number of digits.
  const scale = BigInt(fraction.length) - BigInt(exponentText);
  const s = scale > 0n ? Number(scale) : 0;
  const unit = 10n ** BigInt(s);
  const turn = 360n * unit;
  // The residue in [0, 360), scaled by 10^s: exact integer arithmetic.
  let residue = scale > 0n ? digits % turn : (digits * powMod(10n, -scale, turn)) % turn;
  if (sign === '-' && residue !== 0n) residue = turn - residue;
  if (residue > 180n * unit) residue -= turn;
  const magnitude = (residue < 0n ? -residue : residue).toString().padStart(s + 1, '0');
  const decimal = s > 0 ? `${magnitude.slice(0, -s)}.${magnitude.slice(-s)}` : magnitude;
  const value = Number(`${residue < 0n ? '-' : ''}${decimal}`);
  // A residue just above −180 can round to the double −180, which is the same angle as 180.
  return { ok: true, value: value === -180 ? 180 : value === 0 ? 0 : value };
}

/** An angle typed in degrees, returned in radians in (−π, π], reduced exactly (parseDegreesText). */
export function parseDegrees(text: string): Parsed<number> {
  const parsed = parseDegreesText(text);
  // wrapAngle only guards against degToRad rounding a residue just above −180 onto −π.
  return parsed.ok ? { ok: true, value: wrapAngle(degToRad(parsed.value)) } : parsed;
}

/**
 * What separates the numbers of a typed axis: spaces, a semicolon, or a comma beside a space.
 * A comma between digits is a decimal comma ("0,5 0 1"), as a point is ("0.5 0 1").
 */
const AXIS_SEPARATOR = /\s*;\s*|\s*,\s+|\s+,\s*|\s+/;

/**
 * An axis typed as "x y z": three numbers separated by spaces (or semicolons, or commas with a
 * space), each with a decimal point or comma; or "x,y,z" with commas alone, as the link writes
 * it. Commas alone that cannot be read as three numbers ("0,5,0,5,1") are refused as
 * ambiguous. Must be finite and non-zero.
 */
export function parseAxis(text: string): Parsed<Vec3> {
  const flat = text.trim().replace(/\u2212/g, '-');
  const spaced = flat.split(AXIS_SEPARATOR).filter((s) => s.length > 0);
  const parts = spaced.length === 1 ? flat.split(',') : spaced;
  if (parts.length !== 3) return { ok: false, error: 'error.axisFormat' };
  const values: number[] = [];
  for (const part of parts) {
    const parsed = parseNumber(part);
    if (!parsed.ok)
      return parsed.error === 'error.notFinite'
        ? { ok: false, error: 'error.axisNotFinite' }
        : { ok: false, error: 'error.axisFormat' };
    values.push(parsed.value);
  }
  const [x = 0, y = 0, z = 0] = values;
  return checkAxis(vec3(x, y, z));
}

/** Accepts a vector as an axis when it is finite and not zero (also not lost to underflow). */
export function checkAxis(v: Vec3): Parsed<Vec3> {
  if (![v.x, v.y, v.z].every(Number.isFinite)) return { ok: false, error: 'error.axisNotFinite' };
  // Scale by the largest component first: subnormal components (1e−320) would otherwise keep
  // too few digits to normalise to a unit vector, and huge ones would overflow.
  const biggest = Math.max(Math.abs(v.x), Math.abs(v.y), Math.abs(v.z));
  if (!(biggest > 0)) return { ok: false, error: 'error.axisZero' };
  const x = v.x / biggest;
  const y = v.y / biggest;
  const z = v.z / biggest;
  const len = Math.hypot(x, y, z);
  return { ok: true, value: vec3(x / len, y / len, z / len) };
}
