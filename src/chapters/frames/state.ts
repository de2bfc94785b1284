/** The special-frames chapter's own choice: how many of the three turns are made (0 to 3). */
import { mapReading, readDigit } from '../../state/params';
import { defineSlice } from '../../state/slices';

const MAX_STEP = 3;

export const framesState = defineSlice('frames', {
  defaults: { step: 0 },
  clamp: (s) => ({ step: Math.min(MAX_STEP, Math.max(0, s.step)) }),
  params: [
    {
      name: 'step',
      read: (raw) => mapReading(readDigit(raw, MAX_STEP), (step) => ({ step })),
      write: (s) => (s.step === 0 ? undefined : String(s.step)),
    },
  ],
});

/** Sets the step (an integer, clamped to 0–3); anything else changes nothing. */
export function setFrameStep(step: number): void {
  if (Number.isInteger(step)) framesState.patch({ step });
}

/** The step shown now. */
export function useFrameStep(): number {
  return framesState.use((s) => s.step);
}
