/**
 * The algebra chapter's own choices: which 3D picture, the picked cell of the table, how far the
 * basis has turned, and the length of the quaternion whose inverse is shown. They live in the
 * store's slice of this chapter, so a link, a preset, a reset and a lecture step carry them.
 */
import { BASIS_UNITS, type BasisUnit } from '../../quaternion';
import {
  bad,
  formatNumber,
  isOneOf,
  mapReading,
  ok,
  readChoice,
  readRange,
} from '../../state/params';
import { defineSlice } from '../../state/slices';

/** Which 3D picture is shown. */
export const ALGEBRA_VIEWS = ['product', 'basis'] as const;
export type AlgebraView = (typeof ALGEBRA_VIEWS)[number];
/** The range and step of the inverse block's length s. */
export const INVERSE_SCALE = { min: 0.25, max: 2, step: 0.05 } as const;

export interface AlgebraChoices {
  readonly view: AlgebraView;
  /** The picked cell of the unit table: row times column. */
  readonly row: BasisUnit;
  readonly column: BasisUnit;
  /** How far the basis has turned: 0 shows i, j, k; 1 the article's i′, j′, k′. */
  readonly turn: number;
  /** a = s·q in the inverse block, so that |a| ≠ 1 can be seen. */
  readonly scale: number;
}
export type AlgebraState = AlgebraChoices;

const DEFAULTS: AlgebraChoices = { view: 'product', row: 'i', column: 'j', turn: 1, scale: 1.5 };

export const algebraState = defineSlice('algebra', {
  defaults: DEFAULTS,
  clamp: (a) => ({
    ...a,
    turn: Math.min(1, Math.max(0, a.turn)),
    scale: Math.min(INVERSE_SCALE.max, Math.max(INVERSE_SCALE.min, a.scale)),
  }),
  params: [
    {
      name: 'view',
      read: (raw) => mapReading(readChoice(ALGEBRA_VIEWS, raw), (view) => ({ view })),
      write: (a) => (a.view === DEFAULTS.view ? undefined : a.view),
    },
    {
      name: 'cell',
      read: (raw) => {
        const [row, column] = [raw[0] ?? '', raw[1] ?? ''];
        if (raw.length !== 2 || !isOneOf(BASIS_UNITS, row) || !isOneOf(BASIS_UNITS, column))
          return bad('url.notCell');
        return ok({ row, column });
      },
      write: (a) =>
        a.row === DEFAULTS.row && a.column === DEFAULTS.column ? undefined : `${a.row}${a.column}`,
    },
    {
      name: 'turn',
      read: (raw) => mapReading(readRange(raw, 0, 100), (percent) => ({ turn: percent / 100 })),
      write: (a) => (a.turn === DEFAULTS.turn ? undefined : formatNumber(a.turn * 100, 4)),
    },
    {
      name: 'inv',
      read: (raw) =>
        mapReading(readRange(raw, INVERSE_SCALE.min, INVERSE_SCALE.max), (scale) => ({ scale })),
      write: (a) => (a.scale === DEFAULTS.scale ? undefined : formatNumber(a.scale, 4)),
    },
  ],
});

/** Reads one value of the chapter's choices. */
export function useAlgebra<T>(select: (a: AlgebraChoices) => T): T {
  return algebraState.use(select);
}

/**
 * Changes some of the chapter's choices. Values out of range are clamped; a non-finite number or
 * an unknown unit changes nothing.
 */
export function setAlgebra(patch: Partial<AlgebraChoices>): void {
  const next: { -readonly [K in keyof AlgebraChoices]?: AlgebraChoices[K] } = {};
  if (patch.view !== undefined && isOneOf(ALGEBRA_VIEWS, patch.view)) next.view = patch.view;
  if (patch.row !== undefined && BASIS_UNITS.includes(patch.row)) next.row = patch.row;
  if (patch.column !== undefined && BASIS_UNITS.includes(patch.column)) next.column = patch.column;
  if (patch.turn !== undefined && Number.isFinite(patch.turn)) next.turn = patch.turn;
  if (patch.scale !== undefined && Number.isFinite(patch.scale)) next.scale = patch.scale;
  algebraState.patch(next);
}
