import type { ChapterMetaKeys } from '../../i18n';

/** The converter's English texts. Their keys are the chapter's message keys. */
export const texts = {
  'chapter.convert.alt':
    'A die with dotted faces, turned by the pasted rotation, with the rotation’s axis drawn through it as a green line, and the coordinate axes.',
  'convert.label.axis': 'rotation axis',
  'convert.box.label': 'A rotation, in any form',
  'convert.box.read': 'Read',
  'convert.box.hint':
    'A quaternion (four numbers, or a constructor call from three.js, Unity, Eigen, gl-matrix or SciPy), an axis and angle, a rotation vector, a 3×3 matrix or Euler angles with their order. Enter reads it; Shift+Enter starts a new line.',
  'convert.order.legend': 'Four bare numbers are',
  'convert.order.auto': 'as read',
  'convert.order.wxyz': 'w first (w, x, y, z)',
  'convert.order.xyzw': 'w last (x, y, z, w)',
  'convert.order.hint':
    'Nothing in four bare numbers says which is w. A constructor call or labels would say it. “As read” takes them in the order chosen under Conventions: {order}.',
  'convert.examples': 'Try',
  'convert.readAs.library.three': 'Read as three.js: new Quaternion(x, y, z, w), w last.',
  'convert.readAs.library.threeOrUnity':
    'Read as new Quaternion(x, y, z, w), w last: three.js and Unity agree on the order.',
  'convert.readAs.library.unity': 'Read as Unity: new Quaternion(x, y, z, w), w last.',
  'convert.readAs.library.eigen':
    'Read as Eigen: Quaternion(w, x, y, z), w first (coeffs() is x, y, z, w).',
  'convert.readAs.library.glMatrix': 'Read as gl-matrix: quat.fromValues(x, y, z, w), w last.',
  'convert.readAs.library.scipy': 'Read as SciPy: Rotation.from_quat([x, y, z, w]), w last.',
  'convert.readAs.library.scipyScalarFirst':
    'Read as SciPy with scalar_first=True: [w, x, y, z], w first.',
  'convert.readAs.quaternion.labelled': 'Read as a quaternion with named components.',
  'convert.readAs.quaternion.identity':
    'Read as the identity: with the ±1 as w, these numbers are “no rotation”, which is what code prints before anything turns. Read the other way they are a half turn.',
  'convert.readAs.quaternion.ambiguous':
    'Four bare numbers: nothing says which one is w. They are read {order}, as chosen in the conventions panel or by the switch below; switch the order to see the other reading.',
  'convert.readAs.axisAngle': 'Read as an axis and an angle.',
  'convert.readAs.rotationVector':
    'Read as a rotation vector: its direction is the axis and its length the angle, in radians.',
  'convert.readAs.matrix':
    'Read as a 3×3 rotation matrix (rows), checked to be orthonormal with determinant +1.',
  'convert.readAs.euler': 'Read as Euler angles {order}, {frame}.',
  'convert.frame.intrinsic': 'intrinsic',
  'convert.frame.extrinsic': 'extrinsic',
  'convert.normalised': 'The numbers had length {norm}; they were scaled to a unit quaternion.',
  'convert.form.read': 'q as read',
  'convert.form.hamilton': 'q⁻¹: this turn as every library takes it (Hamilton, active)',
  'convert.meaning.jpl':
    'Read in JPL’s product, these numbers turn a vector by q ⊗ v ⊗ q⁻¹, which is Hamilton’s q⁻¹ v q: the same axis, the opposite angle. The die, the matrix, the Euler angles and the code show that turn; a library, which multiplies by Hamilton’s rule, needs q⁻¹ = (−x, −y, −z, w) for it.',
  'convert.meaning.passive':
    'Read passively, these numbers turn the frame, and a vector’s coordinates in the turned frame are q⁻¹ v q: the active turn by q⁻¹, about the same axis by the opposite angle. The die, the matrix, the Euler angles and the code show that map of coordinates; a library needs q⁻¹ = (−x, −y, −z, w) for it.',
  'convert.meaning.both':
    'JPL’s product and the passive sense together turn a vector as Hamilton’s active q v q⁻¹ does: q ⊗ v ⊗ q⁻¹ read passively is q⁻¹ ⊗ v ⊗ q, Hamilton’s q v q⁻¹. The two swaps cancel, and the forms below are those of q itself.',
  'convert.form.wxyzInverse': 'q⁻¹, w first',
  'convert.form.xyzwInverse': 'q⁻¹, w last',
  'convert.form.negatedInverse': '−q⁻¹, the same rotation',
  'convert.form.wxyz': 'q, w first',
  'convert.form.xyzw': 'q, w last',
  'convert.form.negated': '−q, the same rotation',
  'convert.form.axisAngle': 'axis and angle',
  'convert.form.axisAngleValue': 'axis {axis}, angle {angle}°',
  'convert.form.matrix': 'matrix (rows)',
  'convert.euler.caption': 'Euler angles in every order, in degrees to 0.1° (first, second, third)',
  'convert.euler.axes': 'axes',
  'convert.euler.angles': 'angles',
  'convert.euler.order': 'order',
  'convert.euler.lock':
    'gimbal lock: the first and third angles are not determined one by one, and the third is set to 0',
  'convert.refuse.empty': 'Paste something first: the box is empty.',
  'convert.refuse.notNumbers': '“{fragment}” is neither a number nor a word this box knows.',
  'convert.refuse.nonFinite': '“{fragment}” is not a finite number.',
  'convert.refuse.wrongCount.quaternion': 'A quaternion is four numbers; here there are {count}.',
  'convert.refuse.wrongCount.axisAngle':
    'An axis and an angle are four numbers, three for the axis and one for the angle; here there are {count}.',
  'convert.refuse.wrongCount.rotationVector':
    'A rotation vector is three numbers; here there are {count}.',
  'convert.refuse.wrongCount.matrix': 'A 3×3 matrix is nine numbers; here there are {count}.',
  'convert.refuse.wrongCount.euler': 'Euler angles are three numbers; here there are {count}.',
  'convert.refuse.wrongCount.any':
    'Four numbers make a quaternion and nine a matrix; here there are {count}.',
  'convert.refuse.bareTriple':
    'Three numbers alone could be Euler angles or a rotation vector: write “euler XYZ …” with an order, or “rotvec …”.',
  'convert.refuse.ambiguousComma':
    'Commas between digits and spaces between numbers: is the comma a decimal point? Write decimals with a point.',
  'convert.refuse.mixedUnits': 'Degrees and radians in one text: use one unit.',
  'convert.refuse.zeroQuaternion':
    'The zero quaternion is no rotation: it has no direction to normalise.',
  'convert.refuse.zeroAxis': 'The zero axis has no direction.',
  'convert.refuse.unknownOrder': '“{given}” is not an Euler order. Known orders: {known}.',
  'convert.refuse.noOrder': 'Euler angles need their order, such as ZYX. Known orders: {known}.',
  'convert.refuse.notOrthonormal':
    'Not a rotation matrix: its rows are off orthonormal by {error}, more than the {tolerance} allowed for rounding.',
  'convert.refuse.reflection':
    'This matrix is a mirror image (determinant {determinant}), which no rotation makes.',
  'convert.refuse.tooLong': 'The text is longer than {max} characters.',
  'convert.try':
    'Paste a quaternion straight from your code, for example `new THREE.Quaternion(0.1, 0.2, 0.3, 0.927)`, and see the die turned by it. Then switch the order of four bare numbers, or try the examples: the same rotation in Eigen’s order, a matrix, Euler angles.',
  'convert.order':
    'The same four numbers mean different rotations in different libraries. three.js, Unity, gl-matrix and SciPy (by default) store x, y, z, w, with w last; Eigen’s constructor and this page take w first. A constructor call says which order it is, so it is read in that order; four bare numbers do not.',
  'convert.sign':
    'q and −q are one rotation: every form below is the same for both, except the four numbers, which change sign. A library may give you either.',
  'convert.code.title': 'The same rotation in code',
  'convert.code.hint':
    'Each snippet builds this rotation from its axis and angle, with a comment on the library’s pitfall. The three.js and gl-matrix ones are run against the real libraries in the tests.',
} as const;

export type ConvertMessageKey = keyof typeof texts;

declare module '../../i18n' {
  interface ChapterMessages
    extends Record<keyof typeof texts | ChapterMetaKeys<'convert'>, string> {}
}
