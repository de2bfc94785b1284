/**
 * How one value of a link is read and written. Reading is strict: a value that is malformed or
 * out of range is refused with the reason a person reads in the notice, never guessed at.
 */
import type { MessageKey } from '../i18n';
import { radToDeg, type Vec3, wrapDegrees } from '../quaternion';
import { parseAxis, parseDegrees, parseNumber } from './inputs';

export type Reading<T> =
  | { readonly ok: true; readonly value: T }
  | {
      readonly ok: false;
      readonly reason: MessageKey;
      readonly vars?: Readonly<Record<string, string>>;
    };

export const ok = <T>(value: T): Reading<T> => ({ ok: true, value });
export const bad = <T = never>(
  reason: MessageKey,
  vars?: Readonly<Record<string, string>>,
): Reading<T> => (vars ? { ok: false, reason, vars } : { ok: false, reason });

/** The same reading with its value changed by `f`. */
export function mapReading<T, U>(reading: Reading<T>, f: (value: T) => U): Reading<U> {
  return reading.ok ? ok(f(reading.value)) : reading;
}

export function isOneOf<T extends string>(list: readonly T[], raw: string): raw is T {
  return (list as readonly string[]).includes(raw);
}

/** An angle in degrees of any size, reduced exactly (parseDegrees), as radians in (−π, π]. */
export function readAngle(raw: string): Reading<number> {
  const parsed = parseDegrees(raw);
  if (parsed.ok) return ok(parsed.value);
  return bad(parsed.error === 'error.angleTooLong' ? 'url.tooLong' : 'url.notDegrees');
}

/** An axis "x,y,z", normalised; a zero vector is refused. */
export function readAxis(raw: string): Reading<Vec3> {
  const parsed = parseAxis(raw);
  if (!parsed.ok) return bad(parsed.error === 'error.axisZero' ? 'url.zeroAxis' : 'url.notAxis');
  return ok(parsed.value);
}

/** One digit from 0 to `max`. */
export function readDigit(raw: string, max: number): Reading<number> {
  if (!/^\d$/.test(raw) || Number(raw) > max)
    return bad('url.outOfRange', { min: '0', max: String(max) });
  return ok(Number(raw));
}

/** "1" or "0". */
export function readFlag(raw: string): Reading<boolean> {
  return raw === '1' || raw === '0' ? ok(raw === '1') : bad('url.notBoolean');
}

export function readChoice<T extends string>(list: readonly T[], raw: string): Reading<T> {
  return isOneOf(list, raw) ? ok(raw) : bad('url.notOneOf', { list: list.join(', ') });
}

/** A finite number in [min, max]. */
export function readRange(raw: string, min: number, max: number): Reading<number> {
  const parsed = parseNumber(raw);
  if (!parsed.ok) return bad('url.notNumber');
  if (parsed.value < min || parsed.value > max)
    return bad('url.outOfRange', { min: String(min), max: String(max) });
  return ok(parsed.value);
}

/** A number with at most `digits` decimals, without trailing zeros (and never "-0"). */
export function formatNumber(value: number, digits: number): string {
  const fixed = value.toFixed(digits).replace(/\.?0+$/, '');
  return fixed === '-0' ? '0' : fixed;
}

/**
 * An angle in radians written in degrees with at most `digits` decimals, in (−180, 180]: a
 * value that rounds to −180 is written 180, so a link reads back exactly what was shown.
 */
export function formatAngle(rad: number, digits: number): string {
  const text = formatNumber(wrapDegrees(radToDeg(rad)), digits);
  return text === '-180' ? '180' : text;
}

export function formatAxis(v: Vec3): string {
  return [v.x, v.y, v.z].map((c) => formatNumber(c, 6)).join(',');
}
