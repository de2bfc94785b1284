/** The live TeX of the 2+2 chapter: numbers from the core, coloured by their owner. */
import { texColor, texDegrees, texNumber } from '../../components/tex';
import { PALETTE } from '../../scene/palette';
import type { PlanePart, PlanesView } from './model';

/** (6.7): the split into the (w, z) and (x, y) planes, the xy part to the left of i. */
export const TEX_SPLIT =
  '\\begin{aligned} q &= (q_0 + k\\,q_3) + (q_1 + k\\,q_2)\\,i \\\\ &= q_{03} + q_{12}\\,i \\end{aligned}';

/** (6.18) in the q-frame: e^{kφ} multiplies both parts, so both turn by φ. */
export const TEX_LAW =
  '\\begin{aligned} q &= e^{k\\varphi} \\\\ qp &= e^{k\\varphi}p_{03} + \\left(e^{k\\varphi}p_{12}\\right) i \\end{aligned}';

/** r e^{k θ} with r and θ in `color`; just 0 when the part is 0. */
function texPolar(part: PlanePart, color: string): string {
  if (part.angle === null) return texColor(color, '0');
  return `${texColor(color, texNumber(part.radius))}\\,e^{k\\,${texColor(color, texDegrees(part.angle))}}`;
}

/** (6.8): p = |p₀₃| e^{kθ₀₃} + |p₁₂| e^{kθ₁₂} i, or the same for qp, with live numbers. */
export function texPolarForm(view: PlanesView, which: 'p' | 'qp'): string {
  const color = which === 'p' ? PALETTE.p : PALETTE.product;
  const name = which === 'p' ? 'p' : '(qp)';
  const angle = which === 'p' ? '\\theta' : '\\psi';
  const wz = view.parts.wz[which];
  const xy = view.parts.xy[which];
  return (
    `\\begin{aligned} ${which} &= |${name}_{03}|\\,e^{k${angle}_{03}} + |${name}_{12}|\\,e^{k${angle}_{12}}\\,i \\\\ ` +
    `&= ${texPolar(wz, color)} + ${texPolar(xy, color)}\\,i \\end{aligned}`
  );
}

/** a − b in degrees, with b in brackets when it is negative. */
function texDifference(a: number, b: number): string {
  const bText = texDegrees(b);
  const red = texColor(PALETTE.product, texDegrees(a));
  const blue = texColor(PALETTE.p, bText.startsWith('-') ? `(${bText})` : bText);
  return `${red} - ${blue}`;
}

/** The turn of each plane, Δ = arg qp − arg p, worked out with the current angles. */
export function texTurns(view: PlanesView): string {
  const lines = (plane: 'wz' | 'xy', sub: string) => {
    const { p, qp } = view.parts[plane];
    const by = view.turn[plane];
    const definition = `\\Delta_{${sub}} &= \\arg(qp)_{${sub}} - \\arg p_{${sub}}`;
    if (by === null || p.angle === null || qp.angle === null) {
      return `${definition} \\\\ &= \\text{---}`;
    }
    return `${definition} \\\\ &= ${texDifference(qp.angle, p.angle)} \\equiv ${texColor(PALETTE.q, texDegrees(by))}`;
  };
  return `\\begin{aligned} ${lines('wz', '03')} \\\\ ${lines('xy', '12')} \\end{aligned}`;
}
