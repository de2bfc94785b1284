import type { ChapterMetaKeys } from '../../i18n';

/** The left chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'readout.radius': 'cylinder radius $|\\vec p_{\\perp n}|$',
  'readout.distance': 'distance of qp from the axis n',
  'readout.invariant': 'equal for every φ',
  'left.try': 'Press “Play φ”, or drag φ. Then change the axis of q or the angle θ of p.',
  'left.notice':
    'The red arrow qp never leaves the cylinder about the green axis: its distance from the axis stays equal to the radius, however φ moves. Its tip draws an ellipse on the cylinder, in a plane through the origin.',
  'left.why':
    'Write p₀ for the scalar part of p and [[vec|$\\vec p$]] for its vector part, the blue arrow. Multiplying by q = cos φ + n sin φ on the left turns the part of $\\vec p$ perpendicular to n, $\\vec p_{\\perp n}$, by +φ about n: counter-clockwise when n points at you. The part of $\\vec p$ along n and the scalar part p₀ turn together in the (w, n) plane, so the tip also slides along the cylinder, but its distance from the axis stays $|\\vec p_{\\perp n}|$.',
  'left.predict': 'Before you press “Play φ”: which way round the cylinder will qp go?',
  'left.reveal': 'Show the answer',
  'left.answer':
    'Counter-clockwise as seen from the tip of n, by the angle φ itself (not 2φ). Play it and watch the trace.',
  'left.frame':
    'In the [[qframe|q-frame]] (n along z, m in the yz-plane) p has two parts: its (w, z) part [[p03|p₀₃]] = p₀ + k p₃, with length |p₀₃| and angle [[theta03|θ₀₃]], and its (x, y) part, which there is just j p₂. The same product then reads as two turns by φ: (6.18) adds φ to θ₀₃ in the (w, z) plane and turns j p₂ by φ in the (x, y) plane ($e^{-k\\varphi}$ on the right of j is the same turn as $e^{k\\varphi}$ on its left).',
  'left.degenerateRadius':
    '$\\vec p$ lies on the axis of q, so the cylinder has shrunk to its axis line: qp moves along the line.',

  // The article's swapped directions, and p = ±1.
  'left.articleSign':
    'A note for readers of the article: its prose says that the left action turns p “clockwise” and the right action turns q “counter-clockwise”. Its own formulas (6.18) and (6.23) say the opposite, and this explorer follows the formulas: qp turns by +φ about n, counter-clockwise seen from the tip of n, and the right action (next chapter) turns by −θ about m.',
  'left.degenerateScalar':
    'p = ±1, so $\\vec p = 0$: p has no arrow, the cylinder about n has radius 0 and has shrunk to its axis line, and qp = ±q moves along that line.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'left'>, string> {}
}
