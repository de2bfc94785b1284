import type { ChapterMetaKeys } from '../../i18n';

/** The slerp chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.slerp.alt':
    'One of three pictures. The ball of rotations: a wire ball whose centre is the identity (no rotation), with the ends q₀ (green) and q₁ (blue) marked; the short slerp path from q₀ to q₁ as a solid red line with a red dot at t, the long way round as a faint red line with its own dot, the Euler-angle path as a violet line with a violet dot, and a yellow dot for nlerp, which runs on the short path. The 3-sphere in stereographic projection from −1: 1 at the origin inside a faint unit sphere, the points q₀, q₁ and −q₁, the short slerp arc (solid red) to whichever of q₁ and −q₁ is nearer q₀, the long arc (faint red) to the other, and the Euler-angle path in violet, each with its dot at t. The die: a die with dotted faces turned by the chosen way at t.',
  'slerp.label.short': 'slerp',
  'slerp.label.long': 'long way',
  'slerp.label.nlerp': 'nlerp',
  'slerp.label.euler': 'Euler XYZ',
  'slerp.label.same': 'same rotation',
  'slerp.view.legend': 'Picture',
  'slerp.view.ball': 'Ball of rotations',
  'slerp.view.sphere': 'On the 3-sphere',
  'slerp.view.die': 'The die',
  'slerp.toggle.sphere': 'pure unit quaternions (the unit sphere)',
  'slerp.method.short': 'slerp, short way',
  'slerp.method.long': 'slerp, long way',
  'slerp.method.nlerp': 'nlerp',
  'slerp.method.euler': 'Euler angles XYZ',
  'slerp.t.label': 'Time t from q₀ to q₁',
  'slerp.t.input': 'Time t, from 0 to 1',
  'slerp.t.hint': 'Playing runs t from 0 to 1 and back.',
  'slerp.end.q0': 'Start q₀ = cos φ₀ + n₀ sin φ₀',
  'slerp.end.q1': 'End q₁ = cos φ₁ + n₁ sin φ₁',
  'slerp.end.angle': 'Quaternion angle of {name}',
  'slerp.negate': 'q₁ → −q₁ (the same rotation)',
  'slerp.drag.legend': 'Dragging the die turns',
  'slerp.drag.hint.q0': 'drag to turn q₀',
  'slerp.drag.hint.q1': 'drag to turn q₁',
  'slerp.drag.note':
    'When you drag the die, it shows that end: t jumps to 0 for q₀ and to 1 for q₁.',
  'slerp.follow.legend': 'The die follows',
  'slerp.preset.legend': 'Try',
  'slerp.preset.small': 'A small turn',
  'slerp.preset.wide': 'A wide turn: nlerp is uneven',
  'slerp.preset.flip': 'q₀ · q₁ < 0: q₁ is flipped',
  'slerp.preset.opposite': 'q₁ = −q₀',
  'slerp.preset.same': 'q₀ = q₁',
  'slerp.flat.caption':
    'The ball of rotations drawn flat, as seen from the starting view: slerp the short way (solid) and the long way (faint), the Euler blend (dotted), the ends q₀ and q₁ (rings), and each way’s point at t.',
  'slerp.formula.perUnit': 'per unit of t',
  'slerp.formula.long': 'the long way:',
  'slerp.plot.title': 'Angular speed over t, degrees per unit of t',
  'slerp.plot.alt':
    'A plot of the angular speed over t from 0 to 1. slerp is a flat line at {short}° per unit of t; nlerp runs from {nlerpMin}° to {nlerpMax}°; the Euler-angle blend from {eulerMin}° to {eulerMax}°.',
  'slerp.plot.short': 'slerp: {value}° now, the same for every t',
  'slerp.plot.nlerp': 'nlerp: {value}° now, from {min}° to {max}°',
  'slerp.plot.euler': 'Euler XYZ: {value}° now, from {min}° to {max}°',
  'slerp.plot.long': 'slerp the long way (not plotted): {value}°, the same for every t',
  'slerp.degenerate.same':
    'q₀ = q₁: there is nothing to interpolate. The short way is a single point, and nlerp and the Euler blend stand still with it. Only the long way moves: it goes half round the 3-sphere to −q₀, and the die makes a full turn of 360° about q₀’s axis, ending where it began.',
  'slerp.degenerate.opposite':
    'q₁ = −q₀: the same rotation with the opposite sign. The short path is a single point, since the libraries flip q₁ back to q₀; the long way goes half round the 3-sphere, and the die makes a full turn of 360° about q₀’s axis.',
  'slerp.degenerate.lock':
    'An end is within 1° of Euler y = ±90° (gimbal lock): there x and z are not determined separately, only their sum or difference, and the Euler blend can swing wildly.',
  'slerp.readout.flipped': 'q₀ · q₁ < 0 (the short way goes to −q₁)',
  'slerp.readout.yes': 'yes',
  'slerp.readout.no': 'no',
  'slerp.readout.shortTurn': 'rotation from q₀ to q₁, the short way (2Ω)',
  'slerp.readout.longTurn': 'the long way round (360° − 2Ω)',
  'slerp.readout.short': 'slerp at t, short way',
  'slerp.readout.long': 'slerp at t, long way',
  'slerp.readout.nlerp': 'nlerp at t',
  'slerp.readout.euler': 'Euler XYZ blend at t',
  'slerp.readout.euler0': 'Euler angles XYZ of q₀ (x, y, z)',
  'slerp.readout.euler1': 'Euler angles XYZ of q₁ (x, y, z)',
  'slerp.try':
    'Press “Play t” and watch the dots run from q₀ to q₁ in the ball of rotations: red for slerp, yellow for nlerp, violet for the Euler angles. Then switch the picture to the die and, under “The die follows”, choose each way in turn. Try the presets too.',
  'slerp.predict':
    'Before you press “q₁ → −q₁”: −q₁ is the same rotation as q₁. Which of the paths will change?',
  'slerp.reveal': 'Show the answer',
  'slerp.answer':
    'None of them. The short way always goes to whichever of q₁ and −q₁ is nearer q₀, so it goes where it went before; only the sign of q₀ · q₁ changes, and with it whether q₁ is flipped. The long way still takes the other way round, and the Euler angles of −q₁ are those of q₁.',
  'slerp.notice':
    'slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t runs along the great circle of the 3-sphere through q₀ and q₁ at a constant pace: the die turns about one fixed axis at a constant angular speed, the flat red line of the plot. In the ball its path is straight only when q₀ and q₁ turn about one axis, or one of them is 1; in general it is a curve, yet it is the shortest way between the two orientations.',
  'slerp.sign':
    'Every rotation has two quaternions, q₁ and −q₁, opposite points of the 3-sphere. From q₀ one of them is less than 90° away along the great circle and the other more: slerp towards the first is the short way round (solid), towards the second the long way (faint), and both end at the same rotation. The long way turns the die 360° − 2Ω instead of 2Ω, the other way about the same axis.',
  'slerp.sphereView':
    'On the 3-sphere, projected from −1 as in the chapter “The 3-sphere”, q₁ and −q₁ are two different points, and slerp runs along the one great circle through q₀ and both of them: the short way to the nearer (solid), the long way the other way round to the farther (faint). The two arcs make half of that circle, and their ends are one rotation. nlerp keeps to the short arc. The Euler blend, taken with the sign that starts it at q₀, leaves the circle and ends at q₁ or −q₁, whichever its angles lead to.',
  'slerp.libraries':
    'three.js’s Quaternion.slerpQuaternions (and slerp) and gl-matrix’s quat.slerp take the short way: when q₀ · q₁ < 0 they flip q₁ to −q₁ first. Passing −q₁ yourself does not give the long way, as they flip it back; for the long way you have to write slerp without the flip. Mind the order of the components too: both store a quaternion as (x, y, z, w), with w last.',
  'slerp.nlerp':
    'nlerp normalises the linear blend of the components, ((1 − t) q₀ + t q₁′)/|…|, where q₁′ is whichever of ±q₁ is nearer q₀. It stays on the same great circle as slerp, so its path in the ball is the same, but its pace is not: it is fastest in the middle and slowest at the ends, more so the wider the turn. It is cheap, and for small turns the difference is tiny.',
  'slerp.euler':
    'The Euler blend interpolates each of the three Euler angles linearly and on its own, in three.js’s default order XYZ (the rotation Rx(x) Ry(y) Rz(z)). It starts at q₀ and ends at q₁, but it takes a different and usually longer path, at a varying speed; near y = ±90° (gimbal lock) it can swing wildly.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'slerp'>, string> {}
}
