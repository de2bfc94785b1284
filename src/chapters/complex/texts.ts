import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Complex numbers" chapter, in English and Russian. */
export const complexTexts = defineTexts(
  {
    'chapter.complex.title': 'Complex numbers',
    'chapter.complex.short': 'multiply two points of the plane',
    'chapter.complex.cite': '§2, (2.7)–(2.15)',
    'chapter.complex.alt':
      'The complex plane with the unit circle: the factors z₁ (green) and z₂ (blue), their product z₁z₂ (red), the arcs of their angles and the mirror images z̄₁, z̄₂.',
    'complex.point': 'Point {name}',
    'complex.pointRole': 'movable point',
    'complex.pointValue': '{name} = {value}; r = {r}, φ = {phi}',
    'complex.pointHelp':
      'Drag z₁ or z₂, or focus one and move it with the arrow keys (0.1 a press; with Shift 0.01). A factor stays within {max} of 0.',
    'complex.zoomIn': 'Zoom in',
    'complex.zoomOut': 'Zoom out',
    'complex.outside': '{name} is outside the view (r = {r}): zoom out to see it.',
    'complex.factor': 'Factor {name}',
    'complex.modulus': 'Modulus r of {name}',
    'complex.modulusInput': 'r of {name}',
    'complex.angle': 'Angle φ of {name}, degrees',
    'complex.angleInput': 'φ of {name} in degrees',
    'complex.presets': 'Try z₂ =',
    'complex.presetI': 'i (a quarter turn)',
    'complex.presetMinusOne': '−1 (a half turn)',
    'complex.presetConjugate': 'z̄₁ (the mirror of z₁)',
    'complex.showConjugates': 'conjugates z̄₁, z̄₂',
    'complex.showEuler': 'e^(iφ₁) on the unit circle, with cos φ₁ and sin φ₁',
    'complex.rule': 'By the rule (2.7): r₁r₂ = {r}, φ₁ + φ₂ = {phi}.',
    'complex.wrapped': 'φ₁ + φ₂ = {sum} points the same way as {wrapped}: a full turn is 360°.',
    'complex.zero':
      'A factor is 0: it has no angle, and the product is 0 whatever the other factor is.',
    'complex.try':
      'Drag the green point z₁ and the blue point z₂, or set their distance r and angle φ with the sliders. Watch the red point z₁z₂.',
    'complex.predict': 'Before you press “i (a quarter turn)”: where will z₁z₂ go when z₂ = i?',
    'complex.reveal': 'Show the answer',
    'complex.answer':
      'To z₁ turned a quarter turn counter-clockwise, at the same distance from 0: i has r = 1 and φ = 90°, so it only turns.',
    'complex.notice':
      'The red distance is always the green one times the blue one, and the red arc is the green arc followed by the blue one. A factor on the unit circle (r = 1) does not stretch anything: it only turns. The mirror image z̄ across the real axis has the opposite angle, so z z̄ has angle 0 and lies on the positive real axis, at |z|².',
    'complex.why':
      'Writing z = r(cos φ + i sin φ) and multiplying out with i² = −1 gives r₁r₂(cos(φ₁ + φ₂) + i sin(φ₁ + φ₂)) by the addition formulas of sine and cosine. That is why multiplying by z stretches the whole plane by r and turns it by φ about 0, and why e^(iφ) is a fair name for cos φ + i sin φ: angles add the way exponents do.',
    'complex.bridge':
      'Keep this picture: a unit factor turns the plane by its angle. A unit quaternion cos φ + n sin φ does the same, turning two planes at once by φ; the later chapters show which planes.',
  },
  {
    'chapter.complex.title': 'Комплексные числа',
    'chapter.complex.short': 'умножение точек плоскости',
    'chapter.complex.cite': '§2, (2.7)–(2.15)',
    'chapter.complex.alt':
      'Комплексная плоскость с единичной окружностью: множители z₁ (зелёный) и z₂ (синий), их произведение z₁z₂ (красное), дуги их углов и зеркальные отражения z̄₁, z̄₂.',
    'complex.point': 'Точка {name}',
    'complex.pointRole': 'подвижная точка',
    'complex.pointValue': '{name} = {value}; r = {r}, φ = {phi}',
    'complex.pointHelp':
      'Перетащите z₁ или z₂ либо выберите точку клавишей Tab и двигайте стрелками (на 0,1 за нажатие, с Shift — на 0,01). Множитель не уходит от 0 дальше чем на {max}.',
    'complex.zoomIn': 'Приблизить',
    'complex.zoomOut': 'Отдалить',
    'complex.outside': '{name} за краем рисунка (r = {r}): отдалите, чтобы увидеть.',
    'complex.factor': 'Множитель {name}',
    'complex.modulus': 'Модуль r числа {name}',
    'complex.modulusInput': 'r числа {name}',
    'complex.angle': 'Угол φ числа {name}, градусы',
    'complex.angleInput': 'φ числа {name} в градусах',
    'complex.presets': 'Попробуйте z₂ =',
    'complex.presetI': 'i (четверть оборота)',
    'complex.presetMinusOne': '−1 (пол-оборота)',
    'complex.presetConjugate': 'z̄₁ (отражение z₁)',
    'complex.showConjugates': 'сопряжённые z̄₁, z̄₂',
    'complex.showEuler': 'e^(iφ₁) на единичной окружности, с cos φ₁ и sin φ₁',
    'complex.rule': 'По правилу (2.7): r₁r₂ = {r}, φ₁ + φ₂ = {phi}.',
    'complex.wrapped':
      'φ₁ + φ₂ = {sum} указывает туда же, куда {wrapped}: полный оборот — это 360°.',
    'complex.zero':
      'Один из множителей равен 0: у него нет угла, и произведение равно 0, каким бы ни был другой множитель.',
    'complex.try':
      'Перетаскивайте зелёную точку z₁ и синюю точку z₂ или задавайте их расстояние r и угол φ ползунками. Следите за красной точкой z₁z₂.',
    'complex.predict': 'Прежде чем нажать «i (четверть оборота)»: куда попадёт z₁z₂, когда z₂ = i?',
    'complex.reveal': 'Показать ответ',
    'complex.answer':
      'В точку z₁, повёрнутую на четверть оборота против часовой стрелки, на том же расстоянии от 0: у i r = 1 и φ = 90°, поэтому оно только поворачивает.',
    'complex.notice':
      'Красное расстояние всегда равно зелёному, умноженному на синее, а красная дуга — это зелёная дуга, за которой идёт синяя. Множитель на единичной окружности (r = 1) ничего не растягивает, а только поворачивает. Отражение z̄ относительно действительной оси имеет противоположный угол, поэтому у z z̄ угол 0, и оно лежит на положительной действительной полуоси, в точке |z|².',
    'complex.why':
      'Если записать z = r(cos φ + i sin φ) и перемножить, пользуясь i² = −1, то по формулам сложения синуса и косинуса получится r₁r₂(cos(φ₁ + φ₂) + i sin(φ₁ + φ₂)). Поэтому умножение на z растягивает всю плоскость в r раз и поворачивает её на φ вокруг 0, и поэтому cos φ + i sin φ честно обозначают e^(iφ): углы складываются так же, как показатели степени.',
    'complex.bridge':
      'Запомните эту картинку: единичный множитель поворачивает плоскость на свой угол. Единичный кватернион cos φ + n sin φ делает то же самое, но поворачивает на φ сразу две плоскости; какие — покажут следующие главы.',
  },
);
