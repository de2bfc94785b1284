import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Unit quaternions" chapter, in English and Russian. */
export const unitTexts = defineTexts(
  {
    'chapter.unit.title': 'Unit quaternions',
    'chapter.unit.short': 'q as a point of the unit ball',
    'chapter.unit.cite': '§6, (6.1), (6.31)',
    'chapter.unit.alt':
      'The unit ball drawn as a wire sphere, with the arrow vec q (green) inside it on the diameter through the axis n, p (blue) and the rotated q p q⁻¹ (red). With −q shown: the arrow −q (yellow-green) at the opposite point, a wire ball marking (−q) p (−q)⁻¹ on the tip of q p q⁻¹, and the products qp and (−q) p pointing opposite ways.',
    'unit.label.negQ': '−q',
    'unit.label.conj': 'q p q⁻¹',
    'unit.label.negConj': '(−q) p (−q)⁻¹',
    'unit.label.negQp': '(−q) p',
    'unit.toggle.sphere': 'boundary of the unit ball',
    'unit.toggle.diameter': 'the diameter along n',
    'unit.negate.legend': 'q and −q',
    'unit.negate.show': 'Show −q beside q',
    'unit.negate.halfTurn': 'Add 180° to φ',
    'unit.negate.hint': 'φ + 180° turns q into −q.',
    'unit.readout.radius': '|vec q|, the distance from the centre of the ball',
    'unit.readout.scalar': 'q₀ = ±√(1 − |vec q|²), with the sign of q',
    'unit.readout.axis': 'n = vec q / |vec q| (5.1)',
    'unit.readout.axisUndefined': 'undefined (vec q = 0)',
    'unit.readout.axisFlipped':
      'This is −n, because sin φ < 0: (5.1) reads q as cos(−φ) + (−n) sin(−φ), which is the same quaternion.',
    'unit.readout.negQ': '−q',
    'unit.readout.sameRotation': 'The same rotation',
    'unit.readout.conjDifference': 'largest difference between q p q⁻¹ and (−q) p (−q)⁻¹',
    'unit.readout.differentProducts': 'Different products',
    'unit.readout.productSum': 'largest component of qp + (−q) p, since (−q) p = −qp',
    'unit.readout.showNegHint': 'Press “Show −q beside q” to compare.',
    'unit.degenerate.noAxis':
      'q = ±1: vec q = 0, so n = vec q / |vec q| is undefined (0 / 0). Every axis gives the same q, and the rotation q p q⁻¹ does nothing.',
    'unit.figure.title': '3+1: the scalar part beside the ball',
    'unit.figure.alt':
      'The unit circle of the plane spanned by 1 and n: q₀ up, vec q · n across. q is the point at the angle φ = {phi} from the q₀ axis; its height is q₀ = {q0} and its distance from the centre of the ball is |vec q| = {r}.',
    'unit.figure.scalar': '|vec q| = {r},  q₀ = ±√(1 − |vec q|²) = {q0}',
    'unit.figure.choice':
      'The point of the ball fixes q₀ only up to its sign. The other choice, q₀ = {other} (the hollow dot), is another quaternion over the same point: it rotates by −2φ.',
    'unit.figure.negate':
      '−q is the opposite point of the circle (φ + 180°), with q₀ = {q0}, and the opposite point of the ball.',
    'unit.try':
      'Drag φ or press play: the point vec q slides along the diameter of the ball through n, and beside the ball q runs round the unit circle with its scalar part q₀. Then show −q and press “Add 180° to φ”.',
    'unit.predict':
      'Before you press “Add 180° to φ”: where will the arrow q go, and will q p q⁻¹ move?',
    'unit.reveal': 'Show the answer',
    'unit.answer':
      'q jumps to the opposite point of the ball and q₀ changes sign: φ + 180° gives −q. But q p q⁻¹ stays exactly where it was, because −q makes the same rotation. Only the product qp turns round, into −qp.',
    'unit.notice':
      'A unit quaternion has four components but only three are free: its vector part can be any point of the unit ball, and then q₀ is fixed up to its sign. On the boundary sphere q₀ = 0 and q is a pure vector; at the centre q = ±1. q and −q sit at opposite points of the ball with opposite q₀.',
    'unit.why':
      'Because |q|² = q₀² + q₁² + q₂² + q₃² = 1 (6.1), no component is larger than 1, so there is an angle φ with q₀ = cos φ and |vec q| = |sin φ|. Dividing vec q by its length gives its direction n, and then q = cos φ + n sin φ (6.31). At q = ±1 the length is 0 and there is nothing to divide: every n will do. In q p q⁻¹ the factor q appears twice, so its sign cancels; in qp it appears once, so the sign stays.',
    'unit.formulas.negation': 'q beside −q, with the current numbers:',
  },
  {
    'chapter.unit.title': 'Единичные кватернионы',
    'chapter.unit.short': 'q как точка единичного шара',
    'chapter.unit.cite': '§6, (6.1), (6.31)',
    'chapter.unit.alt':
      'Единичный шар, нарисованный проволочной сферой, внутри него стрелка vec q (зелёная) на диаметре вдоль оси n, p (синяя) и повёрнутый q p q⁻¹ (красная). Если показан −q: стрелка −q (жёлто-зелёная) в противоположной точке, проволочный шарик на конце q p q⁻¹, отмечающий (−q) p (−q)⁻¹, и произведения qp и (−q) p, направленные в противоположные стороны.',
    'unit.label.negQ': '−q',
    'unit.label.conj': 'q p q⁻¹',
    'unit.label.negConj': '(−q) p (−q)⁻¹',
    'unit.label.negQp': '(−q) p',
    'unit.toggle.sphere': 'граница единичного шара',
    'unit.toggle.diameter': 'диаметр вдоль n',
    'unit.negate.legend': 'q и −q',
    'unit.negate.show': 'Показать −q рядом с q',
    'unit.negate.halfTurn': 'Прибавить 180° к φ',
    'unit.negate.hint': 'φ + 180° превращает q в −q.',
    'unit.readout.radius': '|vec q|, расстояние от центра шара',
    'unit.readout.scalar': 'q₀ = ±√(1 − |vec q|²), со знаком q',
    'unit.readout.axis': 'n = vec q / |vec q| (5.1)',
    'unit.readout.axisUndefined': 'не определена (vec q = 0)',
    'unit.readout.axisFlipped':
      'Это −n, потому что sin φ < 0: по (5.1) q читается как cos(−φ) + (−n) sin(−φ), а это тот же кватернион.',
    'unit.readout.negQ': '−q',
    'unit.readout.sameRotation': 'Один и тот же поворот',
    'unit.readout.conjDifference': 'наибольшая разница между q p q⁻¹ и (−q) p (−q)⁻¹',
    'unit.readout.differentProducts': 'Разные произведения',
    'unit.readout.productSum': 'наибольшая компонента qp + (−q) p, ведь (−q) p = −qp',
    'unit.readout.showNegHint': 'Нажмите «Показать −q рядом с q», чтобы сравнить.',
    'unit.degenerate.noAxis':
      'q = ±1: vec q = 0, поэтому n = vec q / |vec q| не определена (0 / 0). Любая ось даёт тот же q, а поворот q p q⁻¹ ничего не делает.',
    'unit.figure.title': '3+1: скалярная часть рядом с шаром',
    'unit.figure.alt':
      'Единичная окружность в плоскости, натянутой на 1 и n: q₀ вверх, vec q · n вправо. q — точка под углом φ = {phi} от оси q₀; её высота q₀ = {q0}, а расстояние от центра шара |vec q| = {r}.',
    'unit.figure.scalar': '|vec q| = {r},  q₀ = ±√(1 − |vec q|²) = {q0}',
    'unit.figure.choice':
      'Точка шара задаёт q₀ только с точностью до знака. Другой выбор, q₀ = {other} (пустой кружок), — это другой кватернион над той же точкой: он поворачивает на −2φ.',
    'unit.figure.negate':
      '−q — противоположная точка окружности (φ + 180°), с q₀ = {q0}, и противоположная точка шара.',
    'unit.try':
      'Двигайте φ или нажмите «пуск»: точка vec q скользит по диаметру шара вдоль n, а рядом с шаром q бежит по единичной окружности вместе со своей скалярной частью q₀. Потом покажите −q и нажмите «Прибавить 180° к φ».',
    'unit.predict':
      'Прежде чем нажать «Прибавить 180° к φ»: куда перейдёт стрелка q и сдвинется ли q p q⁻¹?',
    'unit.reveal': 'Показать ответ',
    'unit.answer':
      'q перепрыгнет в противоположную точку шара, и q₀ сменит знак: φ + 180° даёт −q. А q p q⁻¹ останется точно на месте, потому что −q задаёт тот же поворот. Развернётся только произведение qp — оно станет −qp.',
    'unit.notice':
      'У единичного кватерниона четыре компоненты, но свободны только три: векторная часть может быть любой точкой единичного шара, а q₀ тогда определён с точностью до знака. На граничной сфере q₀ = 0 и q — чистый вектор; в центре q = ±1. q и −q стоят в противоположных точках шара, и их q₀ противоположны.',
    'unit.why':
      'Поскольку |q|² = q₀² + q₁² + q₂² + q₃² = 1 (6.1), ни одна компонента не больше 1 по модулю, поэтому есть угол φ, для которого q₀ = cos φ и |vec q| = |sin φ|. Разделив vec q на его длину, получаем направление n, и тогда q = cos φ + n sin φ (6.31). При q = ±1 длина равна 0 и делить не на что: подойдёт любая n. В q p q⁻¹ множитель q встречается дважды, поэтому его знак сокращается; в qp — один раз, и знак остаётся.',
    'unit.formulas.negation': 'q рядом с −q, с текущими числами:',
  },
);
