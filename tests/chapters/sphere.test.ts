import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  orbitFormula,
  planesFormula,
  projectionFormulas,
} from '../../src/chapters/sphere/formulas';
import {
  fieldLinking,
  fieldStarts,
  fieldView,
  linkingText,
  sphereView,
} from '../../src/chapters/sphere/model';
import { spherePlanes } from '../../src/chapters/sphere/planes';
import { DEFAULT_FIELD, sphereState } from '../../src/chapters/sphere/state';
import { texAngle } from '../../src/components/tex';
import {
  degToRad,
  derive,
  dot,
  type GeometryParams,
  length,
  mul,
  projectedFibre,
  scale,
  stereographic,
  sub,
  turnQuat,
  type Vec3,
  vec3,
  wrapAngle,
} from '../../src/quaternion';
import { CLIP_RADIUS, FADE_RADIUS } from '../../src/scene/stereographicView';
import { angle, nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: angle,
  m: nonZeroVec3,
  theta: angle,
});

/** The round torus: n ⊥ m. */
const CLIFFORD: GeometryParams = {
  n: vec3(0, 0, 1),
  phi: degToRad(60),
  m: vec3(1, 0, 0),
  theta: degToRad(45),
};

function runPoints(run: Float32Array): Vec3[] {
  return Array.from({ length: run.length / 3 }, (_, i) =>
    vec3(run[3 * i] ?? 0, run[3 * i + 1] ?? 0, run[3 * i + 2] ?? 0),
  );
}

