/** The rotation chapter's own choice: 0 shows q p q⁻¹ at once, 1 and 2 the two steps p q⁻¹ and q(p q⁻¹). */
import { mapReading, readDigit } from '../../state/params';
import { defineSlice } from '../../state/slices';

const MAX_STEP = 2;

export const rotationState = defineSlice('rotation', {
  defaults: { step: 0 },
  clamp: (s) => ({ step: Math.min(MAX_STEP, Math.max(0, s.step)) }),
  params: [
    {
      name: 'cstep',
      read: (raw) => mapReading(readDigit(raw, MAX_STEP), (step) => ({ step })),
      write: (s) => (s.step === 0 ? undefined : String(s.step)),
    },
  ],
});

/** Sets the step (an integer, clamped to 0–2); anything else changes nothing. */
export function setConjStep(step: number): void {
  if (Number.isInteger(step)) rotationState.patch({ step });
}

/** The step shown now. */
export function useConjStep(): number {
  return rotationState.use((s) => s.step);
}
