/**
 * What the converter shows, from the core only (DESIGN.md, item 14): the pasted text read as a
 * rotation (quaternion in either order, axis-angle, rotation vector, matrix, Euler angles, or a
 * constructor call from code), and every form of that rotation, with code for each library.
 */
import {
  asHamiltonActive,
  type CodeSnippet,
  type ComponentOrder,
  codeSnippet,
  type ParsedRotation,
  type ProductConvention,
  parseRotation,
  type Quat,
  type RotationForms,
  type RotationInput,
  type RotationSense,
  rotationForms,
  SNIPPET_LIBRARIES,
  toAxisAngle,
  turnsInversely,
} from '../../quaternion';
import { dieModel, type SolidModel } from '../../scene/solidModel';
import { useStore } from '../../state/store';
import { type ConvertSlice, readingOrder, useConvert } from './state';

/**
 * The reader's conventions: the order four bare numbers are read in when nothing says it, and
 * the product and sense, which say how the pasted numbers turn a vector.
 */
export interface Reading {
  readonly order: ComponentOrder;
  readonly product: ProductConvention;
  readonly sense: RotationSense;
}

const DEFAULT_READING: Reading = { order: 'wxyz', product: 'hamilton', sense: 'active' };

export interface ConvertModel {
  readonly input: RotationInput;
  /** The rotation as read: for four bare numbers, in the order chosen. */
  readonly read: Quat;
  /**
   * The rotation shown, drawn and written in every form: how `read` turns a vector in the
   * reader's product and sense, as Hamilton's active quaternion (every library's): `read`, or
   * its inverse under JPL's product or the passive sense (asHamiltonActive).
   */
  readonly rotation: Quat;
  /** The rotation shown is the inverse of the one read (turnsInversely). */
  readonly inverted: boolean;
  readonly forms: RotationForms;
  /** Four bare numbers: the reader may switch the order they are read in. */
  readonly orderOpen: boolean;
  /** Code that builds the same rotation from its axis and angle, in every library. */
  readonly snippets: readonly CodeSnippet[];
}

let cache: { key: string; model: ConvertModel | null } | null = null;

/** Reads a text; the same result for the same text (it is read again only when it changes). */
export function parsed(text: string): ParsedRotation {
  return parseRotation(text);
}

/** The converter's model for the slice; null only for a text the slice would never keep. */
export function convertModel(
  slice: ConvertSlice,
  reading: Reading = DEFAULT_READING,
): ConvertModel | null {
  const key = `${reading.order} ${reading.product} ${reading.sense} ${slice.order}\n${slice.text}`;
  if (cache?.key === key) return cache.model;
  const result = parseRotation(slice.text);
  let model: ConvertModel | null = null;
  if (result.ok) {
    const { input } = result;
    // The order switch applies where the parser had to choose: four bare numbers.
    const open =
      input.kind === 'quaternion' &&
      (input.basis.code === 'ambiguous' || input.basis.code === 'identity');
    const read =
      input.kind === 'quaternion' && open
        ? input.readings[
            readingOrder(
              slice.order,
              // Nothing in the numbers says their order: they are read in the reader's.
              input.basis.code === 'ambiguous' ? reading.order : input.order,
            )
          ]
        : result.rotation;
    const rotation = asHamiltonActive(read, reading.product, reading.sense);
    const { axis, angle } = toAxisAngle(rotation);
    model = {
      input,
      read,
      rotation,
      inverted: turnsInversely(reading.product, reading.sense),
      orderOpen: open,
      forms: rotationForms(rotation),
      snippets: SNIPPET_LIBRARIES.map((library) =>
        codeSnippet(library, { kind: 'axisAngle', axis, angle }),
      ),
    };
  }
  cache = { key, model };
  return model;
}

export const DIE: SolidModel = dieModel(0.5);

/** The converter's model in the reader's product and sense; renders again when either changes. */
export function useConvertModel(): ConvertModel | null {
  const slice = useConvert((s) => s);
  const order = useStore((s) => s.order);
  const product = useStore((s) => s.product);
  const sense = useStore((s) => s.sense);
  return convertModel(slice, { order, product, sense });
}
