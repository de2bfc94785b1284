/**
 * The URL codec: the whole state as query parameters, version 1. Parsing is strict: a value
 * that is malformed, out of range or hostile is ignored and named in `issues`, while every
 * other parameter still applies. See README, "URL parameters".
 */
import { isLang, type Lang, type MessageKey } from '../i18n';
import {
  BASIS_UNITS,
  degToRad,
  fromPolarComplex,
  radToDeg,
  type Vec3,
  wrapAngle,
} from '../quaternion';
import { installedSlices, isChapterId } from './chapters';
import { MAX_SPEED, MIN_SPEED } from './defaults';
import { parseAxis, parseNumber } from './inputs';
import {
  ALGEBRA_VIEWS,
  ANGLE_IDS,
  type AngleId,
  type Choices,
  COMPLEX_EXTENTS,
  DEFAULT_ALGEBRA,
  DEFAULT_COMPLEX_VIEW,
  DEFAULT_TOGGLES,
  EXAMPLE_ANGLES,
  FRAME_IDS,
  INVERSE_SCALE,
  TOGGLE_IDS,
  type ToggleId,
  type UrlIssue,
} from './store';

export const URL_VERSION = '1';
/** Longer values are not read at all: no parameter of ours needs more. */
const MAX_VALUE_LENGTH = 200;
/** Parameters past this many are not read. */
const MAX_PARAMS = 40;
/** Largest modulus of a complex factor in the complex-numbers chapter. */
export const MAX_MODULUS = 3;
/** The camera's distance from the origin, as the orbit controls allow it. */
export const MIN_CAMERA_DISTANCE = 1.5;
export const MAX_CAMERA_DISTANCE = 12;
/** Most states in a lecture sequence, and the longest sequence value read. */
const MAX_SEQUENCE = 20;
const MAX_SEQUENCE_LENGTH = 8000;

type Values = { -readonly [K in keyof Choices]?: Choices[K] } & {
  /** Each chapter's patch of its slice, merged over its defaults at the end. */
  slicePatches?: Record<string, object>;
  hide?: ToggleId[];
  reveal?: ToggleId[];
  /** Chapter-local choices, each read on its own and merged over the defaults at the end. */
  algebraPatch?: { -readonly [K in keyof Choices['algebra']]?: Choices['algebra'][K] };
  complexPatch?: { -readonly [K in keyof Choices['complexView']]?: Choices['complexView'][K] };
};
type Reading =
  | { readonly ok: true; readonly apply: (v: Values) => void }
  | {
      readonly ok: false;
      readonly reason: MessageKey;
      readonly vars?: Readonly<Record<string, string>>;
    };

const ok = (apply: (v: Values) => void): Reading => ({ ok: true, apply });
const bad = (reason: MessageKey, vars?: Readonly<Record<string, string>>): Reading =>
  vars ? { ok: false, reason, vars } : { ok: false, reason };

function oneOf<T extends string>(list: readonly T[], raw: string): raw is T {
  return (list as readonly string[]).includes(raw);
}

function readAngle(raw: string, apply: (v: Values, rad: number) => void): Reading {
  const parsed = parseNumber(raw);
  if (!parsed.ok || !Number.isFinite(degToRad(parsed.value))) return bad('url.notDegrees');
  const rad = wrapAngle(degToRad(parsed.value));
  return ok((v) => apply(v, rad));
}

function readAxis(raw: string, apply: (v: Values, axis: Vec3) => void): Reading {
  const parsed = parseAxis(raw);
  if (!parsed.ok) return bad(parsed.error === 'error.axisZero' ? 'url.zeroAxis' : 'url.notAxis');
  return ok((v) => apply(v, parsed.value));
}

function readInteger(raw: string, max: number, apply: (v: Values, k: number) => void): Reading {
  if (!/^\d$/.test(raw) || Number(raw) > max)
    return bad('url.outOfRange', { min: '0', max: String(max) });
  return ok((v) => apply(v, Number(raw)));
}

