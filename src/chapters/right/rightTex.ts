/**
 * The TeX of the right-multiplication formulas, with the current numbers substituted and
 * coloured by the object they belong to (q green, p blue, the product red).
 */
import { texColor, texDegrees, texNumber, texQuat, texVec } from '../../components/tex';
import type { Derived } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import type { RightActionTerms, RightFrameForm } from './rightAction';

const q = (body: string) => texColor(PALETTE.q, body);
const p = (body: string) => texColor(PALETTE.p, body);
const product = (body: string) => texColor(PALETTE.product, body);

/** "+ 0.500" or "- 0.500": a coefficient that follows another term. */
export function signed(value: number, paint: (body: string) => string, digits = 3): string {
  const text = texNumber(Math.abs(value), digits);
  const sign = value < 0 && Number(text) !== 0 ? '-' : '+';
  return `${sign} ${paint(text)}`;
}

/** "+ 65.0°" or "− 65.0°": an angle that follows another. */
function signedDegrees(rad: number, paint: (body: string) => string): string {
  const text = texDegrees(Math.abs(rad));
  const sign = rad < 0 && !/^0(\.0+)?\^/.test(text) ? '-' : '+';
  return `${sign} ${paint(text)}`;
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

/** The cylinder invariant: |vec(qp)⊥m| = |vec q⊥m|. */
export function rightInvariantTex(d: Derived): string {
  return (
    `|\\overrightarrow{qp}_{\\perp ${p('m')}}| = ${product(texNumber(d.qpDistanceToM))}` +
    ` = |${q('\\vec q')}_{\\perp ${p('m')}}| = ${q(texNumber(d.rightCylinder.radius))}`
  );
}

/** The sense of the turn: vec q⊥m turned about m by −θ gives vec(qp)⊥m. */
export function rightTurnTex(f: RightFrameForm): string {
  const turn = f.turn === null ? '\\text{—}' : product(texDegrees(f.turn));
  return `\\angle\\bigl(${q('\\vec q')}_{\\perp m} \\to \\overrightarrow{qp}_{\\perp m}\\bigr) = ${turn} = -${p('\\theta')}`;
}

/** (6.21): q in p's special frame. */
export function qInPFrameTex(f: RightFrameForm): string {
  return [
    '\\begin{aligned}',
    `${q('q')} &= |q_{03}|\\,e^{k\\varphi_{03}} + j\\,q_2 \\\\`,
    `&= ${q(texNumber(f.q03Modulus))}\\,e^{k\\,${q(texDegrees(f.q03Angle))}} + j\\,(${q(texNumber(f.q2))})`,
    '\\end{aligned}',
  ].join('\n');
}

/** (6.22): p in its own special frame. */
export function pInPFrameTex(f: RightFrameForm): string {
  return `${p('p')} = e^{k\\theta} = e^{k\\,${p(texDegrees(f.theta))}}`;
}

/** (6.23): the product in p's special frame, as a formula and as the product itself. */
export function qpInPFrameTex(f: RightFrameForm): string {
  const mod = q(texNumber(f.q03Modulus));
  const theta = p(texDegrees(f.theta));
  return [
    '\\begin{aligned}',
    `qp &= |q_{03}|\\,e^{k(\\varphi_{03}+\\theta)} + j\\,q_2\\,e^{k\\theta} \\\\`,
    `&= ${mod}\\,e^{k(${q(texDegrees(f.q03Angle))} ${signedDegrees(f.theta, p)})} + j\\,(${q(texNumber(f.q2))})\\,e^{k\\,${theta}} \\\\`,
    `&= ${product(texQuat(f.qp))}`,
    '\\end{aligned}',
  ].join('\n');
}

/** Why (6.23) turns by −θ: j moves across the exponential and flips its sign. */
export function signFlipTex(f: RightFrameForm): string {
  return [
    '\\begin{aligned}',
    `j\\,q_2\\,e^{k\\theta} &= e^{-k\\theta}\\,j\\,q_2 = q_2\\sin\\theta\\,i + q_2\\cos\\theta\\,j \\\\`,
    `&= ${product(texNumber(f.qp.x))}\\,i ${signed(f.qp.y, product, 4)}\\,j`,
    '\\end{aligned}',
  ].join('\n');
}
