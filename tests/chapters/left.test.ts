import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { leftActionTex, leftFrameTex, leftInvariantTex } from '../../src/chapters/left/leftTex';
import { texVec } from '../../src/components/tex';
import { degToRad, derive, normalizeVec3, vec3, vectorPart } from '../../src/quaternion';

const params = {
  n: normalizeVec3(vec3(-1, 1, 1)),
  phi: degToRad(70),
  m: normalizeVec3(vec3(1, 2, 3)),
  theta: degToRad(60),
};

describe('the left chapter’s formulas', () => {
  const d = derive(params);
  it('typeset without a KaTeX error', () => {
    for (const tex of [
      leftActionTex(d, params.phi),
      leftInvariantTex(d),
      leftFrameTex(d, params.phi),
    ]) {
      expect(() =>
        katex.renderToString(tex, { throwOnError: true, displayMode: true }),
      ).not.toThrow();
    }
  });
  it('end with the product the core computes', () => {
    expect(leftActionTex(d, params.phi)).toContain(texVec(vectorPart(d.qp)));
  });
  it('show both distances of the invariant equal', () => {
    const tex = leftInvariantTex(d);
    const numbers = [...tex.matchAll(/\{(\d\.\d{4})\}/g)].map((m) => m[1]);
    expect(numbers).toHaveLength(2);
    expect(numbers[0]).toBe(numbers[1]);
  });
});
