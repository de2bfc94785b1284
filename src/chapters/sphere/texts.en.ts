import type { ChapterMetaKeys } from '../../i18n';

/** The 3-sphere chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.sphere.alt':
    'The unit quaternions in stereographic projection from −1 into 3-space: 1 at the origin, the pure unit quaternions on a faint unit sphere, −1 at infinity. q (green) on its line along n, p (blue) and qp (red) on the white circle, p’s Hopf fibre, and a field of coloured fibres, each a circle linked once with every other.',
  'sphere.label.qLine': 'cos t + n sin t',
  'sphere.toggle.sphere': 'pure unit quaternions (the unit sphere)',
  'sphere.toggle.qLine': 'q’s great circle (the line along n)',
  'sphere.field.legend': 'Field of fibres',
  'sphere.field.count': 'Fibres in the field',
  'sphere.field.side': 'Which fibres',
  'sphere.field.left': 'Left: (cos t + n sin t) x',
  'sphere.field.right': 'Right: x (cos t + n sin t)',
  'sphere.field.hintLeft':
    'Each circle is the orbit of one starting point under left multiplication. The starting points are p (cos s + n sin s) for s = j · 180°/N, j = 0, 1, …, N − 1, where N is the number of fibres. They lie on p’s right orbit, so their fibres lie on one torus about q’s line.',
  'sphere.field.hintRight':
    'Each circle is the orbit of one starting point under right multiplication. The starting points are (cos s + n sin s) p for s = j · 180°/N, j = 0, 1, …, N − 1, where N is the number of fibres. They lie on p’s left orbit, so their fibres lie on one torus about q’s line.',
  'sphere.preset.legend': 'Examples for this chapter',
  'sphere.preset.clifford': 'Clifford torus (n ⊥ m, θ = 45°)',
  'sphere.preset.thin': 'Thin torus (n close to m)',
  'sphere.preset.pMinusOne': 'p = −1',
  'sphere.preset.qMinusOne': 'q = −1 (φ = 180°)',
  'sphere.preset.parallel': 'n ∥ m',
  'sphere.readout.atInfinity': 'at infinity (the point −1)',
  'sphere.readout.sigmaQ': 'σ(q) = tan(φ/2) n',
  'sphere.readout.sigmaP': 'σ(p)',
  'sphere.readout.sigmaQp': 'σ(qp)',
  'sphere.readout.orbitCenter': 'centre of p’s fibre (the white circle)',
  'sphere.readout.orbitRadius': 'radius of p’s fibre',
  'sphere.readout.orbitLine': 'p’s fibre passes through −1: a line, direction',
  'sphere.readout.linkingLeft': 'linking number of the first two left fibres (Gauss integral)',
  'sphere.readout.linkingRight': 'linking number of the first two right fibres (Gauss integral)',
  'sphere.readout.linkingFew': 'needs at least two fibres',
  'sphere.readout.linkingLine': 'not computed: a fibre through −1 is a line',
  'sphere.readout.linkingValue': '{rounded} (integral {value})',
  'sphere.plane.wzTitle': '(w, z) plane: w + k z',
  'sphere.plane.xyTitle': '(x, y) plane: x + k y',
  'sphere.plane.label': '{plane}, in q’s frame (n along z)',
  'sphere.plane.atOrigin': 'at the origin (no angle)',
  'sphere.plane.pointAt': 'angle {angle}, radius {radius}',
  'sphere.plane.describe':
    'q: {q}. p: {p}. {product}: {qp}. The drawing shows the whole circle that {product} traces as φ goes once round.',
  'sphere.plane.turnNone': 'p has no part in this plane, so there is no angle to compare.',
  'sphere.plane.turnCaption': '{product} is p turned by {turn}; φ = {phi}',
  'sphere.plane.figure': 'The same turn in the 2+2 planes, in q’s frame',
  'sphere.try':
    'Press “Play φ”. q runs out along its line and comes back from the other side, while qp runs round the white circle through p. Then change the number of fibres in the field and switch between left and right fibres.',
  'sphere.predict':
    'Before you look closely: is each coloured circle linked with every other, like two links of a chain, or could you pull two of them apart? And the right fibres?',
  'sphere.reveal': 'Show the answer',
  'sphere.answer':
    'Any two of them are linked, exactly once. The Gauss integral, shown among the numbers above, gives +1 for left fibres. Right fibres are linked too, but the other way round: −1. Together the circles of one field lie on one torus, and each of them winds once round it and once through its hole (Villarceau circles).',
  'sphere.notice':
    'A unit quaternion has four components with q₀² + q₁² + q₂² + q₃² = 1: it is a point of the 3-sphere S³ in ℝ⁴. To see S³, project it stereographically from −1: 1 goes to the origin, the pure unit quaternions (q₀ = 0) to the unit sphere, and −1 to infinity. Points close to −1 fly far out; the picture fades them and then leaves them out.',
  'sphere.why':
    'As φ runs, qp = (cos φ + n sin φ) p runs round a great circle of S³, and the projection takes a great circle to a true circle, or to a line when it passes through −1. That circle is p’s Hopf fibre. Through every point of S³ there is exactly one such fibre, and no two of them meet. q’s own great circle, cos t + n sin t, is the fibre through 1 (and through −1, so it is drawn as a line): cos t + n sin t lands at tan(t/2) n, on the line along n.',
  'sphere.planes':
    'Why the article’s 2+2 picture works: left multiplication by q is one rigid turn of ℝ⁴ that turns two orthogonal planes by the same φ. In q’s frame (n along z) these are the (w, z) and (x, y) planes, drawn below. Right multiplication turns (x, y) the other way, by −φ, which is why its fibres link the other way: switch the field to right fibres, and the planes show pq.',
  'sphere.formula.circle': 'circle,',
  'sphere.formula.line': 'line',
  'sphere.degenerate.pMinusOne':
    'p = −1 is the point at infinity: it cannot be drawn, and its fibre is the line along n. Choose θ ≠ 180° to bring p back.',
  'sphere.degenerate.qMinusOne':
    'q = −1 (φ = 180°) is the point at infinity, where the two ends of q’s line meet, so q itself cannot be drawn. qp = −p is still drawn.',
  'sphere.degenerate.line':
    'p lies on q’s own great circle (m ∥ n, or p = 1), which passes through −1, so p’s fibre is drawn as a line: the line along n.',
  'sphere.degenerate.parallel':
    'The field’s axis n is parallel to m (or p = ±1). Then p lies on q’s own great circle and commutes with cos s + n sin s, so every starting point lies on that circle: the field shrinks to one fibre, drawn as the line along n. Turn m away from n to spread it into a torus.',
  // The tangent's name in the formulas, in the page's language.
  'sphere.formula.tan': 'tan',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'sphere'>, string> {}
}
