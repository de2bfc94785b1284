/**
 * "Copy as code" in each chapter: the operation built from the chapter's state, and the code
 * generated from it, run against three.js and gl-matrix, gives what the chapter's readout shows.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { slerpModel, slerpNow, slerpOperation, timeOf } from '../../src/chapters/slerp/model';
import type { SlerpSlice } from '../../src/chapters/slerp/state';
import {
  axisAngleOperation,
  productOperation,
  rotationOperation,
} from '../../src/components/snippetOperations';
import {
  degToRad,
  derive,
  dotQuat,
  fromPolar,
  type SnippetOperation,
  vec3,
  vectorPart,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_TIMEOUT_MS, unitVec3 } from '../arbitraries';
import { asQuat, asVec3, runSnippet } from '../quaternion/runSnippet';

/** Each run builds and runs a function (and, for slerp, the chapter's whole model). */
const RUNS = { numRuns: 200 } as const;
const library = fc.constantFrom('three' as const, 'gl-matrix' as const);

/**
 * An angle as the store holds it, in (−π, π], spread over the whole range: fc.double favours
 * tiny angles, where q ≈ 1 and a product in the wrong order would pass unseen.
 */
const storedAngle = fc.integer({ min: -179_999, max: 180_000 }).map((k) => degToRad(k / 1000));
/** A state as the store holds it: any non-zero axes, angles in (−π, π]. */
const geometry = fc.record({
  n: nonZeroVec3,
  phi: storedAngle,
  m: nonZeroVec3,
  theta: storedAngle,
});

// The article's worked example (§7): q = cos 70° + n sin 70°, p = (1, 2, 3)/√14 as θ = 90°.
const example = derive({
  n: vec3(-1, 1, 1),
  phi: degToRad(70),
  m: vec3(1, 2, 3),
  theta: degToRad(90),
});

describe('the operation each chapter copies', () => {
  it('left and right chapters copy the product q p of the current q and p', () => {
    expect(productOperation(example)).toEqual({ kind: 'product', q: example.q, p: example.p });
  });

  it('the rotation chapter copies the vector part of p turned by q', () => {
    const op = rotationOperation(example);
    expect(op).toEqual({ kind: 'rotate', q: example.q, v: vectorPart(example.p) });
  });

  it('the unit chapter copies q built from its axis n and the rotation angle 2φ', () => {
    const op = axisAngleOperation(example, degToRad(70));
    expect(op).toEqual({ kind: 'axisAngle', axis: example.n, angle: degToRad(140) });
  });

  it('the slerp chapter copies slerp from q₀ to q₁ at the current t', () => {
    const slice: SlerpSlice = {
      view: 'ball',
      follow: 'short',
      drag: 'q1',
      n0: vec3(0, 0, 1),
      phi0: degToRad(15),
      n1: vec3(1, 0, 0),
      phi1: degToRad(70),
    };
    const op: SnippetOperation = slerpOperation(slerpModel(slice), 0.25);
    expect(op).toEqual({
      kind: 'slerp',
      q: fromPolar(vec3(0, 0, 1), degToRad(15)),
      p: fromPolar(vec3(1, 0, 0), degToRad(70)),
      t: 0.25,
    });
  });
});

describe('the copied code, run against the libraries, gives the readout', () => {
  it(
    'q p in the left and right chapters',
    () => {
      fc.assert(
        fc.property(library, geometry, (lib, state) => {
          const d = derive(state);
          expect(asQuat(runSnippet(lib, productOperation(d)))).toEqualQuat(d.qp, 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'the vector part of q p q⁻¹ in the rotation chapter',
    () => {
      fc.assert(
        fc.property(library, geometry, (lib, state) => {
          const d = derive(state);
          const rotated = asVec3(runSnippet(lib, rotationOperation(d)));
          expect(rotated).toBeVec3CloseTo(vectorPart(d.qpqInv), 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'q itself, sign included, in the unit chapter',
    () => {
      fc.assert(
        fc.property(library, geometry, (lib, state) => {
          const d = derive(state);
          const built = asQuat(runSnippet(lib, axisAngleOperation(d, state.phi)));
          expect(built).toEqualQuat(d.q, 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'the short way at t in the slerp chapter',
    () => {
      const ends = fc
        .record({ n0: unitVec3, phi0: storedAngle, n1: unitVec3, phi1: storedAngle })
        // Away from q₁ = ±q₀, where the libraries switch to their own near-equal shortcuts.
        .filter((e) => Math.abs(dotQuat(fromPolar(e.n0, e.phi0), fromPolar(e.n1, e.phi1))) < 0.999);
      const phi = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
      fc.assert(
        fc.property(library, ends, phi, (lib, e, playhead) => {
          const slice: SlerpSlice = { view: 'ball', follow: 'short', drag: 'q1', ...e };
          const model = slerpModel(slice);
          const t = timeOf(playhead);
          const mid = asQuat(runSnippet(lib, slerpOperation(model, t)));
          expect(mid).toEqualQuat(slerpNow(model, t).at.short, 1e-12);
        }),
        { numRuns: 60 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});
