import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Rotation q p q⁻¹" chapter, in English and Russian. */
export const rotationTexts = defineTexts(
  {
    'chapter.rotation.title': 'Rotation q p q⁻¹',
    'chapter.rotation.short': 'the cone and the double angle',
    'chapter.rotation.cite': '§6, (6.24)–(6.29)',
    'chapter.rotation.alt':
      'Arrows from the origin: q (green), p (blue) and q p q⁻¹ (red). q p q⁻¹ sweeps a translucent cone about the axis n of q, and its tip runs on a circle of the cylinder about n. In the two-step mode an orange arrow p q⁻¹ shows the halfway point; the comparison adds q⁻¹ p and q⁻¹ p q.',
    'rotation.label.qpqInv': 'q p q⁻¹',
    'rotation.label.pqInv': 'p q⁻¹',
    'rotation.label.qInvP': 'q⁻¹ p',
    'rotation.label.qInvPq': 'q⁻¹ p q',
    'rotation.toggle.cone': 'cone swept by q p q⁻¹',
    'rotation.toggle.trace': 'trace of the tip',
    'rotation.toggle.circle': 'whole circle',
    'rotation.toggle.compare': 'compare with q⁻¹ p and q⁻¹ p q',
    'rotation.steps.legend': 'At once or in two steps',
    'rotation.steps.direct': 'At once',
    'rotation.steps.one': 'Step 1: p q⁻¹',
    'rotation.steps.two': 'Step 2: q (p q⁻¹)',
    'rotation.steps.back': 'Previous step',
    'rotation.steps.next': 'Next step',
    'rotation.steps.status0': 'q p q⁻¹ at once: the arrow turns by 2φ about n.',
    'rotation.steps.status1':
      'Step 1 of 2, p → p q⁻¹: q⁻¹ on the right turns the part perpendicular to n by +φ, and the tip slides along the cylinder.',
    'rotation.steps.status2':
      'Step 2 of 2, p q⁻¹ → q (p q⁻¹): q on the left turns it by another +φ and slides it back to the height of p.',
    'rotation.readout.pqInv': 'p q⁻¹ (after step 1)',
    'rotation.readout.qpqInv': 'q p q⁻¹',
    'rotation.readout.qInvP': 'q⁻¹ p (turns by −φ)',
    'rotation.readout.qInvPq': 'q⁻¹ p q (turns by −2φ)',
    'rotation.readout.p0': 'scalar part p₀',
    'rotation.readout.r0': 'scalar part (q p q⁻¹)₀',
    'rotation.readout.kept': 'equal for every φ: q p q⁻¹ keeps the scalar part of p',
    'rotation.table.caption': 'What each product does to p, measured about n',
    'rotation.table.product': 'product',
    'rotation.table.turn': 'turn',
    'rotation.table.along': 'along n',
    'rotation.table.scalar': 'scalar',
    'rotation.table.start': 'p (start)',
    'rotation.table.note':
      'Turn: how far the part perpendicular to n has turned from that of p, in (−180°, 180°]; 2φ is taken modulo 360°.',
    'rotation.degenerate.onAxis':
      'vec p lies on the axis n: the cone has shrunk to a line and q p q⁻¹ does not move at all, whatever φ is. There is nothing perpendicular to n to turn.',
    'rotation.degenerate.pScalar':
      'p = ±1 has no vector part: there is nothing to rotate, and q p q⁻¹ = p.',
    'rotation.degenerate.qScalar':
      'q = ±1 (φ = 0° or 180°): the rotation angle 2φ is 0° or 360°, so q p q⁻¹ = p.',
    'rotation.try':
      'Press play on φ, or drag it, and watch the red arrow q p q⁻¹. Then press “Next step” to make the same rotation in two moves, and tick the comparison to add q⁻¹ p and q⁻¹ p q.',
    'rotation.predict':
      'Before you press play: when the quaternion angle φ goes from 0° to 90°, how far round the axis n will q p q⁻¹ go?',
    'rotation.reveal': 'Show the answer',
    'rotation.answer':
      'Half a turn, 180°: the rotation angle is 2φ, twice the quaternion angle. At φ = 180° the arrow is back where it started, although q is now −1.',
    'rotation.notice':
      'The arrow sweeps a cone with its apex at the origin, and its tip runs on one circle of the cylinder about n, at the height of p. Its length, its height along n and the scalar part never change: compare p₀ with (q p q⁻¹)₀ in the numbers.',
    'rotation.why':
      'Each multiplication moves p on the cylinder about n. q⁻¹ on the right turns the perpendicular part by +φ and turns the (w, z) part by −φ, so p q⁻¹ slides along the cylinder and its scalar part changes. q on the left turns the perpendicular part by another +φ but turns the (w, z) part by +φ, back to where it was. Together the perpendicular part has turned by 2φ and everything else is as in p. With q⁻¹ on the left (q⁻¹ p, then q⁻¹ p q) every turn goes the other way.',
    'rotation.formulas.world': 'The product itself, with the current numbers:',
    'rotation.formulas.frame':
      'The article’s computation, in q’s special frame (n along k and p with no i-part; choose “q-frame” to see the scene in it):',
    'rotation.formulas.steps': 'The two steps in the same frame:',
  },
  {
    'chapter.rotation.title': 'Поворот q p q⁻¹',
    'chapter.rotation.short': 'конус и двойной угол',
    'chapter.rotation.cite': '§6, (6.24)–(6.29)',
    'chapter.rotation.alt':
      'Стрелки из начала координат: q (зелёная), p (синяя) и q p q⁻¹ (красная). q p q⁻¹ заметает полупрозрачный конус вокруг оси n кватерниона q, а её конец бежит по окружности на цилиндре вокруг n. В режиме двух шагов оранжевая стрелка p q⁻¹ показывает середину пути; сравнение добавляет q⁻¹ p и q⁻¹ p q.',
    'rotation.label.qpqInv': 'q p q⁻¹',
    'rotation.label.pqInv': 'p q⁻¹',
    'rotation.label.qInvP': 'q⁻¹ p',
    'rotation.label.qInvPq': 'q⁻¹ p q',
    'rotation.toggle.cone': 'конус, который заметает q p q⁻¹',
    'rotation.toggle.trace': 'след конца стрелки',
    'rotation.toggle.circle': 'вся окружность',
    'rotation.toggle.compare': 'сравнить с q⁻¹ p и q⁻¹ p q',
    'rotation.steps.legend': 'Сразу или в два шага',
    'rotation.steps.direct': 'Сразу',
    'rotation.steps.one': 'Шаг 1: p q⁻¹',
    'rotation.steps.two': 'Шаг 2: q (p q⁻¹)',
    'rotation.steps.back': 'Предыдущий шаг',
    'rotation.steps.next': 'Следующий шаг',
    'rotation.steps.status0': 'q p q⁻¹ сразу: стрелка поворачивается на 2φ вокруг n.',
    'rotation.steps.status1':
      'Шаг 1 из 2, p → p q⁻¹: q⁻¹ справа поворачивает перпендикулярную к n часть на +φ, а конец стрелки скользит вдоль цилиндра.',
    'rotation.steps.status2':
      'Шаг 2 из 2, p q⁻¹ → q (p q⁻¹): q слева поворачивает её ещё на +φ и возвращает на высоту p.',
    'rotation.readout.pqInv': 'p q⁻¹ (после шага 1)',
    'rotation.readout.qpqInv': 'q p q⁻¹',
    'rotation.readout.qInvP': 'q⁻¹ p (поворот на −φ)',
    'rotation.readout.qInvPq': 'q⁻¹ p q (поворот на −2φ)',
    'rotation.readout.p0': 'скалярная часть p₀',
    'rotation.readout.r0': 'скалярная часть (q p q⁻¹)₀',
    'rotation.readout.kept': 'равны при любом φ: q p q⁻¹ сохраняет скалярную часть p',
    'rotation.table.caption': 'Что каждое произведение делает с p (измерено относительно n)',
    'rotation.table.product': 'произведение',
    'rotation.table.turn': 'поворот',
    'rotation.table.along': 'вдоль n',
    'rotation.table.scalar': 'скаляр',
    'rotation.table.start': 'p (начало)',
    'rotation.table.note':
      'Поворот: на сколько перпендикулярная к n часть повернулась относительно такой же части p, в пределах (−180°, 180°]; 2φ берётся по модулю 360°.',
    'rotation.degenerate.onAxis':
      'vec p лежит на оси n: конус выродился в прямую, и q p q⁻¹ вообще не движется, каким бы ни был φ. Перпендикулярной к n части, которую можно было бы повернуть, нет.',
    'rotation.degenerate.pScalar':
      'У p = ±1 нет векторной части: поворачивать нечего, и q p q⁻¹ = p.',
    'rotation.degenerate.qScalar':
      'q = ±1 (φ = 0° или 180°): угол поворота 2φ равен 0° или 360°, поэтому q p q⁻¹ = p.',
    'rotation.try':
      'Запустите φ или двигайте его и следите за красной стрелкой q p q⁻¹. Потом нажмите «Следующий шаг», чтобы сделать тот же поворот в два хода, и включите сравнение, чтобы добавить q⁻¹ p и q⁻¹ p q.',
    'rotation.predict':
      'Прежде чем нажать «пуск»: когда угол кватерниона φ пройдёт от 0° до 90°, на сколько q p q⁻¹ повернётся вокруг оси n?',
    'rotation.reveal': 'Показать ответ',
    'rotation.answer':
      'На пол-оборота, 180°: угол поворота равен 2φ, удвоенному углу кватерниона. При φ = 180° стрелка возвращается на место, хотя q теперь равен −1.',
    'rotation.notice':
      'Стрелка заметает конус с вершиной в начале координат, а её конец бежит по одной окружности цилиндра вокруг n, на высоте p. Длина стрелки, её высота вдоль n и скалярная часть не меняются: сравните p₀ и (q p q⁻¹)₀ в числах.',
    'rotation.why':
      'Каждое умножение двигает p по цилиндру вокруг n. q⁻¹ справа поворачивает перпендикулярную часть на +φ, а часть (w, z) — на −φ, поэтому p q⁻¹ сдвигается вдоль цилиндра и его скалярная часть меняется. q слева поворачивает перпендикулярную часть ещё на +φ, а часть (w, z) — на +φ, то есть обратно. В итоге перпендикулярная часть повернулась на 2φ, а всё остальное осталось как у p. Если q⁻¹ стоит слева (q⁻¹ p, затем q⁻¹ p q), все повороты идут в другую сторону.',
    'rotation.formulas.world': 'Само произведение, с текущими числами:',
    'rotation.formulas.frame':
      'Вычисление из статьи, в специальной системе координат q (n направлена по k, у p нет i-части; выберите «Система q», чтобы увидеть сцену в ней):',
    'rotation.formulas.steps': 'Два шага в той же системе координат:',
  },
);
