import fc from 'fast-check';
import { Euler, Object3D, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { branchNote } from '../../src/chapters/euler/EulerReadouts';
import {
  eulerModel,
  gimbalRings,
  lockDistance,
  ringSequence,
} from '../../src/chapters/euler/model';
import {
  type EulerSlice,
  eulerState,
  lockAngle,
  sweepPlace,
  sweptMiddle,
} from '../../src/chapters/euler/state';
import { registry } from '../../src/chapters/registry';
import { type MessageKey, translate } from '../../src/i18n';
import {
  dot,
  EULER_ORDERS,
  type EulerFrame,
  type EulerOrder,
  fromAxisAngle,
  fromEuler,
  isProperEuler,
  mul,
  type Quat,
  rotate,
  sameRotation,
  TAIT_BRYAN_ORDERS,
  toEuler,
  vec3,
  wrapAngle,
} from '../../src/quaternion';
import { DEFAULT_TOGGLES } from '../../src/state/store';
import { parseUrl } from '../../src/state/url';
import { PROPERTY_TIMEOUT_MS } from '../arbitraries';
import { allMessages } from '../messages';

await allMessages();

const UNIT = { X: vec3(1, 0, 0), Y: vec3(0, 1, 0), Z: vec3(0, 0, 1) } as const;
const orders = fc.constantFrom(...EULER_ORDERS);
const frames = fc.constantFrom<EulerFrame>('intrinsic', 'extrinsic');
/** Angles uniform over (−π, π): fc.double would crowd them near 0. */
const angleArb = fc
  .noBias(fc.integer({ min: -3_141_000, max: 3_141_000 }))
  .map((k) => k / 1_000_000);

const slice = (
  order: EulerOrder,
  frame: EulerFrame,
  [a0, a1, a2]: readonly [number, number, number],
): EulerSlice => ({ order, frame, a0, a1, a2, sweep: null });

/** |a − b| in ℝ⁴, with the sign of q chosen to match (q and −q are one rotation). */
function gap(a: Quat, b: Quat): number {
  const s = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -1 : 1;
  return Math.hypot(a.w - s * b.w, a.x - s * b.x, a.y - s * b.y, a.z - s * b.z);
}

const finiteDeep = (value: unknown): boolean => {
  if (typeof value === 'number') return Number.isFinite(value);
  if (value && typeof value === 'object') return Object.values(value).every(finiteDeep);
  return true;
};

describe('the gimbal rings', () => {
  it(
    'compose to fromEuler of the angles, to 1e−12, in every order and frame away from the lock',
    () => {
      fc.assert(
        fc.property(orders, frames, angleArb, angleArb, angleArb, (order, frame, a0, a1, a2) => {
          fc.pre(lockDistance(order, a1) > 1e-3);
          const angles = [a0, a1, a2] as const;
          const rings = gimbalRings(order, frame, angles);
          // Each ring turns by its own angle about its own letter, carried by the rings outside.
          let composed: Quat = { w: 1, x: 0, y: 0, z: 0 };
          for (const ring of rings) {
            composed = mul(composed, fromAxisAngle(UNIT[ring.letter], angles[ring.angleIndex]));
            expect(gap(ring.frame, composed)).toBeLessThan(1e-12);
          }
          expect(gap(composed, fromEuler({ order, frame, angles }))).toBeLessThan(1e-12);
          expect(gap(eulerModel(slice(order, frame, angles)).rotation, composed)).toBeLessThan(
            1e-12,
          );
        }),
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('are nested outer to inner in the sequence of the turns: intrinsic a-b-c, extrinsic c-b-a', () => {
    expect(ringSequence('ZYX', 'intrinsic')).toEqual([
      ['Z', 0],
      ['Y', 1],
      ['X', 2],
    ]);
    expect(ringSequence('ZYX', 'extrinsic')).toEqual([
      ['X', 2],
      ['Y', 1],
      ['Z', 0],
    ]);
  });

  it('agree with three.js: the rings as nested Object3Ds, the orientation as its Euler', () => {
    fc.assert(
      fc.property(orders, frames, angleArb, angleArb, angleArb, (order, frame, a0, a1, a2) => {
        const angles = [a0, a1, a2] as const;
        const rings = gimbalRings(order, frame, angles);
        let parent: Object3D | null = null;
        const world = new Quaternion();
        for (const ring of rings) {
          const node = new Object3D();
          const u = UNIT[ring.letter];
          node.setRotationFromAxisAngle(new Vector3(u.x, u.y, u.z), angles[ring.angleIndex]);
          parent?.add(node);
          parent = node;
          node.updateWorldMatrix(true, false);
          node.getWorldQuaternion(world);
          expect(gap(ring.frame, { w: world.w, x: world.x, y: world.y, z: world.z })).toBeLessThan(
            1e-12,
          );
        }
      }),
    );
    // three's Euler is intrinsic and keeps its angles by axis (x, y, z), whatever the order.
    fc.assert(
      fc.property(
        fc.constantFrom(...TAIT_BRYAN_ORDERS),
        angleArb,
        angleArb,
        angleArb,
        (order, a0, a1, a2) => {
          const byAxis = { X: 0, Y: 0, Z: 0 };
          [a0, a1, a2].forEach((a, k) => {
            byAxis[order[k] as 'X' | 'Y' | 'Z'] = a;
          });
          const three = new Quaternion().setFromEuler(
            new Euler(byAxis.X, byAxis.Y, byAxis.Z, order),
          );
          const ours = eulerModel(slice(order, 'intrinsic', [a0, a1, a2])).rotation;
          expect(gap(ours, { w: three.w, x: three.x, y: three.y, z: three.z })).toBeLessThan(1e-12);
        },
      ),
    );
  });

  it('have the outer and inner rings coplanar at the lock, and only there', () => {
    fc.assert(
      fc.property(
        orders,
        frames,
        angleArb,
        angleArb,
        fc.boolean(),
        (order, frame, a0, a2, mirror) => {
          const lock = mirror ? wrapAngle(lockAngle(order) + Math.PI) : lockAngle(order);
          const model = eulerModel(slice(order, frame, [a0, lock, a2]));
          const [outer, middle, inner] = model.rings;
          expect(model.locked).toBe(true);
          expect(Math.abs(dot(outer.normal, inner.normal))).toBeCloseTo(1, 12);
          // The middle ring stands square to both.
          expect(dot(outer.normal, middle.normal)).toBeCloseTo(0, 12);
          // A ring's marker lies in the ring's plane, square to its axis.
          for (const ring of model.rings) {
            expect(dot(ring.marker, ring.normal)).toBeCloseTo(0, 12);
            expect(Math.hypot(ring.marker.x, ring.marker.y, ring.marker.z)).toBeCloseTo(
              ring.radius,
              12,
            );
          }
          // The ring's pose draws a ring of the xy-plane square to its axis.
          for (const ring of model.rings) {
            const n = rotate(ring.pose, vec3(0, 0, 1));
            expect(Math.abs(dot(n, ring.normal))).toBeCloseTo(1, 12);
          }
        },
      ),
    );
    // 20° from the lock, the two axes are 20° apart.
    const away = eulerModel(slice('ZYX', 'intrinsic', [0.3, lockAngle('ZYX') - 0.349, 0.2]));
    expect(away.locked).toBe(false);
    expect(Math.abs(dot(away.rings[0].normal, away.rings[2].normal))).toBeCloseTo(
      Math.cos(0.349),
      12,
    );
  });

  it('never give NaN at or near the lock, and the reading back rebuilds the orientation', () => {
    const offsets = [0, 1e-15, -1e-12, 1e-9, -1e-7, 2e-7, 1e-5, -1e-3, 0.01];
    for (const order of EULER_ORDERS)
      for (const frame of ['intrinsic', 'extrinsic'] as const)
        for (const mirror of [false, true])
          for (const d of offsets) {
            const lock = lockAngle(order) + (mirror ? Math.PI : 0);
            const model = eulerModel(slice(order, frame, [0.7, wrapAngle(lock + d), -0.4]));
            expect(finiteDeep(model)).toBe(true);
            expect(model.distanceToLock).toBeCloseTo(Math.abs(d), 12);
            const { reading } = model;
            // Within euler.ts's lock tolerance (1e−7) the reading is that of the locked
            // orientation, so it rebuilds this one to within its distance from the lock.
            const slack = model.distanceToLock + 1e-12;
            expect(gap(fromEuler(reading), model.rotation)).toBeLessThanOrEqual(slack);
            for (const other of model.others)
              expect(sameRotation(fromEuler(other.reading), model.rotation, 1e-6)).toBe(true);
          }
  });

  it('state the branch at the lock: ZYX at pitch 90° keeps yaw − roll and sets roll to 0', () => {
    const model = eulerModel(slice('ZYX', 'intrinsic', [0.5, Math.PI / 2, 0.2]));
    expect(model.reading.lockedAngle).toBe(2);
    expect(model.reading.angles[2]).toBe(0);
    expect(model.reading.lockedCombination?.sign).toBe(-1);
    expect(model.reading.lockedCombination?.value).toBeCloseTo(0.3, 12);
    const t = (key: MessageKey, vars?: Readonly<Record<string, string | number>>) =>
      translate('en', key, vars);
    expect(branchNote(t, model.reading)).toBe(
      'Only α − γ = 17.2° is fixed by the orientation: the reading sets γ to 0 and puts it all in α.',
    );
    const ru = (key: MessageKey, vars?: Readonly<Record<string, string | number>>) =>
      translate('ru', key, vars);
    expect(branchNote(ru, model.reading)).toContain('γ полагается равным 0');
    // Away from the lock there is no branch to state.
    expect(branchNote(t, eulerModel(eulerState.defaults).reading)).toBeNull();
  });

  it('tells the classical orders from Tait–Bryan ones by where they lock', () => {
    expect(lockAngle('ZXZ')).toBe(0);
    expect(lockAngle('ZYX')).toBe(Math.PI / 2);
    expect(lockDistance('ZXZ', Math.PI)).toBe(0);
    expect(lockDistance('XYZ', -Math.PI / 2)).toBe(0);
    expect(isProperEuler('ZXZ') && !isProperEuler('XYZ')).toBe(true);
  });
});

describe('the sweep of the middle angle', () => {
  it('passes the lock half way, and starts where the angle is', () => {
    for (const order of EULER_ORDERS) {
      expect(sweptMiddle(order, 0.5)).toBeCloseTo(lockAngle(order), 12);
      expect(sweepPlace(order, sweptMiddle(order, 0.2))).toBeCloseTo(0.2, 12);
      expect(sweepPlace(order, lockAngle(order) + 3)).toBe(1);
    }
    const running = { ...eulerState.defaults, sweep: 0.5 };
    expect(eulerModel(running).locked).toBe(true);
  });
});

describe('the Euler chapter’s slice and link', () => {
  const param = (name: string) => {
    const p = eulerState.params.find((x) => x.name === name);
    if (!p) throw new Error(`no parameter ${name}`);
    return p;
  };

  it('is registered after the converter', () => {
    const ids: readonly string[] = registry.ids;
    expect(ids.indexOf('euler')).toBe(ids.indexOf('convert') + 1);
  });

  it('writes nothing for the defaults', () => {
    for (const p of eulerState.params) expect(p.write(eulerState.defaults)).toBeUndefined();
  });

  it('reads back what it writes: order, frame and the three angles', () => {
    const wholeHundredths = fc.integer({ min: -17_999, max: 18_000 }).map((k) => k / 100);
    fc.assert(
      fc.property(
        orders,
        frames,
        wholeHundredths,
        wholeHundredths,
        wholeHundredths,
        (order, frame, d0, d1, d2) => {
          const rad = (d: number) => (d * Math.PI) / 180;
          const s = slice(order, frame, [rad(d0), rad(d1), rad(d2)]);
          const search = eulerState.params
            .map((p) => [p.name, p.write(s)] as const)
            .filter(([, v]) => v !== undefined)
            .map(([n, v]) => `${n}=${encodeURIComponent(v ?? '')}`)
            .join('&');
          const { values, issues } = parseUrl(`ch=euler&${search}`, DEFAULT_TOGGLES);
          expect(issues).toEqual([]);
          const read = eulerState.of({ slices: values.slices ?? {} });
          expect(read.order).toBe(order);
          expect(read.frame).toBe(frame);
          for (const [k, d] of [
            ['a0', d0],
            ['a1', d1],
            ['a2', d2],
          ] as const)
            expect(wrapAngle(read[k] - rad(d))).toBeCloseTo(0, 10);
        },
      ),
    );
  });

  it('refuses a bad value with the page-language message, and keeps the rest of the link', () => {
    const { values, issues } = parseUrl(
      'ch=euler&eorder=ZZX&eframe=sideways&ea=abc&eb=45&ec=twelve',
      DEFAULT_TOGGLES,
    );
    expect(issues.map((i) => [i.param, i.reason])).toEqual([
      ['eorder', 'url.notOneOf'],
      ['eframe', 'url.notOneOf'],
      ['ea', 'url.notDegrees'],
      ['ec', 'url.notDegrees'],
    ]);
    const read = eulerState.of({ slices: values.slices ?? {} });
    // What was refused keeps its default; the good angle is taken.
    expect(read).toEqual({ ...eulerState.defaults, a1: (45 * Math.PI) / 180 });
    expect(values.chapter).toBe('euler');
    // The message names the choices, in both languages.
    const [first] = issues;
    expect(translate('en', first?.reason ?? 'url.notOneOf', first?.vars)).toContain('ZYX');
    expect(translate('ru', first?.reason ?? 'url.notOneOf', first?.vars)).toContain('ZYX');
  });

  it('reads an order in lower case, and clamps a state that is out of range', () => {
    expect(param('eorder').read('zxz')).toEqual({ ok: true, value: { order: 'ZXZ' } });
    const clamp = eulerState.clamp;
    if (!clamp) throw new Error('the slice clamps');
    expect(
      clamp({
        order: 'QQQ' as EulerOrder,
        frame: 'odd' as EulerFrame,
        a0: Number.NaN,
        a1: 7,
        a2: Number.POSITIVE_INFINITY,
        sweep: 3,
      }),
    ).toEqual({ ...eulerState.defaults, a1: wrapAngle(7) });
  });

  it('gives the same orientation as toEuler reads back in the current order', () => {
    const model = eulerModel(eulerState.defaults);
    expect(model.reading).toEqual(toEuler(model.rotation, 'ZYX', 'intrinsic'));
    expect(model.reading.angles.map((a) => Math.round((a * 180) / Math.PI))).toEqual([30, 40, 20]);
  });
});
