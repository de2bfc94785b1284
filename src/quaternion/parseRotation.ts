/**
 * The converter's reader: any pasted text becomes a recognised rotation or a refusal that says
 * what is wrong, never an exception and never NaN. What it reads:
 *
 * - **Four numbers**: a quaternion. Bare numbers do not say their order, so both readings are
 *   returned (w-first and w-last) with the one used and why (see `OrderBasis`). Labelled
 *   components (`w: 0.9, x: 0.1, …`, in any order) and constructor calls copied from code fix
 *   the order (rotationText.ts lists the libraries). A non-unit quaternion is normalised and
 *   its norm reported; the zero quaternion is refused.
 * - **Axis and angle**: four numbers with the word `axis` or `angle`, or with a unit on one of
 *   them (`(0, 0, 1), 90°`, `axis 0 0 1 angle 90`). The angle is the number with the unit, else
 *   the one after `angle`, else the last; the other three are the axis (any non-zero length).
 * - **Rotation vector**: three numbers with `rotvec`, `from_rotvec` or `vector`: the axis times
 *   the angle, in radians unless a degree unit is named.
 * - **Matrix**: nine numbers, row by row (nested brackets are fine), checked to be a rotation
 *   within ORTHONORMAL_MATRIX: orthonormal columns and det > 0.
 * - **Euler angles**: three numbers with an order such as `XYZ` or `zxz` (any case), intrinsic
 *   unless the word `extrinsic` is there.
 *
 * A comma always separates numbers; text such as `1,5 2,5`, with commas between digits and
 * spaces between numbers, is refused, since its commas may be decimal commas.
 * Angles are in degrees unless `rad` is named (or `options.angleUnit` says otherwise). Three
 * bare numbers are refused rather than guessed: they could be Euler angles in any of 24
 * conventions or a rotation vector, and the text must say which.
 */
import { type ComponentOrder, type Components, fromComponents } from './conventions';
import { EULER_ORDERS, type EulerAngles, type EulerOrder, fromEuler } from './euler';
import { checkMatrix3, fromMatrix3 } from './matrixRotation';
import { fromAxisAngle } from './polar';
import { norm, type Quat, quat } from './quat';
import type { Matrix3 } from './rotation';
import type {
  AngleUnit,
  OrderBasis,
  ParsedRotation,
  ParseOptions,
  RefusalReason,
  RotationInput,
} from './rotationInput';
import {
  findLibraryCall,
  hasAmbiguousComma,
  type NumberToken,
  tokenize,
  unitOfWord,
} from './rotationText';
import { ORTHONORMAL_MATRIX } from './tolerances';
import { length, vec3 } from './vec3';

/** Words that may stand beside the numbers; any other word is refused. */
const KEYWORDS = new Set(
  [
    'euler intrinsic extrinsic axis angle about rotvec from_rotvec rotation vector matrix',
    'from_matrix quaternion quat np numpy array r deg degree degrees ° rad radian radians w x y z',
  ]
    .join(' ')
    .split(' '),
);
const LABELS = ['w', 'x', 'y', 'z'] as const;

function refuse(reason: RefusalReason): ParsedRotation {
  return { ok: false, reason };
}

function accept(rotation: Quat, input: RotationInput): ParsedRotation {
  return { ok: true, rotation, input };
}

/** NumPy's wrapper, `np.array([…])`, may stand around a constructor's numbers. */
const ARRAY_WORDS = new Set(['np', 'numpy', 'array']);
const inCall = (word: string) => ARRAY_WORDS.has(word);
/** A keyword, or three letters x, y, z that may name an Euler order. */
const inText = (word: string) => KEYWORDS.has(word) || /^[xyz]{3}$/.test(word);

/** The numbers of `tokens`, or the refusal for its first word not allowed or non-finite number. */
function numbersOf(
  tokens: ReturnType<typeof tokenize>,
  isAllowed: (word: string) => boolean,
): NumberToken[] | RefusalReason {
  const numbers: NumberToken[] = [];
  for (const token of tokens) {
    if (token.kind === 'word') {
      if (!isAllowed(token.text)) return { code: 'notNumbers', fragment: token.text };
      continue;
    }
    if (!Number.isFinite(token.value)) return { code: 'nonFinite', fragment: token.text };
    numbers.push(token);
  }
  return numbers;
}

function toRadians(value: number, unit: AngleUnit): number {
  return unit === 'rad' ? value : (value / 180) * Math.PI;
}

