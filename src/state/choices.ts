/**
 * What the shared state is: the user's choices that every chapter reads (q, p, playback, the
 * camera, the frame, the language, embedding and the lecture), their defaults, and the state
 * the store adds to them. A chapter's own choices are its slice (./slices.ts).
 */
import type { Lang, MessageKey } from '../i18n';
import type {
  AngleRange,
  ComponentOrder,
  ProductConvention,
  RotationSense,
  Vec3,
} from '../quaternion';
import { type ChapterId, openingFrame, startChapter } from './chapters';
import { DEFAULT_M, DEFAULT_N, DEFAULT_PHI, DEFAULT_SPEED, DEFAULT_THETA } from './defaults';

export type { ChapterId } from './chapters';

/** Objects a person can show or hide. Each chapter offers the ones it draws. */
export const TOGGLE_IDS = [
  'cylinder',
  'cylinderM',
  'trace',
  'path',
  'sphere',
  'arcs',
  'cone',
  'compare',
  'axes',
  'labels',
  'scalar',
] as const;
export type ToggleId = (typeof TOGGLE_IDS)[number];
export type Toggles = { readonly [K in ToggleId]: boolean };

/** The angles that can play. */
export const ANGLE_IDS = ['phi', 'theta'] as const;
export type AngleId = (typeof ANGLE_IDS)[number];

/** Which frame the 3D scene and the tables are shown in (DESIGN.md geometry 5). */
export const FRAME_IDS = ['world', 'q', 'p'] as const;
export type FrameId = (typeof FRAME_IDS)[number];

/**
 * The palettes a reader can choose (their colours are in src/scene/palette.ts): `default`, the
 * article's, and `cb`, safe for colour-blind readers.
 */
export const PALETTE_IDS = ['default', 'cb'] as const;
export type PaletteId = (typeof PALETTE_IDS)[number];

/**
 * The themes a reader can choose: `auto` follows the system's `prefers-color-scheme`, live.
 * What is shown is always one of the two others (ShownTheme; state/theme.ts decides).
 */
export const THEME_IDS = ['auto', 'dark', 'light'] as const;
export type ThemeId = (typeof THEME_IDS)[number];
export type ShownTheme = Exclude<ThemeId, 'auto'>;

/**
 * The conventions a reader reads quaternions in (DESIGN.md, item 14; quaternion/conventions.ts):
 * the order the four numbers are written in, Hamilton's product or JPL's, and whether q turns
 * the vector or the frame. Like the language they are the reader's: lock leaves them free.
 */
export const COMPONENT_ORDERS: readonly ComponentOrder[] = ['wxyz', 'xyzw'];
export const PRODUCT_CONVENTIONS: readonly ProductConvention[] = ['hamilton', 'jpl'];
export const ROTATION_SENSES: readonly RotationSense[] = ['active', 'passive'];

/** The projection scale (`scale=`) enlarges text, labels and lines by at most this much. */
export const MIN_SCALE = 1;
export const MAX_SCALE = 2;

/** A parameter of the link that could not be used, and why. */
export interface UrlIssue {
  readonly param: string;
  /** Why it was ignored, as a message key (both languages say it). */
  readonly reason: MessageKey;
  readonly vars?: Readonly<Record<string, string>>;
}

