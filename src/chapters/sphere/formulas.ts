/**
 * The TeX of the 3-sphere chapter's live formulas: σ of q, p and qp with the current numbers,
 * p's fibre as a circle, and the 2+2 turn in q's frame. Numbers from the derived geometry and
 * the chapter's model only.
 */
import { texAngle, texColor, texNumber, texVec } from '../../components/tex';
import { type Derived, vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import type { SphereView } from './model';
import type { SpherePlanes } from './planes';

export interface SphereTex {
  readonly id: string;
  readonly tex: string;
}

const INFINITY = '\\infty';
/** 1 + x₀ with its sign written out: 1 − 0.423, not 1 + (−0.423). */
const onePlus = (w: number) => `1 ${w < 0 ? '-' : '+'} ${texNumber(Math.abs(w), 3)}`;
const inQ = (body: string) => texColor(PALETTE.q, body);
const inP = (body: string) => texColor(PALETTE.p, body);
const inQp = (body: string) => texColor(PALETTE.product, body);

/**
 * σ(x) = vec x / (1 + x₀) for q, p and qp, and q's place on its line, tan(φ/2) n; `words.tan`
 * names the tangent in the page's language (tan, tg).
 */
export function projectionFormulas(
  d: Derived,
  v: SphereView,
  phi: number,
  words: { readonly tan: string },
): readonly SphereTex[] {
  const point = (p: typeof v.q) => (p ? texVec(p) : INFINITY);
  const tan = `\\operatorname{${words.tan}}`;
  return [
    {
      id: 'sigma',
      tex: '\\sigma(x) = \\frac{\\vec x}{1 + x_0},\\qquad \\sigma(1) = 0,\\qquad \\sigma(-1) = \\infty',
    },
    {
      id: 'q',
      tex:
        `\\begin{aligned}\\sigma(${inQ('q')}) &= ${tan}\\tfrac{\\varphi}{2}\\,\\vec n = ${tan} ${texAngle(phi / 2)}\\,${texVec(d.n)}\\\\` +
        `&= ${inQ(point(v.q))}\\end{aligned}`,
    },
    {
      id: 'p',
      tex:
        `\\begin{aligned}\\sigma(${inP('p')}) &= \\frac{${texVec(vectorPart(d.p))}}{${onePlus(d.p.w)}}\\\\` +
        `&= ${inP(point(v.p))}\\end{aligned}`,
    },
    {
      id: 'qp',
      tex:
        `\\begin{aligned}\\sigma(${inQp('qp')}) &= \\frac{${texVec(vectorPart(d.qp))}}{${onePlus(d.qp.w)}}\\\\` +
        `&= ${inQp(point(v.qp))}\\end{aligned}`,
    },
  ];
}

/**
 * p's fibre: the circle (or line) t ↦ σ((cos t + n sin t) p), on which qp sits at t = φ.
 * `words` names the shape in the page's language.
 */
export function orbitFormula(
  v: SphereView,
  words: { readonly circle: string; readonly line: string },
): string {
  const shape = v.orbit.shape;
  const head = 't &\\mapsto \\sigma\\big((\\cos t + \\vec n \\sin t)\\,p\\big):\\\\';
  return shape.kind === 'circle'
    ? `\\begin{aligned}${head}&\\text{${words.circle}}\\ c = ${texVec(shape.center)},\\ r = ${texNumber(shape.radius, 3)}\\end{aligned}`
    : `\\begin{aligned}${head}&\\text{${words.line}}\\ \\parallel ${texVec(shape.direction)}\\end{aligned}`;
}

/**
 * In q's frame (n = k): q x turns (w, z) and (x, y) by the same φ; x q turns (w, z) by φ and
 * (x, y) by −φ, since i e^{kφ} = e^{−kφ} i. The product is the one `planes` shows.
 */
export function planesFormula(planes: SpherePlanes, phi: number): string {
  const turn = (x: number | null) => (x === null ? '\\text{—}' : texAngle(x));
  const product =
    planes.side === 'left'
      ? 'q\\,(x_{03} + x_{12}\\,i) &= e^{k\\varphi}x_{03} + e^{k\\varphi}x_{12}\\,i'
      : '(x_{03} + x_{12}\\,i)\\,q &= x_{03}e^{k\\varphi} + x_{12}e^{-k\\varphi}\\,i';
  return (
    `\\begin{aligned}${product},\\quad \\varphi = ${texAngle(phi)}\\\\` +
    `\\Delta_{wz} &= ${turn(planes.turn.wz)},\\quad \\Delta_{xy} = ${turn(planes.turn.xy)}\\end{aligned}`
  );
}
