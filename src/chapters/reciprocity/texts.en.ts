import type { ChapterMetaKeys } from '../../i18n';

/** The reciprocity chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.reciprocity.alt':
    'Three arrows from the origin: q (green), p (blue) and their product qp (red). A translucent green cylinder about the axis n of q and a translucent blue cylinder about the axis m of p both pass through the tip of qp. A wire unit sphere carries the yellow arcs of the spherical triangle joining the directions of q, p and qp.',
  'reciprocity.object.sphere': 'unit sphere',
  'reciprocity.object.arcs': 'spherical triangle',
  'reciprocity.invariant': 'each pair equal for every φ and θ',
  'reciprocity.sides': 'sides of the spherical triangle (yellow arcs)',
  'reciprocity.side': '{from}–{to}',
  'reciprocity.sideMissing': 'no arc',
  'reciprocity.try':
    'Play φ, then θ, then both at once. Drag either axis by its knob. Turn on the unit sphere and the spherical triangle to follow the directions of the vector parts [[vec|$\\vec q$]], $\\vec p$ and $\\overrightarrow{qp}$.',
  'reciprocity.predict':
    'Press “Play θ” alone. The blue cylinder about m keeps its size. What will the green cylinder about n do, and will qp stay on it?',
  'reciprocity.reveal': 'Show the answer',
  'reciprocity.answer':
    'It swells and shrinks, because its radius $|\\vec p_{\\perp n}|$ belongs to p, and p is changing. Yet qp stays on it at every moment, and on the blue cylinder too.',
  'reciprocity.notice':
    'The red arrow qp lies on both cylinders at once: its distance from n is the radius of the green cylinder and its distance from m is the radius of the blue one, whatever φ and θ are. The rings on the two cylinders always meet at its tip.',
  'reciprocity.why':
    'One product, two readings. As q acting on p from the left (6.19), $\\overrightarrow{qp}_{\\perp n}$ is $\\vec p_{\\perp n}$ turned by +φ about n, so its distance from n is $|\\vec p_{\\perp n}|$. As p acting on q from the right (6.20), $\\overrightarrow{qp}_{\\perp m}$ is $\\vec q_{\\perp m}$ turned by −θ about m, so its distance from m is $|\\vec q_{\\perp m}|$. (Here [[vec|$\\vec p$]] is the vector part of p, and $\\vec p_{\\perp n}$ its part perpendicular to n.) Both readings are true of the same arrow, so it sits where the two cylinders cross. The arcs on the unit sphere join the directions of the three vector parts: the spherical triangle, whose corners move as the angles play.',
  'reciprocity.formulas': 'The two readings, in numbers',
  'reciprocity.noDirection':
    '$ {vec} = 0$ ({name} = ±1): it has no direction, so the arcs to {name} are left out.',
  'reciprocity.same':
    '$ {from}$ and $ {to}$ point the same way: the arc between them is a single point.',
  'reciprocity.opposite':
    '$ {from}$ and $ {to}$ point opposite ways: every half great circle joins them, and one of them is drawn.',
  'reciprocity.degenerateNScalar':
    'p = ±1, so $\\vec p = 0$: the green cylinder about n has radius 0 and has shrunk to its axis line.',
  'reciprocity.degenerateNAlong':
    '$\\vec p$ lies along the axis n of q, so the green cylinder has shrunk to its axis line.',
  'reciprocity.degenerateMScalar':
    'q = ±1, so $\\vec q = 0$: the blue cylinder about m has radius 0 and has shrunk to its axis line.',
  'reciprocity.degenerateMAlong':
    '$\\vec q$ lies along the axis m of p, so the blue cylinder has shrunk to its axis line.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'reciprocity'>, string> {}
}