function readComplex(raw: string, apply: (v: Values, r: number, deg: number) => void): Reading {
  const parts = raw.split(',');
  if (parts.length !== 2) return bad('url.notComplex');
  const r = parseNumber(parts[0] ?? '');
  const a = parseNumber(parts[1] ?? '');
  if (!r.ok || !a.ok) return bad('url.notComplex');
  if (r.value < 0 || r.value > MAX_MODULUS)
    return bad('url.outOfRange', { min: '0', max: String(MAX_MODULUS) });
  return ok((v) => apply(v, r.value, a.value));
}

function readFlag(raw: string, apply: (v: Values, on: boolean) => void): Reading {
  return raw === '1' || raw === '0' ? ok((v) => apply(v, raw === '1')) : bad('url.notBoolean');
}

function readChoice<T extends string>(
  list: readonly T[],
  raw: string,
  apply: (v: Values, value: T) => void,
): Reading {
  return oneOf(list, raw)
    ? ok((v) => apply(v, raw))
    : bad('url.notOneOf', { list: list.join(', ') });
}

/** A finite number in [min, max]. */
function readRange(
  raw: string,
  min: number,
  max: number,
  apply: (v: Values, x: number) => void,
): Reading {
  const parsed = parseNumber(raw);
  if (!parsed.ok) return bad('url.notNumber');
  if (parsed.value < min || parsed.value > max)
    return bad('url.outOfRange', { min: String(min), max: String(max) });
  return ok((v) => apply(v, parsed.value));
}

const algebra = (v: Values) => {
  v.algebraPatch ??= {};
  return v.algebraPatch;
};
const complexView = (v: Values) => {
  v.complexPatch ??= {};
  return v.complexPatch;
};

function readToggles(raw: string, apply: (v: Values, ids: ToggleId[]) => void): Reading {
  const ids = raw.split(',').filter((s) => s.length > 0);
  if (!ids.every((id) => oneOf(TOGGLE_IDS, id))) return bad('url.unknownObject');
  return ok((v) => apply(v, ids));
}

