/**
 * The TeX of the unit chapter's live formulas, (6.1), (6.31) and n from (5.1), and the pair
 * q, −q: numbers substituted and coloured by the object they belong to.
 */
import { texAngle, texColor, texNumber, texQuat, texVec } from '../../components/tex';
import type { Derived } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { UNIT_COLORS } from './colors';
import { signText, type UnitView } from './model';

const Q = (body: string) => texColor(UNIT_COLORS.q, body);

export interface UnitTex {
  /** A stable key for the list. */
  readonly id: string;
  readonly tex: string;
  readonly cite?: string;
}

/** The formulas for q = cos φ + n sin φ, its norm, its scalar part and its axis. */
export function unitFormulas(d: Derived, v: UnitView, phi: number): readonly UnitTex[] {
  const { q, n } = d;
  const sq = (x: number) => texNumber(x * x, 3);
  const sign = signText(v.ball.sign) === '+' ? '+' : '-';
  const fraction = `\\vec n = \\frac{\\vec q}{|\\vec q|}`;
  const axis = v.ball.axis
    ? `\\begin{aligned}${fraction} &= \\frac{${texVec({ x: q.x, y: q.y, z: q.z })}}{${texNumber(v.ball.radius, 3)}}\\\\` +
      `&= ${Q(texVec(v.ball.axis))}\\end{aligned}`
    : `${fraction} = \\frac{(0,\\ 0,\\ 0)}{0}\\ \\ ?`;
  return [
    {
      id: 'polar',
      cite: '6.31',
      tex:
        '\\begin{aligned}q &= \\cos\\varphi + \\vec n\\,\\sin\\varphi\\\\' +
        `&= \\cos ${texAngle(phi)} + ${texVec(n)}\\,\\sin ${texAngle(phi)}\\\\` +
        `&= ${Q(texQuat(q))}\\end{aligned}`,
    },
    {
      id: 'norm',
      cite: '6.1',
      tex:
        '\\begin{aligned}|q|^2 &= q_0^2 + q_1^2 + q_2^2 + q_3^2\\\\' +
        `&= ${sq(q.w)} + ${sq(q.x)} + ${sq(q.y)} + ${sq(q.z)}` +
        ` = ${texNumber(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 3)}\\end{aligned}`,
    },
    {
      id: 'scalar',
      tex:
        `q_0 = \\pm\\sqrt{1 - |\\vec q|^2} = ${sign}\\sqrt{1 - ${texNumber(v.ball.radius ** 2, 4)}}` +
        ` = ${Q(`${sign}${texNumber(v.ball.scalarSize)}`)}`,
    },
    { id: 'axis', cite: '5.1', tex: axis },
  ];
}

/** −q beside q: φ + π, the same rotation, the opposite product. */
export function negationFormulas(d: Derived, v: UnitView): readonly UnitTex[] {
  const negQ = (body: string) => texColor(UNIT_COLORS.negQ, body);
  return [
    {
      id: 'negQ',
      tex:
        '\\begin{aligned}-q &= \\cos(\\varphi + \\pi) + \\vec n\\,\\sin(\\varphi + \\pi)\\\\' +
        `&= ${negQ(texQuat(d.negQ))}\\end{aligned}`,
    },
    {
      id: 'negConj',
      tex:
        `\\begin{aligned}(-q)\\,p\\,(-q)^{-1} &= ${texColor(UNIT_COLORS.conj, texQuat(v.negConj))}\\\\` +
        '&= q\\,p\\,q^{-1}\\end{aligned}',
    },
    {
      id: 'negQp',
      tex:
        `\\begin{aligned}(-q)\\,p &= ${texColor(UNIT_COLORS.negQp, texQuat(d.negQp))}\\\\&= -(q\\,p)\\\\` +
        `q\\,p &= ${texColor(UNIT_COLORS.qp, texQuat(d.qp))}\\end{aligned}`,
    },
    { id: 'p', tex: `p = ${texColor(PALETTE.p, texQuat(d.p))}` },
  ];
}
