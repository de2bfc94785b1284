/**
 * The TeX of the left-action reading, the companion of ../right/rightTex.ts: the current
 * numbers substituted and coloured by their object (q green, p blue, the product red).
 */
import { texColor, texNumber, texVec } from '../../components/tex';
import type { Derived } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { signed } from '../right/rightTex';
import type { LeftActionTerms } from './leftAction';

const q = (body: string) => texColor(PALETTE.q, body);
const p = (body: string) => texColor(PALETTE.p, body);
const product = (body: string) => texColor(PALETTE.product, body);

/** vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n, symbols first, then numbers. */
export function leftActionTex(t: LeftActionTerms): string {
  return [
    '\\begin{aligned}',
    `\\overrightarrow{qp} &= ${q('\\cos\\varphi')}\\,${p('\\vec p')} + ${q('\\sin\\varphi')}\\,(${q('n')}\\times ${p('\\vec p')}) + ${p('p_0')}${q('\\sin\\varphi')}\\,${q('n')} \\\\`,
    `&= ${q(texNumber(t.cosPhi, 3))}\\,${p(texVec(t.vp))} \\\\`,
    `&\\quad ${signed(t.sinPhi, q)}\\,${texVec(t.nCrossVp)} \\\\`,
    `&\\quad ${signed(t.p0SinPhi, (b) => b)}\\,${q(texVec(t.n))} \\\\`,
    `&= ${product(texVec(t.vqp))}`,
    '\\end{aligned}',
  ].join('\n');
}

/** The left cylinder invariant: |vec(qp)⊥n| = |vec p⊥n|. */
export function leftInvariantTex(d: Derived): string {
  return (
    `|\\overrightarrow{qp}_{\\perp ${q('n')}}| = ${product(texNumber(d.qpDistanceToN))}` +
    ` = |${p('\\vec p')}_{\\perp ${q('n')}}| = ${p(texNumber(d.leftCylinder.radius))}`
  );
}