/** How each parameter is read. The order here is the order in which links are written. */
const READERS = {
  v: (raw: string) => (raw === URL_VERSION ? ok(() => {}) : bad('url.unknownVersion')),
  ch: (raw: string) =>
    isChapterId(raw) ? ok((v) => (v.chapter = raw)) : bad('url.unknownChapter'),
  lang: (raw: string) => (isLang(raw) ? ok((v) => (v.lang = raw)) : bad('url.unknownLanguage')),
  phi: (raw: string) => readAngle(raw, (v, rad) => (v.phi = rad)),
  n: (raw: string) => readAxis(raw, (v, axis) => (v.n = axis)),
  theta: (raw: string) => readAngle(raw, (v, rad) => (v.theta = rad)),
  m: (raw: string) => readAxis(raw, (v, axis) => (v.m = axis)),
  speed: (raw: string) => {
    const parsed = parseNumber(raw);
    if (!parsed.ok) return bad('url.notNumber');
    const rad = degToRad(parsed.value);
    const [min, max] = [radToDeg(MIN_SPEED), radToDeg(MAX_SPEED)].map((x) => String(Math.round(x)));
    if (rad < MIN_SPEED || rad > MAX_SPEED)
      return bad('url.outOfRange', { min: min ?? '', max: max ?? '' });
    return ok((v) => (v.speed = rad));
  },
  play: (raw: string) => {
    // "1" is kept as a short form for "phi", the angle most chapters play.
    const ids = raw === '1' ? ['phi'] : raw === '0' ? [] : raw.split(',');
    if (!ids.every((id) => oneOf(ANGLE_IDS, id))) return bad('url.unknownAngle');
    return ok((v) => (v.playing = { phi: ids.includes('phi'), theta: ids.includes('theta') }));
  },
  frame: (raw: string) =>
    oneOf(FRAME_IDS, raw) ? ok((v) => (v.frame = raw)) : bad('url.unknownFrame'),
  step: (raw: string) => readInteger(raw, 3, (v, k) => (v.frameStep = k)),
  cstep: (raw: string) => readInteger(raw, 2, (v, k) => (v.conjStep = k)),
  neg: (raw: string) =>
    raw === '1' || raw === '0' ? ok((v) => (v.negate = raw === '1')) : bad('url.notBoolean'),
  z1: (raw: string) => readComplex(raw, (v, r, deg) => (v.z1 = fromPolarComplex(r, degToRad(deg)))),
  z2: (raw: string) => readComplex(raw, (v, r, deg) => (v.z2 = fromPolarComplex(r, degToRad(deg)))),
  zoom: (raw: string) =>
    readInteger(raw, COMPLEX_EXTENTS.length - 1, (v, k) => (complexView(v).zoom = k)),
  conj: (raw: string) => readFlag(raw, (v, on) => (complexView(v).conjugates = on)),
  euler: (raw: string) => readFlag(raw, (v, on) => (complexView(v).euler = on)),
  view: (raw: string) => readChoice(ALGEBRA_VIEWS, raw, (v, view) => (algebra(v).view = view)),
  cell: (raw: string) => {
    const [row, column] = [raw[0] ?? '', raw[1] ?? ''];
    if (raw.length !== 2 || !oneOf(BASIS_UNITS, row) || !oneOf(BASIS_UNITS, column))
      return bad('url.notCell');
    return ok((v) => Object.assign(algebra(v), { row, column }));
  },
  turn: (raw: string) => readRange(raw, 0, 100, (v, percent) => (algebra(v).turn = percent / 100)),
  inv: (raw: string) =>
    readRange(raw, INVERSE_SCALE.min, INVERSE_SCALE.max, (v, s) => (algebra(v).scale = s)),
  ex: (raw: string) => readChoice(EXAMPLE_ANGLES, raw, (v, angle) => (v.example = angle)),
  cam: (raw: string) => {
    const parts = raw.split(',').map((part) => parseNumber(part));
    if (parts.length !== 3 || !parts.every((part) => part.ok)) return bad('url.notAxis');
    const [x = 0, y = 0, z = 0] = parts.map((part) => (part.ok ? part.value : 0));
    const distance = Math.hypot(x, y, z);
    if (distance < MIN_CAMERA_DISTANCE || distance > MAX_CAMERA_DISTANCE) {
      return bad('url.outOfRange', {
        min: String(MIN_CAMERA_DISTANCE),
        max: String(MAX_CAMERA_DISTANCE),
      });
    }
    return ok((v) => (v.camera = { x, y, z }));
  },
  embed: (raw: string) => readFlag(raw, (v, on) => (v.embed = on)),
  controls: (raw: string) => readFlag(raw, (v, on) => (v.embedControls = on)),
  lock: (raw: string) => readFlag(raw, (v, on) => (v.locked = on)),
  seq: (raw: string) => {
    const states = raw.split('|').filter((state) => state.length > 0);
    if (states.length > MAX_SEQUENCE) return bad('url.tooMany', { max: String(MAX_SEQUENCE) });
    // Each state must itself be a clean link; one that is not is refused whole, not guessed at.
    if (states.some((state) => parseUrl(state, DEFAULT_TOGGLES).issues.length > 0))
      return bad('url.badSequence');
    return ok((v) => (v.sequence = states));
  },
  hide: (raw: string) => readToggles(raw, (v, ids) => (v.hide = ids)),
  show: (raw: string) => readToggles(raw, (v, ids) => (v.reveal = ids)),
} satisfies Record<string, (raw: string) => Reading>;

/** The installed chapter slice that has a parameter `name`, if any. */
function findSliceParam(name: string) {
  for (const slice of installedSlices()) {
    const param = slice.params.find((p) => p.name === name);
    if (param) return { slice, param };
  }
  return undefined;
}

