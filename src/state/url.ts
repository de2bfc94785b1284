/**
 * The URL codec: the whole state as query parameters, version 1. Parsing is strict: a value
 * that is malformed, out of range or hostile is ignored and named in `issues`, while every
 * other parameter still applies. The shared parameters are read here; each chapter's own are
 * read by its slice (./slices.ts). See README, "URL parameters".
 */

import { isLang, type Lang } from '../i18n';
import { degToRad, radToDeg } from '../quaternion';
import {
  installedSlices,
  isChapterId,
  offeredFrames,
  openingFrame,
  startChapter,
} from './chapters';
import { MAX_SPEED, MIN_SPEED } from './defaults';
import { parseNumber } from './inputs';
import { MAX_STEP_NOTE, MAX_STEP_TITLE, readStep, stepFits } from './lectureSteps';
import {
  bad,
  formatAngle,
  formatAxis,
  formatNumber,
  isOneOf,
  mapReading,
  ok,
  type Reading,
  readAngle,
  readAxis,
  readChoice,
  readFlag,
  readRange,
} from './params';
import {
  ANGLE_IDS,
  type AngleId,
  type Choices,
  COMPONENT_ORDERS,
  DEFAULT_TOGGLES,
  defaultChoices,
  FRAME_IDS,
  MAX_SCALE,
  MIN_SCALE,
  PALETTE_IDS,
  PRODUCT_CONVENTIONS,
  ROTATION_SENSES,
  THEME_IDS,
  TOGGLE_IDS,
  type ToggleId,
  type UrlIssue,
} from './store';

export const URL_VERSION = '1';
/** Longer values are not read at all: no parameter of ours needs more. */
const MAX_VALUE_LENGTH = 200;
/** Parameters past this many are not read. */
const MAX_PARAMS = 40;
/**
 * The camera's distance from the origin, as the orbit controls allow it (they always look at
 * the origin). At the least, the whole figure (the axes reach 1.35 from the origin, the
 * cylinders less) is in front of the near plane, CAMERA_NEAR; at the most, the unit ball
 * still spans a fifth of the view's height.
 */
export const MIN_CAMERA_DISTANCE = 1.5;
export const CAMERA_NEAR = 0.05;
export const MAX_CAMERA_DISTANCE = 12;
/** Most states in a lecture (`seq`), and the longest `seq` value read, in characters. */
export const MAX_LECTURE_STATES = 20;
export const MAX_SEQUENCE_LENGTH = 8000;

/** What one parameter sets: shared choices, or the objects to hide or show. */
type Values = { -readonly [K in keyof Choices]?: Choices[K] } & {
  hide?: ToggleId[];
  reveal?: ToggleId[];
};

function readToggles(raw: string): Reading<ToggleId[]> {
  const ids = raw.split(',').filter((s) => s.length > 0);
  return ids.every((id) => isOneOf(TOGGLE_IDS, id))
    ? ok(ids as ToggleId[])
    : bad('url.unknownObject');
}

function readSpeed(raw: string): Reading<number> {
  const parsed = parseNumber(raw);
  if (!parsed.ok) return bad('url.notNumber');
  const rad = degToRad(parsed.value);
  const [min = '', max = ''] = [MIN_SPEED, MAX_SPEED].map((x) => String(Math.round(radToDeg(x))));
  return rad < MIN_SPEED || rad > MAX_SPEED ? bad('url.outOfRange', { min, max }) : ok(rad);
}

function readCamera(raw: string): Reading<Choices['camera']> {
  const parts = raw.split(',').map((part) => parseNumber(part));
  if (parts.length !== 3 || !parts.every((part) => part.ok)) return bad('url.notAxis');
  const [x = 0, y = 0, z = 0] = parts.map((part) => (part.ok ? part.value : 0));
  const distance = Math.hypot(x, y, z);
  if (distance < MIN_CAMERA_DISTANCE || distance > MAX_CAMERA_DISTANCE)
    return bad('url.outOfRange', {
      min: String(MIN_CAMERA_DISTANCE),
      max: String(MAX_CAMERA_DISTANCE),
    });
  return ok({ x, y, z });
}

function readSequence(raw: string): Reading<string[]> {
  const states = raw.split('|').filter((state) => state.length > 0);
  if (states.length > MAX_LECTURE_STATES)
    return bad('url.tooManyStates', {
      max: String(MAX_LECTURE_STATES),
      count: String(states.length),
    });
  // Each state must itself be a clean link (its title and note aside); one that is not is
  // refused whole, not guessed at.
  if (states.some((state) => parseUrl(readStep(state).state, DEFAULT_TOGGLES).issues.length > 0))
    return bad('url.badSequence');
  if (states.some((state) => !stepFits(state)))
    return bad('url.stepTooLong', { title: String(MAX_STEP_TITLE), note: String(MAX_STEP_NOTE) });
  return ok(states);
}

const set =
  <T>(read: (raw: string) => Reading<T>, into: (value: T) => Values) =>
  (raw: string) =>
    mapReading(read(raw), into);

