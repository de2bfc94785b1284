import katex from 'katex';
import { describe, expect, it } from 'vitest';
import {
  leftActionTex,
  leftInvariantTex,
  rightActionTex,
  rightInvariantTex,
  signed,
} from '../../src/components/actionTex';
import { pageTex, texNumber, texVec } from '../../src/components/tex';
import {
  degToRad,
  derive,
  leftActionTerms,
  normalizeVec3,
  rightActionTerms,
  vec3,
  vectorPart,
} from '../../src/quaternion';

const DEFAULT = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };
const CASES = [
  DEFAULT,
  { ...DEFAULT, phi: 0 },
  { ...DEFAULT, theta: 0 },
  { ...DEFAULT, phi: -2 },
  { ...DEFAULT, theta: -Math.PI / 3 },
  { ...DEFAULT, n: DEFAULT.m },
];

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

describe('the TeX of the two readings of qp', () => {
  it('typesets in KaTeX for every state, the degenerate ones included', () => {
    for (const s of CASES) {
      const d = derive(s);
      for (const tex of [
        leftActionTex(leftActionTerms(d)),
        leftInvariantTex(d),
        rightActionTex(rightActionTerms(d)),
        rightInvariantTex(d),
      ])
        expect(typesets(tex)).toBe(true);
    }
  });

  it('substitutes the left reading’s numbers: cos φ, vec p and the product it ends with', () => {
    for (const s of CASES) {
      const d = derive(s);
      const t = leftActionTerms(d);
      const tex = leftActionTex(t);
      expect(tex).toContain(texNumber(t.cosPhi, 3));
      expect(tex).toContain(texVec(t.vp));
      expect(tex).toContain(texVec(vectorPart(d.qp)));
    }
  });

  it('substitutes the right reading’s numbers: cos θ, vec q, vec q × m and the product', () => {
    const d = derive(DEFAULT);
    const t = rightActionTerms(d);
    const action = rightActionTex(t);
    expect(action).toContain(texNumber(t.cosTheta, 3));
    expect(action).toContain(texVec(t.vq));
    expect(action).toContain(texVec(t.vqCrossM));
    expect(action).toContain(texVec(vectorPart(d.qp)));
  });

  it('shows both distances of each cylinder invariant, and they are equal', () => {
    const d = derive({ ...DEFAULT, n: normalizeVec3(vec3(-1, 1, 1)), phi: degToRad(70) });
    for (const [tex, radius] of [
      [leftInvariantTex(d), d.leftCylinder.radius],
      [rightInvariantTex(d), d.rightCylinder.radius],
    ] as const) {
      const numbers = [...tex.matchAll(/\{(\d\.\d{4})\}/g)].map((m) => m[1]);
      expect(numbers).toHaveLength(2);
      expect(numbers[0]).toBe(numbers[1]);
      expect(numbers[1]).toBe(texNumber(radius));
    }
  });

  it('signs a coefficient once, and never shows −0', () => {
    const plain = (b: string) => b;
    expect(signed(0.5, plain)).toBe('+ 0.500');
    expect(signed(-0.5, plain)).toBe('- 0.500');
    expect(signed(-0.00001, plain)).toBe('+ 0.000');
    expect(signed(-0.12345, plain, 4)).toBe('- 0.1235');
  });
});
