import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { algebraFraming } from '../../src/chapters/algebra/framing';
import { framesFraming } from '../../src/chapters/frames/framing';
import { leftFraming } from '../../src/chapters/left/framing';
import { planesFraming } from '../../src/chapters/planes/framing';
import { reciprocityFraming } from '../../src/chapters/reciprocity/framing';
import { rightFraming } from '../../src/chapters/right/framing';
import { rotationFraming } from '../../src/chapters/rotation/framing';
import { unitFraming } from '../../src/chapters/unit/framing';
import { derive, framingDirection, length, vectorPart } from '../../src/quaternion';
import { DEFAULT_LOOK } from '../../src/scene/framing';
import { PRESETS } from '../../src/state/presets';
import { type AppState, type FrameId, useStore } from '../../src/state/store';
import { angle, nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';
import { meetsThresholds, reportView } from '../framingCheck';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const FRAMINGS = {
  algebra: algebraFraming,
  frames: framesFraming,
  left: leftFraming,
  planes: planesFraming,
  reciprocity: reciprocityFraming,
  right: rightFraming,
  rotation: rotationFraming,
  unit: unitFraming,
} as const;
type Framed = keyof typeof FRAMINGS;
const FRAMED = Object.keys(FRAMINGS) as Framed[];
const FRAMES: readonly FrameId[] = ['world', 'q', 'p'];

function stateOf(patch: Partial<AppState>, slices: Record<string, object> = {}): AppState {
  return { ...useStore.getState(), ...patch, slices };
}

/** What a chapter's view shows from its framed camera (or from `from`). */
function viewOf(chapter: Framed, s: AppState, from?: 'default look') {
  const spec = FRAMINGS[chapter].spec(derive(s), s);
  return reportView(spec, from ? DEFAULT_LOOK : framingDirection(spec));
}

describe('the views framed by the geometry', () => {
  it('before, the default look hid qp behind q in the q-frame of left multiplication', () => {
    const r = viewOf('left', stateOf({ frame: 'q' }), 'default look');
    expect(r.pairShare).toBeLessThan(0.2);
  });

  it('now part q and qp in every q-frame view at the defaults', () => {
    const views: [Framed, AppState][] = [
      ['left', stateOf({ frame: 'q' })],
      ['right', stateOf({ frame: 'q' })],
      ['planes', stateOf({ frame: 'q' })],
      ['frames', stateOf({ frame: 'q' }, { frames: { step: 3 } })],
      [
        'algebra',
        stateOf({}, { algebra: { view: 'basis', row: 'i', column: 'j', turn: 1, scale: 1.5 } }),
      ],
    ];
    for (const [chapter, s] of views)
      expect(meetsThresholds(viewOf(chapter, s)), chapter).toBe(true);
  });

  it('meet every threshold in every chapter and frame, for random q and p', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...FRAMED),
        fc.constantFrom(...FRAMES),
        fc.constantFrom('product', 'basis'),
        nonZeroVec3,
        nonZeroVec3,
        angle,
        angle,
        (chapter, frame, view, n, m, phi, theta) => {
          const algebra = { view, row: 'i', column: 'j', turn: 1, scale: 1.5 };
          const s = stateOf({ frame, n, m, phi, theta }, { algebra });
          const r = viewOf(chapter, s);
          expect(meetsThresholds(r, 0.999), `${chapter} ${JSON.stringify(r)}`).toBe(true);
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('meet every threshold at every preset, q = ±1 and p = ±1 included', () => {
    for (const preset of PRESETS)
      for (const chapter of FRAMED)
        for (const frame of FRAMES) {
          const s = stateOf({ ...preset.choices, frame });
          const r = viewOf(chapter, s);
          expect(meetsThresholds(r, 0.999), `${preset.id} ${chapter} ${frame}`).toBe(true);
        }
  });

  it('give a finite camera when every arrow but the axes has shrunk to a point', () => {
    const s = stateOf({ phi: 0, theta: Math.PI });
    const d = derive(s);
    expect(length(vectorPart(d.qp))).toBeLessThan(1e-12);
    for (const chapter of FRAMED) {
      const c = framingDirection(FRAMINGS[chapter].spec(d, s));
      expect([c.x, c.y, c.z].every(Number.isFinite), chapter).toBe(true);
    }
  });
});

describe('the framed view keeps above the figure', () => {
  // The (x, y) plane seen from below 15° closes to a line: Algebra's product at its defaults was
  // framed from 3° up, with x and y drawn on one line.
  const elevation = (d: { z: number }) =>
    (Math.asin(Math.min(1, Math.max(-1, d.z))) * 180) / Math.PI;

  it('looks from at least 15° up in every chapter and frame, at the defaults', () => {
    for (const chapter of FRAMED)
      for (const frame of FRAMES) {
        const s = stateOf({ frame });
        const direction = framingDirection(FRAMINGS[chapter].spec(derive(s), s));
        expect(elevation(direction), `${chapter} in the ${frame} frame`).toBeGreaterThanOrEqual(
          15 - 1e-9,
        );
      }
  });

  it('and for random q and p', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...FRAMED),
        nonZeroVec3,
        angle,
        nonZeroVec3,
        angle,
        (chapter, n, phi, m, theta) => {
          const s = stateOf({ n, phi, m, theta });
          const direction = framingDirection(FRAMINGS[chapter].spec(derive(s), s));
          expect(elevation(direction)).toBeGreaterThanOrEqual(15 - 1e-9);
        },
      ),
      PROPERTY_RUNS,
    );
  });
});
