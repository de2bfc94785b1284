import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  candidateCorner,
  DIRECTIONS,
  type Disc,
  type LabelRequest,
  layoutLabels,
  MARGIN,
  type Placement,
} from '../../src/scene/labelLayout';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

const BOUNDS = { width: 800, height: 600 };

const label = (x: number, y: number, more: Partial<LabelRequest> = {}): LabelRequest => ({
  anchor: { x, y },
  width: 40,
  height: 18,
  priority: 1,
  ...more,
});

interface Box {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

const boxOf = (p: Placement, l: LabelRequest): Box => ({ x: p.x, y: p.y, w: l.width, h: l.height });

/** Strict intersection of two boxes, independent of the layout's own margin. */
const intersects = (a: Box, b: Box) =>
  a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

const coversDisc = (a: Box, d: Disc) => {
  const nx = Math.max(a.x, Math.min(d.x, a.x + a.w));
  const ny = Math.max(a.y, Math.min(d.y, a.y + a.h));
  return Math.hypot(d.x - nx, d.y - ny) < d.r;
};

const contains = (a: Box, p: { x: number; y: number }) =>
  p.x > a.x && p.x < a.x + a.w && p.y > a.y && p.y < a.y + a.h;

describe('layoutLabels', () => {
  it('puts a lone label beside its anchor, in the preferred direction, without a leader', () => {
    const [p] = layoutLabels([label(400, 300, { prefer: { x: 1, y: 0 } })], [], BOUNDS);
    expect(p).toMatchObject({ candidate: 0, leader: false, free: true });
    // Right of the anchor, centred on it vertically.
    expect(p?.x).toBeGreaterThan(400);
    expect((p?.y ?? 0) + 9).toBeCloseTo(300, 6);
  });

  it('moves a label off an obstacle that lies where it would go', () => {
    const handle: Disc = { x: 430, y: 300, r: 10 };
    const l = label(400, 300, { prefer: { x: 1, y: 0 } });
    const [p] = layoutLabels([l], [handle], BOUNDS);
    expect(p?.free).toBe(true);
    expect(coversDisc(boxOf(p as Placement, l), handle)).toBe(false);
  });

  it('gives two labels on one anchor two places that do not meet', () => {
    const a = label(400, 300, { priority: 2 });
    const b = label(400, 300, { priority: 1 });
    const [pa, pb] = layoutLabels([a, b], [], BOUNDS);
    expect(pa?.free && pb?.free).toBe(true);
    expect(intersects(boxOf(pa as Placement, a), boxOf(pb as Placement, b))).toBe(false);
  });

  it('gives the higher priority the first choice, whatever the order of the list', () => {
    const low = label(400, 300, { priority: 0, prefer: { x: 1, y: 0 } });
    const high = label(400, 300, { priority: 5, prefer: { x: 1, y: 0 } });
    const [pLow, pHigh] = layoutLabels([low, high], [], BOUNDS);
    expect(pHigh?.candidate).toBe(0);
    expect(pLow?.candidate).not.toBe(0);
  });

  it('keeps a label inside the view near an edge', () => {
    const l = label(795, 5, { prefer: { x: 1, y: -1 } });
    const [p] = layoutLabels([l], [], BOUNDS);
    expect(p?.free).toBe(true);
    expect(p?.x).toBeGreaterThanOrEqual(0);
    expect((p?.x ?? 0) + l.width).toBeLessThanOrEqual(BOUNDS.width);
    expect(p?.y).toBeGreaterThanOrEqual(0);
  });

  it('keeps the previous place while it is free, though another is preferred now', () => {
    const before = label(400, 300, { prefer: { x: 1, y: 0 }, previous: 3 });
    const [p] = layoutLabels([before], [], BOUNDS);
    expect(p?.candidate).toBe(3);
  });

  it('leaves the previous place when something now covers it', () => {
    const at3 = candidateCorner({ x: 400, y: 300 }, 40, 18, 3);
    const blocker: Disc = { x: at3.x + 20, y: at3.y + 9, r: 6 };
    const [p] = layoutLabels([label(400, 300, { previous: 3 })], [blocker], BOUNDS);
    expect(p?.candidate).not.toBe(3);
    expect(p?.free).toBe(true);
  });

  it('comes back from an outer ring as soon as the first ring has room', () => {
    const [p] = layoutLabels([label(400, 300, { previous: DIRECTIONS * 2 })], [], BOUNDS);
    expect(p?.leader).toBe(false);
  });

  it('says when nothing was free, and then still places every label', () => {
    const tiny = { width: 30, height: 20 };
    const many = [label(15, 10), label(15, 10), label(15, 10)];
    const placed = layoutLabels(many, [], tiny);
    expect(placed).toHaveLength(3);
    expect(placed.some((p) => !p.free)).toBe(true);
    for (const p of placed) expect(Number.isFinite(p.x) && Number.isFinite(p.y)).toBe(true);
  });

  it('places a box not measured yet without letting it block the others', () => {
    const unmeasured = label(400, 300, {
      width: 0,
      height: 0,
      priority: 9,
      prefer: { x: 1, y: 0 },
    });
    const other = label(400, 300, { prefer: { x: 1, y: 0 } });
    const [, p] = layoutLabels([unmeasured, other], [], BOUNDS);
    expect(p?.candidate).toBe(0);
  });
});

const point = (w: number, h: number) =>
  fc.record({
    x: fc.double({ noNaN: true, min: 0, max: w }),
    y: fc.double({ noNaN: true, min: 0, max: h }),
  });

const request = fc.record({
  anchor: point(BOUNDS.width, BOUNDS.height),
  width: fc.double({ noNaN: true, min: 8, max: 90 }),
  height: fc.double({ noNaN: true, min: 12, max: 22 }),
  priority: fc.integer({ min: 0, max: 3 }),
  prefer: point(2, 2).map(({ x, y }) => ({ x: x - 1, y: y - 1 })),
});

const disc = fc.record({
  x: fc.double({ noNaN: true, min: 0, max: BOUNDS.width }),
  y: fc.double({ noNaN: true, min: 0, max: BOUNDS.height }),
  r: fc.double({ noNaN: true, min: 2, max: 14 }),
});

/** A figure's labels crowded into its middle, many on one point (parallel vectors). */
const crowded = fc.array(
  fc.record({
    anchor: fc.constantFrom({ x: 400, y: 300 }, { x: 410, y: 296 }, { x: 380, y: 320 }),
    width: fc.double({ noNaN: true, min: 8, max: 70 }),
    height: fc.constant(18),
    priority: fc.integer({ min: 0, max: 3 }),
  }),
  { maxLength: 8 },
);

describe('layoutLabels, for any figure', () => {
  it(
    'is deterministic',
    () => {
      fc.assert(
        fc.property(
          fc.array(request, { maxLength: 12 }),
          fc.array(disc, { maxLength: 8 }),
          (ls, ds) => {
            expect(layoutLabels(ls, ds, BOUNDS)).toEqual(layoutLabels(ls, ds, BOUNDS));
          },
        ),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'puts no two free labels over each other, over an obstacle or over its own anchor',
    () => {
      fc.assert(
        fc.property(
          fc.array(request, { maxLength: 12 }),
          fc.array(disc, { maxLength: 8 }),
          (ls, ds) => {
            const placed = layoutLabels(ls, ds, BOUNDS);
            const boxes = placed.map((p, i) => boxOf(p, ls[i] as LabelRequest));
            placed.forEach((p, i) => {
              if (!p.free) return;
              const b = boxes[i] as Box;
              expect(contains(b, (ls[i] as LabelRequest).anchor)).toBe(false);
              for (const d of ds) expect(coversDisc(b, d)).toBe(false);
              boxes.forEach((other, j) => {
                if (j !== i && placed[j]?.free) expect(intersects(b, other)).toBe(false);
              });
            });
          },
        ),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'finds room for up to eight labels crowded on nearly one point, clear of each other',
    () => {
      fc.assert(
        fc.property(crowded, (ls) => {
          const placed = layoutLabels(ls, [], BOUNDS);
          expect(placed.every((p) => p.free)).toBe(true);
          for (let i = 0; i < ls.length; i++)
            for (let j = i + 1; j < ls.length; j++) {
              const a = boxOf(placed[i] as Placement, ls[i] as LabelRequest);
              const b = boxOf(placed[j] as Placement, ls[j] as LabelRequest);
              expect(intersects(a, b)).toBe(false);
            }
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'is stable: fed its own choices back, it keeps every one of them',
    () => {
      fc.assert(
        fc.property(
          fc.array(request, { maxLength: 12 }),
          fc.array(disc, { maxLength: 8 }),
          (ls, ds) => {
            const first = layoutLabels(ls, ds, BOUNDS);
            const again = layoutLabels(
              ls.map((l, i) => ({ ...l, previous: first[i]?.candidate ?? -1 })),
              ds,
              BOUNDS,
            );
            expect(again.map((p) => p.candidate)).toEqual(first.map((p) => p.candidate));
          },
        ),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'is stable: when the preferred direction turns a little, free labels stay where they were',
    () => {
      const turned = fc.double({ noNaN: true, min: -0.2, max: 0.2 });
      fc.assert(
        fc.property(fc.array(request, { maxLength: 6 }), turned, (ls, by) => {
          const wide = { width: 100_000, height: 100_000 };
          const moved = (l: LabelRequest) => ({
            ...l,
            anchor: { x: l.anchor.x + 50_000, y: l.anchor.y + 50_000 },
          });
          const first = layoutLabels(ls.map(moved), [], wide);
          const next = layoutLabels(
            ls.map((l, i) => {
              const x = l.prefer?.x ?? 0;
              const y = l.prefer?.y ?? 0;
              const prefer = {
                x: x * Math.cos(by) - y * Math.sin(by),
                y: x * Math.sin(by) + y * Math.cos(by),
              };
              return { ...moved(l), prefer, previous: first[i]?.candidate ?? -1 };
            }),
            [],
            wide,
          );
          next.forEach((p, i) => {
            if (first[i]?.free) expect(p.candidate).toBe(first[i]?.candidate);
          });
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('keeps labels at least the margin apart', () => {
    const a = label(400, 300, { priority: 2 });
    const b = label(400, 300, { priority: 1 });
    const [pa, pb] = layoutLabels([a, b], [], BOUNDS);
    const grow = (x: Box): Box => ({
      x: x.x - MARGIN / 2,
      y: x.y - MARGIN / 2,
      w: x.w + MARGIN,
      h: x.h + MARGIN,
    });
    expect(intersects(grow(boxOf(pa as Placement, a)), grow(boxOf(pb as Placement, b)))).toBe(
      false,
    );
  });
});
