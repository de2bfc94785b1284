/**
 * The TeX of the right-multiplication formulas in p's special frame, (6.21)–(6.23), with the
 * current numbers substituted and coloured by the object they belong to (q green, p blue, the
 * product red). The action's terms and invariant are src/components/actionTex.ts.
 */
import { signed } from '../../components/actionTex';
import {
  texAngle,
  texColor,
  texDegrees,
  texNumber,
  texPolarPart,
  texQuat,
} from '../../components/tex';
import { PALETTE } from '../../scene/palette';
import type { RightFrameForm } from './model';

const q = (body: string) => texColor(PALETTE.q, body);
const p = (body: string) => texColor(PALETTE.p, body);
const product = (body: string) => texColor(PALETTE.product, body);

/** "+ 65.0°" or "− 65.0°": an angle that follows another. */
function signedDegrees(rad: number, paint: (body: string) => string): string {
  const text = texDegrees(Math.abs(rad));
  const sign = rad < 0 && !/^0(\.0+)?\^/.test(text) ? '-' : '+';
  return `${sign} ${paint(text)}`;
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
    `&= ${texPolarPart(f.q03Modulus, f.q03Angle, q)} + j\\,(${q(texNumber(f.q2))})`,
    '\\end{aligned}',
  ].join('\n');
}

/** (6.22): p in its own special frame. */
export function pInPFrameTex(f: RightFrameForm): string {
  return `${p('p')} = e^{k\\theta} = e^{k\\,${p(texAngle(f.theta))}}`;
}

/** (6.23): the product in p's special frame, as a formula and as the product itself. */
export function qpInPFrameTex(f: RightFrameForm): string {
  const theta = p(texAngle(f.theta));
  const turned =
    f.q03Angle === null
      ? q('0')
      : `${q(texNumber(f.q03Modulus))}\\,e^{k(${q(texAngle(f.q03Angle))} ${signedDegrees(f.theta, p)})}`;
  return [
    '\\begin{aligned}',
    `qp &= |q_{03}|\\,e^{k(\\varphi_{03}+\\theta)} + j\\,q_2\\,e^{k\\theta} \\\\`,
    `&= ${turned} + j\\,(${q(texNumber(f.q2))})\\,e^{k\\,${theta}} \\\\`,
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
