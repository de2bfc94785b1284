import fc from 'fast-check';
import { beforeEach, describe, expect, it } from 'vitest';
import { texPolarForm, texTurns } from '../../src/chapters/planes/formulas';
import { PLANE_IDS, planesView, turnedByPhi } from '../../src/chapters/planes/model';
import { texts as planesEn } from '../../src/chapters/planes/texts.en';
import { texts as planesRu } from '../../src/chapters/planes/texts.ru';
import {
  argComplex,
  degToRad,
  derive,
  splitTwoPlusTwo,
  vec3,
  wrapAngle,
} from '../../src/quaternion';
import {
  type AppState,
  applyChoices,
  defaultChoices,
  type FrameId,
  useStore,
} from '../../src/state/store';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const planesTexts = { en: planesEn, ru: planesRu };

beforeEach(() => applyChoices({ ...defaultChoices('en'), chapter: 'planes' }));

const GENERIC = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

function stateIn(frame: FrameId): AppState {
  return { ...useStore.getState(), frame };
}

/** Angles whose sine and cosine are clear of zero, so that both parts of p have an angle. */
const generic = fc.double({ noNaN: true, min: 0.1, max: Math.PI / 2 - 0.1 });

describe('the law of (6.18): in the q-frame left multiplication turns both planes by φ', () => {
  it('turns the (w, z) part and the (x, y) part of p by φ, mod 2π', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, generic, (n, m, phi, theta) => {
        const view = planesView(derive({ n, phi, m, theta }), stateIn('q'));
        const wz = argComplex(view.parts.wz.qp.value) - argComplex(view.parts.wz.p.value);
        const xy = argComplex(view.parts.xy.qp.value) - argComplex(view.parts.xy.p.value);
        // A part shorter than about 1e−6 has an ill-defined angle; the generic θ keeps p's off 0.
        if (view.parts.wz.p.radius > 1e-6) expect(wrapAngle(wz - phi)).toBeCloseTo(0, 8);
        if (view.parts.xy.p.radius > 1e-6) expect(wrapAngle(xy - phi)).toBeCloseTo(0, 8);
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps the radius of each part, so the trace in the q-frame is two circles', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, angle, (n, m, phi, theta) => {
        const view = planesView(derive({ n, phi, m, theta }), stateIn('q'));
        for (const id of PLANE_IDS) {
          expect(view.parts[id].qp.radius).toBeCloseTo(view.parts[id].p.radius, 12);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('puts q on the unit circle at angle φ in (w, z) and at the origin of (x, y)', () => {
    const view = planesView(derive(GENERIC), stateIn('q'));
    expect(view.parts.wz.q.radius).toBeCloseTo(1, 14);
    expect(view.parts.wz.q.angle).toBeCloseTo(GENERIC.phi, 12);
    expect(view.parts.xy.q.angle).toBeNull();
  });

  it('need not hold in the world frame', () => {
    const view = planesView(derive(GENERIC), stateIn('world'));
    expect(turnedByPhi(view.turn.wz, GENERIC.phi)).toBe(false);
    expect(turnedByPhi(planesView(derive(GENERIC), stateIn('q')).turn.xy, GENERIC.phi)).toBe(true);
  });

  it('counts a turn by φ modulo a full turn, and no angle as no turn', () => {
    expect(turnedByPhi(wrapAngle(degToRad(190)), degToRad(190))).toBe(true);
    expect(turnedByPhi(degToRad(40), degToRad(40.001))).toBe(false);
    expect(turnedByPhi(null, 0)).toBe(false);
  });
});

describe('the views in each frame', () => {
  it('split the same quaternions that the 3D view shows turned', () => {
    const d = derive(GENERIC);
    for (const frame of ['world', 'q', 'p'] as const) {
      const view = planesView(d, stateIn(frame));
      expect(view.parts.wz.qp.value).toEqual(splitTwoPlusTwo(view.qp).wz);
      expect(view.qp.w).toBe(d.qp.w);
    }
  });

  it('has no angle where p has no part: p along n in the q-frame', () => {
    const view = planesView(derive({ ...GENERIC, m: vec3(-1, 1, 1) }), stateIn('q'));
    expect(view.parts.xy.p.angle).toBeNull();
    expect(view.turn.xy).toBeNull();
    expect(texTurns(view)).toContain('---');
  });

  it('writes p and qp in polar form with the numbers of the view', () => {
    const view = planesView(derive(GENERIC), stateIn('q'));
    expect(texPolarForm(view, 'p')).toContain('p_{03}');
    expect(texPolarForm(view, 'qp')).toContain('(qp)_{12}');
  });
});

describe('the texts', () => {
  it('are written in both languages, with the Russian side in Russian', () => {
    for (const key of Object.keys(planesTexts.en) as (keyof typeof planesTexts.en)[]) {
      expect(planesTexts.ru[key].trim()).not.toBe('');
    }
    expect(planesTexts.ru['planes.why']).toMatch(/[а-яё]/i);
  });
});
