import type { ChapterMetaKeys } from '../../i18n';

/** The unit chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.unit.alt':
    'The unit ball drawn as a wire sphere, with the arrow of the vector part of q (green) inside it on the diameter through the axis n, p (blue) and the rotated q p q⁻¹ (red). With −q shown: the arrow −q (yellow-green) at the opposite point, a wire ball marking (−q) p (−q)⁻¹ on the tip of q p q⁻¹, and the products qp and (−q) p pointing opposite ways.',
  'unit.label.negQ': '−q',
  'unit.label.conj': 'q p q⁻¹',
  'unit.label.negConj': '(−q) p (−q)⁻¹',
  'unit.label.negQp': '(−q) p',
  'unit.toggle.sphere': 'boundary of the unit ball',
  'unit.toggle.diameter': 'the diameter along n',
  'unit.negate.legend': 'q and −q',
  'unit.negate.show': 'Show −q beside q',
  'unit.negate.halfTurn': 'Add 180° to φ: φ → {result}',
  'unit.negate.hint': 'φ + 180° turns q into −q: the opposite point of the ball.',
  'unit.readout.radius': '$|\\vec q|$, the distance from the centre of the ball',
  'unit.readout.scalar':
    'q₀ = ±√(1 − $|\\vec q|^2$): the point of the ball gives its size, q itself its sign',
  'unit.readout.axis': 'n = $\\vec q / |\\vec q|$ (5.1)',
  'unit.readout.axisUndefined': 'undefined ($\\vec q = 0$)',
  'unit.readout.axisFlipped':
    'This is −n, because sin φ < 0: (5.1) reads q as cos(−φ) + (−n) sin(−φ), which is the same quaternion.',
  'unit.readout.negQ': '−q = −q₀ − q₁i − q₂j − q₃k, at the opposite point of the ball',
  'unit.readout.otherSign': '−q̄ = −q₀ + q₁i + q₂j + q₃k, over the same point of the ball',
  'unit.readout.sameRotation': 'The same rotation',
  'unit.readout.conjDifference': 'largest difference between q p q⁻¹ and (−q) p (−q)⁻¹',
  'unit.readout.differentProducts': 'Different products',
  'unit.readout.productSum': 'largest component of qp + (−q) p, since (−q) p = −qp',
  'unit.readout.showNegHint': 'Press “Show −q beside q” to compare.',
  'unit.degenerate.noAxis':
    'q = ±1: $\\vec q = 0$, so n = $\\vec q / |\\vec q|$ is undefined (0 / 0). Every axis gives the same q, and the rotation q p q⁻¹ does nothing.',
  'unit.figure.title': '3+1: the scalar part beside the ball',
  'unit.figure.alt':
    'The unit circle of the plane spanned by 1 and n: q₀ = cos φ up and sin φ across. q is the point at the angle φ = {phi} from the q₀ axis; its height is q₀ = {q0} and its distance from the centre of the ball, the length of the vector part of q, is {r}.',
  'unit.figure.scalar': '$|\\vec q|$ = {r},  q₀ = ±√(1 − $|\\vec q|^2$) = {q0}',
  'unit.figure.choice':
    'The point of the ball fixes q₀ only up to its sign. The other choice is −q̄ = −q₀ + q₁i + q₂j + q₃k (the hollow ring), with q₀ = {other}: the same point of the ball, the other sign of q₀. It is minus the conjugate of q, and it rotates the other way, by −2φ.',
  'unit.figure.negate':
    '−q = −q₀ − q₁i − q₂j − q₃k (yellow-green), with q₀ = {q0}: the opposite point of the circle (φ + 180°) and the opposite point of the ball. It makes the same rotation as q.',
  'unit.try':
    'Drag φ or press “Play φ”: the point [[vec|$\\vec q$]] slides along the diameter of the ball through n, and beside the ball q runs round the unit circle with its scalar part q₀. Then show −q and press “Add 180° to φ”.',
  'unit.predict':
    'Before you press “Add 180° to φ”: where will the arrow q go, and will q p q⁻¹ move?',
  'unit.reveal': 'Show the answer',
  'unit.answer':
    'q jumps to the opposite point of the ball and q₀ changes sign: φ + 180° gives −q. But q p q⁻¹ stays exactly where it was, because −q makes the same rotation. Only the product qp turns round, into −qp.',
  'unit.notice':
    'A unit quaternion has four components but only three are free: its vector part $\\vec q$ can be any point of the unit ball, and then q₀ is fixed up to its sign. On the boundary sphere q₀ = 0 and q is a pure vector; at the centre q = ±1. q and −q sit at opposite points of the ball with opposite q₀.',
  'unit.why':
    'Because |q|² = q₀² + q₁² + q₂² + q₃² = 1 (6.1), no component is larger than 1, so there is an angle φ with q₀ = cos φ and $|\\vec q|$ = |sin φ|. Dividing $\\vec q$ by its length gives its direction n, and then q = cos φ + n sin φ (6.31). At q = ±1 the length is 0 and there is nothing to divide: every n will do. In q p q⁻¹ the factor q appears twice, so its sign cancels; in qp it appears once, so the sign stays.',
  'unit.formulas.negation': 'q beside −q, with the current numbers:',
} as const;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'unit'>, string> {}
}