/** How each shared parameter is read. The order here is the order in which links are written. */
const READERS: Readonly<Record<string, (raw: string) => Reading<Values>>> = {
  v: (raw) => (raw === URL_VERSION ? ok({}) : bad('url.unknownVersion')),
  ch: (raw) => (isChapterId(raw) ? ok({ chapter: raw }) : bad('url.unknownChapter')),
  lang: (raw) => (isLang(raw) ? ok({ lang: raw }) : bad('url.unknownLanguage')),
  palette: (raw) => (isOneOf(PALETTE_IDS, raw) ? ok({ palette: raw }) : bad('url.unknownPalette')),
  theme: (raw) =>
    isOneOf(THEME_IDS, raw)
      ? ok({ theme: raw })
      : bad('url.unknownTheme', { list: THEME_IDS.join(', ') }),
  order: set(
    (raw) => readChoice(COMPONENT_ORDERS, raw),
    (order) => ({ order }),
  ),
  product: set(
    (raw) => readChoice(PRODUCT_CONVENTIONS, raw),
    (product) => ({ product }),
  ),
  sense: set(
    (raw) => readChoice(ROTATION_SENSES, raw),
    (sense) => ({ sense }),
  ),
  bg: (raw) => (raw === 'transparent' ? ok({ transparent: true }) : bad('url.unknownBg')),
  scale: set(
    (raw) => readRange(raw, MIN_SCALE, MAX_SCALE),
    (scale) => ({ scale }),
  ),
  phi: set(readAngle, (phi) => ({ phi })),
  n: set(readAxis, (n) => ({ n })),
  theta: set(readAngle, (theta) => ({ theta })),
  m: set(readAxis, (m) => ({ m })),
  speed: set(readSpeed, (speed) => ({ speed })),
  play: (raw) => {
    // "1" is kept as a short form for "phi", the angle most chapters play.
    const ids = raw === '1' ? ['phi'] : raw === '0' ? [] : raw.split(',');
    if (!ids.every((id) => isOneOf(ANGLE_IDS, id))) return bad('url.unknownAngle');
    return ok({ playing: { phi: ids.includes('phi'), theta: ids.includes('theta') } });
  },
  frame: (raw) => (isOneOf(FRAME_IDS, raw) ? ok({ frame: raw }) : bad('url.unknownFrame')),
  cam: set(readCamera, (camera) => ({ camera })),
  embed: set(readFlag, (embed) => ({ embed })),
  controls: set(readFlag, (embedControls) => ({ embedControls })),
  lock: set(readFlag, (locked) => ({ locked })),
  keys: (raw) => (raw === 'host' ? ok({ hostKeys: true }) : bad('url.unknownKeys')),
  seq: set(readSequence, (sequence) => ({ sequence })),
  hide: set(readToggles, (hide) => ({ hide })),
  show: set(readToggles, (reveal) => ({ reveal })),
};

/** The names of the parameters every chapter shares: no chapter's slice may reuse one. */
export const SHARED_PARAMS: readonly string[] = Object.keys(READERS);

/** The reader of parameter `name`: a shared one, or an installed chapter slice's. */
function readerOf(name: string): ((raw: string, into: Parsing) => Reading<unknown>) | undefined {
  const shared = Object.hasOwn(READERS, name) ? READERS[name] : undefined;
  if (shared)
    return (raw, into) => {
      const reading = shared(raw);
      if (reading.ok) Object.assign(into.values, reading.value);
      return reading;
    };
  for (const slice of installedSlices()) {
    const param = slice.params.find((p) => p.name === name);
    if (param)
      return (raw, into) => {
        const reading = param.read(raw);
        if (reading.ok) into.slices[slice.id] = { ...into.slices[slice.id], ...reading.value };
        return reading;
      };
  }
  return undefined;
}

/**
 * A frame that the link's chapter does not offer (Rotation has no p-frame) is refused by name,
 * so that the link never says one thing while the scene shows another. A chapter without a frame
 * choice ignores the frame: its scene is the same in every frame.
 */
function refuseFrameNotOffered(values: Values, issues: UrlIssue[]): void {
  const offered = offeredFrames(values.chapter ?? startChapter());
  if (values.frame === undefined || offered.length === 0 || offered.includes(values.frame)) return;
  issues.push({ param: 'frame', reason: 'url.notOneOf', vars: { list: offered.join(', ') } });
  delete values.frame;
}