function quaternionInput(
  values: Components,
  order: ComponentOrder,
  basis: OrderBasis,
): ParsedRotation {
  const size = norm(quat(...values));
  if (!(size > 0)) return refuse({ code: 'zeroQuaternion' });
  // Finite components whose norm overflows (four of 1e308): no norm to report.
  if (!Number.isFinite(size)) return refuse({ code: 'nonFinite', fragment: 'norm' });
  const unit = values.map((v) => v / size) as unknown as Components;
  const readings = { wxyz: fromComponents(unit, 'wxyz'), xyzw: fromComponents(unit, 'xyzw') };
  const input: RotationInput = { kind: 'quaternion', values, norm: size, readings, order, basis };
  return accept(readings[order], input);
}

/** The order of bare numbers: the identity reading if one end is ±1 and the rest 0. */
function bareOrder(values: Components): { order: ComponentOrder; basis: OrderBasis } {
  const [a, b, c, d] = values;
  if (b === 0 && c === 0 && (a === 0) !== (d === 0)) {
    return { order: a !== 0 ? 'wxyz' : 'xyzw', basis: { code: 'identity' } };
  }
  return { order: 'wxyz', basis: { code: 'ambiguous' } };
}

/** Labelled components `w 0.9 x 0.1 …`: each label right before its number, all four once. */
function labelledValues(tokens: ReturnType<typeof tokenize>): Components | null {
  const found = new Map<string, number>();
  tokens.forEach((token, i) => {
    const next = tokens[i + 1];
    if (token.kind === 'word' && LABELS.includes(token.text as 'w') && next?.kind === 'number') {
      found.set(token.text, next.value);
    }
  });
  if (found.size !== 4) return null;
  return LABELS.map((label) => found.get(label) ?? 0) as unknown as Components;
}

function axisAngleInput(numbers: NumberToken[], words: string[], unit: AngleUnit): ParsedRotation {
  if (numbers.length !== 4) {
    return refuse({ code: 'wrongCount', kind: 'axisAngle', count: numbers.length, expected: [4] });
  }
  const withUnit = numbers.filter((n) => n.unit !== null);
  const afterAngle = words.indexOf('angle');
  let index = numbers.length - 1;
  if (withUnit.length === 1) index = numbers.indexOf(withUnit[0] as NumberToken);
  else if (afterAngle >= 0 && words[afterAngle + 1] === '#') {
    index = words.slice(0, afterAngle).filter((w) => w === '#').length;
  }
  const [x = 0, y = 0, z = 0] = numbers.filter((_, i) => i !== index).map((n) => n.value);
  // Divided by its largest component first, so that its length cannot overflow.
  const largest = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(largest > 0)) return refuse({ code: 'zeroAxis' });
  const axis = vec3(x / largest, y / largest, z / largest);
  const angle = toRadians((numbers[index] as NumberToken).value, unit);
  return accept(fromAxisAngle(axis, angle), { kind: 'axisAngle', axis, angle, unit });
}

function rotationVectorInput(numbers: NumberToken[], unit: AngleUnit): ParsedRotation {
  if (numbers.length !== 3) {
    return refuse({
      code: 'wrongCount',
      kind: 'rotationVector',
      count: numbers.length,
      expected: [3],
    });
  }
  const [x = 0, y = 0, z = 0] = numbers.map((n) => toRadians(n.value, unit));
  const vector = vec3(x, y, z);
  const angle = length(vector);
  if (!Number.isFinite(angle)) {
    const largest = numbers.reduce((a, b) => (Math.abs(b.value) > Math.abs(a.value) ? b : a));
    return refuse({ code: 'nonFinite', fragment: largest.text });
  }
  // The zero vector is the identity: no turn, about any axis.
  const rotation = angle > 0 ? fromAxisAngle(vector, angle) : quat(1, 0, 0, 0);
  return accept(rotation, { kind: 'rotationVector', vector, angle, unit });
}

