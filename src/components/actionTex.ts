/**
 * The TeX of the two readings of one product (DESIGN.md geometries 1 and 2), for the left,
 * right and reciprocity chapters: each action's three terms and its cylinder invariant, with
 * the current numbers substituted and coloured by their object (q green, p blue, qp red).
 */
import type { Derived, LeftActionTerms, RightActionTerms } from '../quaternion';
import { PALETTE } from '../scene/palette';
import { texColor, texNumber, texVec } from './tex';

const q = (body: string) => texColor(PALETTE.q, body);
const p = (body: string) => texColor(PALETTE.p, body);
const product = (body: string) => texColor(PALETTE.product, body);

/** "+ 0.500" or "- 0.500": a coefficient that follows another term, never "- 0.000". */
export function signed(value: number, paint: (body: string) => string, digits = 3): string {
  const text = texNumber(Math.abs(value), digits);
  const sign = value < 0 && Number(text) !== 0 ? '-' : '+';
  return `${sign} ${paint(text)}`;
}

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

/** vec(qp) = cos θ·vec q + sin θ·(vec q × m) + q₀ sin θ·m, symbols first, then numbers. */
export function rightActionTex(t: RightActionTerms): string {
  return [
    '\\begin{aligned}',
    `\\overrightarrow{qp} &= ${p('\\cos\\theta')}\\,${q('\\vec q')} + ${p('\\sin\\theta')}\\,(${q('\\vec q')}\\times ${p('m')}) + ${q('q_0')}${p('\\sin\\theta')}\\,${p('m')} \\\\`,
    `&= ${p(texNumber(t.cosTheta, 3))}\\,${q(texVec(t.vq))} \\\\`,
    `&\\quad ${signed(t.sinTheta, p)}\\,${texVec(t.vqCrossM)} \\\\`,
    `&\\quad ${signed(t.q0SinTheta, (b) => b)}\\,${p(texVec(t.m))} \\\\`,
    `&= ${product(texVec(t.vqp))}`,
    '\\end{aligned}',
  ].join('\n');
}

/** The right cylinder invariant: |vec(qp)⊥m| = |vec q⊥m|. */
export function rightInvariantTex(d: Derived): string {
  return (
    `|\\overrightarrow{qp}_{\\perp ${p('m')}}| = ${product(texNumber(d.qpDistanceToM))}` +
    ` = |${q('\\vec q')}_{\\perp ${p('m')}}| = ${q(texNumber(d.rightCylinder.radius))}`
  );
}
