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

/** A finite number written in plain decimal or exponent notation (a Unicode minus is accepted). */
export function parseNumber(text: string): Parsed<number> {
  const trimmed = text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(',', '.');
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(trimmed)) {
    return { ok: false, error: 'error.notNumber', vars: { value: quoteInput(text) } };
  }
  const value = trimmed.length > MAX_NUMBER_TEXT ? Number.POSITIVE_INFINITY : Number(trimmed);
  if (!Number.isFinite(value))
    return { ok: false, error: 'error.notFinite', vars: { value: quoteInput(text) } };
  return { ok: true, value: Object.is(value, -0) ? 0 : value };
}

/** An angle typed in degrees, returned in radians wrapped into (−π, π]. */
export function parseDegrees(text: string): Parsed<number> {
  const parsed = parseNumber(text);
  if (!parsed.ok) return parsed;
  return { ok: true, value: wrapAngle(degToRad(parsed.value)) };
}

/** An axis typed as "x y z" (spaces, commas or semicolons between). Must be finite and non-zero. */
export function parseAxis(text: string): Parsed<Vec3> {
  const parts = text
    .trim()
    .replace(/\u2212/g, '-')
    .split(/[\s,;]+/)
    .filter((s) => s.length > 0);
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
