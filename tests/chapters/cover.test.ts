import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { matrixFormulas } from '../../src/chapters/cover/formulas';
import {
  BELT_SECTIONS,
  beltDiePose,
  beltTime,
  COVER_TOLERANCE,
  coverLoop,
  coverView,
  DIE,
  fillBelt,
  frameOfN,
  turnDie,
} from '../../src/chapters/cover/model';
import { type CoverSlice, coverState } from '../../src/chapters/cover/state';
import { texNumber } from '../../src/components/tex';
import {
  beltHomotopy,
  degToRad,
  derive,
  fromPolar,
  fromVector,
  type GeometryParams,
  length,
  rotate,
  rotationBallPoint,
  sandwichProduct,
  toMatrix3,
  turnQuat,
  vec3,
  X_AXIS,
  Z_AXIS,
} from '../../src/quaternion';
import { modelVertex } from '../../src/scene/solidModel';
import { angle, nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: angle,
  m: nonZeroVec3,
  theta: angle,
});
const slice: fc.Arbitrary<CoverSlice> = fc.record({
  view: fc.constantFrom('die' as const, 'ball' as const, 'belt' as const),
  half: fc.boolean(),
  shrink: fc.double({ min: 0, max: 1, noNaN: true }),
});
const FULL: CoverSlice = { view: 'die', half: false, shrink: 0 };
const STATE: GeometryParams = { n: Z_AXIS, phi: degToRad(40), m: X_AXIS, theta: 0 };

