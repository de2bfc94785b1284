/** The 3-sphere chapter's own choices: how many fibres the field shows, and left or right ones. */
import type { FibreSide } from '../../quaternion';
import { mapReading, readDigit, readFlag } from '../../state/params';
import { defineSlice } from '../../state/slices';

/** The most fibres the field holds (the count control is one digit). */
export const MAX_FIELD = 9;

/** Fibres in the field when the chapter opens. */
export const DEFAULT_FIELD = 6;

export const sphereState = defineSlice('sphere', {
  defaults: { field: DEFAULT_FIELD, right: false },
  clamp: (s) => ({ ...s, field: Math.min(MAX_FIELD, Math.max(0, Math.round(s.field))) }),
  params: [
    {
      name: 'fib',
      read: (raw) => mapReading(readDigit(raw, MAX_FIELD), (field) => ({ field })),
      write: (s) => (s.field === DEFAULT_FIELD ? undefined : String(s.field)),
    },
    {
      name: 'rfib',
      read: (raw) => mapReading(readFlag(raw), (right) => ({ right })),
      write: (s) => (s.right ? '1' : undefined),
    },
  ],
});

export function setFieldCount(field: number): void {
  sphereState.patch({ field });
}

export function setRightFibres(right: boolean): void {
  sphereState.patch({ right });
}

/** The field's count and side, as the scene and readouts read them. */
export function useField(): { readonly count: number; readonly side: FibreSide } {
  const count = sphereState.use((s) => s.field);
  const right = sphereState.use((s) => s.right);
  return { count, side: right ? 'right' : 'left' };
}

/** The field's count and side in a state (the store's, with the playhead's angles). */
export function fieldOf(state: Parameters<typeof sphereState.of>[0]): {
  readonly count: number;
  readonly side: FibreSide;
} {
  const s = sphereState.of(state);
  return { count: s.field, side: s.right ? 'right' : 'left' };
}
