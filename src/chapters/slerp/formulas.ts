/**
 * The TeX of the slerp chapter's live formulas: slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t step by step,
 * its sine form, and its constant angular speed, with the current numbers coloured by the
 * object they belong to. All numbers come from the core (model.ts).
 */
import { texColor, texDegrees, texNumber, texQuat } from '../../components/tex';
import { SLERP_COLORS } from './colors';
import type { SlerpModel, SlerpNow } from './model';

export interface SlerpTex {
  readonly id: string;
  readonly tex: string;
}

const Q0 = (body: string) => texColor(SLERP_COLORS.q0, body);
const Q1 = (body: string) => texColor(SLERP_COLORS.q1, body);
const S = (body: string) => texColor(SLERP_COLORS.short, body);

/** The words inside the formulas, in the page's language. */
export interface SlerpFormulaWords {
  /** “per unit t” after the speed. */
  readonly perUnit: string;
  /** “the long way:” before the long way's turn. */
  readonly long: string;
}

/**
 * The product form, to the end q₁′ (q₁, or −q₁ when q₀ · q₁ < 0), at the current t; `words`
 * are the formulas' words in the page's language.
 */
export function slerpFormulas(
  model: SlerpModel,
  now: SlerpNow,
  words: SlerpFormulaWords,
): readonly SlerpTex[] {
  const { way } = model;
  const t = texNumber(now.t, 2);
  const end = way.flipped ? '-q_1' : 'q_1';
  return [
    {
      id: 'ends',
      tex:
        `\\begin{gathered}q_0 = ${Q0(texQuat(way.q0))},\\quad q_1 = ${Q1(texQuat(way.q1))}\\\\` +
        `q_0 \\cdot q_1 = ${texNumber(way.dot, 4)}` +
        (way.flipped
          ? " < 0 \\;\\Rightarrow\\; q_1' = -q_1"
          : " \\ge 0 \\;\\Rightarrow\\; q_1' = q_1") +
        '\\end{gathered}',
    },
    {
      id: 'product',
      tex:
        `\\begin{aligned}\\operatorname{slerp}(q_0, ${end}, t) &= q_0\\,(q_0^{-1}\\,q_1')^{t},\\quad t = ${t}\\\\` +
        `q_0^{-1}\\,q_1' &= ${texQuat(now.steps.relative)}\\\\` +
        `(q_0^{-1}\\,q_1')^{${t}} &= ${texQuat(now.steps.power)}\\\\` +
        `q_0\\,(q_0^{-1}\\,q_1')^{${t}} &= ${S(texQuat(now.steps.result))}\\end{aligned}`,
    },
    {
      id: 'sine',
      tex:
        `\\operatorname{slerp} = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\,q_0 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\,q_1',` +
        `\\quad \\cos\\Omega = |q_0 \\cdot q_1| ,\\ \\Omega = ${texDegrees(way.omega)}`,
    },
    {
      id: 'speed',
      tex:
        `|\\omega| = 2\\Omega = ${texDegrees(way.shortTurn)}\\ \\text{${words.perUnit}},` +
        `\\qquad \\text{${words.long}}\\ 2\\pi - 2\\Omega = ${texDegrees(way.longTurn)}`,
    },
  ];
}
