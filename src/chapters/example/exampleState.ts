/** Which angle the worked example uses: the article's φ = 70°, or the meant φ = 35°. */
import { create } from 'zustand';
import { WORKED_EXAMPLE, type WorkedExample, workedExample } from '../../quaternion';

export type ExampleAngle = 'article' | 'meant';

export const useExampleAngle = create<{ readonly angle: ExampleAngle }>()(() => ({
  angle: 'article',
}));

export function setExampleAngle(angle: ExampleAngle): void {
  useExampleAngle.setState({ angle });
}

const ARTICLE = workedExample(WORKED_EXAMPLE.phi);
const MEANT = workedExample(WORKED_EXAMPLE.meantPhi);

/** The example's numbers for the chosen angle (both computed once, by the core). */
export function useWorkedExample(): WorkedExample {
  const angle = useExampleAngle((s) => s.angle);
  return angle === 'article' ? ARTICLE : MEANT;
}
