import { describe, expect, it } from 'vitest';
import { registry } from '../../src/chapters/registry';
import { flatPicture, flatView, project, START_CAMERA } from '../../src/components/flatPicture';
import { cross, degToRad, derive, dot, normalizeVec3, scale, vec3 } from '../../src/quaternion';
import type { ChapterId } from '../../src/state/chapters';

/** The flat picture as the chapter's manifest declares it. */
function flatOf(id: ChapterId) {
  const spec = registry.flat(id);
  if (!spec) throw new Error(`${id} declares no flat picture`);
  return spec;
}

const d = derive({
  n: normalizeVec3(vec3(-1, 1, 1)),
  phi: degToRad(50),
  m: normalizeVec3(vec3(1, 2, 3)),
  theta: degToRad(70),
});

const gap = (a: { x: number; y: number }, b: { x: number; y: number }) =>
  Math.hypot(a.x - b.x, a.y - b.y);
const nearest = (points: readonly { x: number; y: number }[], p: { x: number; y: number }) =>
  Math.min(...points.map((q) => gap(q, p)));

describe('flatView', () => {
  it('is a right-handed screen basis looking from the camera at the origin, z upwards', () => {
    const { right, up } = flatView();
    const toCamera = normalizeVec3(START_CAMERA);
    expect(dot(right, right)).toBeCloseTo(1, 12);
    expect(dot(up, up)).toBeCloseTo(1, 12);
    expect(dot(right, up)).toBeCloseTo(0, 12);
    expect(dot(right, toCamera)).toBeCloseTo(0, 12);
    // right × up points at the viewer, as screen x × screen y does.
    const out = cross(right, up);
    expect(dot(out, toCamera)).toBeCloseTo(1, 12);
    // The z-axis is drawn upwards, and the camera's own direction is drawn as a point.
    expect(project(flatView(), vec3(0, 0, 1)).y).toBeGreaterThan(0.5);
    const end = project(flatView(), scale(START_CAMERA, 0.3));
    expect(Math.hypot(end.x, end.y)).toBeLessThan(1e-12);
  });

  it('looking straight down z still gives a basis, not NaN', () => {
    const { right, up } = flatView(vec3(0, 0, 5));
    for (const c of [right.x, right.y, right.z, up.x, up.y, up.z])
      expect(Number.isFinite(c)).toBe(true);
    expect(dot(right, up)).toBeCloseTo(0, 12);
  });
});

describe('flatPicture', () => {
  it('draws q, p and qp where the core puts them, and qp on the trace of φ', () => {
    const pic = flatPicture(flatOf('left'), d);
    const view = flatView();
    const [q, p, qp] = pic.arrows;
    expect(q?.tip).toEqual(project(view, vec3(d.q.x, d.q.y, d.q.z)));
    expect(p?.tip).toEqual(project(view, vec3(d.p.x, d.p.y, d.p.z)));
    expect(qp?.tip).toEqual(project(view, vec3(d.qp.x, d.qp.y, d.qp.z)));
    expect(pic.traces).toHaveLength(1);
    // At φ = 0 the product is p: the trace passes through p and through the current qp.
    const trace = pic.traces[0] ?? [];
    expect(nearest(trace, p?.tip ?? { x: 9, y: 9 })).toBeLessThan(0.05);
    expect(nearest(trace, qp?.tip ?? { x: 9, y: 9 })).toBeLessThan(0.05);
  });

  it('shows the trace of θ in the right chapter and both in reciprocity', () => {
    const right = flatPicture(flatOf('right'), d);
    expect(right.traces).toHaveLength(1);
    const qp = right.arrows[2]?.tip ?? { x: 9, y: 9 };
    const q = right.arrows[0]?.tip ?? { x: 9, y: 9 };
    expect(nearest(right.traces[0] ?? [], qp)).toBeLessThan(0.05);
    // At θ = 0 the product is q.
    expect(nearest(right.traces[0] ?? [], q)).toBeLessThan(0.05);
    const both = flatPicture(flatOf('reciprocity'), d);
    expect(both.traces).toHaveLength(2);
    for (const trace of both.traces) expect(nearest(trace, qp)).toBeLessThan(0.05);
  });

  it('draws q p q⁻¹ on its circle in the rotation chapter', () => {
    const pic = flatPicture(flatOf('rotation'), d);
    expect(pic.arrows.map((a) => a.name)).toEqual(['q', 'p', 'qpq⁻¹']);
    const tip = pic.arrows[2]?.tip ?? { x: 9, y: 9 };
    expect(tip).toEqual(project(flatView(), vec3(d.qpqInv.x, d.qpqInv.y, d.qpqInv.z)));
    expect(nearest(pic.traces[0] ?? [], tip)).toBeLessThan(0.05);
    expect(nearest(pic.traces[0] ?? [], pic.arrows[1]?.tip ?? { x: 9, y: 9 })).toBeLessThan(0.05);
  });

  it('says a zero vector part is not drawn, and never yields NaN (q = 1, p = −1)', () => {
    const degenerate = derive({ n: vec3(0, 0, 1), phi: 0, m: vec3(1, 0, 0), theta: Math.PI });
    const pic = flatPicture(flatOf('left'), degenerate);
    expect(pic.arrows.map((a) => a.drawn)).toEqual([false, false, false]);
    const numbers = [
      ...pic.arrows.flatMap((a) => [a.tip.x, a.tip.y]),
      ...pic.traces.flat().flatMap((p) => [p.x, p.y]),
    ];
    for (const x of numbers) expect(Number.isFinite(x)).toBe(true);
  });
});