function matrixInput(numbers: NumberToken[]): ParsedRotation {
  if (numbers.length !== 9) {
    return refuse({ code: 'wrongCount', kind: 'matrix', count: numbers.length, expected: [9] });
  }
  const v = numbers.map((n) => n.value);
  const row = (i: number) => [v[3 * i] ?? 0, v[3 * i + 1] ?? 0, v[3 * i + 2] ?? 0] as const;
  const matrix: Matrix3 = [row(0), row(1), row(2)];
  const { orthonormalityError, determinant } = checkMatrix3(matrix);
  // Overflowing entries give an infinite or NaN error: refused, as not orthonormal.
  if (!(orthonormalityError <= ORTHONORMAL_MATRIX)) {
    const error = Number.isFinite(orthonormalityError) ? orthonormalityError : Number.MAX_VALUE;
    return refuse({ code: 'notOrthonormal', error, tolerance: ORTHONORMAL_MATRIX });
  }
  if (determinant < 0) return refuse({ code: 'reflection', determinant });
  const input: RotationInput = { kind: 'matrix', matrix, orthonormalityError, determinant };
  return accept(fromMatrix3(matrix), input);
}

function eulerInput(numbers: NumberToken[], words: string[], unit: AngleUnit): ParsedRotation {
  const named = words.filter((w) => /^[xyz]{3}$/.test(w));
  const order = named[0]?.toUpperCase() ?? null;
  if (order === null || !EULER_ORDERS.includes(order as EulerOrder)) {
    return refuse({ code: 'unknownOrder', given: order, known: EULER_ORDERS });
  }
  if (numbers.length !== 3) {
    return refuse({ code: 'wrongCount', kind: 'euler', count: numbers.length, expected: [3] });
  }
  const [a = 0, b = 0, c = 0] = numbers.map((n) => toRadians(n.value, unit));
  const frame = words.includes('extrinsic') ? 'extrinsic' : 'intrinsic';
  const euler: EulerAngles = { order: order as EulerOrder, frame, angles: [a, b, c] };
  return accept(fromEuler(euler), { kind: 'euler', euler, unit });
}

/**
 * The rotation that `text` describes, or why it describes none (see the top of this file for
 * what is read). Never throws; every number in a result is finite.
 */
export function parseRotation(text: string, options: ParseOptions = {}): ParsedRotation {
  if (text.trim() === '') return refuse({ code: 'empty' });
  if (hasAmbiguousComma(text)) return refuse({ code: 'ambiguousComma' });
  const call = findLibraryCall(text);
  if (call) {
    const numbers = numbersOf(tokenize(call.args), inCall);
    if (!Array.isArray(numbers)) return refuse(numbers);
    if (numbers.length !== 4) {
      return refuse({
        code: 'wrongCount',
        kind: 'quaternion',
        count: numbers.length,
        expected: [4],
      });
    }
    const values = numbers.map((n) => n.value) as unknown as Components;
    return quaternionInput(values, call.order, { code: 'library', library: call.library });
  }
  const tokens = tokenize(text);
  const numbers = numbersOf(tokens, inText);
  if (!Array.isArray(numbers)) return refuse(numbers);
  // The words in sequence, each number standing as '#', to find what follows a keyword.
  const words = tokens.map((t) => (t.kind === 'word' ? t.text : '#'));
  const has = (word: string) => words.includes(word);
  const units = new Set(numbers.map((n) => n.unit).concat(words.map(unitOfWord)));
  units.delete(null);
  if (units.size > 1) return refuse({ code: 'mixedUnits' });
  const named = [...units][0] as AngleUnit | undefined;
  const unit = named ?? options.angleUnit ?? 'deg';
  if (has('euler') || words.some((w) => /^[xyz]{3}$/.test(w))) {
    return eulerInput(numbers, words, unit);
  }
  if (has('rotvec') || has('from_rotvec') || has('vector')) {
    return rotationVectorInput(numbers, named ?? 'rad');
  }
  if (has('axis') || has('angle') || has('about') || named) {
    return axisAngleInput(numbers, words, unit);
  }
  if (has('matrix') || has('from_matrix') || numbers.length === 9) return matrixInput(numbers);
  if (numbers.length === 4) {
    const labelled = labelledValues(tokens);
    if (labelled) return quaternionInput(labelled, 'wxyz', { code: 'labelled' });
    const values = numbers.map((n) => n.value) as unknown as Components;
    const { order, basis } = bareOrder(values);
    return quaternionInput(values, order, basis);
  }
  if (has('quaternion') || has('quat')) {
    return refuse({ code: 'wrongCount', kind: 'quaternion', count: numbers.length, expected: [4] });
  }
  if (numbers.length === 3) return refuse({ code: 'bareTriple' });
  return refuse({ code: 'wrongCount', kind: null, count: numbers.length, expected: [4, 9] });
}
