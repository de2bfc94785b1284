import type { ChapterMetaKeys } from '../../i18n';

/** The matrices chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.matrices.alt':
    'The three matrix forms of q with the current numbers: the 3×3 rotation matrix, the 2×2 complex matrix and the 4×4 real matrix, and the matrix products that equal qp.',
  'matrices.citePreamble': 'preamble',
  'matrices.section.rotation': 'The rotation matrix M(n, α), with α = 2φ',
  'matrices.section.complex': 'The 2×2 complex form',
  'matrices.section.real': 'The 4×4 real form',
  'matrices.section.product': 'Matrix products are quaternion products',
  'matrices.withValues':
    'For the current q: n is its axis, and α = 2φ is the rotation it makes (φ is the quaternion angle). R(q) is the same rotation computed from the four components of q instead.',
  'matrices.applyIntro':
    'The matrix turns [[vec|$\\vec p$]], the vector part of p, exactly as the conjugation q p q⁻¹ does:',
  'matrices.applyIntroJpl':
    'The matrix turns [[vec|$\\vec p$]], the vector part of p, exactly as the conjugation $q^{-1} \\otimes p \\otimes q$ does (JPL’s way of writing Hamilton’s q p q⁻¹):',
  'matrices.productIntro':
    'Multiply the matrix of q by the matrix of p, and you get the matrix of qp: entry by entry, up to rounding.',
  'matrices.productIntroJpl':
    'Multiply the matrix of q by the matrix of p, and you get the matrix of $p \\otimes q$ (Hamilton’s qp): entry by entry, up to rounding.',
  'matrices.jplNote':
    'In JPL’s product $q \\otimes p$ is Hamilton’s p q, so the matrices change roles. The 4×4 matrix of q multiplies by q on the left in Hamilton’s product ($p \\mapsto qp$), which in JPL’s is multiplying by q on the right ($p \\mapsto p \\otimes q$). So [q][p] is the matrix of $p \\otimes q$, and JPL’s $q \\otimes p$ is [p][q], with the matrix of p on the left.',
  'matrices.orderNote':
    'Rows and columns in the order (x, y, z, w): the matrix takes the components of p, written w-last, to those of the product, also w-last. It is the w-first matrix with its rows and columns rearranged.',
  'matrices.largestDifference': 'Largest difference:',
  'matrices.check.rotation': 'M(n, 2φ) against R(q)',
  'matrices.check.apply': '$M\\vec p$ against q p q⁻¹',
  'matrices.check.applyJpl': '$M\\vec p$ against $q^{-1} \\otimes p \\otimes q$',
  'matrices.check.complex': '2×2: [q][p] against [qp]',
  'matrices.check.complexJpl': '2×2: $[q][p]$ against $[p \\otimes q]$',
  'matrices.check.real': '4×4: [q][p] against [qp]',
  'matrices.check.realJpl': '4×4: $[q][p]$ against $[p \\otimes q]$',
  'matrices.checksNote':
    'Each is the largest difference of any entry. Around 10⁻¹⁶ is the rounding of double-precision numbers: the two ways agree exactly.',
  'matrices.try':
    'Drag φ and θ, or turn the axes, and watch every entry change while the four differences stay at rounding level.',
  'matrices.predict':
    'Before you try it: set φ = 180°, so that q = −1. What do the 3×3, the 2×2 and the 4×4 matrices become?',
  'matrices.reveal': 'Show the answer',
  'matrices.answer':
    'The 3×3 matrix is the identity: a rotation by 2φ = 360° does nothing. The 2×2 and 4×4 matrices are minus the identity. The rotation matrix cannot tell q from −q; the other two can.',
  'matrices.notice':
    'Nine numbers of the 3×3 matrix come from four numbers of q. The first column of the 4×4 form is q itself, and every other column is q multiplied by i, j or k. The determinant of the 2×2 form is |q|², which is 1 here.',
  'matrices.noticeWLast':
    'Nine numbers of the 3×3 matrix come from four numbers of q. In the order (x, y, z, w) the last column of the 4×4 form is q itself, and the other columns are q multiplied by i, j and k. The determinant of the 2×2 form is |q|², which is 1 here.',
  'matrices.why':
    'The 4×4 matrix is what multiplying by q on the left does to the four components of p, so multiplying two such matrices is multiplying the quaternions. The 2×2 form packs the same numbers into complex entries. The 3×3 matrix describes v ↦ q v q⁻¹ instead, which uses q twice: that is where the angle 2φ comes from, and why q and −q give the same matrix.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'matrices'>, string> {}
}
