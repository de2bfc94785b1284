import type { ReactNode } from 'react';
import { Formula } from '../../components/Formula';
import { formatDegrees, formatNumber } from '../../components/format';
import { formatSci } from '../../components/scientificNotation';
import { texColor, texDegrees, texNumber } from '../../components/tex';
import { useT } from '../../components/useT';
import { length, type Quat, vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { DIGITS, formatFull, formatPure, texFull, texPure, texVec6 } from './formulas';
import { useExampleAngle, useWorkedExample } from './state';

const { q: G, p: B, product: R } = PALETTE;

function Step(props: { n: number; title: string; children: ReactNode }) {
  return (
    <li className="example-step">
      <h3>
        <span className="example-step-number">{props.n}</span> {props.title}
      </h3>
      {props.children}
    </li>
  );
}

/** A number on screen that tests can compare with the core exactly. */
function Value({ id, q, pure = false }: { id: string; q: Quat; pure?: boolean }) {
  return (
    <p
      className="mono example-value"
      data-testid={`example-${id}`}
      data-quat={`${q.w},${q.x},${q.y},${q.z}`}
    >
      {pure ? formatPure(q) : formatFull(q)}
    </p>
  );
}

/** The worked example of §7, one step at a time, each with its numbers to 6 decimals. */
export function ExampleSteps() {
  const t = useT();
  const e = useWorkedExample();
  const article = useExampleAngle() === 'article';
  const phi = texColor(G, texDegrees(e.phi, 0));
  return (
    <section
      className="example-figure"
      // biome-ignore lint/a11y/noNoninteractiveTabindex: it scrolls, and a keyboard must be able to scroll it (axe: scrollable-region-focusable).
      tabIndex={0}
      aria-label={t('chapter.example.alt')}
    >
      <p className="example-problem">{t('example.problem')}</p>
      <ol className="example-steps">
        <Step n={1} title={t('example.step.normalise')}>
          <Formula
            wrap
            display
            tex={`\\sqrt{1^2+2^2+3^2} = \\sqrt{14} = ${texNumber(e.pointLength, DIGITS)},\\quad \\vec p = ${texVec6(e.pointUnit, B)}`}
          />
          <Formula
            wrap
            display
            tex={`\\sqrt{(-1)^2+1^2+1^2} = \\sqrt{3} = ${texNumber(e.axisLength, DIGITS)},\\quad \\vec n = ${texVec6(e.n, G)}`}
          />
        </Step>
        <Step n={2} title={t('example.step.p')}>
          <Formula
            wrap
            display
            cite="5.1"
            tex={`p = \\cos 90^\\circ + \\vec p \\sin 90^\\circ = ${texPure(e.p, B)}`}
          />
          <Value id="p" q={e.p} pure />
        </Step>
        <Step n={3} title={t('example.step.q', { phi: formatDegrees(e.phi, 0) })}>
          <Formula
            wrap
            display
            cite="6.31"
            tex={`q = \\cos ${phi} + \\vec n \\sin ${phi} = ${texColor(G, texNumber(e.q.w, DIGITS))} + ${texVec6(e.n, G)}\\cdot ${texColor(G, texNumber(length(vectorPart(e.q)), DIGITS))}`}
          />
          <Formula wrap display tex={`q = ${texFull(e.q, G)}`} />
          <Value id="q" q={e.q} />
        </Step>
        <Step n={4} title={t('example.step.qInv')}>
          <Formula
            wrap
            display
            cite="5.5"
            tex={`q^{-1} = \\bar q / |q|^2 = \\bar q = ${texFull(e.qInv, G)}`}
          />
          <Value id="qInv" q={e.qInv} />
        </Step>
        <Step n={5} title={t('example.step.pq')}>
          <Formula wrap display cite="5.2" tex={`p\\,q = ${texFull(e.pq, R)}`} />
          <Value id="pq" q={e.pq} />
          {article && <p className="hint">{t('example.article.pq')}</p>}
        </Step>
        <Step n={6} title={t('example.step.result')}>
          <Formula wrap display tex={`q^{-1}(p\\,q) = ${texPure(e.result, R)}`} />
          <Value id="result" q={e.result} pure />
          <p className="hint">
            {t('example.scalarZero', {
              w: formatSci(e.result.w),
              length: formatNumber(length(vectorPart(e.result)), DIGITS),
            })}
          </p>
          {article && <p className="hint">{t('example.article.result')}</p>}
        </Step>
        <Step n={7} title={t('example.step.check')}>
          <p>
            {t('example.turn', {
              turn: formatDegrees(e.resultTurn),
              twoPhi: formatDegrees(2 * e.phi),
            })}
          </p>
          <Formula wrap display cite="6.24" tex={`q\\,p\\,q^{-1} = ${texPure(e.conjugated, R)}`} />
          <Value id="conjugated" q={e.conjugated} pure />
          <p>{t('example.turnConjugated', { turn: formatDegrees(e.conjugatedTurn) })}</p>
        </Step>
      </ol>
    </section>
  );
}
