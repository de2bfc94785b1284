import type { ChapterMetaKeys } from '../../i18n';

/** The double-cover chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.cover.alt':
    'One of three pictures. The die: a die with dotted faces turned by q p q⁻¹ about the green axis n. The ball of rotations: a wire ball whose centre is the identity (no rotation); the loop of rotations drawn as light lines that run out to the surface and come back in from the opposite point, with a green dot for the current rotation. The belt: a ribbon, red on one side and blue on the other, from a grey wall to a small die, each cross-section turned by R(H(s, t)).',
  'cover.label.rotation': 'R now',
  'cover.label.same': 'same rotation',
  'cover.view.legend': 'Picture',
  'cover.view.die': 'The die',
  'cover.view.ball': 'Ball of rotations',
  'cover.view.belt': 'Belt trick',
  'cover.turn.legend': 'The object turns',
  'cover.turn.full': '720° (the object’s quaternion goes once round)',
  'cover.turn.half': '360° (the object’s quaternion goes only half round)',
  'cover.turn.fullHint': 'The belt’s time t is φ: 0 → 360° while the object turns 720°.',
  'cover.turn.halfHint':
    'The belt’s time t is φ/2: 0 → 180° while φ goes once round and the object turns 360°.',
  'cover.shrink.label': 'Shrink the loop',
  'cover.shrink.input': 'Shrink the loop, from 0 to 1',
  'cover.shrink.hint':
    'The loop drawn is the path of the belt’s cross-section s = 1 − x, where x is the value of “Shrink the loop”. At 0 it is the object’s own loop; at 1 it is the wall’s, which never turns, so the loop is a single point at the centre.',
  'cover.shrink.play': 'Play the shrinking',
  'cover.shrink.pause': 'Pause the shrinking',
  'cover.shrink.playHint':
    'It runs from the object’s loop to the wall and back. The 720° loop stays a loop all the way to a point; the 360° loop breaks open as soon as it starts.',
  'cover.preset.legend': 'Try',
  'cover.preset.minusOne': 'φ = 180°: the die is back, q = −1',
  'cover.preset.twist': 'Belt half way: one full twist',
  'cover.preset.shrunk': 'The 720° loop, half shrunk',
  'cover.readout.yes': 'yes',
  'cover.readout.no': 'no',
  'cover.readout.phi': 'quaternion angle φ, counted from 0 to 360°',
  'cover.readout.angle': 'rotation angle 2φ, from 0 to 720°',
  'cover.readout.back': 'The die is where it started: R(q) = I',
  'cover.readout.minusOne': 'q = −1',
  'cover.readout.matrixDifference':
    'largest difference between corresponding entries of R(q) and R(−q)',
  'cover.readout.t': 'the belt’s time t',
  'cover.readout.object': 'the object at the belt’s end, H(1, t) about n',
  'cover.readout.s': 'the cross-section s whose loop is drawn',
  'cover.readout.section': 'its turn, H(s, t) in n’s frame (about n only at s = 1)',
  'cover.readout.ballPoint': 'its point of the ball, (α/π) u, u its own axis',
  'cover.degenerate.minusOne':
    'q = −1: the die is exactly where it started, because R(−1) is the identity, yet the quaternion is not 1. The rotation is the same; the quaternion is not.',
  'cover.degenerate.one': 'q = 1: no rotation, and the quaternion is back at its start.',
  'cover.degenerate.loopOpen':
    'This path does not close: its end H(s, 180°) is not the identity, so it is no longer a loop. A 360° loop cannot be shrunk with its ends held at the identity.',
  'cover.figure.title': 'q on its circle: 1 → −1 → 1',
  'cover.figure.titleHalf': 'The object’s quaternion q′ = cos(φ/2) + n sin(φ/2): only 1 → −1',
  'cover.figure.alt':
    'The circle of the unit quaternions cos φ + n sin φ in the plane spanned by 1 and n, with 1 at the top and −1 at the bottom. q is the point φ = {phi} round from 1; the die has turned 2φ = {angle}.',
  'cover.figure.angles': 'φ = {phi}: the die has turned 2φ = {angle}',
  'cover.figure.altBelt':
    'The circle of the unit quaternions cos t + n sin t in the plane spanned by 1 and n, with 1 at the top and −1 at the bottom. The object at the belt’s end, cos t + n sin t, is the point t = {phi} round from 1; it has turned 2t = {angle}.',
  'cover.figure.anglesBelt': 't = {phi}: the object has turned 2t = {angle}',
  'cover.try':
    'Press “Play φ” and watch the die and the circle beside it together. Or try the example “φ = 180°”. Then switch the picture to the ball of rotations and to the belt, and play φ again.',
  'cover.predict':
    'Before you play: at the moment the die is first back where it started, where will q be on its circle?',
  'cover.reveal': 'Show the answer',
  'cover.answer':
    'Half way round, at q = −1. The die has turned 360° (2φ with φ = 180°) and looks exactly as it did, but q is −1, not 1. Only when φ reaches 360°, and the die has turned 720°, is q back at 1.',
  'cover.notice':
    'q p q⁻¹ contains q twice, so q and −q turn every vertex of the die in the same way: R(q) = R(−q), entry by entry. Every rotation has two quaternions, opposite points of the 3-sphere. As q goes once round its circle, R(q) turns the die round twice.',
  'cover.why':
    'Since q = cos φ + n sin φ turns by 2φ, the rotations 0° and 360° belong to φ = 0 and φ = 180°: to 1 and −1. The quaternion remembers something that the rotation forgets: whether an even or an odd number of full turns has been made so far.',
  'cover.ball':
    'The ball of rotations: the rotation by α about n is the point (α/π) n of the unit ball, so the identity (no rotation) is the centre and the half turns (α = 180°) are the surface, where opposite points are one rotation. As the die turns 0 → 360° its point runs out along n, jumps from the surface to the opposite point, and comes back: one diameter, a loop that cannot be shrunk to a point. The 720° loop runs that diameter twice, and it can be shrunk: move the “Shrink the loop” slider.',
  'cover.belt':
    'The belt trick (Dirac): a belt runs from a fixed wall to the die. Its cross-section at s is turned by R(H(s, t)); at the wall nothing turns, at the die the turn is cos t + n sin t, which is q while the object turns 720°. At t = 180° the die has turned 360° and the belt has one full twist. Go on to 360° and the belt comes back flat, with the die turned 720° and the wall never moved. Switch to “360°” to see that after one turn the twist stays.',
  'cover.halfNote':
    'The object turns only 360°. When φ comes round to 0 again the belt’s time jumps from 180° back to 0°: the twist cannot be taken out without turning the object again.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'cover'>, string> {}
}