interface Parsing {
  readonly values: Values;
  /** Each chapter's patch of its slice, merged over its defaults at the end. */
  readonly slices: Record<string, object>;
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
  const parsing: Parsing = { values: {}, slices: {} };
  const params = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const seen = new Set<string>();
  let count = 0;
  for (const [name, raw] of params) {
    count += 1;
    if (count > MAX_PARAMS) {
      issues.push({ param: '…', reason: 'url.tooMany', vars: { max: String(MAX_PARAMS) } });
      break;
    }
    const read = readerOf(name);
    if (!read) {
      issues.push({
        param: name.length > 24 ? `${name.slice(0, 24)}…` : name,
        reason: 'url.unknownParam',
      });
    } else if (seen.has(name)) {
      issues.push({ param: name, reason: 'url.duplicate' });
    } else if (raw.length > (name === 'seq' ? MAX_SEQUENCE_LENGTH : MAX_VALUE_LENGTH)) {
      seen.add(name);
      issues.push(
        name === 'seq'
          ? {
              param: name,
              reason: 'url.lectureTooLong',
              vars: { max: String(MAX_SEQUENCE_LENGTH) },
            }
          : { param: name, reason: 'url.tooLong' },
      );
    } else {
      seen.add(name);
      const reading = read(raw, parsing);
      if (!reading.ok)
        issues.push({
          param: name,
          reason: reading.reason,
          ...(reading.vars ? { vars: reading.vars } : {}),
        });
    }
  }
  refuseFrameNotOffered(parsing.values, issues);
  const { hide, reveal, ...chosen } = parsing.values;
  const result: Partial<Choices> = {
    ...chosen,
    ...(Object.keys(parsing.slices).length > 0 ? { slices: slicesFrom(parsing.slices) } : {}),
    ...(hide || reveal
      ? {
          show: Object.fromEntries(
            TOGGLE_IDS.map((id) => [
              id,
              reveal?.includes(id) ? true : hide?.includes(id) ? false : baseShow[id],
            ]),
          ) as Choices['show'],
        }
      : {}),
  };
  return result.lang ? { values: result, issues, lang: result.lang } : { values: result, issues };
}

/**
 * The whole state a link stands for: its values over the defaults of the chapter it names (so a
 * link without `frame` opens in that chapter's own frame). Used for the page's link, Back and
 * Forward, a lecture's step and the host's setState alike.
 */
export function choicesFromLink(values: Partial<Choices>, lang: Lang): Choices {
  return { ...defaultChoices(lang, values.chapter ?? startChapter()), ...values, lang };
}

/**
 * Whether the page's own link (on load, or Back and Forward) opens on the welcome page: it names
 * no chapter, or none that exists, and is not an embed, which opens the first chapter. States
 * read from elsewhere (a lecture's step, the host's setState) never open it.
 */
export function opensWelcome(values: Partial<Choices>): boolean {
  return values.chapter === undefined && values.embed !== true;
}

/** Writes the choices as a query string (without "?"). Values equal to a neutral default are left out. */
export function serializeUrl(c: Choices): string {
  const params = new URLSearchParams();
  params.set('v', URL_VERSION);
  // The welcome's link names no chapter: that is what opens it (opensWelcome).
  if (!c.welcome || c.embed) params.set('ch', c.chapter);
  params.set('lang', c.lang);
  if (c.palette !== 'default') params.set('palette', c.palette);
  if (c.theme !== 'auto') params.set('theme', c.theme);
  if (c.order !== 'wxyz') params.set('order', c.order);
  if (c.product !== 'hamilton') params.set('product', c.product);
  if (c.sense !== 'active') params.set('sense', c.sense);
  if (c.transparent) params.set('bg', 'transparent');
  if (c.scale !== 1) params.set('scale', formatNumber(c.scale, 2));
  params.set('phi', formatAngle(c.phi, 4));
  params.set('n', formatAxis(c.n));
  params.set('theta', formatAngle(c.theta, 4));
  params.set('m', formatAxis(c.m));
  params.set('speed', formatNumber(radToDeg(c.speed), 3));
  const playing = ANGLE_IDS.filter((id: AngleId) => c.playing[id]);
  if (playing.length > 0) params.set('play', playing.join(','));
  // The frame is written unless it is the one the chapter opens in (the world, or the q-frame of
  // the 2+2 planes): a link read back shows the same frame.
  if (c.frame !== openingFrame(c.chapter)) params.set('frame', c.frame);
  // A chapter's own choices are written for that chapter only, and only where they differ
  // from the defaults, so that links stay short.
  const slice = installedSlices().find((sl) => sl.id === c.chapter);
  for (const param of slice?.params ?? []) {
    const value = param.write(c.slices[c.chapter] ?? slice?.defaults ?? {});
    if (value !== undefined) params.set(param.name, value);
  }
  if (c.camera) params.set('cam', formatAxis(c.camera));
  if (c.embed) params.set('embed', '1');
  if (c.embed && !c.embedControls) params.set('controls', '0');
  if (c.locked) params.set('lock', '1');
  if (c.embed && c.hostKeys) params.set('keys', 'host');
  if (c.sequence.length > 0) params.set('seq', c.sequence.join('|'));
  // Objects are written relative to the defaults: hidden ones that are shown by default, and
  // shown ones that are hidden by default.
  const hidden = TOGGLE_IDS.filter((id) => !c.show[id] && DEFAULT_TOGGLES[id]);
  const shown = TOGGLE_IDS.filter((id) => c.show[id] && !DEFAULT_TOGGLES[id]);
  if (hidden.length > 0) params.set('hide', hidden.join(','));
  if (shown.length > 0) params.set('show', shown.join(','));
  // Commas are safe in a query and keep links readable.
  return params.toString().replace(/%2C/g, ',');
}
