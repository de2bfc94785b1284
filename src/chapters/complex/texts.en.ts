import type { ChapterMetaKeys } from '../../i18n';

/** The complex chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.complex.alt':
    'The complex plane with the unit circle: the factors z₁ (green) and z₂ (blue), their product z₁z₂ (red), the arcs of their angles and the mirror images z̄₁, z̄₂.',
  'complex.point': 'Point {name}',
  'complex.pointRole': 'movable point',
  'complex.pointValue': '{name} = {value}; r = {r}, φ = {phi}',
  'complex.pointHelp':
    'Drag z₁ or z₂, or focus one and move it with the arrow keys (0.1 a press; with Shift 0.01). A factor stays within {max} of 0.',
  'complex.zoomIn': 'Zoom in',
  'complex.zoomOut': 'Zoom out',
  'complex.outside': '{name} is outside the view (r = {r}): zoom out to see it.',
  'complex.factor': 'Factor {name}',
  'complex.modulus': 'Modulus r of {name}',
  'complex.modulusInput': 'r of {name}',
  'complex.angle': 'Angle φ of {name}, degrees',
  'complex.angleInput': 'φ of {name} in degrees',
  'complex.presets': 'Try z₂ =',
  'complex.presetI': 'i (a quarter turn)',
  'complex.presetMinusOne': '−1 (a half turn)',
  'complex.presetConjugate': 'z̄₁ (the mirror of z₁)',
  'complex.showConjugates': 'conjugates z̄₁, z̄₂',
  'complex.showEuler': '$e^{i\\varphi_1}$ on the unit circle, with cos φ₁ and sin φ₁',
  'complex.rule': 'By the rule (2.7): r₁r₂ = {r}, φ₁ + φ₂ = {phi}.',
  'complex.wrapped': 'φ₁ + φ₂ = {sum} points the same way as {wrapped}: a full turn is 360°.',
  'complex.zero':
    'A factor is 0: it has no angle, and the product is 0 whatever the other factor is.',
  'complex.try':
    'Drag the green point z₁ and the blue point z₂, or set their modulus r (the distance from 0) and angle φ with the sliders. Watch the red point z₁z₂.',
  'complex.predict': 'Before you press “i (a quarter turn)”: where will z₁z₂ go when z₂ = i?',
  'complex.reveal': 'Show the answer',
  'complex.answer':
    'To z₁ turned a quarter turn counter-clockwise, at the same distance from 0: i has r = 1 and φ = 90°, so it only turns.',
  'complex.notice':
    'The red distance is always the green one times the blue one, and the red arc is the green arc followed by the blue one. A factor on the unit circle (r = 1) does not stretch anything: it only turns. The mirror image z̄ across the real axis has the opposite angle, so z z̄ has angle 0 and lies on the positive real axis, at |z|².',
  'complex.why':
    'Writing z = r(cos φ + i sin φ) and multiplying out with i² = −1 gives r₁r₂(cos(φ₁ + φ₂) + i sin(φ₁ + φ₂)) by the addition formulas of sine and cosine. That is why multiplying by z stretches the whole plane by r and turns it by φ about 0, and why $e^{i\\varphi}$ is a fair name for cos φ + i sin φ: angles add the way exponents do.',
  'complex.bridge':
    'Keep this picture: a unit factor turns the plane by its angle. A unit quaternion cos φ + n sin φ does the same, turning two planes at once by φ; the later chapters show which planes.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'complex'>, string> {}
}
