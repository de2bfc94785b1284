/**
 * What the converter shows, from the core only (DESIGN.md, item 14): the pasted text read as a
 * rotation (quaternion in either order, axis-angle, rotation vector, matrix, Euler angles, or a
 * constructor call from code), and every form of that rotation, with code for each library.
 */
import {
  type CodeSnippet,
  codeSnippet,
  type ParsedRotation,
  parseRotation,
  type Quat,
  type RotationForms,
  type RotationInput,
  rotationForms,
  SNIPPET_LIBRARIES,
  toAxisAngle,
} from '../../quaternion';
import { dieModel, type SolidModel } from '../../scene/solidModel';
import { type ConvertSlice, readingOrder } from './state';

export interface ConvertModel {
  readonly input: RotationInput;
  /** The rotation shown: for a quaternion, in the order chosen. */
  readonly rotation: Quat;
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
export function convertModel(slice: ConvertSlice): ConvertModel | null {
  const key = `${slice.order}\n${slice.text}`;
  if (cache?.key === key) return cache.model;
  const result = parseRotation(slice.text);
  let model: ConvertModel | null = null;
  if (result.ok) {
    const { input } = result;
    // The order switch applies where the parser had to choose: four bare numbers.
    const open =
      input.kind === 'quaternion' &&
      (input.basis.code === 'ambiguous' || input.basis.code === 'identity');
    const rotation =
      input.kind === 'quaternion' && open
        ? input.readings[readingOrder(slice.order, input.order)]
        : result.rotation;
    const { axis, angle } = toAxisAngle(rotation);
    model = {
      input,
      rotation,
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
