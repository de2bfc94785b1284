/** Which angle the worked example uses: the article's φ = 70°, or the meant φ = 35°. */
import { WORKED_EXAMPLE, type WorkedExample, workedExample } from '../../quaternion';
import { useStore } from '../../state/store';

export type { ExampleAngle } from '../../state/store';
export { setExampleAngle } from '../../state/store';

/** The chosen angle (a choice in the main store, so the link carries it). */
export function useExampleAngle() {
  return useStore((s) => s.example);
}

const ARTICLE = workedExample(WORKED_EXAMPLE.phi);
const MEANT = workedExample(WORKED_EXAMPLE.meantPhi);

/** The example's numbers for the chosen angle (both computed once, by the core). */
export function useWorkedExample(): WorkedExample {
  return useExampleAngle() === 'article' ? ARTICLE : MEANT;
}
