/**
 * The TeX of the left-multiplication formulas, with the current numbers substituted and
 * coloured by the object they belong to (q green, p blue, the product red).
 */
import { texColor, texDegrees, texNumber, texQuat, texVec } from '../../components/tex';
import { cross, type Derived, distanceToAxis, turnQuat, vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';

const q = (body: string) => texColor(PALETTE.q, body);
const p = (body: string) => texColor(PALETTE.p, body);
const product = (body: string) => texColor(PALETTE.product, body);

/** vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n (DESIGN.md geometry 1), with numbers. */
export function leftActionTex(d: Derived, phi: number): string {
  const vp = vectorPart(d.p);
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const sign = (x: number) => (x < 0 && Number(texNumber(Math.abs(x), 3)) !== 0 ? '-' : '+');
  return [
    '\\begin{aligned}',
    `\\overrightarrow{qp} &= ${q('\\cos\\varphi')}\\,${p('\\vec p')} + ${q('\\sin\\varphi')}\\,(${q('n')}\\times ${p('\\vec p')}) + ${p('p_0')}${q('\\sin\\varphi')}\\,${q('n')} \\\\`,
    `&= ${q(texNumber(c, 3))}\\,${p(texVec(vp))} \\\\`,
    `&\\quad ${sign(s)} ${q(texNumber(Math.abs(s), 3))}\\,${texVec(cross(d.n, vp))} \\\\`,
    `&\\quad ${sign(d.p.w * s)} ${texNumber(Math.abs(d.p.w * s), 3)}\\,${q(texVec(d.n))} \\\\`,
    `&= ${product(texVec(vectorPart(d.qp)))}`,
    '\\end{aligned}',
  ].join('\n');
}

/** The invariant: the distance of qp from the axis n equals that of p. */
export function leftInvariantTex(d: Derived): string {
  return `\\lvert ${product('\\overrightarrow{qp}')}_{\\perp ${q('n')}} \\rvert = ${product(texNumber(distanceToAxis(vectorPart(d.qp), d.n)))} = \\lvert ${p('\\vec p')}_{\\perp ${q('n')}} \\rvert = ${p(texNumber(d.leftCylinder.radius))}`;
}

/**
 * (6.16)–(6.18) in q's special frame: q = e^{kφ}, p = p₀₃ + j p₂, qp turned by φ in both planes.
 * Three formulas, one per equation number, each as its polar form over its numbers, so that
 * each fits the side panel with its number beside it.
 */
export function leftFrameTex(d: Derived, phi: number): readonly LeftFrameFormula[] {
  const r = d.qFrame.rotation;
  const pf = turnQuat(r, d.p);
  const qpf = turnQuat(r, d.qp);
  const p03 = p(texNumber(Math.hypot(pf.w, pf.z)));
  const p2 = p(texNumber(pf.y));
  const angle = q(texDegrees(phi));
  const lines = (first: string, second: string) =>
    ['\\begin{aligned}', `${first} \\\\`, `&= ${second}`, '\\end{aligned}'].join('\n');
  return [
    { cite: '6.16', tex: lines(`${q('q')} &= e^{k\\,${angle}}`, q(texQuat(turnQuat(r, d.q)))) },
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
