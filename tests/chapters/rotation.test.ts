import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { frameFormulas, stepFormulas, worldFormulas } from '../../src/chapters/rotation/formulas';
import {
  asConjStep,
  cylinderFor,
  ROW_IDS,
  rotationView,
  SAMPLES_PER_TURN,
  samplesFor,
  shownInStep,
  TURN_IN_PHI,
} from '../../src/chapters/rotation/model';
import { texts as rotationEn } from '../../src/chapters/rotation/texts.en';
import { texts as rotationRu } from '../../src/chapters/rotation/texts.ru';
import {
  CIRCLE_CAPACITY,
  fillCircleTrace,
  fillStepOne,
  fillStepTwo,
  fillWholeCircle,
  STEP_CAPACITY,
  WHOLE_CIRCLE_SAMPLES,
} from '../../src/chapters/rotation/traces';
import { texQuat } from '../../src/components/tex';
import {
  applyMatrix3,
  axisAngleMatrix,
  degToRad,
  derive,
  distanceToAxis,
  dot,
  extendRange,
  type GeometryParams,
  startRange,
  type Vec3,
  vec3,
  vectorPart,
  wrapAngle,
} from '../../src/quaternion';
import { angle, nonZeroVec3, PROPERTY_RUNS } from '../arbitraries';

const rotationTexts = { en: rotationEn, ru: rotationRu };

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: angle,
  m: nonZeroVec3,
  theta: angle,
});

function sample(buffer: Float64Array, i: number): Vec3 {
  return vec3(
    buffer[3 * i] ?? Number.NaN,
    buffer[3 * i + 1] ?? Number.NaN,
    buffer[3 * i + 2] ?? Number.NaN,
  );
}

/** The largest distance of the first `count` samples from the cylinder about `axis`. */
function largestOffCylinder(buffer: Float64Array, count: number, axis: Vec3, radius: number) {
  let largest = 0;
  for (let i = 0; i < count; i++)
    largest = Math.max(largest, Math.abs(distanceToAxis(sample(buffer, i), axis) - radius));
  return largest;
}

/** The article's example as a state: n = (−1, 1, 1), φ = 70°, p = (1, 2, 3)/√14. */
const EXAMPLE: GeometryParams = {
  n: vec3(-1, 1, 1),
  phi: degToRad(70),
  m: vec3(1, 2, 3),
  theta: degToRad(90),
};

describe('rotationView: the numbers of the rotation chapter', () => {
  it('measures each product’s turn about n as its multiple of φ (0, +φ, +2φ, −φ, −2φ)', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const view = rotationView(d, input.phi);
        for (const id of ROW_IDS) {
          const turn = view.rows[id].turn;
          const expected = wrapAngle(TURN_IN_PHI[id] * input.phi);
          // A short perpendicular part is badly conditioned, and ±π is the seam of (−π, π].
          if (d.cone.radius < 1e-3 || Math.PI - Math.abs(expected) < 1e-6) continue;
          expect(turn).toBeDefined();
          expect(turn ?? Number.NaN).toBeCloseTo(expected, 6);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps the scalar part and the height along n in q p q⁻¹ and q⁻¹ p q, not in p q⁻¹', () => {
    const d = derive(EXAMPLE);
    const view = rotationView(d, EXAMPLE.phi);
    for (const id of ['qpqInv', 'qInvPq'] as const) {
      expect(view.rows[id].value.w).toBeCloseTo(d.p.w, 14);
      expect(view.rows[id].along).toBeCloseTo(view.rows.p.along, 14);
    }
    // The article's point (6.25): after one step the (w, z) part has moved.
    expect(Math.abs(view.rows.pqInv.value.w - d.p.w)).toBeGreaterThan(0.1);
  });

  it('rotates the article’s example by 2φ = 140°, not by 70°', () => {
    const d = derive(EXAMPLE);
    const view = rotationView(d, EXAMPLE.phi);
    expect(view.rows.qpqInv.turn ?? Number.NaN).toBeCloseTo(degToRad(140), 12);
    const expected = applyMatrix3(axisAngleMatrix(d.n, degToRad(140)), vectorPart(d.p));
    expect(vectorPart(view.rows.qpqInv.value)).toBeVec3CloseTo(expected, 1e-12);
  });

  it('says when vec p lies on the axis: no turn to measure, the cone a line', () => {
    const d = derive({ n: vec3(0, 0, 1), phi: 0.7, m: vec3(0, 0, -2), theta: 0.9 });
    const view = rotationView(d, 0.7);
    expect(view.onAxis).toBe(true);
    expect(view.pScalar).toBe(false);
    expect(view.rows.qpqInv.turn).toBeUndefined();
    expect(vectorPart(view.rows.qpqInv.value)).toBeVec3CloseTo(vectorPart(d.p), 1e-15);
  });

  it('says when p = ±1 (nothing to rotate) and when q = ±1 (no rotation)', () => {
    const pOne = rotationView(derive({ ...EXAMPLE, theta: 0 }), EXAMPLE.phi);
    expect(pOne.pScalar).toBe(true);
    expect(pOne.onAxis).toBe(false);
    const qMinusOne = rotationView(derive({ ...EXAMPLE, phi: Math.PI }), Math.PI);
    expect(qMinusOne.qScalar).toBe(true);
    expect(qMinusOne.rows.qpqInv.value).toEqualQuat(qMinusOne.rows.p.value, 1e-15);
  });

  it('gives the same object for the same derived geometry (one computation per change)', () => {
    const d = derive(EXAMPLE);
    expect(rotationView(d, EXAMPLE.phi)).toBe(rotationView(d, EXAMPLE.phi));
  });
});

