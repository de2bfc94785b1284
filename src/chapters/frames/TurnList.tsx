import { formatDegrees } from '../../components/format';
import { useT } from '../../components/useT';
import type { FrameStep } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { type FrameTarget, targetFrame, targetOf, turnState } from './model';
import { useFrameStep } from './state';

const GOALS = ['frames.goal1', 'frames.goal2', 'frames.goal3'] as const;

/** The turns towards the chosen frame, in the current state. */
export function TurnList() {
  const step = useFrameStep();
  const frame = useLiveState((s) => s.frame);
  const special = targetFrame(useLiveState(selectDerived), frame);
  return <TurnListView turns={special.steps} made={step} target={targetOf(frame)} />;
}

interface TurnListViewProps {
  readonly turns: readonly FrameStep[];
  readonly made: number;
  readonly target: FrameTarget;
}

/** The three turns: axis, angle, what each achieves, and which are made. */
export function TurnListView({ turns, made, target }: TurnListViewProps) {
  const t = useT();
  const [a, b] = target === 'q' ? ['q', 'p'] : ['p', 'q'];
  return (
    <ol className="frames-turns">
      {turns.map((turn, i) => {
        const state = turnState(i, made);
        return (
          <li
            key={turn.about}
            data-state={state}
            aria-current={i === made - 1 ? 'step' : undefined}
            data-testid={`frames-turn-${i + 1}`}
          >
            <strong>
              {t('frames.turn', { k: i + 1, axis: turn.about, angle: formatDegrees(turn.angle) })}
            </strong>
            {state !== 'later' && (
              <span className="frames-turn-mark">
                {state === 'made' ? ` ✓ ${t('frames.made')}` : ` → ${t('frames.next')}`}
              </span>
            )}
            <br />
            {t(GOALS[i] ?? 'frames.goal1', { a, b })}
          </li>
        );
      })}
    </ol>
  );
}
