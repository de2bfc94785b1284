import type { ChapterMetaKeys } from '../../i18n';

/** The Euler chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.euler.alt':
    'A die with dotted faces inside three nested gimbal rings, each square to the axis it turns about and coloured by that axis (x red, y green, z blue), with a marker and a label naming its angle; at gimbal lock the outer and inner rings lie in one plane and are drawn thicker in yellow.',
  'euler.ring.label': '{symbol} · {axis}',
  'euler.order.legend': 'Order of the turns',
  'euler.order.ZYX': 'ZYX: yaw, pitch, roll',
  'euler.order.XYZ': 'XYZ: three.js’s default',
  'euler.order.ZXZ': 'ZXZ: classical',
  'euler.order.more': 'Other orders',
  'euler.frame.legend': 'Each turn is about',
  'euler.frame.intrinsic': 'the turned axes (intrinsic)',
  'euler.frame.extrinsic': 'the fixed axes (extrinsic)',
  'euler.frame.intrinsicShort': 'intrinsic',
  'euler.frame.extrinsicShort': 'extrinsic',
  'euler.frame.intrinsicHint':
    'The second turn is about its axis as the first turn left it, and so on: the outer ring makes the first turn.',
  'euler.frame.extrinsicHint':
    'Every turn is about an axis of the world, which stays put: the first turn is made by the inner ring, and the outer ring makes the last one.',
  'euler.angle.first': '{symbol}, the first turn, about the {axis} axis{name}',
  'euler.angle.second': '{symbol}, the second turn, about the {axis} axis{name}',
  'euler.angle.third': '{symbol}, the third turn, about the {axis} axis{name}',
  'euler.angle.yaw': ' (yaw)',
  'euler.angle.pitch': ' (pitch)',
  'euler.angle.roll': ' (roll)',
  'euler.sweep.play': 'Sweep β through the lock',
  'euler.sweep.pause': 'Stop the sweep of β',
  'euler.toLock': 'Set β to {value}: the lock',
  'euler.readback': 'The angles read back from q ({order}, {frame})',
  'euler.lock.branch':
    'Only {combination} = {value} is fixed by the orientation: the reading sets {zeroed} to 0 and puts it all in {carrier}.',
  'euler.lock.title': 'Gimbal lock.',
  'euler.lock.note':
    'The outer and inner rings lie in one plane and turn about one line: α and γ now make the same turn, and no setting of the rings can turn the object about the third direction. One degree of freedom is lost.',
  'euler.near':
    'Close to the lock ({distance} away): the outer and inner axes nearly line up, so a small turn of the object can take large changes of α and γ.',
  'euler.others.caption': 'The same orientation in other orders, degrees (first, second, third)',
  'euler.others.order': 'order',
  'euler.others.lock':
    '* At the lock one angle is set to 0: the third for intrinsic orders, the first for extrinsic ones, which is the same turn.',
  'euler.slerp.note':
    'The quaternion has no such point: as β sweeps through the lock, q moves on at an even pace, and slerp from any orientation to any other turns steadily about one axis. Only the description by three angles breaks down there, not the rotation.',
  'euler.try':
    'Drag the three angles and watch each ring turn the rings inside it. Then press “Set β to 90°” (0° in a classical order such as ZXZ), or sweep β through it, and watch the outer and inner rings fall into one plane.',
  'euler.rings':
    'Each ring is drawn square to the axis it turns about, and carries the rings inside it. In an intrinsic order the outer ring makes the first turn, about an axis of the world; the middle ring turns about its axis as the outer ring left it; the inner ring holds the die. The orientation is their product, $q = q_1(\\alpha)\\, q_2(\\beta)\\, q_3(\\gamma)$.',
  'euler.why':
    'At the lock the middle turn has swung the inner ring’s axis onto the outer ring’s axis. Two of the three rings then do the same job and only α + γ or α − γ matters: read back from q, one of them has to be chosen, and the reading sets γ to 0, as three.js does. Close to the lock the reading is still defined, but a small turn of the object can swing α and γ by a lot.',
  'euler.orders':
    'Which angle locks depends on the order. Aerospace uses ZYX: yaw, then pitch, then roll, and it locks at pitch ±90°, pointing straight up or down. three.js’s `Euler` uses XYZ by default and locks at y = ±90°. A classical order such as ZXZ repeats its first axis and locks at 0° and 180°, where the object has not been tilted at all.',
  'euler.quaternion':
    'The lock is a flaw of the three-angle description, not of the rotation. A quaternion has no such point: the rotations around the locked one are as smooth in q as any others, which is why animation and flight software keep orientations as quaternions and interpolate them with slerp.',
} as const;

export type EulerMessageKey = keyof typeof texts;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'euler'>, string> {}
}
