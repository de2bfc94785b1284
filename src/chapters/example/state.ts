/** The worked example's own choice: the article's printed φ = 70°, or the meant φ = 35°. */
import { WORKED_EXAMPLE, type WorkedExample, workedExample } from '../../quaternion';
import { isOneOf, mapReading, readChoice } from '../../state/params';
import { defineSlice } from '../../state/slices';

export const EXAMPLE_ANGLES = ['article', 'meant'] as const;
export type ExampleAngle = (typeof EXAMPLE_ANGLES)[number];

export const exampleState = defineSlice('example', {
  defaults: { angle: 'article' as ExampleAngle },
  params: [
    {
      name: 'ex',
      read: (raw) => mapReading(readChoice(EXAMPLE_ANGLES, raw), (angle) => ({ angle })),
      write: (s) => (s.angle === 'article' ? undefined : s.angle),
    },
  ],
});

export function setExampleAngle(angle: ExampleAngle): void {
  if (isOneOf(EXAMPLE_ANGLES, angle)) exampleState.patch({ angle });
}

/** The chosen angle. */
export function useExampleAngle(): ExampleAngle {
  return exampleState.use((s) => s.angle);
}

const ARTICLE = workedExample(WORKED_EXAMPLE.phi);
const MEANT = workedExample(WORKED_EXAMPLE.meantPhi);

/** The example's numbers for the chosen angle (both computed once, by the core). */
export function useWorkedExample(): WorkedExample {
  return useExampleAngle() === 'article' ? ARTICLE : MEANT;
}
