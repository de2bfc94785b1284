import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { ZeroPartNote } from '../../components/ZeroPartNote';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { texPForm, texProductForm, texQForm, texTurnsSoFar } from './formulas';
import { framesNotes, qFrameForms, targetFrame, turnsOf } from './model';

const AXIS_OF = { q: 'n', p: 'm' } as const;

/**
 * The turns made so far, the simple forms (6.16)–(6.18) in the q-frame with live numbers, and
 * what the frame does in the degenerate cases.
 */
export function FramesReadouts() {
  const t = useT();
  const s = useLiveState();
  const d = selectDerived(s);
  const notes = framesNotes(d, s.frame);
  const { q, form } = qFrameForms(d, s.phi);
  const names = { a: notes.first, b: notes.second };
  return (
    <div className="frames-readouts">
      <p className="hint">{t('frames.turnsSoFar')}</p>
      <Formula tex={texTurnsSoFar(targetFrame(d, s.frame), turnsOf(s).frameStep)} display />
      <h3 className="frames-heading">{t('frames.formHeading')}</h3>
      <Formula tex={texQForm(s.phi, q)} display cite="6.16" />
      <Formula tex={texPForm(form)} display cite="6.17" />
      <Formula tex={texProductForm(s.phi, form)} display cite="6.18" />
      {form.theta03 === null && <ZeroPartNote name="p′" />}
      <p className="hint">{t('frames.formNote')}</p>
      <p className="hint">
        <Prose text={t('frames.builtFromAxes')} />
      </p>
      {notes.firstIsOne && (
        <p className="degenerate" role="note" data-testid="frames-first-one">
          <Prose text={t('frames.firstIsOne', { ...names, axis: AXIS_OF[notes.first] })} />
        </p>
      )}
      {notes.secondIsOne && (
        <p className="degenerate" role="note" data-testid="frames-second-one">
          <Prose text={t('frames.secondIsOne', { ...names, axis: AXIS_OF[notes.second] })} />
        </p>
      )}
      {notes.thirdFree && (
        <p className="degenerate" role="note" data-testid="frames-third-free">
          {t('frames.thirdFree', { ...names, axis: AXIS_OF[notes.second] })}
        </p>
      )}
    </div>
  );
}
