import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the left-multiplication chapter, in English and Russian. */
export const leftTexts = defineTexts(
  {
    'chapter.left.title': 'Left multiplication',
    'chapter.left.short': 'q acts on p',
    'chapter.left.cite': '§6, (6.16)–(6.18)',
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
  },
  {
    'chapter.left.title': 'Умножение слева',
    'chapter.left.short': 'q действует на p',
    'chapter.left.cite': '§6, (6.16)–(6.18)',
    'readout.radius': 'радиус цилиндра |vec p⊥n|',
    'readout.distance': 'расстояние от qp до оси n',
    'readout.invariant': 'равны при любом φ',
    'left.try': 'Нажмите «пуск» или двигайте φ. Потом поменяйте ось q или угол θ кватерниона p.',
    'left.notice':
      'Красная стрелка qp не сходит с цилиндра вокруг зелёной оси: её расстояние до оси всё время равно радиусу, как бы ни менялся φ. Конец стрелки рисует на цилиндре эллипс, лежащий в плоскости через начало координат.',
    'left.why':
      'Умножение слева на q = cos φ + n sin φ поворачивает перпендикулярную к n часть p на +φ вокруг n (против часовой стрелки, если n смотрит на вас). Часть вдоль n и скалярная часть перемешиваются друг с другом, поэтому конец стрелки ещё и скользит вдоль цилиндра, но расстояние до оси измениться не может.',
    'left.predict': 'Прежде чем нажать «пуск»: в какую сторону qp пойдёт вокруг цилиндра?',
    'left.reveal': 'Показать ответ',
    'left.answer':
      'Против часовой стрелки, если смотреть с конца n, и на сам угол φ (а не 2φ). Запустите и посмотрите на след.',
    'left.frame':
      'В специальной системе q (n вдоль z, m в плоскости yz) то же произведение выглядит как два поворота на φ: в плоскости (w, z) и в плоскости (x, y).',
    'left.degenerateRadius':
      'vec p лежит на оси q, поэтому цилиндр выродился в свою ось: qp движется вдоль этой прямой.',
  },
);
