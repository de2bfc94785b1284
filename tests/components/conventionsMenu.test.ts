import { describe, expect, it } from 'vitest';
import { conventionChecks } from '../../src/components/ConventionsMenu';

// The panel's checks, against values worked by hand: i·j is +k under Hamilton and −k under JPL;
// x turned 90° about z is y actively, and −y passively (the frame turns, x is then at −y′).
describe('the conventions panel’s checks', () => {
  it('writes i, j and i·j in the order chosen, with JPL’s sign', () => {
    const hamilton = conventionChecks('wxyz', 'hamilton', 'active');
    expect(hamilton.i).toEqual([0, 1, 0, 0]);
    expect(hamilton.j).toEqual([0, 0, 1, 0]);
    expect(hamilton.ij).toEqual([0, 0, 0, 1]);
    expect(hamilton.ijName).toBe('k');
    const jplLast = conventionChecks('xyzw', 'jpl', 'active');
    expect(jplLast.i).toEqual([1, 0, 0, 0]);
    expect(jplLast.ij).toEqual([0, 0, -1, 0]);
    expect(jplLast.ijName).toBe('−k');
    expect(jplLast.q).toEqual([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  });

  it('turns x by 90° about z to y actively and to −y passively or under JPL', () => {
    const close = (v: number[]) => v.map((c) => expect.closeTo(c, 12));
    expect(conventionChecks('wxyz', 'hamilton', 'active').turned).toEqual(close([0, 1, 0]));
    expect(conventionChecks('wxyz', 'hamilton', 'passive').turned).toEqual(close([0, -1, 0]));
    expect(conventionChecks('xyzw', 'jpl', 'active').turned).toEqual(close([0, -1, 0]));
    expect(conventionChecks('xyzw', 'jpl', 'passive').turned).toEqual(close([0, 1, 0]));
  });
});
