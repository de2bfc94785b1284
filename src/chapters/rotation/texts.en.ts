import type { ChapterMetaKeys } from '../../i18n';

/** The rotation chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.rotation.alt':
    'Arrows from the origin: q (green), p (blue) and q p q⁻¹ (red). q p q⁻¹ sweeps a translucent cone about the axis n of q, and its tip runs on a circle of the cylinder about n. In the two-step mode an orange arrow p q⁻¹ shows the halfway point; the comparison adds q⁻¹ p and q⁻¹ p q.',
  'rotation.label.qpqInv': 'q p q⁻¹',
  'rotation.label.pqInv': 'p q⁻¹',
  'rotation.label.qInvP': 'q⁻¹ p',
  'rotation.label.qInvPq': 'q⁻¹ p q',
  'rotation.toggle.cone': 'cone swept by q p q⁻¹',
  'rotation.toggle.trace': 'trace of the tip',
  'rotation.toggle.circle': 'whole circle',
  'rotation.toggle.compare': 'compare with q⁻¹ p and q⁻¹ p q',
  'rotation.steps.legend': 'At once or in two steps',
  'rotation.steps.direct': 'At once',
  'rotation.steps.one': 'Step 1: p q⁻¹',
  'rotation.steps.two': 'Step 2: q (p q⁻¹)',
  'rotation.steps.back': 'Previous step',
  'rotation.steps.next': 'Next step',
  'rotation.steps.status0': 'q p q⁻¹ at once: the arrow turns by 2φ about n.',
  'rotation.steps.status1':
    'Step 1 of 2, p → p q⁻¹: q⁻¹ on the right turns the part perpendicular to n by +φ, and the tip slides along the cylinder.',
  'rotation.steps.status2':
    'Step 2 of 2, p q⁻¹ → q (p q⁻¹): q on the left turns it by another +φ and slides it back to the height of p.',
  'rotation.readout.pqInv': 'p q⁻¹ (after step 1)',
  'rotation.readout.qpqInv': 'q p q⁻¹',
  'rotation.readout.qInvP': 'q⁻¹ p (turns by −φ)',
  'rotation.readout.qInvPq': 'q⁻¹ p q (turns by −2φ)',
  'rotation.readout.p0': 'scalar part p₀',
  'rotation.readout.r0': 'scalar part (q p q⁻¹)₀',
  'rotation.readout.kept': 'equal for every φ: q p q⁻¹ keeps the scalar part of p',
  'rotation.table.caption': 'What each product does to p, measured about n',
  'rotation.table.product': 'product',
  'rotation.table.turn': 'turn',
  'rotation.table.along': 'along n',
  'rotation.table.scalar': 'scalar',
  'rotation.table.start': 'p (start)',
  'rotation.table.note':
    'Turn: how far the part perpendicular to n has turned from that of p, in (−180°, 180°]; 2φ is taken modulo 360°.',
  'rotation.degenerate.onAxis':
    '$\\vec p$ lies on the axis n: the cone has shrunk to a line and q p q⁻¹ does not move at all, whatever φ is. There is nothing perpendicular to n to turn.',
  'rotation.degenerate.pScalar':
    'p = ±1 has no vector part: there is nothing to rotate, and q p q⁻¹ = p.',
  'rotation.degenerate.qScalar':
    'q = ±1 (φ = 0° or 180°): the rotation angle 2φ is 0° or 360°, so q p q⁻¹ = p.',
  'rotation.try':
    'Press “Play φ”, or drag φ, and watch the red arrow q p q⁻¹. Then press “Next step” to make the same rotation in two moves, and tick “compare with q⁻¹ p and q⁻¹ p q” to add those two products.',
  'rotation.predict':
    'Before you press “Play φ”: when the quaternion angle φ goes from 0° to 90°, how far round the axis n will q p q⁻¹ go?',
  'rotation.reveal': 'Show the answer',
  'rotation.answer':
    'Half a turn, 180°: the rotation angle is 2φ, twice the quaternion angle. At φ = 180° the arrow is back where it started, although q is now −1.',
  'rotation.notice':
    'The arrow sweeps a cone with its apex at the origin, and its tip runs on one circle of the cylinder about n, at the height of p. Its length, its height along n and the scalar part never change: compare p₀ with (q p q⁻¹)₀ in the numbers.',
  'rotation.why':
    'Each multiplication moves p on the cylinder about n. q⁻¹ on the right turns the part perpendicular to n by +φ and turns the (w, n) part (the scalar part with the height along n) by −φ, so p q⁻¹ slides along the cylinder and its scalar part changes. q on the left turns the perpendicular part by another +φ but turns the (w, n) part by +φ, back to where it was. Together the perpendicular part has turned by 2φ and everything else is as in p. With q⁻¹ on the left (q⁻¹ p, then q⁻¹ p q) every turn goes the other way.',
  'rotation.formulas.world': 'The product itself, with the current numbers:',
  'rotation.formulas.frame':
    'The article’s computation, in the [[qframe|q-frame]] (n along k and p with no i-part; choose “q-frame” to see the scene in it: n then points up the labelled z-axis and p lies in the yz-plane). There p = |p₀₃| $e^{k\\theta_{03}}$ + j p₂, with [[p03|p₀₃]] = p₀ + k p₃ the (w, z) part of p and [[theta03|θ₀₃]] its angle:',
  'rotation.formulas.steps': 'The two steps in the same frame:',
  // The two steps on the 2+2 planes (StepsFigure): the half angle made visible.
  'rotation.planes.figure': 'The two steps on the 2+2 planes, in the q-frame',
  'rotation.planes.wzTitle': '(w, z): the scalar part and the height along n',
  'rotation.planes.xyTitle': '(x, y): the part across n',
  'rotation.planes.wzLabel': 'The (w, z) plane of p, p q⁻¹ and q p q⁻¹ in the q-frame',
  'rotation.planes.xyLabel': 'The (x, y) plane of p, p q⁻¹ and q p q⁻¹ in the q-frame',
  'rotation.planes.describe': 'p: {p}. p q⁻¹: {pqInv}. q p q⁻¹: {qpqInv}.',
  'rotation.planes.pointAt': 'angle {angle}, radius {radius}',
  'rotation.planes.atOrigin': 'at the origin (no angle)',
  'rotation.planes.wzCaption':
    'Step 1 turns (w, z) by −φ = {one}; step 2 turns it back by +φ = {two}. The scalar part and the height along n are those of p again.',
  'rotation.planes.xyCaption':
    'Step 1 turns (x, y) by +φ = {one}, step 2 by another +φ = {two}: 2φ = {sum} in all.',
  'rotation.planes.wzNone':
    'p has no (w, z) part in the q-frame (p₀ = 0 and p is perpendicular to n): nothing turns in this plane.',
  'rotation.planes.xyNone':
    'The vector part of p lies along n: nothing turns in the (x, y) plane, and q p q⁻¹ = p.',
  'rotation.planes.halfAngle':
    'Each step turns each plane by φ. In (w, z) the two turns cancel; in (x, y) they add up to 2φ. That is why q = cos φ + n sin φ carries half the angle of the rotation it makes.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'rotation'>, string> {}
}
