import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Worked example" chapter, in English and Russian. */
export const exampleTexts = defineTexts(
  {
    'chapter.example.title': 'Worked example',
    'chapter.example.short': 'the article’s rotation, step by step',
    'chapter.example.cite': '§7',
    'chapter.example.alt':
      'The worked example of §7 as a list of steps, each with its formula and its numbers to six decimals.',
    'example.problem':
      'The problem: turn the point of the unit sphere in the direction (1, 2, 3) about the axis (−1, 1, 1). The article takes q = cos 70° + n sin 70° and computes q⁻¹(pq). Every number below is computed live by the same code as the rest of the explorer.',
    'example.step.normalise': 'Make both directions unit vectors',
    'example.step.p': 'The point as a pure quaternion (its own angle is 90°)',
    'example.step.q': 'The quaternion of the axis, with φ = {phi}',
    'example.step.qInv': 'Its inverse: for a unit quaternion, just the conjugate',
    'example.step.pq': 'First product: p q',
    'example.step.result': 'Second product: q⁻¹ (p q)',
    'example.step.check': 'What this did to p',
    'example.article.pq': 'The article rounds this to −0.58 − 0.05i − 0.4j + 0.71k.',
    'example.article.result': 'The article rounds this to −0.93i − 0.179j + 0.312k.',
    'example.scalarZero':
      'The scalar part is 0 up to rounding ({w}): the answer is a pure quaternion again, a point of space, and its length is {length}, so it is still on the unit sphere.',
    'example.turn':
      'q⁻¹ p q turned p by {turn} about n (the right-hand rule: counter-clockwise seen from the tip of n is positive). The size of the turn is 2φ = {twoPhi}, twice the quaternion angle.',
    'example.turnConjugated': 'The usual order q p q⁻¹ turns the other way: by {turn} about n.',
    'example.angle.legend': 'Quaternion angle φ of q',
    'example.angle.article': 'φ = 70°, as in the article (a 140° rotation)',
    'example.angle.meant': 'φ = 35°: the 70° rotation that was meant',
    'example.send': 'Open this rotation in 3D',
    'example.sendHint':
      'Opens the chapter “Rotation q p q⁻¹” with this q and p. It draws q p q⁻¹, which turns the opposite way from the article’s q⁻¹(pq).',
    'example.note.halfArticle':
      'Watch the angle. The problem asks for 70°, and the article puts φ = 70° into q. But q p q⁻¹ rotates by 2φ, so this q rotates by 140°, not 70°.',
    'example.note.halfMeant':
      'With φ = {phi} the rotation is 2φ = {twoPhi}: the turn the problem asked for.',
    'example.note.direction':
      'The order matters too: q⁻¹ p q turns by {back}, the opposite way from q p q⁻¹, which turns by {forward}. Both are rotations about n; they are inverse to each other.',
    'example.try':
      'Read the steps top to bottom, then switch φ to 35° and watch every number change. Finally open the rotation in 3D.',
    'example.predict':
      'Before you switch to φ = 35°: will the answer’s scalar part still be 0, and by how much will p turn?',
    'example.reveal': 'Show the answer',
    'example.answer':
      'The scalar part stays 0 for every φ, because p is a pure quaternion and conjugation keeps the scalar part. The turn becomes 2 × 35° = 70°, now the turn the problem asked for.',
    'example.notice':
      'pq alone is not a point: it has a scalar part (−0.58 when φ = 70°). Only the second multiplication by q⁻¹ brings the scalar part back to 0 and returns a point on the sphere, at the same angle from the axis as p.',
    'example.why':
      'Multiplying by q on one side turns the part of p across the axis by φ; the matching factor on the other side turns it by another φ and undoes the stretching into the scalar part. Two half-turns of φ make the rotation by 2φ, which is why a rotation by α uses the quaternion angle α/2.',
  },
  {
    'chapter.example.title': 'Практический пример',
    'chapter.example.short': 'поворот из статьи по шагам',
    'chapter.example.cite': '§7',
    'chapter.example.alt':
      'Практический пример из §7 в виде списка шагов, у каждого своя формула и числа с шестью знаками после запятой.',
    'example.problem':
      'Задача: повернуть точку единичной сферы в направлении (1, 2, 3) вокруг оси (−1, 1, 1). В статье берут q = cos 70° + n sin 70° и вычисляют q⁻¹(pq). Все числа ниже вычисляет на лету тот же код, что и во всех остальных главах.',
    'example.step.normalise': 'Делаем оба направления единичными векторами',
    'example.step.p': 'Точка как чистый кватернион (его собственный угол 90°)',
    'example.step.q': 'Кватернион оси с φ = {phi}',
    'example.step.qInv': 'Обратный к нему: для единичного кватерниона это просто сопряжённый',
    'example.step.pq': 'Первое произведение: p q',
    'example.step.result': 'Второе произведение: q⁻¹ (p q)',
    'example.step.check': 'Что это сделало с p',
    'example.article.pq': 'В статье это округлено до −0.58 − 0.05i − 0.4j + 0.71k.',
    'example.article.result': 'В статье это округлено до −0.93i − 0.179j + 0.312k.',
    'example.scalarZero':
      'Скалярная часть равна 0 с точностью до округления ({w}): ответ снова чистый кватернион, то есть точка пространства, и его длина {length} — он по-прежнему на единичной сфере.',
    'example.turn':
      'q⁻¹ p q повернул p на {turn} вокруг n (по правилу правой руки: против часовой стрелки, если смотреть с конца n, — положительное направление). Величина поворота 2φ = {twoPhi}, вдвое больше угла кватерниона.',
    'example.turnConjugated':
      'Привычный порядок q p q⁻¹ поворачивает в другую сторону: на {turn} вокруг n.',
    'example.angle.legend': 'Угол φ кватерниона q',
    'example.angle.article': 'φ = 70°, как в статье (поворот на 140°)',
    'example.angle.meant': 'φ = 35°: задуманный поворот на 70°',
    'example.send': 'Открыть этот поворот в 3D',
    'example.sendHint':
      'Откроет главу «Поворот q p q⁻¹» с этими q и p. Там показан q p q⁻¹, который поворачивает в сторону, противоположную q⁻¹(pq) из статьи.',
    'example.note.halfArticle':
      'Обратите внимание на угол. В задаче нужен поворот на 70°, и в статье в q подставлено φ = 70°. Но q p q⁻¹ поворачивает на 2φ, поэтому этот q поворачивает на 140°, а не на 70°.',
    'example.note.halfMeant':
      'При φ = {phi} поворот равен 2φ = {twoPhi} — тот, что требовался в задаче.',
    'example.note.direction':
      'Порядок тоже важен: q⁻¹ p q поворачивает на {back}, в другую сторону, чем q p q⁻¹, который поворачивает на {forward}. Оба — повороты вокруг n, и они обратны друг другу.',
    'example.try':
      'Прочтите шаги сверху вниз, затем переключите φ на 35° и посмотрите, как меняется каждое число. В конце откройте поворот в 3D.',
    'example.predict':
      'Прежде чем переключить на φ = 35°: останется ли скалярная часть ответа равной 0 и на сколько повернётся p?',
    'example.reveal': 'Показать ответ',
    'example.answer':
      'Скалярная часть остаётся 0 при любом φ: p — чистый кватернион, а сопряжение сохраняет скалярную часть. Поворот станет 2 × 35° = 70° — именно таким, как требовалось.',
    'example.notice':
      'Само pq — ещё не точка: у него есть скалярная часть (при φ = 70° она равна −0.58). Только второе умножение, на q⁻¹, возвращает скалярную часть к 0, и получается точка на сфере под тем же углом к оси, что и p.',
    'example.why':
      'Умножение на q с одной стороны поворачивает поперечную к оси часть p на φ; парный множитель с другой стороны поворачивает её ещё на φ и убирает то, что ушло в скалярную часть. Два поворота на φ дают поворот на 2φ — поэтому для поворота на α берут кватернион с углом α/2.',
  },
);
