/**
 * The TeX of the left-multiplication formulas in q's special frame, (6.16)–(6.18), with the
 * current numbers substituted and coloured by the object they belong to (q green, p blue, the
 * product red). The action's terms and invariant are src/components/actionTex.ts.
 */
import { texAngle, texColor, texNumber, texQuat } from '../../components/tex';
import { type Derived, inFrame } from '../../quaternion';
import { PALETTE } from '../../scene/palette';

const q = (body: string) => texColor(PALETTE.q, body);
const p = (body: string) => texColor(PALETTE.p, body);
const product = (body: string) => texColor(PALETTE.product, body);

/**
 * (6.16)–(6.18) in q's special frame: q = e^{kφ}, p = p₀₃ + j p₂, qp turned by φ in both planes.
 * Three formulas, one per equation number, each as its polar form over its numbers, so that
 * each fits the side panel with its number beside it.
 */
export function leftFrameTex(d: Derived, phi: number): readonly LeftFrameFormula[] {
  const { q: qf, p: pf, qp: qpf } = inFrame(d, d.qFrame.rotation);
  const p03 = p(texNumber(Math.hypot(pf.w, pf.z)));
  const p2 = p(texNumber(pf.y));
  const angle = q(texAngle(phi));
  const lines = (first: string, second: string) =>
    ['\\begin{aligned}', `${first} \\\\`, `&= ${second}`, '\\end{aligned}'].join('\n');
  return [
    { cite: '6.16', tex: lines(`${q('q')} &= e^{k\\,${angle}}`, q(texQuat(qf))) },
    {
      cite: '6.17',
      tex: lines(`${p('p')} &= ${p03}\\,e^{k\\theta_{03}} + j\\,${p2}`, p(texQuat(pf))),
    },
    {
      cite: '6.18',
      tex: lines(
        `${product('qp')} &= ${p03}\\,e^{k(\\theta_{03} + ${angle})} + j\\,${p2}\\,e^{-k\\,${angle}}`,
        product(texQuat(qpf)),
      ),
    },
  ];
}

/** One formula of the special frame, with the article's equation number. */
export interface LeftFrameFormula {
  readonly cite: string;
  readonly tex: string;
}
