/**
 * The URL codec: the whole state as query parameters, version 1. Parsing is strict: a value
 * that is malformed, out of range or hostile is ignored and named in `issues`, while every
 * other parameter still applies. See README, "URL parameters".
 */
import { isLang, type Lang } from '../i18n';
import { degToRad, radToDeg, type Vec3, wrapAngle } from '../quaternion';
import { MAX_SPEED, MIN_SPEED } from './defaults';
import { parseAxis, parseNumber } from './inputs';
import {
  CHAPTER_IDS,
  type ChapterId,
  type Choices,
  TOGGLE_IDS,
  type ToggleId,
  type UrlIssue,
} from './store';

export const URL_VERSION = '1';
/** Longer values are not read at all: no parameter of ours needs more. */
const MAX_VALUE_LENGTH = 200;
/** Parameters past this many are not read. */
const MAX_PARAMS = 40;

const KNOWN = ['v', 'ch', 'lang', 'phi', 'n', 'theta', 'm', 'speed', 'play', 'hide'] as const;
type Known = (typeof KNOWN)[number];

export interface ParsedUrl {
  /** The choices the link sets; parameters it lacks or that were ignored are absent. */
  readonly values: Partial<Choices>;
  readonly issues: readonly UrlIssue[];
  /** The language named by the link, if any (it overrides the remembered one). */
  readonly lang?: Lang;
}

function isKnown(name: string): name is Known {
  return (KNOWN as readonly string[]).includes(name);
}

function isChapter(value: string): value is ChapterId {
  return (CHAPTER_IDS as readonly string[]).includes(value);
}

function isToggle(value: string): value is ToggleId {
  return (TOGGLE_IDS as readonly string[]).includes(value);
}

type Reading =
  | { ok: true; apply: (v: Record<string, unknown>) => void }
  | { ok: false; reason: string };

function readParam(name: Known, raw: string): Reading {
  const bad = (reason: string): Reading => ({ ok: false, reason });
  switch (name) {
    case 'v':
      return raw === URL_VERSION ? { ok: true, apply: () => {} } : bad(`unknown version “${raw}”`);
    case 'ch':
      return isChapter(raw)
        ? { ok: true, apply: (v) => (v.chapter = raw) }
        : bad('unknown chapter');
    case 'lang':
      return isLang(raw) ? { ok: true, apply: (v) => (v.lang = raw) } : bad('unknown language');
    case 'phi':
    case 'theta': {
      const parsed = parseNumber(raw);
      if (!parsed.ok) return bad('not a finite number of degrees');
      const rad = wrapAngle(degToRad(parsed.value));
      return { ok: true, apply: (v) => (v[name] = rad) };
    }
    case 'n':
    case 'm': {
      const parsed = parseAxis(raw);
      if (!parsed.ok)
        return bad(
          parsed.error === 'error.axisZero'
            ? 'the zero axis has no direction'
            : 'not three finite numbers',
        );
      return { ok: true, apply: (v) => (v[name] = parsed.value) };
    }
    case 'speed': {
      const parsed = parseNumber(raw);
      if (!parsed.ok) return bad('not a number');
      const rad = degToRad(parsed.value);
      if (rad < MIN_SPEED || rad > MAX_SPEED)
        return bad(`out of range (${radToDeg(MIN_SPEED)}–${radToDeg(MAX_SPEED)})`);
      return { ok: true, apply: (v) => (v.speed = rad) };
    }
    case 'play':
      return raw === '1' || raw === '0'
        ? { ok: true, apply: (v) => (v.playing = raw === '1') }
        : bad('must be 0 or 1');
    case 'hide': {
      const ids = raw.split(',').filter((s) => s.length > 0);
      if (!ids.every(isToggle)) return bad('unknown object');
      return { ok: true, apply: (v) => (v.hide = ids) };
    }
  }
}

/**
 * Reads a query string (with or without the leading "?"). Never throws. The hidden objects
 * come back as `values.show` merged over `baseShow`.
 */
export function parseUrl(search: string, baseShow: Choices['show']): ParsedUrl {
  const issues: UrlIssue[] = [];
  const values: Record<string, unknown> = {};
  let params: URLSearchParams;
  try {
    params = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  } catch {
    return { values: {}, issues: [{ param: '?', reason: 'unreadable' }] };
  }
  const seen = new Set<string>();
  let count = 0;
  for (const [name, raw] of params) {
    count += 1;
    if (count > MAX_PARAMS) {
      issues.push({ param: '…', reason: `more than ${MAX_PARAMS} parameters` });
      break;
    }
    const label = name.length > 24 ? `${name.slice(0, 24)}…` : name;
    if (!isKnown(name)) {
      issues.push({ param: label, reason: 'unknown parameter' });
      continue;
    }
    if (seen.has(name)) {
      issues.push({ param: name, reason: 'given more than once; the first was used' });
      continue;
    }
    seen.add(name);
    if (raw.length > MAX_VALUE_LENGTH) {
      issues.push({ param: name, reason: 'value too long' });
      continue;
    }
    const reading = readParam(name, raw);
    if (reading.ok) reading.apply(values);
    else issues.push({ param: name, reason: reading.reason });
  }
  const { hide, ...rest } = values as Record<string, unknown> & { hide?: ToggleId[] };
  if (hide) {
    const show = { ...baseShow };
    for (const id of TOGGLE_IDS) show[id] = !hide.includes(id);
    (rest as Record<string, unknown>).show = show;
  }
  const result = rest as Partial<Choices>;
  return result.lang ? { values: result, issues, lang: result.lang } : { values: result, issues };
}

function formatNumber(value: number, digits: number): string {
  const fixed = value.toFixed(digits).replace(/\.?0+$/, '');
  return fixed === '-0' ? '0' : fixed;
}

function formatAxis(v: Vec3): string {
  return [v.x, v.y, v.z].map((c) => formatNumber(c, 6)).join(',');
}

/** Writes the choices as a query string (without "?"), every value explicit but the defaults of toggles. */
export function serializeUrl(c: Choices): string {
  const params = new URLSearchParams();
  params.set('v', URL_VERSION);
  params.set('ch', c.chapter);
  params.set('lang', c.lang);
  params.set('phi', formatNumber(radToDeg(c.phi), 4));
  params.set('n', formatAxis(c.n));
  params.set('theta', formatNumber(radToDeg(c.theta), 4));
  params.set('m', formatAxis(c.m));
  params.set('speed', formatNumber(radToDeg(c.speed), 3));
  if (c.playing) params.set('play', '1');
  const hidden = TOGGLE_IDS.filter((id) => !c.show[id]);
  if (hidden.length > 0) params.set('hide', hidden.join(','));
  // Commas are safe in a query and keep links readable.
  return params.toString().replace(/%2C/g, ',');
}
