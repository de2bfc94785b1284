import type { ChapterMetaKeys } from '../../i18n';

/** The algebra chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.algebra.alt':
    'A 3D view. For the product formula: u = q (green) and v = p (blue), the three vector terms u₀v, v₀u and [u, v] placed head to tail, and their sum, the vector part of uv (red), from the origin. For the rotated basis: the arrows i′, j′, k′, the axis they were turned about, and a red marker at the computed product i′j′.',
  'algebra.scene.u': 'u = q',
  'algebra.scene.v': 'v = p',
  'algebra.scene.uv': 'vec(uv)',
  'algebra.scene.axis': 'rotation axis',
  'algebra.table.row': 'Left factor (row)',
  'algebra.table.column': 'Right factor (column)',
  'algebra.table.caption': 'Multiplication table of 1, i, j, k: the row times the column',
  'algebra.table.corner': 'row times column',
  'algebra.table.captionJpl': 'JPL’s table',
  'algebra.table.captionJplHow': 'of 1, i, j, k: the row ⊗ the column',
  'algebra.rule.one': '1 changes nothing, on either side.',
  'algebra.rule.square': 'Each of i, j, k squares to −1 (4.1.1).',
  'algebra.rule.cyclic':
    'The factors follow the cycle i → j → k → i, so the sign is plus and the answer is the third unit (4.1).',
  'algebra.rule.anticyclic':
    'The factors go against the cycle i → j → k → i, so the sign is minus (4.1).',
  'algebra.rule.cyclicJpl':
    'The factors follow the cycle i → j → k → i, which in JPL’s table gives minus.',
  'algebra.rule.anticyclicJpl':
    'The factors go against the cycle i → j → k → i, which in JPL’s table gives plus.',
  'algebra.rule.swapped': 'Swap them and the sign flips: {swapped}.',
  'algebra.view.legend': '3D picture',
  'algebra.view.product': 'the product formula uv (5.2)',
  'algebra.view.basis': 'the rotated basis i′, j′, k′ (4.1.7–4.1.10)',
  'algebra.uvNote': 'Here u is q and v is p: set them with their angles and axes.',
  'algebra.turn': 'Turn i, j, k towards i′, j′, k′',
  'algebra.turnInput': 'Turn, percent',
  'algebra.scale': 'Length s of a = s·q (for the inverse)',
  'algebra.scaleInput': 's, the length of a',
  'algebra.scalarLine':
    'The scalar terms on a number line: u₀v₀, then −(u, v) added to it, ending at the scalar part of uv.',
  'algebra.readout.u': 'u = q',
  'algebra.readout.v': 'v = p',
  'algebra.readout.uv': 'uv, the sum of the five terms',
  'algebra.readout.uvJpl': '{product}, the sum of the five terms',
  'algebra.jplNote':
    'In JPL’s product $i \\otimes j = -k$, and $u \\otimes v$ is Hamilton’s vu. So the same four numbers, Hamilton’s uv, are JPL’s $v \\otimes u$, and JPL’s $u \\otimes v$ is Hamilton’s product with the factors swapped. The two differ only in the sign of the [[cross|vector product]] [u, v]; the other four terms are the same.',
  'algebra.scalarTerms': 'Scalar part: two numbers.',
  'algebra.vectorTerms': 'Vector part: three arrows, head to tail in the picture.',
  'algebra.basis.distance': 'Distance of the computed i′j′ from k′:',
  'algebra.basis.distanceJpl':
    "Distance of the computed $j' \\otimes i'$ (Hamilton’s i′j′) from k′:",
  'algebra.basis.rounding':
    'Not zero only because the article prints six digits: the basis is exact, the printed numbers are not.',
  'algebra.basis.rotation':
    'i′, j′, k′ are i, j, k turned by {angle} about the axis {axis}. A turned copy of i, j, k multiplies by the same table.',
  'algebra.basis.turned':
    'At {percent}% of the turn, i′j′ differs from k′ by {distance}: any turned copy of the basis keeps ij = k.',
  'algebra.basis.turnedJpl':
    "At {percent}% of the turn, $j' \\otimes i'$ differs from k′ by {distance}: any turned copy of the basis keeps JPL’s table, $i \\otimes j = -k$.",
  'algebra.inverse.title': 'Conjugate, norm and inverse (5.3)–(5.6)',
  'algebra.inverse.intro':
    'q has length 1, so its inverse is just its conjugate. To see the division by |a|², take a = s·q with s = {s}.',
  'algebra.inverse.check': 'a a⁻¹ differs from 1 by {miss}: the inverse undoes a.',
  'algebra.try':
    'Pick a row and a column in the table, then swap them. Then drag the φ and θ sliders in the controls and watch the three coloured arrows: together they always reach the red tip of $\\overrightarrow{uv}$, the [[vec|vector part]] of uv.',
  'algebra.predict':
    'Before you try it: set both axes equal (the preset “Parallel axes”). Which arrow of the product disappears?',
  'algebra.reveal': 'Show the answer',
  'algebra.answer':
    'The amber [[cross|[u, v]]]: the vector product of parallel vectors is zero. Then uv = vu, and the product works like a product of complex numbers.',
  'algebra.notice':
    'Swapping two different units flips the sign, but 1 commutes with everything. In the product formula only [u, v] notices the order of u and v; the other four terms are the same for vu.',
  'algebra.why':
    'Multiply (u₀ + u₁i + u₂j + u₃k)(v₀ + v₁i + v₂j + v₃k) term by term with the table. Products with 1 give u₀v₀, $u_0\\vec v$ and $v_0\\vec u$; squares give −u₁v₁ − u₂v₂ − u₃v₃ = −[[dot|(u, v)]], minus the scalar product; the mixed products like ij = k and ji = −k pair up into the vector product [[cross|[u, v]]]. Turning i, j, k together keeps their table, which is why the rotated basis multiplies in the same way.',
  'algebra.whyJpl':
    'With JPL’s table the mixed products change sign ($i \\otimes j = -k$, $j \\otimes i = k$), so they pair up into minus the [[cross|vector product]]: $u \\otimes v = u_0v_0 - (\\vec u, \\vec v) + u_0\\vec v + v_0\\vec u - [\\vec u, \\vec v]$. That is Hamilton’s formula for vu, as it must be.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'algebra'>, string> {}
}
