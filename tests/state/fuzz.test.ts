import fc from 'fast-check';
import { beforeEach, describe, expect, it } from 'vitest';
import { complexState, setComplex } from '../../src/chapters/complex/state';
import { framesState, setFrameStep } from '../../src/chapters/frames/state';
import { rotationState, setConjStep } from '../../src/chapters/rotation/state';
import { formatQuat } from '../../src/components/format';
import { type Derived, derive, vec3 } from '../../src/quaternion';
import { advancePlayhead } from '../../src/state/playhead';
import {
  applyChoices,
  commitPlayhead,
  DEFAULT_TOGGLES,
  defaultChoices,
  setAxis,
  setPhi,
  setSpeed,
  setTheta,
  useStore,
} from '../../src/state/store';
import { parseUrl, serializeUrl } from '../../src/state/url';

/** Every number reachable from a Derived value, found by walking it. */
function numbersIn(value: unknown, out: number[] = []): number[] {
  if (typeof value === 'number') out.push(value);
  else if (value && typeof value === 'object')
    for (const v of Object.values(value)) numbersIn(v, out);
  return out;
}

function expectSane(d: Derived) {
  for (const x of numbersIn(d)) expect(Number.isFinite(x)).toBe(true);
  for (const q of [d.q, d.p, d.qp, d.qpqInv]) expect(formatQuat(q)).not.toMatch(/NaN|Infinity/);
}

const hostileValue = fc.oneof(
  fc.constantFrom(
    '',
    'abc',
    '1e999',
    '-1e999',
    'NaN',
    '-0',
    'Infinity',
    '0,0,0',
    '1e-320,0,0',
    '1,2',
    '1,2,3,4',
  ),
  fc.constantFrom(
    '<script>alert(1)</script>',
    '%00',
    '%E0%A4%A',
    '../../etc',
    '9'.repeat(1000),
    '\u2212 5',
  ),
  fc.string({ maxLength: 40 }),
  fc.double().map(String),
  fc.tuple(fc.double(), fc.double(), fc.double()).map((t) => t.join(',')),
);
const paramName = fc.constantFrom(
  'v',
  'ch',
  'lang',
  'phi',
  'n',
  'theta',
  'm',
  'speed',
  'play',
  'frame',
  'step',
  'cstep',
  'neg',
  'z1',
  'z2',
  'zoom',
  'conj',
  'euler',
  'view',
  'cell',
  'turn',
  'inv',
  'ex',
  'cam',
  'embed',
  'controls',
  'lock',
  'seq',
  'hide',
  'show',
  'x',
);
const hostileQuery = fc
  .array(fc.tuple(paramName, hostileValue), { maxLength: 30 })
  .map((pairs) => pairs.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&'));

describe('fuzz: hostile links', () => {
  it('never throw, and always give a state whose every derived number is finite', () => {
    fc.assert(
      fc.property(fc.oneof(hostileQuery, fc.string({ maxLength: 400 })), (query) => {
        const { values } = parseUrl(query, DEFAULT_TOGGLES);
        const choices = { ...defaultChoices('en'), ...values };
        expectSane(derive(choices));
        // What we write back is read back without complaint.
        expect(parseUrl(serializeUrl(choices), DEFAULT_TOGGLES).issues).toEqual([]);
      }),
      { numRuns: 600 },
    );
  }, 120_000);
});

const wild = fc.oneof(
  fc.double(),
  fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, -0, 1e-320, 1e308),
);

const action = fc.oneof(
  wild.map((x) => () => setPhi(x)),
  wild.map((x) => () => setTheta(x)),
  fc.tuple(fc.constantFrom('n' as const, 'm' as const), wild, wild, wild).map(
    ([w, x, y, z]) =>
      () =>
        setAxis(w, vec3(x, y, z)),
  ),
  wild.map((x) => () => setSpeed(x)),
  wild.map((x) => () => advancePlayhead(x)),
  fc.integer({ min: -5, max: 8 }).map((k) => () => setFrameStep(k)),
  fc.integer({ min: -5, max: 8 }).map((k) => () => setConjStep(k)),
  fc.tuple(wild, wild).map(
    ([re, im]) =>
      () =>
        setComplex('z1', { re, im }),
  ),
);

describe('fuzz: random sequences of actions', () => {
  beforeEach(() => applyChoices({ ...defaultChoices('en'), playing: { phi: true, theta: true } }));

  it('keep the store valid and every derived number finite', () => {
    fc.assert(
      fc.property(fc.array(action, { maxLength: 40 }), (actions) => {
        for (const run of actions) run();
        commitPlayhead();
        const s = useStore.getState();
        expect(Math.hypot(s.n.x, s.n.y, s.n.z)).toBeCloseTo(1, 9);
        expect(Math.hypot(s.m.x, s.m.y, s.m.z)).toBeCloseTo(1, 9);
        expect(s.phi).toBeGreaterThan(-Math.PI - 1e-12);
        expect(s.phi).toBeLessThanOrEqual(Math.PI);
        expect([0, 1, 2, 3]).toContain(framesState.of(s).step);
        expect([0, 1, 2]).toContain(rotationState.of(s).step);
        const { z1 } = complexState.of(s);
        expect(Number.isFinite(z1.re) && Number.isFinite(z1.im)).toBe(true);
        expectSane(derive(s));
      }),
      { numRuns: 500 },
    );
  }, 120_000);
});
