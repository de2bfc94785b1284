/** The unit-quaternion chapter's own choice: whether −q is shown beside q. */
import { mapReading, readFlag } from '../../state/params';
import { defineSlice } from '../../state/slices';

export const unitState = defineSlice('unit', {
  defaults: { negate: false },
  params: [
    {
      name: 'neg',
      read: (raw) => mapReading(readFlag(raw), (negate) => ({ negate })),
      write: (s) => (s.negate ? '1' : undefined),
    },
  ],
});

export function setNegate(negate: boolean): void {
  unitState.patch({ negate });
}

/** Is −q shown? */
export function useNegate(): boolean {
  return unitState.use((s) => s.negate);
}
