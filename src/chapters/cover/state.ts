/**
 * The double-cover chapter's own choices: which picture is shown (the die, the ball of
 * rotations, the belt), whether the object turns 720° or only 360°, and how far the 720° loop
 * is shrunk in the ball.
 */
import { mapReading, readChoice, readFlag, readRange } from '../../state/params';
import { defineSlice } from '../../state/slices';

export const COVER_VIEWS = ['die', 'ball', 'belt'] as const;
export type CoverViewId = (typeof COVER_VIEWS)[number];

export interface CoverSlice {
  readonly view: CoverViewId;
  /** The object turns only 360° (the quaternion goes half round, 1 → −1) instead of 720°. */
  readonly half: boolean;
  /** How far the loop in the ball is shrunk, 0 (the object's own loop) to 1 (a point). */
  readonly shrink: number;
}

const clamp01 = (x: number) => (Number.isFinite(x) ? Math.min(1, Math.max(0, x)) : 0);

export const coverState = defineSlice<CoverSlice>('cover', {
  defaults: { view: 'die', half: false, shrink: 0 },
  clamp: (s) => ({
    view: (COVER_VIEWS as readonly string[]).includes(s.view) ? s.view : 'die',
    half: s.half === true,
    shrink: clamp01(s.shrink),
  }),
  params: [
    {
      name: 'cview',
      read: (raw) => mapReading(readChoice(COVER_VIEWS, raw), (view) => ({ view })),
      write: (s) => (s.view === 'die' ? undefined : s.view),
    },
    {
      name: 'c360',
      read: (raw) => mapReading(readFlag(raw), (half) => ({ half })),
      write: (s) => (s.half ? '1' : undefined),
    },
    {
      name: 'shrink',
      read: (raw) => mapReading(readRange(raw, 0, 1), (shrink) => ({ shrink })),
      write: (s) => (s.shrink === 0 ? undefined : String(Math.round(s.shrink * 1000) / 1000)),
    },
  ],
});

export function useCover<T>(select: (s: CoverSlice) => T): T {
  return coverState.use(select);
}

export function setCoverView(view: CoverViewId): void {
  coverState.patch({ view });
}

export function setHalfTurn(half: boolean): void {
  coverState.patch({ half });
}

/** Sets the shrink (clamped to [0, 1]); a value that is not a number changes nothing. */
export function setShrink(shrink: number): void {
  if (Number.isFinite(shrink)) coverState.patch({ shrink });
}