describe('the two steps', () => {
  it('show p q⁻¹ in step 1, both in step 2, and q p q⁻¹ alone at once', () => {
    expect(shownInStep(0)).toEqual({ pqInv: false, qpqInv: true });
    expect(shownInStep(1)).toEqual({ pqInv: true, qpqInv: false });
    expect(shownInStep(2)).toEqual({ pqInv: true, qpqInv: true });
  });

  it('read anything but 1 or 2 from the store as "at once"', () => {
    expect(asConjStep(1)).toBe(1);
    expect(asConjStep(2)).toBe(2);
    expect(asConjStep(0)).toBe(0);
    expect(asConjStep(7)).toBe(0);
    expect(asConjStep(Number.NaN)).toBe(0);
  });

  it('trace p → p q⁻¹ → q p q⁻¹ without a jump, each on the cylinder about n', () => {
    const buffer = new Float64Array(STEP_CAPACITY * 3);
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const radius = distanceToAxis(vectorPart(d.p), d.n);
        const one = fillStepOne(buffer, d, input.phi);
        if (one === 0) return;
        expect(sample(buffer, 0)).toBeVec3CloseTo(vectorPart(d.p), 1e-12);
        expect(sample(buffer, one - 1)).toBeVec3CloseTo(vectorPart(d.pqInv), 1e-12);
        expect(largestOffCylinder(buffer, one, d.n, radius)).toBeLessThan(1e-12);
        const two = fillStepTwo(buffer, d, input.phi);
        expect(two).toBe(one);
        expect(sample(buffer, 0)).toBeVec3CloseTo(vectorPart(d.pqInv), 1e-12);
        expect(sample(buffer, two - 1)).toBeVec3CloseTo(vectorPart(d.qpqInv), 1e-12);
        expect(largestOffCylinder(buffer, two, d.n, radius)).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('draw nothing at φ = 0, where both steps stand still', () => {
    const d = derive({ ...EXAMPLE, phi: 0 });
    const buffer = new Float64Array(STEP_CAPACITY * 3);
    expect(fillStepOne(buffer, d, 0)).toBe(0);
    expect(fillStepTwo(buffer, d, 0)).toBe(0);
  });
});

describe('the circle and the cone', () => {
  it('put the whole circle at the height of p, with the radius of the cone', () => {
    const d = derive(EXAMPLE);
    const buffer = new Float64Array(WHOLE_CIRCLE_SAMPLES * 3);
    const count = fillWholeCircle(buffer, d);
    expect(count).toBe(WHOLE_CIRCLE_SAMPLES);
    expect(sample(buffer, 0)).toBeVec3CloseTo(sample(buffer, count - 1), 1e-12);
    for (let i = 0; i < count; i++) {
      expect(dot(sample(buffer, i), d.n)).toBeCloseTo(d.cone.height, 12);
      expect(distanceToAxis(sample(buffer, i), d.n)).toBeCloseTo(d.cone.radius, 12);
    }
  });

  it('trace the arc visited by φ, ending at q p q⁻¹, within the buffer even after a full turn', () => {
    let range = startRange(0.2);
    for (let k = 1; k <= 40; k++) range = extendRange(range, 0.2 + k * 0.2);
    const d = derive({ ...EXAMPLE, phi: range.last });
    const buffer = new Float64Array(CIRCLE_CAPACITY * 3);
    const count = fillCircleTrace(buffer, d, range);
    expect(count).toBeGreaterThan(2 * SAMPLES_PER_TURN - 1);
    expect(count).toBeLessThanOrEqual(CIRCLE_CAPACITY);
    expect(sample(buffer, count - 1)).toBeVec3CloseTo(vectorPart(d.qpqInv), 1e-6);
    expect(fillCircleTrace(buffer, d, startRange(0.3))).toBe(0);
  });

  it('draw a short cylinder around the circle at once and the full one in the steps', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const short = cylinderFor(d, 0);
        expect(short.radius).toBe(d.cone.radius);
        expect(short.halfHeight).toBeGreaterThan(Math.abs(d.cone.height));
        const full = cylinderFor(d, 1);
        expect(full).toBe(d.leftCylinder);
        // p q⁻¹ slides along n: it must stay on the drawn cylinder.
        expect(Math.abs(dot(vectorPart(d.pqInv), d.n))).toBeLessThan(full.halfHeight);
      }),
      PROPERTY_RUNS,
    );
  });

  it('sample in proportion to the angle, never fewer than 2, none for no angle', () => {
    expect(samplesFor(0)).toBe(0);
    expect(samplesFor(1e-12)).toBe(0);
    expect(samplesFor(1e-6)).toBe(2);
    expect(samplesFor(2 * Math.PI)).toBe(SAMPLES_PER_TURN + 1);
    expect(samplesFor(-Math.PI)).toBe(SAMPLES_PER_TURN / 2 + 1);
    expect(samplesFor(Math.PI)).toBeLessThanOrEqual(STEP_CAPACITY);
    expect(samplesFor(4 * Math.PI)).toBeLessThanOrEqual(CIRCLE_CAPACITY);
  });
});