/** Each slice the link names: its defaults, the link's values over them, clamped. */
function slicesFrom(patches: Record<string, object>): Record<string, object> {
  const slices: Record<string, object> = {};
  for (const slice of installedSlices()) {
    const patch = patches[slice.id];
    if (!patch) continue;
    const merged = { ...slice.defaults, ...patch };
    slices[slice.id] = slice.clamp ? slice.clamp(merged) : merged;
  }
  return slices;
}

type Known = keyof typeof READERS;
const KNOWN = Object.keys(READERS) as Known[];

/** The names of the parameters every chapter shares: no chapter's slice may reuse one. */
export const SHARED_PARAMS: readonly string[] = KNOWN;

export interface ParsedUrl {
  /** The choices the link sets; parameters it lacks or that were ignored are absent. */
  readonly values: Partial<Choices>;
  readonly issues: readonly UrlIssue[];
  /** The language named by the link, if any (it overrides the remembered one). */
  readonly lang?: Lang;
}

/**
 * Reads a query string (with or without the leading "?"). Never throws. `hide` and `show`
 * come back as `values.show`, applied over `baseShow`.
 */
export function parseUrl(search: string, baseShow: Choices['show']): ParsedUrl {
  const issues: UrlIssue[] = [];
  const values: Values = {};
  const params = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const seen = new Set<string>();
  let count = 0;
  for (const [name, raw] of params) {
    count += 1;
    if (count > MAX_PARAMS) {
      issues.push({ param: '…', reason: 'url.tooMany', vars: { max: String(MAX_PARAMS) } });
      break;
    }
    const label = name.length > 24 ? `${name.slice(0, 24)}…` : name;
    const sliceParam = oneOf(KNOWN, name) ? undefined : findSliceParam(name);
    if (sliceParam && !seen.has(name) && raw.length <= MAX_VALUE_LENGTH) {
      seen.add(name);
      const reading = sliceParam.param.read(raw);
      if (reading.ok) {
        values.slicePatches ??= {};
        const id = sliceParam.slice.id;
        values.slicePatches[id] = { ...values.slicePatches[id], ...reading.value };
      } else
        issues.push({
          param: name,
          reason: reading.reason,
          ...(reading.vars ? { vars: reading.vars } : {}),
        });
    } else if (sliceParam) {
      issues.push({ param: name, reason: seen.has(name) ? 'url.duplicate' : 'url.tooLong' });
      seen.add(name);
    } else if (!oneOf(KNOWN, name)) {
      issues.push({ param: label, reason: 'url.unknownParam' });
    } else if (seen.has(name)) {
      issues.push({ param: name, reason: 'url.duplicate' });
    } else if (raw.length > (name === 'seq' ? MAX_SEQUENCE_LENGTH : MAX_VALUE_LENGTH)) {
      seen.add(name);
      issues.push({ param: name, reason: 'url.tooLong' });
    } else {
      seen.add(name);
      const reading = READERS[name](raw);
      if (reading.ok) reading.apply(values);
      else
        issues.push({
          param: name,
          reason: reading.reason,
          ...(reading.vars ? { vars: reading.vars } : {}),
        });
    }
  }
  const { hide, reveal, algebraPatch, complexPatch, slicePatches, ...chosen } = values;
  const rest: Partial<Choices> = {
    ...chosen,
    ...(slicePatches ? { slices: slicesFrom(slicePatches) } : {}),
    ...(algebraPatch ? { algebra: { ...DEFAULT_ALGEBRA, ...algebraPatch } } : {}),
    ...(complexPatch ? { complexView: { ...DEFAULT_COMPLEX_VIEW, ...complexPatch } } : {}),
  };
  const result: Partial<Choices> =
    hide || reveal
      ? {
          ...rest,
          show: Object.fromEntries(
            TOGGLE_IDS.map((id) => [
              id,
              reveal?.includes(id) ? true : hide?.includes(id) ? false : baseShow[id],
            ]),
          ) as Choices['show'],
        }
      : rest;
  return result.lang ? { values: result, issues, lang: result.lang } : { values: result, issues };
}

