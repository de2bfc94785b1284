/** The live TeX of the special-frames chapter: numbers from the core, coloured by their owner. */
import {
  texAngle,
  texColor,
  texDegrees,
  texNumber,
  texPolarPart,
  texQuat,
} from '../../components/tex';
import type { Quat, SpecialForm, SpecialFrame } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { TURN_COLOR } from './model';

/** R = R_x(b) R_y(a): the turns made so far, the latest on the left; R = 1 before any. */
export function texTurnsSoFar(frame: SpecialFrame, made: number): string {
  const factors = frame.steps
    .slice(0, made)
    .map((s) => `R_${s.about}(${texColor(TURN_COLOR, texDegrees(s.angle))})`)
    .reverse();
  return `R = ${factors.length > 0 ? factors.join('\\,') : '1'}`;
}

/**
 * (6.16): q = e^{kφ} = cos φ + k sin φ, with φ and the numbers in q's colour.
 * `q` is q in its special frame, where only w and z are non-zero.
 */
export function texQForm(phi: number, q: Quat): string {
  const g = (body: string) => texColor(PALETTE.q, body);
  const sign = q.z < 0 && Number(texNumber(-q.z)) !== 0 ? '-' : '+';
  return (
    `\\begin{aligned} q' &= e^{k\\varphi} = \\cos\\varphi + k\\sin\\varphi \\\\ ` +
    `&= e^{k\\,${g(texAngle(phi))}} = ${g(texNumber(q.w))} ${sign} ${g(texNumber(Math.abs(q.z)))}\\,k \\end{aligned}`
  );
}

/** (6.17): p = |p₀₃| e^{kθ₀₃} + j p₂. */
export function texPForm(form: SpecialForm): string {
  const b = (body: string) => texColor(PALETTE.p, body);
  return (
    `\\begin{aligned} p' &= |p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2 \\\\ ` +
    `&= ${texPolarPart(form.p03Abs, form.theta03, b)} + ${b(texNumber(form.p2))}\\,j \\end{aligned}`
  );
}

/** " + θ" or " − |θ|" in degrees, so that a sum never reads "40° + −25°". */
function texSum(angle: number, color: (body: string) => string): string {
  const text = texDegrees(Math.abs(angle));
  const sign = angle < 0 && !/^0\.0+\^/.test(text) ? '-' : '+';
  return `${sign} ${color(text)}`;
}

/** (6.18): qp = |p₀₃| e^{k(φ+θ₀₃)} + j p₂ e^{−kφ}, then written out w-first. */
export function texProductForm(phi: number, form: SpecialForm): string {
  const r = (body: string) => texColor(PALETTE.product, body);
  const g = (body: string) => texColor(PALETTE.q, body);
  const b = (body: string) => texColor(PALETTE.p, body);
  const turned =
    form.theta03 === null
      ? b('0')
      : `${b(texNumber(form.p03Abs))}\\,e^{k(${g(texAngle(phi))} ${texSum(form.theta03, b)})}`;
  return (
    `\\begin{aligned} q'p' &= |p_{03}|\\,e^{k(\\varphi+\\theta_{03})} + j\\,p_2\\,e^{-k\\varphi} \\\\ ` +
    `&= ${turned} + ` +
    `${b(texNumber(form.p2))}\\,j\\,e^{-k\\,${g(texAngle(phi))}} \\\\ ` +
    `&= ${r(texQuat(form.product))} \\end{aligned}`
  );
}

/** (6.15): a turn of space keeps the product. */
export const TEX_KEEPS_PRODUCT = "R\\,(qp)\\,R^{-1} = (R\\,q\\,R^{-1})(R\\,p\\,R^{-1}) = q'p'";
