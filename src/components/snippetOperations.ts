/**
 * What each chapter's "Copy as code" computes, read from the derived state its readouts show:
 * the code then gives the very numbers on screen (tests/components/snippetOperations.test.ts
 * runs the three.js code and compares).
 */
import { type Derived, type RotationSense, type SnippetOperation, vectorPart } from '../quaternion';

/** The product q p (the left and right chapters: q acts on p, p acts on q; both show q p). */
export function productOperation(d: Derived): SnippetOperation {
  return { kind: 'product', q: d.q, p: d.p };
}

/**
 * The vector part of p turned by q: active, the vector part of q p q⁻¹; passive, that of
 * q⁻¹ p q, p's coordinates in the frame q turns (either way its scalar part stays p₀).
 */
export function rotationOperation(d: Derived, sense: RotationSense = 'active'): SnippetOperation {
  return sense === 'passive'
    ? { kind: 'rotate', q: d.q, v: vectorPart(d.p), sense }
    : { kind: 'rotate', q: d.q, v: vectorPart(d.p) };
}

/**
 * q = cos φ + n sin φ built from its axis n and the rotation angle 2φ, as libraries take it.
 * φ is the state's quaternion angle (in (−π, π]); doubling it is exact.
 */
export function axisAngleOperation(d: Derived, phi: number): SnippetOperation {
  return { kind: 'axisAngle', axis: d.n, angle: 2 * phi };
}
