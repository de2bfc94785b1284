import type { ChapterMetaKeys } from '../../i18n';

/** The frames chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.frames.alt':
    'The arrows q (green), p (blue) and qp (red) with the axes n and m, turned together with the whole space towards a special frame. The fixed coordinate axes stay put; the axis of the current turn is drawn thick and yellow.',
  'frames.sphere': 'unit sphere',
  'frames.stepper': 'The three turns',
  'frames.stepBack': 'Step back',
  'frames.stepForward': 'Step forward',
  'frames.playTurns': 'Play the turns',
  'frames.pauseTurns': 'Pause the turns',
  'frames.status.world': 'World frame: no turn made. Step forward to make turn 1 of 3.',
  'frames.status.partial': 'Turn {k} of 3 made, on the way to the {target}.',
  'frames.status.done': '{target}: all three turns made.',
  'frames.toQ': 'q-frame',
  'frames.toP': 'p-frame',
  'frames.turn': 'Turn {k}: about {axis} by {angle}',
  'frames.goal1': '{a}’s x-component becomes 0',
  'frames.goal2': '{a}’s y-component becomes 0, so {a} lies on the z-axis',
  'frames.goal3': '{b}’s x-component becomes 0; {a} stays on the z-axis',
  'frames.made': 'made',
  'frames.next': 'next',
  'frames.axisNext': 'next turn: about {axis}',
  'frames.axisMade': 'turn {k}: about {axis}',
  'frames.tableCaption': 'Components in the current frame ({made} of 3 turns made)',
  'frames.tableName': 'quaternion',
  'frames.zero': 'zero',
  'frames.tableLegend':
    '✓ in a box marks a component that is zero (|c| < 0.00005). The column w never changes: turning space touches only the vector parts.',
  'frames.switchNote':
    'Here the frame switch says where the turns lead, and goes there: World undoes every turn; q-frame makes the article’s three turns, which put q on the z-axis; p-frame makes the same three turns with p and q exchanged. The step buttons walk the way one turn at a time; from the world they lead to the q-frame.',
  'frames.builtFromAxes':
    'The turns are computed from the axes n and m, not from the vector parts [[vec|$\\vec q$]] and $\\vec p$. So the frame stays still while φ and θ play, and it exists even when q = ±1. In the q-frame n points up the z-axis; for φ < 0, $\\vec q$ = n sin φ points down it.',
  'frames.firstIsOne':
    '{a} = ±1 now: $\\vec {a} = 0$, so every axis is an axis of {a}. The turns use the chosen axis {axis} instead, so they are still defined.',
  'frames.secondIsOne':
    '{b} = ±1 now: $\\vec {b} = 0$. The third turn uses {b}’s axis {axis} instead, so it is still defined.',
  'frames.thirdFree':
    'The axis {axis} of {b} is along the z-axis after two turns, so any turn about z would do: the third turn is free, and it is made the identity (0°).',
  'frames.turnsSoFar': 'The turns made so far, the latest on the left',
  'frames.keepsProduct': 'Turning space keeps the product',
  'frames.formHeading': 'In the q-frame (all three turns towards q)',
  'frames.formNote':
    'j p₂ exp(−kφ) = exp(kφ) j p₂: moved to the right of j, exp(kφ) changes the sign of its angle. So this part, too, is turned by +φ (see the chapter “2+2 planes”).',
  'frames.try':
    'Press “Step forward” three times and watch the table: each turn is a turn of the whole picture about one fixed coordinate axis, and one more component becomes zero. Then press “Play φ”. In the [[qframe|q-frame]] the blue arrow p stays still, the green arrow q only grows and shrinks along the z-axis (its vector part is k sin φ), and the red arrow qp turns about that axis.',
  'frames.predict':
    'Before you step: after the three turns, which components of q and p will be zero, and which column of the table will never change?',
  'frames.reveal': 'Show the answer',
  'frames.answer':
    'q’s x and y and p’s x become zero, so q = cos φ + k sin φ and p has only w, y and z. The column w never changes: a turn of space moves only vector parts.',
  'frames.notice':
    'The scene turns, the camera does not. The lengths of the arrows and the angles between them stay the same, and so does qp’s place relative to q and p: a turn of space cannot change how the product sits among its factors.',
  'frames.why':
    'A turn of space can itself be written with quaternions. For a unit quaternion R = cos α + u sin α, the map a ↦ R a R⁻¹ keeps the scalar part of a and turns its vector part $\\vec a$ by 2α about u: R on the left turns the part of $\\vec a$ across u by α and mixes its part along u with the scalar part, and R⁻¹ on the right turns it by another α and undoes the mixing (the chapter “Rotation q p q⁻¹” draws these two steps). Such a turn keeps every product, because R⁻¹R = 1 in the middle: (R a R⁻¹)(R b R⁻¹) = R (ab) R⁻¹. In the article’s terms (6.15), the dot and cross products of turned vectors are the turned dot and cross products. So we may pick the frame that makes the numbers simplest, multiply there, and read off the geometry.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'frames'>, string> {}
}
