import type { ChapterMetaKeys } from '../../i18n';

/** The planes chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.planes.alt':
    'Three arrows from the origin, q (green), p (blue) and qp (red), shown in the chosen frame with the axis n, the path of qp and the unit circle of the (x, y) plane. Two flat panels show the (w, z) and (x, y) parts of the same three quaternions.',
  'planes.frameWorld': 'world frame',
  'planes.frameQ': 'q-frame',
  'planes.frameP': 'p-frame',
  'planes.figure': 'The 2+2 planes of q, p and qp in the {frame}',
  'planes.wzTitle': '(w, z) plane: w + k z',
  'planes.xyTitle': '(x, y) plane: x + k y',
  'planes.wzLabel':
    'The (w, z) plane in the {frame}: the parts w + k z of q, p and qp as points, with the unit circle, the path of qp and the arc from p to qp.',
  'planes.xyLabel':
    'The (x, y) plane in the {frame}: the parts x + k y of q, p and qp as points, with the unit circle, the path of qp and the arc from p to qp.',
  'planes.describe': 'q: {q}. p: {p}. qp: {qp}. qp’s part is p’s turned by {turn}.',
  'planes.pointAt': 'angle {angle}, radius {radius}',
  'planes.atOrigin': 'at the origin (no angle)',
  'planes.noAngle': 'no angle',
  'planes.turnCaption': 'qp is p turned by {turn}; φ = {phi}',
  'planes.turnNone': 'p has no part in this plane, so there is no angle to compare.',
  'planes.path': 'whole path of qp',
  'planes.frameNote':
    'This chapter opens in the [[qframe|q-frame]], where (6.18) can be seen directly. The switch shows the same planes in the world or in the p-frame, where the law need not hold.',
  'planes.readoutHeading': 'Components in the {frame}',
  'planes.plane': 'plane',
  'planes.argP': 'arg p',
  'planes.argQp': 'arg qp',
  'planes.turned': 'turned by',
  'planes.checkHolds': 'Both planes turned by φ = {phi}, as (6.18) says.',
  'planes.checkQFrame':
    'In the q-frame each plane in which p has a part turns by φ = {phi}; here p has no part in one of them, so that plane has no angle.',
  'planes.checkOther':
    'In this frame the planes turned by {wz} and {xy}, which need not equal φ = {phi}. Switch to the q-frame, where q = exp(kφ), to see both turn by φ.',
  'planes.zeroPart':
    'p has no {plane} part in this frame (it is 0), so that plane has no angle; in the q-frame qp’s part there is 0 too.',
  'planes.signNote':
    'Signs: the (x, y) part is written x + k y and stands to the left of i, as in q = q₀₃ + q₁₂ i. Then left multiplication by exp(kφ) multiplies both parts by exp(kφ), and both angles grow by +φ. Written to the right of i instead, as i |p₁₂| exp(−kθ₁₂), the angle changes sign; this is why (6.18) shows j p₂ exp(−kφ), which is the same turn by +φ.',
  'planes.equivNote': '≡ means equal up to whole turns of 360°.',
  'planes.lawHeading': 'In the q-frame',
  'planes.try':
    'Press “Play φ” and watch the two panels: the red point runs round a circle in each. Then switch to the world and back to the q-frame, and change the axis of p.',
  'planes.predict':
    'Before you press “Play φ” in the q-frame: in which of the two planes will qp turn faster?',
  'planes.reveal': 'Show the answer',
  'planes.answer':
    'In neither: both parts of qp turn at exactly the rate of φ, by the same angle φ. Only the radii differ: |p₀₃| in the (w, z) plane, |p₁₂| in the (x, y) plane.',
  'planes.notice':
    'In the q-frame q is a point of the unit circle in the (w, z) plane at angle φ and sits at the origin of the (x, y) plane. The red point qp is the blue point p turned by φ in both planes, so the trace is an arc of a circle about the origin in each. In the world frame the same product traces curves that are not circles.',
  'planes.why':
    'In the q-frame q = cos φ + k sin φ = exp(kφ) is a “complex number” with k as its imaginary unit. A quaternion splits as p = p₀₃ + p₁₂ i, where both parts, p₀₃ = p₀ + k p₃ and p₁₂ = p₁ + k p₂, are built from 1 and k alone, so they commute with exp(kφ). Hence qp = exp(kφ) p₀₃ + (exp(kφ) p₁₂) i: multiplying by q multiplies each part by exp(kφ), which turns it by φ. In 3D this is the turn of $\\vec p$ about q’s axis, with the slide along the axis that the cylinder shows.',

  // The split of a quaternion into its two planes, before the formulas that use it.
  'planes.split':
    'Each quaternion splits into two “complex numbers” with k as the imaginary unit: its (w, z) part [[p03|p₀₃]] = p₀ + k p₃ and its (x, y) part p₁₂ = p₁ + k p₂, so that p = p₀₃ + p₁₂ i; (6.7) writes the same for q. In polar form p₀₃ = |p₀₃| $e^{k\\theta_{03}}$, where [[theta03|θ₀₃]] is its angle in the (w, z) plane, and p₁₂ has the angle θ₁₂ in the (x, y) plane (6.8). For qp the two angles are called ψ₀₃ and ψ₁₂.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'planes'>, string> {}
}
