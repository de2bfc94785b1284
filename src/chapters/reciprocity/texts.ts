import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Reciprocity" chapter, in English and Russian. */
export const reciprocityTexts = defineTexts(
  {
    'chapter.reciprocity.title': 'Reciprocity',
    'chapter.reciprocity.short': 'one product, two cylinders',
    'chapter.reciprocity.cite': '§6, (6.19)–(6.23)',
    'chapter.reciprocity.alt':
      'Three arrows from the origin: q (green), p (blue) and their product qp (red). A translucent green cylinder about the axis n of q and a translucent blue cylinder about the axis m of p both pass through the tip of qp. A wire unit sphere carries the yellow arcs of the spherical triangle joining the directions of q, p and qp.',
    'reciprocity.object.sphere': 'unit sphere',
    'reciprocity.object.arcs': 'spherical triangle',
    'reciprocity.invariant': 'each pair equal for every φ and θ',
    'reciprocity.sides': 'sides of the spherical triangle (yellow arcs)',
    'reciprocity.side': '{from}–{to}',
    'reciprocity.sideMissing': 'no arc',
    'reciprocity.try':
      'Play φ, then θ, then both at once. Drag either axis by its knob. Turn on the unit sphere and the spherical triangle to follow the directions of vec q, vec p and vec(qp).',
    'reciprocity.predict':
      'Press play on θ alone. The blue cylinder about m keeps its size. What will the green cylinder about n do, and will qp stay on it?',
    'reciprocity.reveal': 'Show the answer',
    'reciprocity.answer':
      'It swells and shrinks, because its radius |vec p⊥n| belongs to p, and p is changing. Yet qp stays on it at every moment, and on the blue cylinder too.',
    'reciprocity.notice':
      'The red arrow qp lies on both cylinders at once: its distance from n is the radius of the green cylinder and its distance from m is the radius of the blue one, whatever φ and θ are. The rings on the two cylinders always meet at its tip.',
    'reciprocity.why':
      'One product, two readings. As q acting on p from the left (6.19), vec(qp)⊥n is vec p⊥n turned by +φ about n, so its distance from n is |vec p⊥n|. As p acting on q from the right (6.20), vec(qp)⊥m is vec q⊥m turned by −θ about m, so its distance from m is |vec q⊥m|. Both readings are true of the same arrow, so it sits where the two cylinders cross. The arcs on the unit sphere join the directions of the three vector parts: the spherical triangle, whose corners move as the angles play.',
    'reciprocity.formulas': 'The two readings, in numbers',
    'reciprocity.noDirection':
      'vec {name} = 0 ({name} = ±1): it has no direction, so the arcs to it are left out.',
    'reciprocity.same':
      'vec {from} and vec {to} point the same way: the arc between them is a single point.',
    'reciprocity.opposite':
      'vec {from} and vec {to} point opposite ways: every half great circle joins them, and one of them is drawn.',
    'reciprocity.degenerateNScalar':
      'p = ±1, so vec p = 0: the green cylinder about n has radius 0 and has shrunk to its axis line.',
    'reciprocity.degenerateNAlong':
      'vec p lies along the axis n of q, so the green cylinder has shrunk to its axis line.',
    'reciprocity.degenerateMScalar':
      'q = ±1, so vec q = 0: the blue cylinder about m has radius 0 and has shrunk to its axis line.',
    'reciprocity.degenerateMAlong':
      'vec q lies along the axis m of p, so the blue cylinder has shrunk to its axis line.',
  },
  {
    'chapter.reciprocity.title': 'Взаимность',
    'chapter.reciprocity.short': 'одно произведение, два цилиндра',
    'chapter.reciprocity.cite': '§6, (6.19)–(6.23)',
    'chapter.reciprocity.alt':
      'Три стрелки из начала координат: q (зелёная), p (синяя) и их произведение qp (красная). Полупрозрачный зелёный цилиндр вокруг оси n кватерниона q и полупрозрачный синий цилиндр вокруг оси m кватерниона p оба проходят через конец qp. На проволочной единичной сфере жёлтыми дугами нарисован сферический треугольник, соединяющий направления q, p и qp.',
    'reciprocity.object.sphere': 'единичная сфера',
    'reciprocity.object.arcs': 'сферический треугольник',
    'reciprocity.invariant': 'в каждой паре равны при любых φ и θ',
    'reciprocity.sides': 'стороны сферического треугольника (жёлтые дуги)',
    'reciprocity.side': '{from}–{to}',
    'reciprocity.sideMissing': 'дуги нет',
    'reciprocity.try':
      'Запустите φ, потом θ, потом оба сразу. Потяните любую ось за её шарик. Включите единичную сферу и сферический треугольник, чтобы следить за направлениями vec q, vec p и vec(qp).',
    'reciprocity.predict':
      'Запустите только θ. Синий цилиндр вокруг m сохраняет размер. Что будет с зелёным цилиндром вокруг n и останется ли на нём qp?',
    'reciprocity.reveal': 'Показать ответ',
    'reciprocity.answer':
      'Он раздувается и сжимается, потому что его радиус |vec p⊥n| зависит от p, а p меняется. И всё же qp в каждый момент остаётся на нём, а также на синем цилиндре.',
    'reciprocity.notice':
      'Красная стрелка qp лежит сразу на обоих цилиндрах: её расстояние до n равно радиусу зелёного цилиндра, а расстояние до m — радиусу синего, какими бы ни были φ и θ. Кольца на двух цилиндрах всегда встречаются у её конца.',
    'reciprocity.why':
      'Одно произведение, два прочтения. Если q действует на p слева (6.19), то vec(qp)⊥n — это vec p⊥n, повёрнутый на +φ вокруг n, поэтому расстояние до n равно |vec p⊥n|. Если p действует на q справа (6.20), то vec(qp)⊥m — это vec q⊥m, повёрнутый на −θ вокруг m, поэтому расстояние до m равно |vec q⊥m|. Оба прочтения верны для одной и той же стрелки, поэтому она лежит там, где цилиндры пересекаются. Дуги на единичной сфере соединяют направления трёх векторных частей: это сферический треугольник, вершины которого движутся вместе с углами.',
    'reciprocity.formulas': 'Два прочтения в числах',
    'reciprocity.noDirection':
      'vec {name} = 0 ({name} = ±1): у него нет направления, поэтому дуги к нему не рисуются.',
    'reciprocity.same': 'vec {from} и vec {to} направлены одинаково: дуга между ними — одна точка.',
    'reciprocity.opposite':
      'vec {from} и vec {to} направлены противоположно: их соединяет любая половина большого круга, и нарисована одна из них.',
    'reciprocity.degenerateNScalar':
      'p = ±1, поэтому vec p = 0: радиус зелёного цилиндра вокруг n равен нулю, и цилиндр выродился в свою ось.',
    'reciprocity.degenerateNAlong':
      'vec p лежит на оси n кватерниона q, поэтому зелёный цилиндр выродился в свою ось.',
    'reciprocity.degenerateMScalar':
      'q = ±1, поэтому vec q = 0: радиус синего цилиндра вокруг m равен нулю, и цилиндр выродился в свою ось.',
    'reciprocity.degenerateMAlong':
      'vec q лежит на оси m кватерниона p, поэтому синий цилиндр выродился в свою ось.',
  },
);
