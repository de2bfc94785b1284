/**
 * The lexical side of parseRotation: pasted text split into numbers and words, and the
 * constructor calls of the libraries whose component order the call itself fixes
 * (DESIGN.md, item 14).
 *
 * A number is a decimal literal as JavaScript, C#, C++, Python and GLSL print it: an optional
 * sign (the typographic minus − too), digits with an optional decimal point, an optional
 * exponent, and an optional `f` suffix (`0.5f`). A decimal comma is not accepted: a comma
 * always separates numbers. Commas, semicolons, colons, equals signs, spaces, quotes, brackets,
 * parentheses, braces and a dot not followed by a digit only separate. Words are kept for the
 * parser to judge; NaN, Infinity and inf are numbers that are not finite.
 */
import type { ComponentOrder } from './conventions';

/** A library whose constructor call was recognised, which fixes the component order. */
export type QuaternionLibrary =
  | 'three'
  | 'threeOrUnity'
  | 'unity'
  | 'eigen'
  | 'glMatrix'
  | 'scipy'
  | 'scipyScalarFirst';

/** A number as written, and the angle unit written right after it, if any. */
export interface NumberToken {
  readonly kind: 'number';
  readonly value: number;
  readonly text: string;
  readonly unit: 'deg' | 'rad' | null;
}

/** A run of letters (lower-cased), or a character that is neither a number nor a separator. */
export interface WordToken {
  readonly kind: 'word';
  readonly text: string;
}

export type Token = NumberToken | WordToken;

const NUMBER = /[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?[fF]?(?![A-Za-z_\d])/y;
const NON_FINITE = /[-+]?(?:nan|infinity|inf)(?![A-Za-z_\d])/iy;
const WORD = /[A-Za-z_][A-Za-z_\d]*/y;
const SEPARATOR = /(?:[\s,;:=()[\]{}"'`]|\.(?!\d))+/y;
const DEGREE_WORDS = new Set(['deg', 'degree', 'degrees', '°']);
const RADIAN_WORDS = new Set(['rad', 'radian', 'radians']);

function match(pattern: RegExp, text: string, at: number): string | null {
  pattern.lastIndex = at;
  const found = pattern.exec(text);
  return found ? found[0] : null;
}

function nonFiniteValue(text: string): number {
  if (/nan/i.test(text)) return Number.NaN;
  return text.startsWith('-') ? Number.NEGATIVE_INFINITY : Number.POSITIVE_INFINITY;
}

/**
 * True when a comma sits between two digits (`1,5`) while some numbers are separated by spaces
 * alone (`1,5 2,5`): the commas may be decimal commas, so the text is not read at all.
 */
export function hasAmbiguousComma(text: string): boolean {
  return /\d,\d/.test(text) && /[\d.][fF]?\s+[-+\u2212]?[.\d]/.test(text);
}

/** The unit a word names, or null. */
export function unitOfWord(word: string): 'deg' | 'rad' | null {
  return DEGREE_WORDS.has(word) ? 'deg' : RADIAN_WORDS.has(word) ? 'rad' : null;
}

/**
 * The tokens of `text`. A unit word or ° right after a number (`90°`, `90 deg`, `1.5rad`) is
 * attached to that number and also kept as a word, so that a parser can see that a unit was
 * named at all.
 */
export function tokenize(text: string): Token[] {
  const source = text.replace(/\u2212/g, '-');
  const tokens: Token[] = [];
  let at = 0;
  while (at < source.length) {
    const literal = match(NUMBER, source, at);
    const nonFinite = literal ? null : match(NON_FINITE, source, at);
    const number = literal ?? nonFinite;
    if (number) {
      const value = literal ? Number(literal.replace(/[fF]$/, '')) : nonFiniteValue(number);
      tokens.push({ kind: 'number', value, text: number, unit: null });
      at += number.length;
      continue;
    }
    const separator = match(SEPARATOR, source, at);
    if (separator) {
      at += separator.length;
      continue;
    }
    const word = match(WORD, source, at) ?? (source[at] as string);
    const lower = word.toLowerCase();
    const unit = unitOfWord(lower);
    const previous = tokens[tokens.length - 1];
    if (unit && previous?.kind === 'number' && previous.unit === null) {
      tokens[tokens.length - 1] = { ...previous, unit };
    }
    tokens.push({ kind: 'word', text: lower });
    at += word.length;
  }
  return tokens;
}

/** A recognised constructor call: the library, its order, and the text of its arguments. */
export interface LibraryCall {
  readonly library: QuaternionLibrary;
  readonly order: ComponentOrder;
  readonly args: string;
}

const CALLS: readonly { pattern: RegExp; library: QuaternionLibrary; order: ComponentOrder }[] = [
  { pattern: /\bnew\s+THREE\s*\.\s*Quaternion\s*\(/, library: 'three', order: 'xyzw' },
  { pattern: /\bQuaternion[fd]\b(?:\s+[A-Za-z_]\w*)?\s*\(/, library: 'eigen', order: 'wxyz' },
  { pattern: /\bquat\s*\.\s*fromValues\s*\(/, library: 'glMatrix', order: 'xyzw' },
  { pattern: /\bfrom_quat\s*\(/, library: 'scipy', order: 'xyzw' },
  { pattern: /\bnew\s+Quaternion\s*\(/, library: 'threeOrUnity', order: 'xyzw' },
];

/** The text from just after an opening parenthesis to its matching closing one (or the end). */
function argumentsFrom(text: string, start: number): string {
  let depth = 1;
  for (let i = start; i < text.length; i++) {
    if (text[i] === '(') depth++;
    if (text[i] === ')' && --depth === 0) return text.slice(start, i);
  }
  return text.slice(start);
}

/**
 * The first known quaternion constructor in `text`, or null. Recognised: three.js
 * `new THREE.Quaternion(x, y, z, w)`; Eigen `Quaterniond(w, x, y, z)`, `Eigen::Quaternionf q(…)`
 * (w first); gl-matrix `quat.fromValues(x, y, z, w)`; SciPy `Rotation.from_quat([x, y, z, w])`,
 * w first with `scalar_first=True`; and `new Quaternion(x, y, z, w)`, which is three.js
 * (imported) or Unity, told apart by C#'s `f` suffix on a number. The call's arguments are
 * returned without SciPy's keyword argument.
 */
export function findLibraryCall(text: string): LibraryCall | null {
  for (const { pattern, library, order } of CALLS) {
    const found = pattern.exec(text);
    if (!found) continue;
    const args = argumentsFrom(text, found.index + found[0].length);
    if (library === 'scipy') {
      const scalarFirst = /\bscalar_first\s*=\s*True\b/.test(args);
      return {
        library: scalarFirst ? 'scipyScalarFirst' : 'scipy',
        order: scalarFirst ? 'wxyz' : 'xyzw',
        args: args.replace(/\bscalar_first\s*=\s*(True|False)\b/, ''),
      };
    }
    if (library === 'threeOrUnity' && /\d[fF](?![A-Za-z_\d])/.test(args)) {
      return { library: 'unity', order, args };
    }
    return { library, order, args };
  }
  return null;
}
