import type { ChapterMetaKeys } from '../../i18n';

/** The rotation chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.rotation.alt':
    'Arrows from the origin: q (green), p (blue) and q p q⁻¹ (red). q p q⁻¹ sweeps a translucent cone about the axis n of q, and its tip runs on a circle of the cylinder about n. In the two-step mode an orange arrow p q⁻¹ shows the halfway point; the comparison adds q⁻¹ p and q⁻¹ p q.',
  'chapter.rotation.altPassive':
    'Arrows from the origin: q (green) and p (blue), which stays put, and the frame turned by q: three arrows x′, y′, z′ that turn by 2φ about the axis n of q as φ changes. p’s coordinates in that frame are q⁻¹ p q; the comparison adds the active turns q⁻¹ p q and q p q⁻¹ as arrows.',
  'rotation.label.qpqInv': 'q p q⁻¹',
  'rotation.label.pqInv': 'p q⁻¹',
  'rotation.label.qInvP': 'q⁻¹ p',
  'rotation.label.qInvPq': 'q⁻¹ p q',
  'rotation.toggle.cone': 'cone swept by q p q⁻¹',
  'rotation.toggle.trace': 'trace of the tip',
  'rotation.toggle.circle': 'whole circle',
  'rotation.toggle.compare': 'compare with q⁻¹ p and q⁻¹ p q',
  'rotation.toggle.comparePassive': 'draw the active turns q⁻¹ p q (−2φ) and q p q⁻¹ (+2φ)',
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
  'rotation.readout.pqInvWhat': 'after step 1',
  'rotation.readout.qInvPWhat': 'turns by −φ',
  'rotation.readout.qInvPqWhat': 'turns by −2φ',
  'rotation.readout.passiveWhat': 'p in the frame turned by q',
  'rotation.readout.activeWhat': 'active: p turned by +2φ',
  'rotation.readout.p0': 'scalar part p₀',
  'rotation.readout.r0': 'scalar part ({product})₀',
  'rotation.readout.kept': 'equal for every φ: {product} keeps the scalar part of p',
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
  // The passive sense (sense=passive): q turns the frame, and q⁻¹ p q reads p in it.
  'rotation.passive.note':
    'Passive sense: here q turns the frame, not p. The axes x′, y′, z′ are x, y, z turned by q, by 2φ about n, while p stays where it is. q⁻¹ p q gives the coordinates of p in that turned frame: its vector part is (p·x′, p·y′, p·z′). This is the same as the active turn by q⁻¹, by −2φ: when the frame turns one way, p seen from it turns the other.',
  'rotation.passive.steps':
    'Passive sense: the frame turns by q all at once, so there are no steps to take here. The planes below split q⁻¹ p q into p → q⁻¹ p → (q⁻¹ p) q.',
  'rotation.passive.try':
    'Press “Play φ”, or drag φ, and watch the axes x′, y′, z′ turn about n while the blue arrow p stays put. Follow the numbers q⁻¹ p q: they are p measured along the turning axes. Tick “draw the active turns” to see q⁻¹ p q as an arrow of its own.',
  'rotation.passive.predict':
    'Before you press “Play φ”: when φ goes from 0° to 90°, how far round n does the frame turn, and which way do the coordinates of p turn?',
  'rotation.passive.answer':
    'The frame turns by 2φ, half a turn at φ = 90°, just as q p q⁻¹ would turn an arrow. The coordinates q⁻¹ p q turn by −2φ, the other way: the turn column of the table says so.',
  'rotation.passive.notice':
    'p does not move; only the frame does. The three axes turn together about n and stay at right angles to one another, so the coordinates of p change but its length and its height along n do not, and the scalar part of q⁻¹ p q stays p₀.',
  'rotation.passive.why':
    'The axis x′ is q $e_x$ q⁻¹, and turning two vectors together keeps their dot product. Turning p and x′ both by q⁻¹ gives $\\vec p\\cdot x^{\\prime} = \\operatorname{vec}(q^{-1}p\\,q)\\cdot e_x$: the first component of q⁻¹ p q is the component of p along x′, and likewise for y′ and z′. So reading p in the frame turned by q is the same as turning p by q⁻¹, that is by −2φ about n.',
  'rotation.passive.formulas.world':
    'The product itself, with the current numbers; its vector part lists the components of p along x′, y′ and z′:',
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
  'rotation.planes.passiveFigure': 'The two steps of q⁻¹ p q on the 2+2 planes, in the q-frame',
  'rotation.planes.passiveWzLabel': 'The (w, z) plane of p, q⁻¹ p and q⁻¹ p q in the q-frame',
  'rotation.planes.passiveXyLabel': 'The (x, y) plane of p, q⁻¹ p and q⁻¹ p q in the q-frame',
  'rotation.planes.passiveDescribe': 'p: {p}. q⁻¹ p: {mid}. q⁻¹ p q: {end}.',
  'rotation.planes.passiveWzCaption':
    'q⁻¹ on the left turns (w, z) by −φ = {one}; q on the right turns it back by +φ = {two}. The scalar part and the height along n are those of p again.',
  'rotation.planes.passiveXyCaption':
    'q⁻¹ on the left turns (x, y) by −φ = {one}, q on the right by another −φ = {two}: −2φ = {sum} in all.',
  'rotation.planes.passiveXyNone':
    'The vector part of p lies along n: nothing turns in the (x, y) plane, and q⁻¹ p q = p.',
  'rotation.planes.passiveHalfAngle':
    'Each factor turns each plane by φ. In (w, z) the turns cancel; in (x, y) they add up to −2φ, against the frame’s 2φ.',
  'rotation.planes.halfAngle':
    'Each step turns each plane by φ. In (w, z) the two turns cancel; in (x, y) they add up to 2φ. That is why q = cos φ + n sin φ carries half the angle of the rotation it makes.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'rotation'>, string> {}
}
