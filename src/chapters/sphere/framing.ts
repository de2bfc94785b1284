import { type Vec3, vec3 } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { fieldView, sphereView } from './model';
import { fieldOf } from './state';

/** Every `stride`-th sample of a drawn run, as points. */
function points(run: Float32Array, stride = 6): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i < run.length / 3; i += stride)
    out.push(vec3(run[3 * i] ?? 0, run[3 * i + 1] ?? 0, run[3 * i + 2] ?? 0));
  return out;
}

/**
 * The drawn circles in view and broadside where they can be: p's fibre and the field's bright
 * runs (what lies further out is faint and may leave the view), with σ(p), σ(qp) and n apart.
 */
export const sphereFraming: ChapterFraming = {
  rule: (s) => {
    const { count, side } = fieldOf(s);
    return `${side} ${count}`;
  },
  spec: (d, s) => {
    const view = sphereView(d);
    const { count, side } = fieldOf(s);
    const field = fieldView(d, side, count);
    const arrows = [view.p, view.qp, d.n].filter((v): v is Vec3 => v !== null);
    const traces = [view.orbit, ...field.fibres]
      .map((f) => points(f.bright))
      .filter((t) => t.length > 2);
    return framingOf([{ arrows, traces }], traces.flat());
  },
};