describe('the live formulas (6.24)–(6.29)', () => {
  const d = derive(EXAMPLE);
  const view = rotationView(d, EXAMPLE.phi);

  it('cite the article’s equations in order', () => {
    const cites = [
      ...worldFormulas(d, EXAMPLE.phi),
      ...frameFormulas(view, EXAMPLE.phi),
      ...stepFormulas(view, EXAMPLE.phi),
    ].map((f) => f.cite);
    expect(cites).toEqual(['6.24', '6.27', '6.16', '6.29', '6.28', '6.25', '6.26']);
  });

  it('substitute the current numbers: the product, 2φ and the frame components', () => {
    const [world, kept] = worldFormulas(d, EXAMPLE.phi);
    expect(world?.tex).toContain(texQuat(d.qpqInv, 3));
    expect(kept?.tex).toContain('140.0^\\circ');
    const eq628 = frameFormulas(view, EXAMPLE.phi)[2]?.tex ?? '';
    expect(eq628).toContain(texQuat(view.frame.qpqInv, 3));
    expect(eq628).toContain('e^{-k\\,140.0^\\circ}');
    const eq625 = stepFormulas(view, EXAMPLE.phi)[0]?.tex ?? '';
    expect(eq625).toContain(texQuat(view.frame.pqInv, 3));
  });

  it('write a negative angle in parentheses in an exponent', () => {
    const dn = derive({ ...EXAMPLE, phi: degToRad(-30) });
    const tex = frameFormulas(rotationView(dn, degToRad(-30)), degToRad(-30))[0]?.tex ?? '';
    expect(tex).toContain('e^{k\\,(-30.0^\\circ)}');
  });
});

describe('the chapter’s texts', () => {
  it('use only the chapter’s own key prefixes', () => {
    for (const key of Object.keys(rotationTexts.en))
      expect(key.startsWith('chapter.rotation.') || key.startsWith('rotation.'), key).toBe(true);
  });

  it('are written in Russian on the Russian side', () => {
    for (const key of [
      'rotation.try',
      'rotation.notice',
      'rotation.why',
      'rotation.answer',
    ] as const) {
      expect(rotationTexts.ru[key]).toMatch(/[а-яё]/i);
      expect(rotationTexts.ru[key]).not.toBe(rotationTexts.en[key]);
    }
  });

  it('name both angles: the quaternion angle φ and the rotation angle 2φ', () => {
    expect(rotationTexts.en['rotation.answer']).toContain('2φ');
    expect(rotationTexts.ru['rotation.answer']).toContain('2φ');
  });
});