describe('the die turned by q p q⁻¹', () => {
  it(
    'has every vertex at vec(q p q⁻¹) of the model’s vertex, to 1e-6 (float32)',
    () => {
      const positions = new Float32Array(3 * DIE.count);
      const normals = new Float32Array(3 * DIE.count);
      fc.assert(
        fc.property(params, (p) => {
          const d = derive(p);
          turnDie(d.q, positions, normals);
          for (let k = 0; k < DIE.count; k += 7) {
            const expected = sandwichProduct(d.q, fromVector(modelVertex(DIE, k)));
            expect(positions[3 * k]).toBeCloseTo(expected.x, 6);
            expect(positions[3 * k + 1]).toBeCloseTo(expected.y, 6);
            expect(positions[3 * k + 2]).toBeCloseTo(expected.z, 6);
          }
        }),
        { numRuns: 200 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('is back where it started at φ = 180°, while q = −1', () => {
    const d = derive({ ...STATE, phi: Math.PI });
    const v = coverView(d, Math.PI, FULL);
    expect(v.qIsMinusOne).toBe(true);
    expect(v.backToStart).toBe(true);
    expect(v.rotationAngle).toBeCloseTo(2 * Math.PI, 12);
    const positions = new Float32Array(3 * DIE.count);
    turnDie(d.q, positions, new Float32Array(3 * DIE.count));
    for (let k = 0; k < DIE.count; k++) {
      const v0 = modelVertex(DIE, k);
      expect(positions[3 * k]).toBeCloseTo(v0.x, 6);
      expect(positions[3 * k + 2]).toBeCloseTo(v0.z, 6);
    }
  });

  it('is not back at φ = 90°: R(q) is a half turn', () => {
    const v = coverView(derive({ ...STATE, phi: Math.PI / 2 }), Math.PI / 2, FULL);
    expect(v.backToStart).toBe(false);
    expect(v.qIsMinusOne).toBe(false);
    expect(v.identityDifference).toBeCloseTo(2, 12);
  });
});

describe('R(q) = R(−q) for the drawn matrix', () => {
  it(
    'has the same entries for q and −q, and the readout is their largest difference',
    () => {
      fc.assert(
        fc.property(params, slice, (p, s) => {
          const d = derive(p);
          const v = coverView(d, p.phi, s);
          expect(v.matrix).toEqual(toMatrix3(d.q));
          const flat = v.matrix.flat();
          const negFlat = toMatrix3(d.negQ).flat();
          flat.forEach((x, k) => {
            expect(Math.abs(x - (negFlat[k] ?? Number.NaN))).toBeLessThan(1e-15);
          });
          expect(v.matrixDifference).toBeLessThan(1e-15);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('writes the drawn matrix into the formula with its entries', () => {
    const v = coverView(derive(STATE), STATE.phi, FULL);
    const tex = matrixFormulas(v).find((f) => f.id === 'matrix')?.tex ?? '';
    for (const row of toMatrix3(derive(STATE).q)) {
      for (const x of row) expect(tex).toContain(texNumber(x, 3));
    }
  });
});

describe('the chapter’s numbers come from the core', () => {
  it('counts φ from 0 to 360° and the rotation 2φ from 0 to 720°', () => {
    expect(coverView(derive(STATE), degToRad(-90), FULL).phiTurned).toBeCloseTo(degToRad(270), 12);
    expect(coverView(derive(STATE), degToRad(-90), FULL).rotationAngle).toBeCloseTo(
      degToRad(540),
      12,
    );
  });

  it(
    'has the object at the belt’s end equal to q while it turns 720°',
    () => {
      fc.assert(
        fc.property(params, (p) => {
          const d = derive(p);
          const v = coverView(d, p.phi, FULL);
          expect(Math.abs(v.object.w - d.q.w)).toBeLessThan(1e-12);
          expect(Math.abs(v.object.x - d.q.x)).toBeLessThan(1e-12);
          expect(Math.abs(v.object.y - d.q.y)).toBeLessThan(1e-12);
          expect(Math.abs(v.object.z - d.q.z)).toBeLessThan(1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('takes the belt’s time as φ/2 when the object turns only 360°', () => {
    expect(beltTime(degToRad(-60), true)).toBeCloseTo(degToRad(150), 12);
    expect(beltTime(degToRad(-60), false)).toBeCloseTo(degToRad(300), 12);
  });

  it(
    'puts the ball’s point at rotationBallPoint of H(s, t) turned onto n',
    () => {
      fc.assert(
        fc.property(params, slice, (p, s) => {
          const d = derive(p);
          const v = coverView(d, p.phi, s);
          const expected = rotationBallPoint(
            turnQuat(frameOfN(d), beltHomotopy(1 - s.shrink, beltTime(p.phi, s.half))),
          );
          expect(
            length(
              vec3(
                v.ballPoint.x - expected.x,
                v.ballPoint.y - expected.y,
                v.ballPoint.z - expected.z,
              ),
            ),
          ).toBeLessThan(1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('the ball of rotations', () => {
  const d = derive(STATE);

  it('draws the 720° loop as two diameters: two jumps between opposite points ±n', () => {
    const loop = coverLoop(d, FULL);
    expect(loop.jumps).toHaveLength(2);
    for (const [out, back] of loop.jumps) {
      expect(Math.abs(Math.abs(out.z) - 1)).toBeLessThan(1e-6);
      expect(back.z).toBeCloseTo(-out.z, 12);
    }
    for (const point of loop.pieces.flat()) expect(Math.hypot(point.x, point.y)).toBeLessThan(1e-9);
  });

  it('draws the 360° loop as one diameter', () => {
    expect(coverLoop(d, { ...FULL, half: true }).jumps).toHaveLength(1);
  });

  it('shrinks the 720° loop: past half way it stays inside the ball, and at 1 it is a point', () => {
    const inside = coverLoop(d, { ...FULL, shrink: 0.6 });
    expect(inside.jumps).toHaveLength(0);
    const all = coverLoop(d, { ...FULL, shrink: 1 }).pieces.flat();
    for (const point of all) expect(length(point)).toBeLessThan(1e-12);
  });

  it('keeps the 720° loop closed at every shrink, and opens the 360° one', () => {
    for (const shrink of [0, 0.25, 0.5, 0.75, 1]) {
      expect(coverView(d, 0, { ...FULL, shrink }).loopCloses).toBe(true);
    }
    expect(coverView(d, 0, { ...FULL, half: true, shrink: 0.5 }).loopCloses).toBe(false);
    expect(coverView(d, 0, { ...FULL, half: true, shrink: 0 }).loopCloses).toBe(true);
  });
});

describe('the belt', () => {
  const d = derive({ n: vec3(0.3, -0.2, 1), phi: 0, m: X_AXIS, theta: 0 });
  const g = frameOfN(d);
  const positions = new Float32Array(6 * BELT_SECTIONS);
  const normals = new Float32Array(6 * BELT_SECTIONS);
  const widthAt = (k: number) =>
    vec3(
      (positions[6 * k + 3] ?? 0) - (positions[6 * k] ?? 0),
      (positions[6 * k + 4] ?? 0) - (positions[6 * k + 1] ?? 0),
      (positions[6 * k + 5] ?? 0) - (positions[6 * k + 2] ?? 0),
    );

  it('has each cross-section turned by R(H(s, t)) about n', () => {
    const t = degToRad(130);
    fillBelt(g, t, positions, normals);
    const first = widthAt(0);
    for (const k of [0, 20, 48, 80, BELT_SECTIONS - 1]) {
      const s = k / (BELT_SECTIONS - 1);
      const turn = turnQuat(g, beltHomotopy(s, t));
      // The section's width is the width at rest (the wall's, H(0, t) = 1) turned by R(H_n(s, t)).
      const expected = rotate(turn, first);
      const w = widthAt(k);
      expect(length(vec3(w.x - expected.x, w.y - expected.y, w.z - expected.z))).toBeLessThan(1e-5);
    }
  });

  it('ends flat at 720°: every cross-section as at the start', () => {
    fillBelt(g, 0, positions, normals);
    const start = Array.from(positions);
    fillBelt(g, 2 * Math.PI, positions, normals);
    Array.from(positions).forEach((x, i) => {
      expect(x).toBeCloseTo(start[i] ?? Number.NaN, 5);
    });
  });

  it('has one full twist at 360°: the width turns once round along the belt', () => {
    fillBelt(g, Math.PI, positions, normals);
    const rest = widthAt(0);
    const mid = widthAt((BELT_SECTIONS - 1) / 2);
    const end = widthAt(BELT_SECTIONS - 1);
    // Half way along, the width is turned half round; at the die, a whole turn: back as at the wall.
    expect(mid.x * rest.x + mid.y * rest.y + mid.z * rest.z).toBeCloseTo(-(length(rest) ** 2), 5);
    expect(end.x * rest.x + end.y * rest.y + end.z * rest.z).toBeCloseTo(length(rest) ** 2, 5);
  });

  it('turns the die at its end by q, after the scene’s frame', () => {
    const phi = degToRad(70);
    const pose = beltDiePose(g, phi);
    const q = fromPolar(d.n, phi);
    const v = vec3(0.1, 0.2, 0.3);
    const a = rotate(pose.rotation, v);
    const b = rotate(q, rotate(g, v));
    expect(length(vec3(a.x - b.x, a.y - b.y, a.z - b.z))).toBeLessThan(1e-12);
  });
});

describe('the chapter’s link parameters', () => {
  it('read back what they write, and refuse bad values by name', () => {
    const [view, half, shrink] = coverState.params;
    expect(view?.read('belt')).toEqual({ ok: true, value: { view: 'belt' } });
    expect(view?.read('cube').ok).toBe(false);
    expect(half?.read('1')).toEqual({ ok: true, value: { half: true } });
    expect(half?.read('yes').ok).toBe(false);
    expect(shrink?.read('0.5')).toEqual({ ok: true, value: { shrink: 0.5 } });
    expect(shrink?.read('2').ok).toBe(false);
    expect(shrink?.write({ ...FULL, shrink: 0.25 })).toBe('0.25');
    expect(view?.write(FULL)).toBeUndefined();
  });

  it('clamps a shrink out of range', () => {
    expect(coverState.clamp?.({ ...FULL, shrink: 3 }).shrink).toBe(1);
    expect(COVER_TOLERANCE).toBeLessThan(1e-6);
  });
});
