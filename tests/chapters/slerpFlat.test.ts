import { describe, expect, it } from 'vitest';
import { slerpModel, slerpNow } from '../../src/chapters/slerp/model';
import { flatMarks } from '../../src/chapters/slerp/SlerpFlat';
import { slerpState } from '../../src/chapters/slerp/state';

describe('the flat picture of slerp', () => {
  const model = slerpModel(slerpState.defaults);
  // nlerp's point lies on slerp's path: on slerp's point at t = 0, 0.5 and 1, and near it between.
  it.each([0, 0.1, 0.25, 0.5, 0.9, 1])('hides no point under one drawn later (t = %s)', (t) => {
    const marks = flatMarks(model, slerpNow(model, t));
    expect(marks.map((m) => m.key).sort()).toEqual(
      ['euler', 'long', 'nlerp', 'q0', 'q1', 'short'].sort(),
    );
    for (const [i, below] of marks.entries()) {
      for (const above of marks.slice(i + 1)) {
        if (above.hollow) continue; // a ring hides nothing inside it
        const apart = Math.hypot(below.at.x - above.at.x, below.at.y - above.at.y);
        expect(apart + below.radius <= above.radius, `${below.key} under ${above.key}`).toBe(false);
      }
    }
  });
});
