import type { ChapterMetaKeys } from '../../i18n';

/** The right chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.right.alt':
    'Three arrows from the origin: q (green), p (blue) and their product qp (red), with a translucent blue cylinder about the axis m of p, the trace of the tip of qp as θ changes and its whole ellipse.',
  'right.radius': 'cylinder radius $|\\vec q_{\\perp m}|$',
  'right.distance': 'distance of qp from the axis m',
  'right.invariant': 'equal for every θ',
  'right.turn': '$\\vec q_{\\perp m}$ turned about m to $\\overrightarrow{qp}_{\\perp m}$',
  'right.turnNote': 'always −θ = {minusTheta}: the opposite sense to the left action',
  'right.turnNone': '$\\vec q_{\\perp m} = 0$: no direction to turn',
  'right.try':
    'Press “Play θ”, or drag θ, and watch qp go round the blue cylinder. Then change the axis of p or the angle φ of q and play again. The [[pframe|p-frame]] stands m upright, along the z-axis, as the article draws it: the labelled axes are then the axes of that frame, and n lies in its yz-plane.',
  'right.predict':
    'Before you press “Play θ”: θ grows. Will qp go round m the same way as it went round n in the left chapter when φ grew?',
  'right.reveal': 'Show the answer',
  'right.answer':
    'No, the other way: clockwise as seen from the tip of m, by θ itself (not 2θ). The readout of the turn shows −θ at every step.',
  'right.notice':
    'The red arrow qp stays on the blue cylinder about m, the axis of p. Its distance from m equals the radius $|\\vec q_{\\perp m}|$ for every θ, where [[vec|$\\vec q$]] is the vector part of q (the green arrow) and $\\vec q_{\\perp m}$ its part perpendicular to m. The tip of qp draws an ellipse on that cylinder, in a plane through the origin.',
  'right.why':
    'Multiplying by p = cos θ + m sin θ on the right turns $\\vec q_{\\perp m}$ by −θ about m. The sense is reversed because the product holds the cross product $\\vec q \\times m$, with its factors in the other order than $n \\times \\vec p$ on the left, and a cross product changes sign when its factors swap. The part of $\\vec q$ along m and the scalar part q₀ turn together in the (w, m) plane, so the tip slides along the cylinder, but its distance from m cannot change.',
  'right.formulas': 'The same, in numbers',
  'right.frameIntro':
    'In the p-frame (m along z, n in the yz-plane) q has a (w, z) part q₀₃ = q₀ + k q₃, with length |q₀₃| and angle φ₀₃, and an (x, y) part, which there is just j q₂. The article writes the factors and the product like this:',
  'right.signNote':
    'The exponent in (6.23) looks like a turn by +θ. But moving j across the exponential flips its sign, so in the (x, y) plane $\\vec q_{\\perp m}$ = j q₂ turns by −θ, clockwise seen from the tip of m:',
  'right.degenerateQ':
    'q = ±1, so $\\vec q = 0$: the cylinder has radius 0 and has shrunk to its axis line m, and qp = ±p moves along that line.',
  'right.degenerateRadius':
    '$\\vec q$ lies along the axis m of p, so the cylinder has shrunk to its axis line: qp moves along the line.',

  // The article's swapped directions.
  'right.articleSign':
    'The article’s prose has the two directions the wrong way round: it says that the right action turns q “counter-clockwise” and the left action turns p “clockwise”. Its formula (6.23), worked out below, gives −θ about m, clockwise seen from the tip of m, and (6.18) gives +φ about n. The explorer shows what the formulas say.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'right'>, string> {}
}
