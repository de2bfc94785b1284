import { convertState } from '../src/chapters/convert/state';
import { eulerState } from '../src/chapters/euler/state';
import { registry } from '../src/chapters/registry';
import { slerpState } from '../src/chapters/slerp/state';
import { formatQuat } from '../src/components/format';
import {
  conj,
  degToRad,
  fromEuler,
  fromPolar,
  interpolation,
  inv,
  mul,
  neg,
  parseRotation,
  type Quat,
  specialFrame,
  turnQuat,
  vec3,
} from '../src/quaternion';

const CHAPTER_IDS = registry.ids;

import { expect, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

// One state for every chapter; the expected numbers come from the core, not from the page.
const q = fromPolar(vec3(1, 2, 2), degToRad(40));
const p = fromPolar(vec3(2, -1, 1), degToRad(65));
const qp = mul(q, p);
const qpqInv = mul(qp, inv(q));
const STATE = 'v=1&lang=en&phi=40&n=1,2,2&theta=65&m=2,-1,1';

/** What each readout shows, by its test id, in the world frame. */
const EXPECTED: Readonly<Record<string, Quat>> = {
  'readout-q': q,
  'readout-p': p,
  'readout-qp': qp,
  'readout-qpqInv': qpqInv,
  'readout-conj': qpqInv,
  // The unit chapter's −q̄: over the same point of the ball as q, with the other sign of q₀.
  'readout-otherSign': neg(conj(q)),
  // The double cover's other quaternion of the same rotation.
  'readout-negQ': neg(q),
};

/**
 * The slerp chapter reads its own two ends (their defaults here) and plays t = φ/180°: its ways
 * at t, from the core's interpolation of the same ends.
 */
const ends = slerpState.defaults;
const way = interpolation(fromPolar(ends.n0, ends.phi0), fromPolar(ends.n1, ends.phi1));
const T = 40 / 180;
/** The converter shows the rotation of its default text (three.js's constructor call). */
const pasted = parseRotation(convertState.defaults.text);
if (!pasted.ok) throw new Error('the converter’s default text is no rotation');

const BY_CHAPTER: Partial<Record<(typeof CHAPTER_IDS)[number], Readonly<Record<string, Quat>>>> = {
  convert: { 'readout-rotation': pasted.rotation },
  slerp: {
    'readout-q0': way.q0,
    'readout-q1': way.q1,
    'readout-short': way.paths.short(T),
    'readout-long': way.paths.long(T),
    'readout-nlerp': way.paths.nlerp(T),
    'readout-euler': way.paths.euler(T),
  },
  // The Euler chapter's orientation, from its own three angles (their defaults here).
  euler: {
    'readout-rotation': fromEuler({
      order: eulerState.defaults.order,
      frame: eulerState.defaults.frame,
      angles: [eulerState.defaults.a0, eulerState.defaults.a1, eulerState.defaults.a2],
    }),
  },
};

/** The 2+2 planes are read in q's special frame, which the chapter opens in. */
const FRAME: Partial<Record<(typeof CHAPTER_IDS)[number], Quat>> = {
  planes: specialFrame(q, p).rotation,
};

test('one state, every chapter: each quaternion on screen is the core’s, in its digits and its data', async ({
  page,
}) => {
  // One page load per chapter, each given the time a load may take on a busy machine.
  test.setTimeout(CHAPTER_IDS.length * 15_000);
  let checked = 0;
  for (const chapter of CHAPTER_IDS) {
    await gotoApp(page, `?${STATE}&ch=${chapter}`);
    const readouts = page.locator('[data-testid^="readout-"][data-quat]');
    for (const readout of await readouts.all()) {
      const id = (await readout.getAttribute('data-testid')) ?? '';
      const world = BY_CHAPTER[chapter]?.[id] ?? EXPECTED[id];
      expect(world, `${chapter}: a readout ${id} that this test does not know`).toBeDefined();
      if (!world) continue;
      const frame = FRAME[chapter];
      const expected = frame ? turnQuat(frame, world) : world;
      const data = await readQuat(readout);
      for (const key of ['w', 'x', 'y', 'z'] as const) {
        expect(data[key], `${chapter} ${id}.${key}`).toBeCloseTo(expected[key], 12);
      }
      await expect(readout.locator('dd').first(), `${chapter} ${id}`).toHaveText(
        formatQuat(expected),
      );
      checked++;
    }
  }
  // q, p and a product in each of the eight chapters that show them.
  expect(checked).toBeGreaterThanOrEqual(8 * 3);
});
