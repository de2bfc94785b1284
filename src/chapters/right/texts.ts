import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Right multiplication" chapter, in English and Russian. */
export const rightTexts = defineTexts(
  {
    'chapter.right.title': 'Right multiplication',
    'chapter.right.short': 'p acts on q',
    'chapter.right.cite': '§6, (6.19)–(6.23)',
    'chapter.right.alt':
      'Three arrows from the origin: q (green), p (blue) and their product qp (red), with a translucent blue cylinder about the axis m of p, the trace of the tip of qp as θ changes and its whole ellipse.',
    'right.object.cylinderM': 'cylinder about m',
    'right.radius': 'cylinder radius |vec q⊥m|',
    'right.distance': 'distance of qp from the axis m',
    'right.invariant': 'equal for every θ',
    'right.angles': 'quaternion angle θ = {theta}; rotation angle 2θ = {twoTheta}',
    'right.turn': 'vec q⊥m turned about m to vec(qp)⊥m',
    'right.turnNote': 'always −θ = {minusTheta}: the opposite sense to the left action',
    'right.turnNone': 'vec q⊥m = 0: no direction to turn',
    'right.try':
      'Press “Play θ”, or drag θ, and watch qp go round the blue cylinder. Then change the axis of p or the angle φ of q and play again. The p-frame stands m upright, as the article draws it.',
    'right.predict':
      'Before you press play: θ grows. Will qp go round m the same way as it went round n in the left chapter when φ grew?',
    'right.reveal': 'Show the answer',
    'right.answer':
      'No, the other way: clockwise as seen from the tip of m, by θ itself (not 2θ). The readout of the turn shows −θ at every step.',
    'right.notice':
      'The red arrow qp stays on the blue cylinder about m, the axis of p: its distance from m equals the radius |vec q⊥m| for every θ. Its tip draws an ellipse on that cylinder, in a plane through the origin.',
    'right.why':
      'Multiplying by p = cos θ + m sin θ on the right turns the part of q perpendicular to m by −θ about m. The sense is reversed because the product holds the cross product vec q × m, with the factors in the other order than n × vec p on the left, and a cross product changes sign when its factors swap. The part along m and the scalar part mix with each other, so the tip slides along the cylinder, but its distance from m cannot change.',
    'right.formulas': 'The same, in numbers',
    'right.frameIntro':
      'In p’s special frame (m along z, n in the yz-plane) the article writes the factors and the product like this:',
    'right.signNote':
      'The exponent in (6.23) looks like a turn by +θ. But moving j across the exponential flips its sign, so in the (x, y) plane vec q⊥m = j q₂ turns by −θ, clockwise seen from m:',
    'right.degenerateQ':
      'q = ±1, so vec q = 0: the cylinder has radius 0 and has shrunk to its axis line m, and qp = ±p moves along that line.',
    'right.degenerateRadius':
      'vec q lies along the axis m of p, so the cylinder has shrunk to its axis line: qp moves along the line.',
  },
  {
    'chapter.right.title': 'Умножение справа',
    'chapter.right.short': 'p действует на q',
    'chapter.right.cite': '§6, (6.19)–(6.23)',
    'chapter.right.alt':
      'Три стрелки из начала координат: q (зелёная), p (синяя) и их произведение qp (красная), полупрозрачный синий цилиндр вокруг оси m кватерниона p, след конца qp при изменении θ и весь его эллипс.',
    'right.object.cylinderM': 'цилиндр вокруг m',
    'right.radius': 'радиус цилиндра |vec q⊥m|',
    'right.distance': 'расстояние от qp до оси m',
    'right.invariant': 'равны при любом θ',
    'right.angles': 'угол кватерниона θ = {theta}; угол поворота 2θ = {twoTheta}',
    'right.turn': 'поворот vec q⊥m вокруг m до vec(qp)⊥m',
    'right.turnNote':
      'всегда −θ = {minusTheta}: в обратную сторону по сравнению с умножением слева',
    'right.turnNone': 'vec q⊥m = 0: поворачивать нечего',
    'right.try':
      'Нажмите «Запустить θ» или двигайте θ и смотрите, как qp обходит синий цилиндр. Потом поменяйте ось p или угол φ кватерниона q и запустите снова. В системе p ось m стоит вертикально, как на рисунке статьи.',
    'right.predict':
      'Прежде чем нажать «пуск»: θ растёт. Пойдёт ли qp вокруг m в ту же сторону, в какую шло вокруг n в главе об умножении слева, когда рос φ?',
    'right.reveal': 'Показать ответ',
    'right.answer':
      'Нет, в другую: по часовой стрелке, если смотреть с конца m, и на сам угол θ (а не 2θ). Показание поворота на каждом шаге равно −θ.',
    'right.notice':
      'Красная стрелка qp не сходит с синего цилиндра вокруг m, оси p: её расстояние до m при любом θ равно радиусу |vec q⊥m|. Конец стрелки рисует на этом цилиндре эллипс, лежащий в плоскости через начало координат.',
    'right.why':
      'Умножение справа на p = cos θ + m sin θ поворачивает перпендикулярную к m часть q на −θ вокруг m. Направление обратное, потому что в произведении стоит векторное произведение vec q × m, где сомножители идут в другом порядке, чем в n × vec p при умножении слева, а векторное произведение при перестановке сомножителей меняет знак. Часть вдоль m и скалярная часть перемешиваются друг с другом, поэтому конец стрелки скользит вдоль цилиндра, но расстояние до m измениться не может.',
    'right.formulas': 'То же в числах',
    'right.frameIntro':
      'В специальной системе координат p (m по оси z, n в плоскости yz) статья записывает сомножители и произведение так:',
    'right.signNote':
      'Показатель в (6.23) выглядит как поворот на +θ. Но если перенести j через экспоненту, знак меняется, так что в плоскости (x, y) вектор vec q⊥m = j q₂ поворачивается на −θ, по часовой стрелке, если смотреть с m:',
    'right.degenerateQ':
      'q = ±1, поэтому vec q = 0: радиус цилиндра равен нулю, цилиндр выродился в свою ось m, и qp = ±p движется вдоль этой прямой.',
    'right.degenerateRadius':
      'vec q лежит на оси m кватерниона p, поэтому цилиндр выродился в свою ось: qp движется вдоль этой прямой.',
  },
);
