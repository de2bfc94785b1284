import type { ChapterMetaKeys } from '../../i18n';

/** The example chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.example.alt':
    'The worked example of §7 as a list of steps, each with its formula and its numbers to six decimals.',
  'example.problem':
    'The problem: turn the point of the unit sphere in the direction (1, 2, 3) about the axis (−1, 1, 1). The article takes q = cos 70° + n sin 70° and computes q⁻¹(pq). Every number below is computed live by the same code as the rest of the explorer.',
  'example.step.normalise': 'Make both directions unit vectors',
  'example.step.p': 'The point as a pure quaternion (its own angle is 90°)',
  'example.step.q': 'The quaternion of the axis, with φ = {phi}',
  'example.step.qInv': 'Its inverse: for a unit quaternion, just the conjugate',
  'example.step.pq': 'First product: p q',
  'example.step.result': 'Second product: q⁻¹ (p q)',
  'example.step.check': 'What this did to p',
  'example.article.pq': 'The article rounds this to −0.58 − 0.05i − 0.4j + 0.71k.',
  'example.article.result':
    'The article prints −0.93i − 0.179j + 0.312k. −0.93 and 0.312 are this result rounded, but −0.179 is a second slip of the article, not rounding: −0.176878 rounds to −0.177.',
  'example.scalarZero':
    'The scalar part is 0 up to rounding ({w}): the answer is a pure quaternion again, a point of space, and its length is {length}, so it is still on the unit sphere.',
  'example.turn':
    'q⁻¹ p q turned p by {turn} about n (the right-hand rule: counter-clockwise seen from the tip of n is positive). The size of the turn is 2φ = {twoPhi}, twice the quaternion angle.',
  'example.turnConjugated': 'The usual order q p q⁻¹ turns the other way: by {turn} about n.',
  'example.angle.legend': 'Quaternion angle φ of q',
  'example.angle.article': 'φ = 70°, as in the article (a 140° rotation)',
  'example.angle.meant': 'φ = 35°: the 70° rotation that was meant',
  'example.send': 'Open this rotation in 3D',
  'example.sendHint':
    'Opens the chapter “Rotation q p q⁻¹” with this q and p. It draws q p q⁻¹, which turns the opposite way from the article’s q⁻¹(pq).',
  'example.note.halfArticle':
    'Watch the angle. The problem asks for 70°, and the article puts φ = 70° into q. But q p q⁻¹ rotates by 2φ, so this q rotates by 140°, not 70°.',
  'example.note.halfMeant':
    'With φ = {phi} the rotation is 2φ = {twoPhi}: the turn the problem asked for.',
  'example.note.direction':
    'The order matters too: q⁻¹ p q turns by {back}, the opposite way from q p q⁻¹, which turns by {forward}. Both are rotations about n; they are inverse to each other.',
  'example.try':
    'Read the steps top to bottom, then switch φ to 35° and watch every number change. Finally open the rotation in 3D.',
  'example.predict':
    'Before you switch to φ = 35°: will the answer’s scalar part still be 0, and by how much will p turn?',
  'example.reveal': 'Show the answer',
  'example.answer':
    'The scalar part stays 0 for every φ, because p is a pure quaternion and conjugation keeps the scalar part. The turn becomes 2 × 35° = 70°, now the turn the problem asked for.',
  'example.notice':
    'pq alone is not a point: it has a scalar part (−0.58 when φ = 70°). Only the second multiplication by q⁻¹ brings the scalar part back to 0 and returns a point on the sphere, at the same angle from the axis as p.',
  'example.why':
    'Multiplying by q on one side turns the part of p across the axis by φ, and at the same time turns the part along the axis together with the scalar part by φ in the (w, n) plane: that is where the scalar part of pq comes from. The matching factor on the other side turns the part across the axis by another φ and turns the (w, n) part back, so the scalar part is 0 again. Two turns by φ make the rotation by 2φ, which is why a rotation by α uses the quaternion angle α/2.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'example'>, string> {}
}
