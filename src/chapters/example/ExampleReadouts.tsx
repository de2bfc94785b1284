import { formatDegrees } from '../../components/format';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { formatFull, formatPure } from './formulas';
import { useExampleAngle, useWorkedExample } from './state';

/** The answer in short, and the note on the half angle and the direction of the turn. */
export function ExampleReadouts() {
  const t = useT();
  const e = useWorkedExample();
  const article = useExampleAngle() === 'article';
  const rows = [
    { id: 'q', name: 'q', text: formatFull(e.q), color: PALETTE.q },
    { id: 'answer', name: 'q⁻¹(pq)', text: formatPure(e.result), color: PALETTE.product },
    { id: 'forward', name: 'q p q⁻¹', text: formatPure(e.conjugated), color: PALETTE.product },
  ];
  return (
    <>
      <dl className="readouts">
        {rows.map((r) => (
          <div key={r.id} className="readout">
            <dt style={{ color: r.color }}>{r.name}</dt>
            <dd className="mono">{r.text}</dd>
          </div>
        ))}
      </dl>
      <p className="hint" data-testid="example-angles">
        {t('readout.angles', { phi: formatDegrees(e.phi), twoPhi: formatDegrees(2 * e.phi) })}
      </p>
      <div className="example-note" role="note">
        <p>
          {t(article ? 'example.note.halfArticle' : 'example.note.halfMeant', {
            phi: formatDegrees(e.phi, 0),
            twoPhi: formatDegrees(2 * e.phi, 0),
          })}
        </p>
        <p>
          {t('example.note.direction', {
            back: formatDegrees(e.resultTurn, 0),
            forward: formatDegrees(e.conjugatedTurn, 0),
          })}
        </p>
      </div>
    </>
  );
}