function formatNumber(value: number, digits: number): string {
  const fixed = value.toFixed(digits).replace(/\.?0+$/, '');
  return fixed === '-0' ? '0' : fixed;
}

function formatAxis(v: Vec3): string {
  return [v.x, v.y, v.z].map((c) => formatNumber(c, 6)).join(',');
}

function formatComplex(z: Choices['z1']): string {
  return `${formatNumber(Math.hypot(z.re, z.im), 6)},${formatNumber(radToDeg(Math.atan2(z.im, z.re)), 4)}`;
}

/** Writes the choices as a query string (without "?"). Values equal to a neutral default are left out. */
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
  const playing = ANGLE_IDS.filter((id: AngleId) => c.playing[id]);
  if (playing.length > 0) params.set('play', playing.join(','));
  if (c.frame !== 'world') params.set('frame', c.frame);
  if (c.frameStep !== 0) params.set('step', String(c.frameStep));
  if (c.conjStep !== 0) params.set('cstep', String(c.conjStep));
  if (c.negate) params.set('neg', '1');
  // A chapter's own choices are written for that chapter only, and only where they differ
  // from the defaults, so that links stay short.
  if (c.chapter === 'complex') {
    params.set('z1', formatComplex(c.z1));
    params.set('z2', formatComplex(c.z2));
    const view = c.complexView;
    if (view.zoom !== DEFAULT_COMPLEX_VIEW.zoom) params.set('zoom', String(view.zoom));
    if (view.conjugates !== DEFAULT_COMPLEX_VIEW.conjugates)
      params.set('conj', view.conjugates ? '1' : '0');
    if (view.euler !== DEFAULT_COMPLEX_VIEW.euler) params.set('euler', view.euler ? '1' : '0');
  }
  if (c.chapter === 'algebra') {
    const a = c.algebra;
    if (a.view !== DEFAULT_ALGEBRA.view) params.set('view', a.view);
    if (a.row !== DEFAULT_ALGEBRA.row || a.column !== DEFAULT_ALGEBRA.column)
      params.set('cell', `${a.row}${a.column}`);
    if (a.turn !== DEFAULT_ALGEBRA.turn) params.set('turn', formatNumber(a.turn * 100, 4));
    if (a.scale !== DEFAULT_ALGEBRA.scale) params.set('inv', formatNumber(a.scale, 4));
  }
  if (c.chapter === 'example' && c.example !== 'article') params.set('ex', c.example);
  const slice = installedSlices().find((sl) => sl.id === c.chapter);
  if (slice) {
    for (const param of slice.params) {
      const value = param.write(c.slices[slice.id] ?? slice.defaults);
      if (value !== undefined) params.set(param.name, value);
    }
  }
  // Objects are written relative to the defaults: hidden ones that are shown by default, and
  // shown ones that are hidden by default.
  if (c.camera) params.set('cam', formatAxis(c.camera));
  if (c.embed) params.set('embed', '1');
  if (c.embed && !c.embedControls) params.set('controls', '0');
  if (c.locked) params.set('lock', '1');
  if (c.sequence.length > 0) params.set('seq', c.sequence.join('|'));
  const hidden = TOGGLE_IDS.filter((id) => !c.show[id] && DEFAULT_TOGGLES[id]);
  const shown = TOGGLE_IDS.filter((id) => c.show[id] && !DEFAULT_TOGGLES[id]);
  if (hidden.length > 0) params.set('hide', hidden.join(','));
  if (shown.length > 0) params.set('show', shown.join(','));
  // Commas are safe in a query and keep links readable.
  return params.toString().replace(/%2C/g, ',');
}
