/**
 * The TeX of the chapter's live formulas, (6.24)–(6.29), built from the derived geometry and
 * the chapter's model: numbers substituted and coloured by the object they belong to.
 */
import {
  texAngle,
  texColor,
  texDegrees,
  texNumber,
  texPolarPart,
  texQuat,
} from '../../components/tex';
import { type Derived, wrapAngle } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { ROTATION_COLORS } from './colors';
import type { RotationView } from './model';

const Q = (body: string) => texColor(PALETTE.q, body);
const P = (body: string) => texColor(PALETTE.p, body);
const R = (body: string) => texColor(ROTATION_COLORS.qpqInv, body);
const H = (body: string) => texColor(ROTATION_COLORS.pqInv, body);
const S = (body: string) => texColor(ROTATION_COLORS.qInvPq, body);

/** An angle as an exponent of e^{k·}: negative angles in parentheses; φ and θ₀₃ as shown (texAngle). */
function texTurn(rad: number, wrapped = true): string {
  const text = wrapped ? texAngle(rad) : texDegrees(rad);
  return rad < 0 && text.startsWith('-') ? `(${text})` : text;
}

/** The formulas of the chapter, each with the article's equation number when it has one. */
export interface RotationTex {
  /** Tells the formulas of a list apart. */
  readonly key: string;
  readonly tex: string;
  readonly cite?: string;
}

/** (6.24) the product in world components and (6.27) what it keeps and what it turns. */
export function worldFormulas(d: Derived, phi: number): readonly RotationTex[] {
  return [
    { key: '6.24', cite: '6.24', tex: `q\\,p\\,q^{-1} = ${R(texQuat(d.qpqInv, 3))}` },
    {
      key: '6.27',
      cite: '6.27',
      tex:
        `\\begin{aligned}(q\\,p\\,q^{-1})_0 &= ${R(texNumber(d.qpqInv.w, 3))} = p_0 = ${P(texNumber(d.p.w, 3))}\\\\` +
        `\\operatorname{vec}(q\\,p\\,q^{-1}) &= R_{\\vec n}(2\\varphi)\\operatorname{vec} p,\\ \\ 2\\varphi = ${texDegrees(2 * phi)}\\end{aligned}`,
    },
  ];
}

/** (6.16), (6.29) and (6.28): q and p in q's special frame, and the article's computation. */
export function frameFormulas(view: RotationView, phi: number): readonly RotationTex[] {
  const f = view.frame;
  // |p₀₃| e^{kθ₀₃}, or 0 when p has no (w, z) part in the frame.
  const p03 = texPolarPart(f.p03, f.theta03, P, 3, (a) => P(texTurn(a)));
  const p2 = P(texNumber(f.p2, 3));
  return [
    { key: '6.16', cite: '6.16', tex: `q = e^{k\\varphi} = ${Q(`e^{k\\,${texTurn(phi)}}`)}` },
    {
      key: '6.29',
      cite: '6.29',
      tex:
        '\\begin{aligned}p &= |p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2\\\\' +
        `&= ${p03} + j\\,${p2}\\end{aligned}`,
    },
    {
      key: '6.28',
      cite: '6.28',
      tex:
        '\\begin{aligned}q\\,p\\,q^{-1} &= e^{k\\varphi}\\,(|p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2)\\,e^{-k\\varphi}\\\\' +
        '&= |p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2\\,e^{-k\\,2\\varphi}\\\\' +
        `&= ${p03} + j\\,${p2}\\,${Q(`e^{-k\\,${texTurn(2 * phi, false)}}`)}\\\\` +
        `&= ${R(texQuat(f.qpqInv, 3))}\\end{aligned}`,
    },
  ];
}

/** (6.25) and (6.26): the two steps in q's frame; the (w, z) part goes −φ and comes back. */
export function stepFormulas(view: RotationView, phi: number): readonly RotationTex[] {
  const f = view.frame;
  const turned = texPolarPart(
    f.p03,
    f.theta03 === null ? null : wrapAngle(f.theta03 - phi),
    P,
    3,
    (a) => texTurn(a),
  );
  const p2 = P(texNumber(f.p2, 3));
  return [
    {
      key: '6.25',
      cite: '6.25',
      tex:
        '\\begin{aligned}p\\,q^{-1} &= |p_{03}|\\,e^{k(\\theta_{03}-\\varphi)} + j\\,p_2\\,e^{-k\\varphi}\\\\' +
        `&= ${turned} + j\\,${p2}\\,e^{-k\\,${texTurn(phi)}}\\\\` +
        `&= ${H(texQuat(f.pqInv, 3))}\\end{aligned}`,
    },
    {
      key: '6.26',
      cite: '6.26',
      tex:
        '\\begin{aligned}q\\,(p\\,q^{-1}) &= |p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2\\,e^{-k\\,2\\varphi}\\\\' +
        `&= ${R(texQuat(f.qpqInv, 3))}\\end{aligned}`,
    },
  ];
}

/**
 * The passive sense: q⁻¹ p q in world components, what it keeps, and its vector part as p's
 * components along the turned axes x′, y′, z′, which is vec p turned by −2φ.
 */
export function passiveWorldFormulas(d: Derived, phi: number): readonly RotationTex[] {
  return [
    { key: 'passive', tex: `q^{-1}\\,p\\,q = ${S(texQuat(d.qInvPq, 3))}` },
    {
      key: 'passiveKept',
      tex:
        `\\begin{aligned}(q^{-1}p\\,q)_0 &= ${S(texNumber(d.qInvPq.w, 3))} = p_0 = ${P(texNumber(d.p.w, 3))}\\\\` +
        "\\operatorname{vec}(q^{-1}p\\,q) &= (\\vec p\\cdot x',\\ \\vec p\\cdot y',\\ \\vec p\\cdot z')\\\\" +
        `&= R_{\\vec n}(-2\\varphi)\\operatorname{vec} p,\\ \\ -2\\varphi = ${texDegrees(-2 * phi)}\\end{aligned}`,
    },
  ];
}

/**
 * The passive counterpart of (6.28) in q's frame: e^{−kφ} j = j e^{kφ}, so the j-part turns by
 * e^{+k 2φ}, the other way from q p q⁻¹, and the (w, z) part stays.
 */
export function passiveFrameFormula(view: RotationView, phi: number): RotationTex {
  const f = view.frame;
  const p03 = texPolarPart(f.p03, f.theta03, P, 3, (a) => P(texTurn(a)));
  const p2 = P(texNumber(f.p2, 3));
  return {
    key: 'passiveFrame',
    tex:
      '\\begin{aligned}q^{-1}p\\,q &= e^{-k\\varphi}\\,(|p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2)\\,e^{k\\varphi}\\\\' +
      '&= |p_{03}|\\,e^{k\\theta_{03}} + j\\,p_2\\,e^{k\\,2\\varphi}\\\\' +
      `&= ${p03} + j\\,${p2}\\,${Q(`e^{k\\,${texTurn(2 * phi, false)}}`)}\\\\` +
      `&= ${S(texQuat(view.framePassive, 3))}\\end{aligned}`,
  };
}
