/**
 * The angle of a (w, z) part that is 0 is undefined: every chapter that writes a polar form
 * r e^{kθ} writes 0 instead, with one threshold (ZERO_PART), so rounding noise in the sixth
 * decimal of an axis cannot flip a shown angle.
 */
import { describe, expect, it } from 'vitest';
import { texPForm, texProductForm } from '../../src/chapters/frames/formulas';
import { qFrameForms } from '../../src/chapters/frames/model';
import { planesView } from '../../src/chapters/planes/model';
import { qInPFrameTex, qpInPFrameTex } from '../../src/chapters/right/formulas';
import { rightFrameForm } from '../../src/chapters/right/model';
import { frameFormulas, stepFormulas } from '../../src/chapters/rotation/formulas';
import { rotationView } from '../../src/chapters/rotation/model';
import { degToRad, derive, normalizeVec3, vec3, ZERO_PART } from '../../src/quaternion';
import { type AppState, useStore } from '../../src/state/store';

/** The issue's state: p = m is pure and perpendicular to n, so p's (w, z) part in q's frame is 0. */
const ISSUE = {
  phi: degToRad(70),
  n: normalizeVec3(vec3(1, 1, 1)),
  theta: degToRad(90),
  m: normalizeVec3(vec3(-1, 1, 0)),
};
/** The same with m changed in its sixth decimal, either way. */
const NUDGED = [1e-6, -1e-6].map((e) => ({ ...ISSUE, m: normalizeVec3(vec3(-1, 1, e)) }));
/** A polar form with a numeric angle: "…e^{k\,…-61.1^\circ…}". */
const NUMERIC_ANGLE = /e\^\{k\\,\\textcolor\{[^}]*\}\{-?\d/;

describe('a zero (w, z) part has no angle', () => {
  it('uses one threshold, below the 4 decimals the readouts show', () => {
    expect(ZERO_PART).toBeLessThanOrEqual(5e-5);
    expect(ZERO_PART).toBeGreaterThan(1e-9);
  });

  it('Special frames: p′ and q′p′ write 0 for the (w, z) part, for m nudged either way', () => {
    for (const state of [ISSUE, ...NUDGED]) {
      const { form } = qFrameForms(derive(state), state.phi);
      expect(form.theta03).toBeNull();
      expect(texPForm(form)).not.toMatch(NUMERIC_ANGLE);
      expect(texPForm(form)).not.toContain('e^{k(');
      expect(texProductForm(state.phi, form)).not.toContain('\\theta_{03}} +');
    }
    const tex = texPForm(qFrameForms(derive(ISSUE), ISSUE.phi).form);
    expect(tex).toContain('&= \\textcolor');
    expect(tex).not.toContain('-61.1');
  });

  it('Rotation: (6.29), (6.28) and (6.25) write 0 for the (w, z) part', () => {
    for (const state of [ISSUE, ...NUDGED]) {
      const view = rotationView(derive(state), state.phi);
      expect(view.frame.theta03).toBeNull();
      for (const f of [...frameFormulas(view, state.phi), ...stepFormulas(view, state.phi)]) {
        expect(f.tex).not.toMatch(/\{0\.000\}\}\\,e\^\{k/);
        expect(f.tex).not.toContain('-61.1');
      }
    }
  });

  it('Right: q’s (w, z) part in p’s frame is 0 when q is pure and n ⟂ m', () => {
    const state = { ...ISSUE, phi: degToRad(90) };
    const f = rightFrameForm(derive(state));
    expect(f.q03Angle).toBeNull();
    expect(qInPFrameTex(f)).not.toMatch(/0\.0000\}\}\\,e\^\{k/);
    expect(qpInPFrameTex(f)).not.toMatch(/0\.0000\}\}\\,e\^\{k/);
  });

  it('2+2 planes: a part of modulus 1e−6 has no angle', () => {
    const state: AppState = { ...useStore.getState(), ...NUDGED[0], frame: 'q' };
    const view = planesView(derive(state), state);
    expect(view.parts.wz.p.radius).toBeLessThan(ZERO_PART);
    expect(view.parts.wz.p.angle).toBeNull();
    expect(view.turn.wz).toBeNull();
  });
});
