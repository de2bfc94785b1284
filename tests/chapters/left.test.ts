import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { leftFrameTex } from '../../src/chapters/left/formulas';
import { pageTex, texQuat } from '../../src/components/tex';
import { degToRad, derive, normalizeVec3, quat, turnQuat, vec3 } from '../../src/quaternion';

const params = {
  n: normalizeVec3(vec3(-1, 1, 1)),
  phi: degToRad(70),
  m: normalizeVec3(vec3(1, 2, 3)),
  theta: degToRad(60),
};

describe('the left chapter’s formulas', () => {
  const d = derive(params);
  it('typeset without a KaTeX error', () => {
    for (const tex of leftFrameTex(d, params.phi).map((f) => f.tex)) {
      expect(() =>
        katex.renderToString(pageTex(tex, 'cb', 'ru'), { throwOnError: true, displayMode: true }),
      ).not.toThrow();
    }
  });
  it('cite (6.16)–(6.18) in q’s frame, with qp = |p₀₃| e^{k(θ₀₃+φ)} + j p₂ e^{−kφ} worked out', () => {
    const formulas = leftFrameTex(d, params.phi);
    expect(formulas.map((f) => f.cite)).toEqual(['6.16', '6.17', '6.18']);
    // p in q's frame, and (6.18) evaluated from its parts rather than by multiplying.
    const pf = turnQuat(d.qFrame.rotation, d.p);
    const modulus = Math.hypot(pf.w, pf.z);
    const theta03 = Math.atan2(pf.z, pf.w);
    const phi = params.phi;
    const expected = quat(
      modulus * Math.cos(theta03 + phi),
      -pf.y * Math.sin(phi),
      pf.y * Math.cos(phi),
      modulus * Math.sin(theta03 + phi),
    );
    expect(formulas[0]?.tex).toContain(texQuat(quat(Math.cos(phi), 0, 0, Math.sin(phi))));
    expect(formulas[2]?.tex).toContain(texQuat(expected));
  });
});
