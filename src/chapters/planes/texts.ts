import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "2+2 planes" chapter, in English and Russian. */
export const planesTexts = defineTexts(
  {
    'chapter.planes.title': '2+2 planes',
    'chapter.planes.short': 'the (w,z) and (x,y) planes',
    'chapter.planes.cite': '§6, (6.7)–(6.8), (6.18)',
    'chapter.planes.alt':
      'Three arrows from the origin, q (green), p (blue) and qp (red), shown in the chosen frame with the axis n, the path of qp and the unit circle of the (x, y) plane. Below, two flat panels show the (w, z) and (x, y) parts of the same three quaternions.',
    'planes.frameWorld': 'world frame',
    'planes.frameQ': 'q-frame',
    'planes.frameP': 'p-frame',
    'planes.figure': 'The 2+2 planes of q, p and qp in the {frame}',
    'planes.wzTitle': '(w, z) plane: w + k z',
    'planes.xyTitle': '(x, y) plane: x + k y',
    'planes.wzLabel':
      'The (w, z) plane in the {frame}: the parts w + k z of q, p and qp as points, with the unit circle, the path of qp and the arc from p to qp.',
    'planes.xyLabel':
      'The (x, y) plane in the {frame}: the parts x + k y of q, p and qp as points, with the unit circle, the path of qp and the arc from p to qp.',
    'planes.describe': 'q: {q}. p: {p}. qp: {qp}. qp’s part is p’s turned by {turn}.',
    'planes.pointAt': 'angle {angle}, radius {radius}',
    'planes.atOrigin': 'at the origin (no angle)',
    'planes.noAngle': 'no angle',
    'planes.turnCaption': 'qp is p turned by {turn}; φ = {phi}',
    'planes.turnNone': 'p has no part in this plane, so there is no angle to compare.',
    'planes.path': 'whole path of qp',
    'planes.frameNote':
      'This chapter opens in the q-frame, where (6.18) can be seen directly. The switch shows the same planes in the world or in the p-frame, where the law need not hold.',
    'planes.readoutHeading': 'Components in the {frame}',
    'planes.plane': 'plane',
    'planes.argP': 'arg p',
    'planes.argQp': 'arg qp',
    'planes.turned': 'turned by',
    'planes.checkHolds': 'Both planes turned by φ = {phi}, as (6.18) says.',
    'planes.checkQFrame':
      'In the q-frame every plane with a part turns by φ = {phi}; here a plane has no part, so it has no angle.',
    'planes.checkOther':
      'In this frame the planes turned by {wz} and {xy}, which need not equal φ = {phi}. Switch to the q-frame, where q = exp(kφ), to see both turn by φ.',
    'planes.zeroPart':
      'p has no {plane} part in this frame (it is 0), so that plane has no angle; in the q-frame qp’s part there is 0 too.',
    'planes.signNote':
      'Signs: the (x, y) part is written x + k y and stands to the left of i, as in q = q₀₃ + q₁₂ i. Then left multiplication by exp(kφ) multiplies both parts by exp(kφ), and both angles grow by +φ. Written to the right of i instead, i exp(−kθ₁₂), the angle changes sign; this is why (6.18) shows j p₂ exp(−kφ), which is the same turn by +φ.',
    'planes.equivNote': '≡ means equal up to whole turns of 360°.',
    'planes.lawHeading': 'In the q-frame',
    'planes.try':
      'Press play on φ and watch the two panels: the red point runs round a circle in each. Then switch to the world and back to the q-frame, and change the axis of p.',
    'planes.predict':
      'Before you press play in the q-frame: in which of the two planes will qp turn faster?',
    'planes.reveal': 'Show the answer',
    'planes.answer':
      'In neither: both parts of qp turn at exactly the rate of φ, by the same angle φ. Only the radii differ: |p₀₃| in one plane, |p₁₂| in the other.',
    'planes.notice':
      'In the q-frame q is a point of the unit circle in the (w, z) plane at angle φ and sits at the origin of the (x, y) plane. The red point qp is the blue point p turned by φ in both planes, so the trace is an arc of a circle about the origin in each. In the world frame the same product traces curves that are not circles.',
    'planes.why':
      'In the q-frame q = cos φ + k sin φ = exp(kφ) is a “complex number” with k as its imaginary unit. A quaternion splits as p = p₀₃ + p₁₂ i, where both parts are built from 1 and k alone, so they commute with exp(kφ). Hence qp = exp(kφ) p₀₃ + (exp(kφ) p₁₂) i: multiplying by q multiplies each part by exp(kφ), which turns it by φ. In 3D this is the turn of vec p about q’s axis, with the slide along the axis that the cylinder shows.',
  },
  {
    'chapter.planes.title': 'Плоскости 2+2',
    'chapter.planes.short': 'плоскости (w,z) и (x,y)',
    'chapter.planes.cite': '§6, (6.7)–(6.8), (6.18)',
    'chapter.planes.alt':
      'Три стрелки из начала координат, q (зелёная), p (синяя) и qp (красная), в выбранной системе координат вместе с осью n, путём qp и единичной окружностью плоскости (x, y). Ниже две плоские панели показывают части (w, z) и (x, y) тех же трёх кватернионов.',
    'planes.frameWorld': 'исходная система',
    'planes.frameQ': 'система q',
    'planes.frameP': 'система p',
    'planes.figure': 'Плоскости 2+2 кватернионов q, p и qp; {frame}',
    'planes.wzTitle': 'Плоскость (w, z): w + k z',
    'planes.xyTitle': 'Плоскость (x, y): x + k y',
    'planes.wzLabel':
      'Плоскость (w, z); {frame}: части w + k z кватернионов q, p и qp в виде точек, с единичной окружностью, путём qp и дугой от p к qp.',
    'planes.xyLabel':
      'Плоскость (x, y); {frame}: части x + k y кватернионов q, p и qp в виде точек, с единичной окружностью, путём qp и дугой от p к qp.',
    'planes.describe': 'q: {q}. p: {p}. qp: {qp}. Часть qp — это часть p, повёрнутая на {turn}.',
    'planes.pointAt': 'угол {angle}, радиус {radius}',
    'planes.atOrigin': 'в начале координат (угла нет)',
    'planes.noAngle': 'угла нет',
    'planes.turnCaption': 'qp — это p, повёрнутый на {turn}; φ = {phi}',
    'planes.turnNone': 'У p нет части в этой плоскости, поэтому сравнивать углы нечего.',
    'planes.path': 'весь путь qp',
    'planes.frameNote':
      'Эта глава открывается в системе q, где (6.18) видно сразу. Переключатель покажет те же плоскости в исходной системе или в системе p, где этот закон выполняться не обязан.',
    'planes.readoutHeading': 'Компоненты: {frame}',
    'planes.plane': 'плоскость',
    'planes.argP': 'arg p',
    'planes.argQp': 'arg qp',
    'planes.turned': 'поворот на',
    'planes.checkHolds': 'Обе плоскости повернулись на φ = {phi}, как и говорит (6.18).',
    'planes.checkQFrame':
      'В системе q каждая плоскость, где есть часть, поворачивается на φ = {phi}; здесь в одной плоскости части нет, и угла у неё нет.',
    'planes.checkOther':
      'В этой системе плоскости повернулись на {wz} и {xy}, что не обязано равняться φ = {phi}. Перейдите в систему q, где q = exp(kφ), и обе повернутся на φ.',
    'planes.zeroPart':
      'У p нет части в плоскости {plane} в этой системе (она равна 0), поэтому угла у этой плоскости нет; в системе q часть qp там тоже 0.',
    'planes.signNote':
      'Знаки: часть (x, y) записана как x + k y и стоит слева от i, как в q = q₀₃ + q₁₂ i. Тогда умножение слева на exp(kφ) умножает обе части на exp(kφ), и оба угла растут на +φ. Если записать её справа от i, i exp(−kθ₁₂), знак угла меняется; поэтому в (6.18) стоит j p₂ exp(−kφ) — это тот же поворот на +φ.',
    'planes.equivNote': '≡ означает равенство с точностью до целых оборотов на 360°.',
    'planes.lawHeading': 'В системе q',
    'planes.try':
      'Запустите φ и смотрите на обе панели: красная точка бежит по окружности в каждой. Потом переключитесь в исходную систему и обратно в систему q и поменяйте ось p.',
    'planes.predict':
      'Прежде чем запустить φ в системе q: в какой из двух плоскостей qp будет поворачиваться быстрее?',
    'planes.reveal': 'Показать ответ',
    'planes.answer':
      'Ни в какой: обе части qp поворачиваются ровно со скоростью φ, на один и тот же угол φ. Различаются только радиусы: |p₀₃| в одной плоскости и |p₁₂| в другой.',
    'planes.notice':
      'В системе q кватернион q — это точка единичной окружности в плоскости (w, z) под углом φ, а в плоскости (x, y) он стоит в начале координат. Красная точка qp — это синяя точка p, повёрнутая на φ в обеих плоскостях, поэтому след в каждой — дуга окружности с центром в начале координат. В исходной системе то же произведение рисует кривые, которые не являются окружностями.',
    'planes.why':
      'В системе q кватернион q = cos φ + k sin φ = exp(kφ) — «комплексное число» с мнимой единицей k. Кватернион раскладывается как p = p₀₃ + p₁₂ i, где обе части составлены только из 1 и k и потому перестановочны с exp(kφ). Отсюда qp = exp(kφ) p₀₃ + (exp(kφ) p₁₂) i: умножение на q умножает каждую часть на exp(kφ), то есть поворачивает её на φ. В трёхмерном пространстве это поворот vec p вокруг оси q вместе со скольжением вдоль оси, которое показывает цилиндр.',
  },
);
