import fc from 'fast-check';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import {
  pInPFrameTex,
  qInPFrameTex,
  qpInPFrameTex,
  rightTurnTex,
  signFlipTex,
} from '../../src/chapters/right/formulas';
import { rightFrameForm } from '../../src/chapters/right/model';
import { pageTex, texDegrees, texNumber, texQuat } from '../../src/components/tex';
import { degToRad, derive, quat, scale, vec3, wrapAngle, ZERO_PART } from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const state = fc.record({ n: unitVec3, phi: angle, m: unitVec3, theta: angle });
/** States whose cylinder about m has a radius of at least about 0.002: axes apart, q ≠ ±1. */
const turningState = fc
  .record({
    n: unitVec3,
    phi: fc.double({ noNaN: true, min: 0.05, max: Math.PI - 0.05 }),
    negative: fc.boolean(),
    m: unitVec3,
    theta: angle,
  })
  .filter(
    ({ n, m }) =>
      Math.hypot(n.y * m.z - n.z * m.y, n.z * m.x - n.x * m.z, n.x * m.y - n.y * m.x) > 0.05,
  )
  .map(({ negative, phi, ...rest }) => ({ ...rest, phi: negative ? -phi : phi }));
const DEFAULT = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

/**
 * KaTeX must accept every formula we build (throwOnError makes a TeX mistake fail here), as the
 * page typesets it, in either palette and language.
 */
function typesets(tex: string): boolean {
  for (const [palette, lang] of [
    ['default', 'en'],
    ['cb', 'ru'],
  ] as const)
    katex.renderToString(pageTex(tex, palette, lang), { displayMode: true, throwOnError: true });
  return true;
}

describe('rightFrameForm: the product in p’s special frame (6.21)–(6.23)', () => {
  it('puts p along k and q in the (w, y, z) space: p = e^{kθ}, q = |q₀₃| e^{kφ₀₃} + j q₂', () => {
    fc.assert(
      fc.property(state, (s) => {
        const f = rightFrameForm(derive(s));
        const theta = wrapAngle(s.theta);
        expect(f.p).toEqualQuat(quat(Math.cos(theta), 0, 0, Math.sin(theta)), 1e-12);
        expect(Math.abs(wrapAngle(f.theta - theta))).toBeLessThan(1e-12);
        expect(Math.abs(f.q.x)).toBeLessThan(1e-12);
        expect(f.q2).toBe(f.q.y);
        // A part that counts as 0 has no angle; it rebuilds as 0, to within ZERO_PART.
        const angle = f.q03Angle ?? 0;
        const rebuilt = quat(
          f.q03Modulus * Math.cos(angle),
          0,
          f.q2,
          f.q03Modulus * Math.sin(angle),
        );
        expect(rebuilt).toEqualQuat(f.q, f.q03Angle === null ? 2 * ZERO_PART : 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('gives qp = |q₀₃| e^{k(φ₀₃+θ)} + j q₂ e^{kθ}, with j e^{kθ} = j cos θ + i sin θ (6.23)', () => {
    fc.assert(
      fc.property(state, (s) => {
        const f = rightFrameForm(derive(s));
        const a = (f.q03Angle ?? 0) + f.theta;
        const expected = quat(
          f.q03Modulus * Math.cos(a),
          f.q2 * Math.sin(f.theta),
          f.q2 * Math.cos(f.theta),
          f.q03Modulus * Math.sin(a),
        );
        expect(f.qp).toEqualQuat(expected, f.q03Angle === null ? 2 * ZERO_PART : 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('measures the turn of vec q⊥m into vec(qp)⊥m as −θ: the opposite sense to the left action', () => {
    fc.assert(
      fc.property(turningState, (s) => {
        const d = derive(s);
        const { turn } = rightFrameForm(d);
        expect(turn).not.toBeNull();
        expect(Math.abs(wrapAngle((turn ?? Number.NaN) + s.theta))).toBeLessThan(1e-9);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns the article’s example by −60° when θ = 60°', () => {
    expect(rightFrameForm(derive(DEFAULT)).turn).toBeCloseTo(degToRad(-60), 12);
  });

  it('has no turn to measure when q = ±1 or when n is along m', () => {
    expect(rightFrameForm(derive({ ...DEFAULT, phi: 0 })).turn).toBeNull();
    expect(rightFrameForm(derive({ ...DEFAULT, phi: Math.PI })).turn).toBeNull();
    expect(rightFrameForm(derive({ ...DEFAULT, n: DEFAULT.m })).turn).toBeNull();
    expect(rightFrameForm(derive({ ...DEFAULT, n: scale(DEFAULT.m, -2) })).turn).toBeNull();
  });
});

describe('the TeX of the right action in p’s frame', () => {
  it('typesets in KaTeX for every state, the degenerate ones included', () => {
    const cases = [
      DEFAULT,
      { ...DEFAULT, phi: 0 },
      { ...DEFAULT, theta: -Math.PI / 3 },
      { ...DEFAULT, n: DEFAULT.m },
    ];
    for (const s of cases) {
      const d = derive(s);
      const f = rightFrameForm(d);
      for (const tex of [
        rightTurnTex(f),
        qInPFrameTex(f),
        pInPFrameTex(f),
        qpInPFrameTex(f),
        signFlipTex(f),
      ])
        expect(typesets(tex)).toBe(true);
    }
  });

  it('substitutes the current numbers: the turn, the product and q’s parts', () => {
    const f = rightFrameForm(derive(DEFAULT));
    expect(rightTurnTex(f)).toContain(texDegrees(degToRad(-60)));
    expect(qpInPFrameTex(f)).toContain(texQuat(f.qp));
    expect(qInPFrameTex(f)).toContain(texNumber(f.q03Modulus));
  });

  it('writes a negative angle after another as a subtraction, never as “+ -”', () => {
    const f = rightFrameForm(derive({ ...DEFAULT, theta: degToRad(-65) }));
    const tex = qpInPFrameTex(f);
    expect(tex).not.toMatch(/\+\s*\\textcolor\{[^}]+\}\{-/);
    expect(tex).toContain('- \\textcolor');
  });

  it('says there is no turn when vec q⊥m is zero', () => {
    expect(rightTurnTex(rightFrameForm(derive({ ...DEFAULT, phi: 0 })))).toContain('\\text{—}');
  });
});
