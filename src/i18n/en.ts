/**
 * English texts. Every string a person reads lives here and in ru.ts; keys are shared and
 * the Russian dictionary is typed against this one, so a missing key fails to compile.
 * `{name}` marks a value filled in by `t()`.
 */
export const en = {
  'app.title': 'Quaternion Geometry',
  'app.tagline': 'See why quaternion multiplication turns space: cylinders, planes and arcs.',
  'app.language': 'Language',
  'app.chapters': 'Chapters',
  'app.controls': 'Controls',
  'app.readouts': 'Numbers',
  'app.explanation': 'What to look at',
  'app.sceneAlt':
    'Three arrows from the origin: q (green), p (blue) and their product qp (red), with a translucent cylinder about the axis of q and the path of the tip of qp.',
  'app.noWebgl':
    'This browser could not start WebGL, so the 3D picture is not shown. The numbers and explanations below still follow every control.',
  'app.chapterError': 'This chapter failed to draw: {message}. The other chapters still work.',
  'app.retry': 'Try again',
  'app.urlNotice': 'Ignored from the link: {list}. The rest of the link was applied.',
  'app.dismiss': 'Dismiss',

  'chapter.left.title': 'Left multiplication',
  'chapter.left.short': 'q acts on p',
  'chapter.left.cite': '§6, (6.16)–(6.18)',

  'object.q': 'q',
  'object.p': 'p',
  'object.qp': 'qp',
  'object.axisN': 'axis n of q',
  'object.cylinder': 'cylinder about n',
  'object.trace': 'trace of qp',
  'object.path': 'whole ellipse',
  'object.axes': 'coordinate axes',
  'object.labels': 'labels',

  'control.phi': 'Quaternion angle φ of q',
  'control.theta': 'Quaternion angle θ of p',
  'control.angleInput': '{name} in degrees',
  'control.rotationNote': 'rotation angle 2{name} = {value}',
  'control.axisOf': 'Axis of {name}',
  'control.azimuth': 'Azimuth of the axis of {name}',
  'control.elevation': 'Elevation of the axis of {name}',
  'control.azimuthShort': 'azimuth',
  'control.elevationShort': 'elevation',
  'control.axisTyped': 'Axis of {name} as x y z',
  'control.apply': 'Apply',
  'control.play': 'Play {name}',
  'control.pause': 'Pause {name}',
  'control.speed': 'Speed, degrees per second',
  'control.show': 'Show',
  'control.clearTrace': 'Clear trace',
  'control.reset': 'Reset',

  'error.notNumber': '“{value}” is not a number. Type a number of degrees, such as 45.',
  'error.notFinite': '“{value}” is too large to be an angle. Type a number of degrees, such as 45.',
  'error.axisFormat': 'Type three numbers separated by spaces or commas, such as 1 2 3.',
  'error.axisZero': 'The axis (0, 0, 0) has no direction. At least one component must be non-zero.',
  'error.axisNotFinite': 'Every component of the axis must be a finite number.',

  'readout.q': 'q = cos φ + n sin φ',
  'readout.p': 'p = cos θ + m sin θ',
  'readout.qp': 'qp',
  'readout.radius': 'cylinder radius |vec p⊥n|',
  'readout.distance': 'distance of qp from the axis n',
  'readout.invariant': 'equal for every φ',
  'readout.angles': 'quaternion angle φ = {phi}; rotation angle 2φ = {twoPhi}',

  'left.try': 'Press play, or drag φ. Then change the axis of q or the angle θ of p.',
  'left.notice':
    'The red arrow qp never leaves the cylinder about the green axis: its distance from the axis stays equal to the radius, however φ moves. Its tip draws an ellipse on the cylinder, in a plane through the origin.',
  'left.why':
    'Multiplying by q = cos φ + n sin φ on the left turns the part of p perpendicular to n by +φ about n (counter-clockwise when n points at you). The part along n and the scalar part mix with each other, so the tip also slides along the cylinder, but its distance from the axis cannot change.',
  'left.predict': 'Before you press play: which way round the cylinder will qp go?',
  'left.reveal': 'Show the answer',
  'left.answer':
    'Counter-clockwise as seen from the tip of n, by the angle φ itself (not 2φ). Play it and watch the trace.',
  'left.degenerateRadius':
    'vec p lies on the axis of q, so the cylinder has shrunk to its axis line: qp moves along the line.',
} as const;

export type MessageKey = keyof typeof en;
export type Messages = { readonly [K in MessageKey]: string };