export interface Choices {
  /** The chapter shown, or the one the welcome leads to (the first) while it is shown. */
  readonly chapter: ChapterId;
  /**
   * The welcome page is shown before the chapters: the page's own link names no chapter. Never
   * in an embed. A chapter's link (`ch=`) leaves it.
   */
  readonly welcome: boolean;
  readonly lang: Lang;
  /** The colours: a reader's way of seeing, as the language is (lock leaves it free). */
  readonly palette: PaletteId;
  /** The theme, another way of seeing: remembered across visits, and free under lock. */
  readonly theme: ThemeId;
  /**
   * `bg=transparent`: embedded, the host page's background shows through the figure; PNG exports
   * leave the scene's background out.
   */
  readonly transparent: boolean;
  /** How the four numbers of a quaternion are written: `(w, x, y, z)` or `(x, y, z, w)`. */
  readonly order: ComponentOrder;
  /** Which product the readouts and formulas are written in: Hamilton's, or JPL's `a ⊗ b = ba`. */
  readonly product: ProductConvention;
  /** Whether q turns the vector (`q p q⁻¹`) or the frame (`q⁻¹ p q`). */
  readonly sense: RotationSense;
  /** Text, labels and line widths are this many times their size (for projection), 1 to 2. */
  readonly scale: number;
  /** q = cos φ + n sin φ; n is kept as a unit vector. */
  readonly n: Vec3;
  readonly phi: number;
  /** p = cos θ + m sin θ; m is kept as a unit vector. */
  readonly m: Vec3;
  readonly theta: number;
  /** Which angles are playing. */
  readonly playing: { readonly [A in AngleId]: boolean };
  /** Playback speed, radians per second. */
  readonly speed: number;
  readonly show: Toggles;
  /** The frame the scene is shown in. */
  readonly frame: FrameId;
  /** The camera position (it always looks at the origin); null for the starting view. */
  readonly camera: Vec3 | null;
  /** Embedded in another page: the figure and, if `embedControls`, its controls only. */
  readonly embed: boolean;
  readonly embedControls: boolean;
  /** The parameters cannot be changed (for a figure on a slide). */
  readonly locked: boolean;
  /** Every clicker key goes to the host page (`keys=host`), even where the figure could use it. */
  readonly hostKeys: boolean;
  /** A lecture sequence: states as query strings, stepped through in presenter mode. */
  readonly sequence: readonly string[];
  /** Each chapter's own choices, by chapter id (./slices.ts); a missing slice has its defaults. */
  readonly slices: Readonly<Record<string, object>>;
}

export interface AppState extends Choices {
  /** The values φ has taken since its trace was last cleared (its trace depends on n, m, θ). */
  readonly phiTrace: AngleRange;
  /** The values θ has taken since its trace was last cleared (its trace depends on n, φ, m). */
  readonly thetaTrace: AngleRange;
  /** What the link asked for that could not be used. */
  readonly urlIssues: readonly UrlIssue[];
  /**
   * Counts the requests to frame the view anew (scene/FramedCamera.tsx): a state from a link or
   * a lecture step, a preset, a reset, a chapter or frame chosen, "Reset view". Not a choice.
   */
  readonly reframe: number;
}

export const DEFAULT_TOGGLES: Toggles = {
  cylinder: true,
  cylinderM: true,
  trace: true,
  path: true,
  sphere: true,
  arcs: true,
  cone: true,
  compare: false,
  axes: true,
  labels: true,
  scalar: true,
};

/** The choices of a fresh page showing `chapter` (the start chapter unless named). */
export function defaultChoices(lang: Lang, chapter: ChapterId = startChapter()): Choices {
  return {
    chapter,
    welcome: false,
    lang,
    palette: 'default',
    theme: 'auto',
    transparent: false,
    order: 'wxyz',
    product: 'hamilton',
    sense: 'active',
    scale: 1,
    n: DEFAULT_N,
    phi: DEFAULT_PHI,
    m: DEFAULT_M,
    theta: DEFAULT_THETA,
    playing: { phi: false, theta: false },
    speed: DEFAULT_SPEED,
    show: DEFAULT_TOGGLES,
    frame: openingFrame(chapter),
    camera: null,
    embed: false,
    embedControls: true,
    locked: false,
    hostKeys: false,
    sequence: [],
    slices: {},
  };
}

/** The names of the choices: what the URL carries. */
const CHOICE_KEYS = Object.keys(defaultChoices('en')) as (keyof Choices)[];

/** The choices alone, without traces or notices: what the URL carries. */
export function choicesOf(s: Choices): Choices {
  return Object.fromEntries(CHOICE_KEYS.map((key) => [key, s[key]])) as unknown as Choices;
}