describe('sphereView: q, p and qp projected from −1', () => {
  it('puts q at tan(φ/2) n on its line, and p and qp where the core’s σ puts them', () => {
    fc.assert(
      fc.property(params, (s) => {
        const d = derive(s);
        const v = sphereView(d);
        expect(v.p).toEqual(stereographic(d.p));
        expect(v.qp).toEqual(stereographic(d.qp));
        if (Math.abs(Math.cos(s.phi / 2)) < 1e-3) return; // q near −1, far out
        const q = v.q as Vec3;
        const expected = scale(d.n, Math.tan(s.phi / 2));
        expect(length(sub(q, expected))).toBeLessThan(1e-9 * (1 + length(expected)));
        expect(v.qAlongN).toBeCloseTo(Math.tan(s.phi / 2), 6);
      }),
      PROPERTY_RUNS,
    );
  });

  it(
    'puts qp on p’s fibre: on its circle, in its plane, to 1e−9',
    () => {
      fc.assert(
        fc.property(params, (s) => {
          const d = derive(s);
          const v = sphereView(d);
          const shape = v.orbit.shape;
          if (shape.kind !== 'circle' || v.qp === null || shape.radius > 1e3) return;
          const r = sub(v.qp, shape.center);
          const scaleOf = 1 + shape.radius;
          expect(Math.abs(length(r) - shape.radius)).toBeLessThan(1e-9 * scaleOf);
          expect(Math.abs(dot(r, shape.normal))).toBeLessThan(1e-9 * scaleOf);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('shows p = −1 at infinity and its fibre as a line, with no NaN drawn', () => {
    const d = derive({ ...CLIFFORD, theta: Math.PI });
    const v = sphereView(d);
    expect(v.p).toBeNull();
    expect(v.orbit.shape.kind).toBe('line');
    for (const run of [v.orbit.bright, v.orbit.faint])
      for (const x of run) expect(Number.isFinite(x)).toBe(true);
  });

  it('shows q = −1 (φ = 180°) at infinity', () => {
    const v = sphereView(derive({ ...CLIFFORD, phi: Math.PI }));
    expect(v.q).toBeNull();
    expect(v.qAlongN).toBeNull();
  });
});

describe("p's fibre as drawn: points near −1 are cut off", () => {
  it(
    'keeps only points within the radius, finite, as one contiguous run',
    () => {
      fc.assert(
        fc.property(params, (s) => {
          const d = derive(s);
          for (const run of [sphereView(d).orbit.bright, sphereView(d).orbit.faint]) {
            const points = runPoints(run);
            for (const p of points) {
              expect(Number.isFinite(p.x + p.y + p.z)).toBe(true);
              expect(length(p)).toBeLessThanOrEqual(CLIP_RADIUS + 1e-5);
            }
          }
          const bright = runPoints(sphereView(d).orbit.bright);
          for (const p of bright) expect(length(p)).toBeLessThanOrEqual(FADE_RADIUS + 1e-5);
        }),
        { numRuns: 300 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('fieldView: a field of Hopf fibres', () => {
  it('links every two left fibres with +1 and every two right fibres with −1', () => {
    const d = derive(CLIFFORD);
    const left = fieldView(d, 'left', 4);
    const right = fieldView(d, 'right', 4);
    expect(fieldLinking(d, left)).toBeCloseTo(1, 1);
    expect(fieldLinking(d, right)).toBeCloseTo(-1, 1);
    expect(linkingText(fieldLinking(d, left))).toBe('+1');
    expect(linkingText(fieldLinking(d, right))).toBe('\u22121');
  });

  it('draws each fibre as the core’s exact shape through its starting point', () => {
    const d = derive(CLIFFORD);
    const field = fieldView(d, 'left', 5);
    const starts = fieldStarts('left', d.n, d.p, 5);
    expect(field.fibres).toHaveLength(5);
    field.fibres.forEach((f, j) => {
      expect(f.start).toEqual(starts[j]);
      expect(f.shape).toEqual(projectedFibre('left', d.n, f.start));
    });
    // The first starting point is p itself.
    expect(starts[0]).toEqual(d.p);
  });

  it('fills a torus of revolution about q’s line: congruent circles, equally far from it', () => {
    for (const side of ['left', 'right'] as const) {
      const field = fieldView(derive(CLIFFORD), side, 6);
      const [first, ...others] = field.fibres.map((f) => f.shape);
      if (first?.kind !== 'circle') throw new Error('the first fibre is not a circle');
      const off = (c: Vec3) => Math.hypot(c.x, c.y); // n = k: the distance from the z axis
      for (const shape of others) {
        if (shape.kind !== 'circle') throw new Error('a fibre is not a circle');
        expect(shape.radius).toBeCloseTo(first.radius, 9);
        expect(off(shape.center)).toBeCloseTo(off(first.center), 9);
        expect(shape.center.z).toBeCloseTo(first.center.z, 9);
      }
    }
  });

  it('collapses to one fibre when n ∥ m, the field’s axis', () => {
    const d = derive({ ...CLIFFORD, m: CLIFFORD.n });
    const field = fieldView(d, 'left', 6);
    expect(field.collapsed).toBe(true);
    expect(field.fibres).toHaveLength(1);
    expect(fieldLinking(d, field)).toBeNull();
  });

  it('keeps the same field while φ plays', () => {
    const a = fieldView(derive(CLIFFORD), 'left', 6);
    const b = fieldView(derive({ ...CLIFFORD, phi: 1.234 }), 'left', 6);
    expect(b).toBe(a);
  });
});

describe('the 2+2 planes beside the 3-sphere', () => {
  it(
    'turn by φ in both planes, in q’s frame',
    () => {
      fc.assert(
        fc.property(params, (s) => {
          const planes = spherePlanes(derive(s));
          for (const turn of [planes.turn.wz, planes.turn.xy]) {
            if (turn === null) continue;
            expect(Math.abs(wrapAngle(turn - s.phi))).toBeLessThan(1e-9);
          }
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'show pq for the right fibres: φ in (w, z) and −φ in (x, y)',
    () => {
      fc.assert(
        fc.property(params, (s) => {
          const d = derive(s);
          const planes = spherePlanes(d, 'right');
          if (planes.turn.wz !== null)
            expect(Math.abs(wrapAngle(planes.turn.wz - s.phi))).toBeLessThan(1e-9);
          if (planes.turn.xy !== null)
            expect(Math.abs(wrapAngle(planes.turn.xy + s.phi))).toBeLessThan(1e-9);
          const pq = mul(d.p, d.q);
          const shown = turnQuat(d.qFrame.rotation, pq);
          expect(planes.parts.wz.qp.value.re).toBeCloseTo(shown.w, 12);
          expect(planes.parts.xy.qp.value.im).toBeCloseTo(shown.y, 12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('the live formulas', () => {
  it('print the product the 2+2 planes show: q x for left fibres, x q with −φ in (x, y) for right', () => {
    const d = derive(CLIFFORD);
    const left = planesFormula(spherePlanes(d, 'left'), CLIFFORD.phi);
    expect(left).toContain(
      'q\\,(x_{03} + x_{12}\\,i) &= e^{k\\varphi}x_{03} + e^{k\\varphi}x_{12}\\,i',
    );
    expect(left).toContain(`\\Delta_{xy} = ${texAngle(CLIFFORD.phi)}`);
    // (x₀₃ + x₁₂ i) q: i e^{kφ} = e^{−kφ} i, so the (x, y) part turns the other way.
    const right = planesFormula(spherePlanes(d, 'right'), CLIFFORD.phi);
    expect(right).toContain(
      '(x_{03} + x_{12}\\,i)\\,q &= x_{03}e^{k\\varphi} + x_{12}e^{-k\\varphi}\\,i',
    );
    expect(right).toContain(`\\Delta_{wz} &= ${texAngle(CLIFFORD.phi)}`);
    expect(right).toContain(`\\Delta_{xy} = ${texAngle(-CLIFFORD.phi)}`);
  });

  it('write tan in the page’s language', () => {
    const d = derive(CLIFFORD);
    const sigmaQ = (tan: string) =>
      projectionFormulas(d, sphereView(d), CLIFFORD.phi, { tan }).find((f) => f.id === 'q')?.tex;
    expect(sigmaQ('tg')).toContain('\\operatorname{tg}\\tfrac{\\varphi}{2}');
    expect(sigmaQ('tg')).not.toContain('\\tan');
    expect(sigmaQ('tan')).toContain('\\operatorname{tan}\\tfrac{\\varphi}{2}');
  });

  it(
    'never show NaN, whatever the state',
    () => {
      fc.assert(
        fc.property(params, (s) => {
          const d = derive(s);
          const v = sphereView(d);
          const all = [
            ...projectionFormulas(d, v, s.phi, { tan: 'tan' }).map((f) => f.tex),
            orbitFormula(v, { circle: 'circle,', line: 'line' }),
            planesFormula(spherePlanes(d), s.phi),
          ];
          for (const tex of all) expect(tex).not.toMatch(/NaN|Infinity/);
        }),
        { numRuns: 300 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('the chapter’s link parameters', () => {
  const [fib, rfib] = sphereState.params;

  it('write nothing for the defaults and read back what they write', () => {
    expect(fib?.write({ field: DEFAULT_FIELD, right: false })).toBeUndefined();
    expect(rfib?.write({ field: DEFAULT_FIELD, right: false })).toBeUndefined();
    expect(fib?.write({ field: 3, right: true })).toBe('3');
    expect(fib?.read('3')).toEqual({ ok: true, value: { field: 3 } });
    expect(rfib?.write({ field: 3, right: true })).toBe('1');
    expect(rfib?.read('1')).toEqual({ ok: true, value: { right: true } });
  });

  it('refuse a count beyond the field’s and a flag that is not 0 or 1', () => {
    expect(fib?.read('x').ok).toBe(false);
    expect(fib?.read('12').ok).toBe(false);
    expect(rfib?.read('yes').ok).toBe(false);
  });
});
