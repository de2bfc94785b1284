/**
 * The TeX of the double-cover chapter's live formulas: q on its circle, the drawn matrix R(q)
 * beside R(−q), the point of the ball of rotations and the belt's H(s, t), with the current
 * numbers coloured by the object they belong to.
 */
import { texColor, texDegrees, texNumber, texQuat, texVec } from '../../components/tex';
import type { Derived, Matrix3 } from '../../quaternion';
import { COVER_COLORS } from './colors';
import type { CoverView } from './model';

export interface CoverTex {
  readonly id: string;
  readonly tex: string;
  readonly cite?: string;
}

function texMatrix(m: Matrix3, color: string, digits = 3): string {
  const body = m.map((row) => row.map((x) => texNumber(x, digits)).join(' & ')).join(' \\\\ ');
  return texColor(color, `\\begin{pmatrix} ${body} \\end{pmatrix}`);
}

const Q = (body: string) => texColor(COVER_COLORS.q, body);

/** q = cos φ + n sin φ with φ from 0 to 360°, and the rotation angle 2φ. */
export function circleFormulas(d: Derived, v: CoverView): readonly CoverTex[] {
  const phi = texDegrees(v.phiTurned);
  return [
    {
      id: 'q',
      cite: '6.31',
      tex:
        `\\begin{aligned}q &= \\cos ${phi} + ${texVec(d.n)}\\,\\sin ${phi}\\\\` +
        `&= ${Q(texQuat(v.q))}\\end{aligned}`,
    },
    {
      id: 'angle',
      tex: `2\\varphi = 2 \\cdot ${phi} = ${texDegrees(v.rotationAngle)}`,
    },
  ];
}

/** R(q) = R(−q): the drawn matrix, entry by entry the same for −q. */
export function matrixFormulas(v: CoverView): readonly CoverTex[] {
  return [
    {
      id: 'matrix',
      tex:
        `R(q) = ${texMatrix(v.matrix, COVER_COLORS.q)} = ` +
        `${texMatrix(v.negMatrix, COVER_COLORS.negQ)} = R(-q)`,
    },
    {
      id: 'negQ',
      tex: `-q = ${texColor(COVER_COLORS.negQ, texQuat(v.negQ))}`,
    },
    {
      id: 'difference',
      tex: `\\max_{ij} |R(q)_{ij} - R(-q)_{ij}| = ${texNumber(v.matrixDifference, 12)}`,
    },
  ];
}

/** The rotation as a point of the ball, (α/π) u about its own axis u, and the belt's H(s, t) in its own frame (n = k). */
export function loopFormulas(v: CoverView): readonly CoverTex[] {
  return [
    {
      id: 'ball',
      tex: `\\frac{\\alpha}{\\pi}\\,\\vec u = ${Q(texVec(v.ballPoint))}`,
    },
    {
      id: 'belt',
      tex:
        '\\begin{aligned}H(s,t) &= (\\sin^2 a + \\cos^2 a\\cos t)\\\\' +
        '&\\quad + i\\,\\sin a\\cos a\\,(1 - \\cos t) + k\\,\\cos a\\sin t\\\\' +
        `a &= (1 - s)\\tfrac{\\pi}{2},\\quad s = ${texNumber(v.s, 3)},\\quad t = ${texDegrees(v.t)}\\\\` +
        `g\\,H(s,t)\\,g^{-1} &= ${Q(texQuat(v.section))}\\end{aligned}`,
    },
  ];
}
