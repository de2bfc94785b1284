import type { ChapterMetaKeys } from '../../i18n';

/** The left chapter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'readout.radius': 'cylinder radius |vec p⊥n|',
  'readout.distance': 'distance of qp from the axis n',
  'readout.invariant': 'equal for every φ',
  'left.try': 'Press play, or drag φ. Then change the axis of q or the angle θ of p.',
  'left.notice':
    'The red arrow qp never leaves the cylinder about the green axis: its distance from the axis stays equal to the radius, however φ moves. Its tip draws an ellipse on the cylinder, in a plane through the origin.',
  'left.why':
    'Multiplying by q = cos φ + n sin φ on the left turns the part of p perpendicular to n by +φ about n (counter-clockwise when n points at you). The part along n and the scalar part mix with each other, so the tip also slides along the cylinder, but its distance from the axis cannot change.',
  'left.predict': 'Before you press play: which way round the cylinder will qp go?',
  'left.reveal': 'Show the answer',
  'left.answer':
    'Counter-clockwise as seen from the tip of n, by the angle φ itself (not 2φ). Play it and watch the trace.',
  'left.frame':
    'In q’s special frame (n along z, m in the yz-plane) the same product reads as two turns by φ: in the (w, z) plane and in the (x, y) plane.',
  'left.degenerateRadius':
    'vec p lies on the axis of q, so the cylinder has shrunk to its axis line: qp moves along the line.',
} as const;

declare module '../../i18n' {
  interface ChapterMessages extends Record<keyof typeof texts | ChapterMetaKeys<'left'>, string> {}
}
