/**
 * How a picture of S³ projected from −1 (DESIGN.md, item 11) is cut to what can be seen: points
 * near −1 go far out, so curves are drawn in full strength near the origin, faint further out,
 * and not at all beyond a radius. Used by every chapter that draws the 3-sphere.
 */
import { length, type Vec3 } from '../quaternion';

/** Within this radius a curve is drawn in full strength; beyond it, faint. */
export const FADE_RADIUS = 2.4;
/** Beyond this radius nothing is drawn: the points there are close to −1, at infinity. */
export const CLIP_RADIUS = 6;

const inside = (v: Vec3 | null, radius: number): v is Vec3 => v !== null && length(v) <= radius;

function triplets(samples: readonly (Vec3 | null)[], indices: readonly number[]): Float32Array {
  const out = new Float32Array(3 * indices.length);
  indices.forEach((i, k) => {
    const v = samples[i] as Vec3;
    out.set([v.x, v.y, v.z], 3 * k);
  });
  return out;
}

/**
 * The longest contiguous run of a closed curve's samples within `radius` (a run may wrap), as
 * xyz triplets. A circle meets a ball in one arc, so for a circle this is all of it in view.
 */
export function clippedRun(samples: readonly (Vec3 | null)[], radius: number): Float32Array {
  const count = samples.length;
  const within = samples.map((v) => inside(v, radius));
  const firstOut = within.indexOf(false);
  if (firstOut < 0) {
    // A closed circle: repeat the first point to close it.
    return triplets(samples, [...samples.keys(), 0]);
  }
  let best: number[] = [];
  let run: number[] = [];
  for (let k = 1; k <= count; k++) {
    const i = (firstOut + k) % count;
    if (within[i]) run.push(i);
    else {
      if (run.length > best.length) best = run;
      run = [];
    }
  }
  return triplets(samples, best);
}

/**
 * The runs of an open curve's samples within `radius`, in order along the curve, as xyz
 * triplets; a run of a single sample is dropped (it draws nothing). An arc of a circle can leave
 * the ball and come back, so there may be two.
 */
export function clippedRuns(samples: readonly (Vec3 | null)[], radius: number): Float32Array[] {
  const runs: Float32Array[] = [];
  let run: number[] = [];
  const close = () => {
    if (run.length > 1) runs.push(triplets(samples, run));
    run = [];
  };
  samples.forEach((v, i) => {
    if (inside(v, radius)) run.push(i);
    else close();
  });
  close();
  return runs;
}
