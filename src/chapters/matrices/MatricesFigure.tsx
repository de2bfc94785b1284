import { type ReactNode, useId } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { texSci } from '../../components/scientificNotation';
import { texColor, texDegrees, texVec } from '../../components/tex';
import { usePhoneLayout } from '../../components/usePhoneLayout';
import { useT } from '../../components/useT';
import { vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import {
  texColumn,
  texComplexEntry,
  texComplexMatrix,
  texNamedComponents,
  texRealAction,
  texRealForm,
  texRealMatrix,
} from './formulas';
import { inOrder, matrixForms } from './model';

const { q: G, p: B, product: R } = PALETTE;

/** The entries of M(n, α) (the article's preamble), row by row, each as two terms "a b". */
const PREAMBLE_ENTRIES = [
  [
    String.raw`\cos\alpha + (1-\cos\alpha)x^2`,
    String.raw`(1-\cos\alpha)xy - (\sin\alpha)z`,
    String.raw`(1-\cos\alpha)xz + (\sin\alpha)y`,
  ],
  [
    String.raw`(1-\cos\alpha)yx + (\sin\alpha)z`,
    String.raw`\cos\alpha + (1-\cos\alpha)y^2`,
    String.raw`(1-\cos\alpha)yz - (\sin\alpha)x`,
  ],
  [
    String.raw`(1-\cos\alpha)zx - (\sin\alpha)y`,
    String.raw`(1-\cos\alpha)zy + (\sin\alpha)x`,
    String.raw`\cos\alpha + (1-\cos\alpha)z^2`,
  ],
] as const;

/**
 * M(n, α) as TeX: the article's matrix, entry by entry; or, narrow (on a phone, where that
 * matrix is wider than the screen even with each entry on two lines), the same matrix in
 * Rodrigues' form, cos α I + (1 − cos α) n nᵀ + sin α [n]×, which breaks after each term.
 */
function preambleTex(narrow: boolean): string {
  if (narrow) {
    return String.raw`M(\vec n, \alpha) = \cos\alpha\, I + {(1-\cos\alpha)\,\vec n\,\vec n^{\mathsf T}} + {\sin\alpha\,[\vec n]_\times},\quad \allowbreak [\vec n]_\times = \begin{pmatrix} 0 & -z & y \\ z & 0 & -x \\ -y & x & 0 \end{pmatrix}`;
  }
  const body = PREAMBLE_ENTRIES.map((row) => row.join(' & ')).join(' \\\\ ');
  return String.raw`M(\vec n, \alpha) = \begin{pmatrix}${body}\end{pmatrix}`;
}

const COMPLEX_FORM = String.raw`q = \begin{pmatrix} a & -\bar b \\ b & \bar a \end{pmatrix}
= \begin{pmatrix} q_0 + i q_2 & -q_1 + i q_3 \\ q_1 + i q_3 & q_0 - i q_2 \end{pmatrix},\quad \allowbreak a = q_0 + i q_2,\ \allowbreak b = q_1 + i q_3`;

const REAL_FORM = String.raw`q = \begin{pmatrix} q_0 & -q_1 & -q_2 & -q_3 \\ q_1 & q_0 & -q_3 & q_2 \\
q_2 & q_3 & q_0 & -q_1 \\ q_3 & -q_2 & q_1 & q_0 \end{pmatrix}`;

function Section({ title, children }: { title: string; children: ReactNode }) {
  const id = useId();
  return (
    <section className="matrices-section" aria-labelledby={id}>
      <h3 id={id}>{title}</h3>
      {children}
    </section>
  );
}

/** TeX names of the products and the sandwich: Hamilton's, or as JPL writes the same numbers. */
const NAMES = {
  hamilton: { qp: 'q\\,p', sandwich: 'q\\,p\\,q^{-1}' },
  jpl: { qp: 'p \\otimes q', sandwich: 'q^{-1} \\otimes p \\otimes q' },
} as const;

/**
 * The three matrix forms of the current q, live, and the products that agree with qp. The 4×4
 * matrices act on the components in the reader's order (rows and columns w-last for xyzw);
 * under JPL's product the same numbers are named as JPL writes them, and a note says that
 * JPL's q ⊗ p is [p][q].
 */
export function MatricesFigure() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const f = matrixForms(d, phi);
  const narrow = usePhoneLayout();
  const order = useStore((s) => s.order);
  const jpl = useStore((s) => s.product === 'jpl');
  const names = NAMES[jpl ? 'jpl' : 'hamilton'];
  const real = (m: Parameters<typeof inOrder>[0]) => inOrder(m, order);
  const check = (id: string, tex: string, value: number) => (
    <p className="matrices-check" data-testid={`matrices-diff-${id}`} data-value={value}>
      {t('matrices.largestDifference')} <Formula tex={`${tex} = ${texSci(value)}`} />
    </p>
  );
  return (
    <section
      className="matrices-figure"
      // biome-ignore lint/a11y/noNoninteractiveTabindex: it scrolls, and a keyboard must be able to scroll it (axe: scrollable-region-focusable).
      tabIndex={0}
      aria-label={t('chapter.matrices.alt')}
    >
      <Section title={t('matrices.section.rotation')}>
        <div className="matrices-preamble">
          <Formula display wrap cite={t('matrices.citePreamble')} tex={preambleTex(narrow)} />
        </div>
        <p>{t('matrices.withValues')}</p>
        <div className="matrices-pair">
          <Formula
            display
            wrap
            tex={`M\\big(${texColor(G, texVec(d.n))},\\ ${texColor(G, texDegrees(f.alpha))}\\big) = ${texRealMatrix(f.preamble, G)}`}
          />
          <Formula display wrap tex={`R(q) = ${texRealMatrix(f.fromQ, G)}`} />
        </div>
        {check('rotation', '\\max_{ij} |M_{ij} - R_{ij}|', f.rotationDifference)}
        <p>
          <Prose text={t(jpl ? 'matrices.applyIntroJpl' : 'matrices.applyIntro')} />
        </p>
        <Formula
          display
          wrap
          cite="6.24"
          tex={`M\\,${texColumn(vectorPart(d.p), B)} = ${texColumn(f.rotatedP, R)},\\qquad \\allowbreak \\operatorname{vec}(${names.sandwich}) = ${texColumn(f.conjugatedP, R)}`}
        />
        {check('apply', `|M \\vec p - \\operatorname{vec}(${names.sandwich})|`, f.applyDifference)}
      </Section>
      <Section title={t('matrices.section.complex')}>
        <Formula display wrap cite="6.4–6.5" tex={texNamedComponents(COMPLEX_FORM, order)} />
        <Formula
          display
          wrap
          tex={`q = ${texComplexMatrix(f.complexQ, G)},\\qquad \\allowbreak \\det q = |a|^2 + |b|^2 = ${texColor(G, texComplexEntry(f.detQ, 4))}`}
        />
      </Section>
      <Section title={t('matrices.section.real')}>
        {order === 'wxyz' ? (
          <Formula display wrap cite="6.6" tex={REAL_FORM} />
        ) : (
          <>
            <Formula display wrap cite="6.6" tex={`q = ${texRealForm(order)}`} />
            <Formula display wrap tex={texRealAction(order, names.qp)} />
            <p className="hint" data-testid="matrices-order-note">
              {t('matrices.orderNote')}
            </p>
          </>
        )}
        <Formula display wrap tex={`q = ${texRealMatrix(real(f.realQ), G)}`} />
      </Section>
      <Section title={t('matrices.section.product')}>
        {jpl ? (
          <>
            <p>
              <Prose text={t('matrices.productIntroJpl')} />
            </p>
            <p className="hint" data-testid="matrices-jpl-note">
              <Prose text={t('matrices.jplNote')} />
            </p>
          </>
        ) : (
          <p>{t('matrices.productIntro')}</p>
        )}
        <Formula
          display
          wrap
          tex={`${names.qp} = ${texRealMatrix(real(f.realQ), G, 3)} \\allowbreak ${texRealMatrix(real(f.realP), B, 3)} = ${texRealMatrix(real(f.realProduct), R, 3)}`}
        />
        {check('real', `\\max_{ij}\\,\\big|[q][p] - [${names.qp}]\\big|_{ij}`, f.realDifference)}
        <Formula
          display
          wrap
          tex={`${names.qp} = ${texComplexMatrix(f.complexQ, G)} \\allowbreak ${texComplexMatrix(f.complexP, B)} = ${texComplexMatrix(f.complexProduct, R)}`}
        />
        {check(
          'complex',
          `\\max_{ij}\\,\\big|[q][p] - [${names.qp}]\\big|_{ij}`,
          f.complexDifference,
        )}
      </Section>
    </section>
  );
}
