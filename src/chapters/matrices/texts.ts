import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Matrices" chapter, in English and Russian. */
export const matricesTexts = defineTexts(
  {
    'chapter.matrices.title': 'Matrices',
    'chapter.matrices.short': 'the same product as matrices',
    'chapter.matrices.cite': 'preamble, (6.4)–(6.6)',
    'chapter.matrices.alt':
      'The three matrix forms of q with the current numbers: the 3×3 rotation matrix, the 2×2 complex matrix and the 4×4 real matrix, and the matrix products that equal qp.',
    'matrices.citePreamble': 'preamble',
    'matrices.section.rotation': 'The rotation matrix M(n, α), with α = 2φ',
    'matrices.section.complex': 'The 2×2 complex form',
    'matrices.section.real': 'The 4×4 real form',
    'matrices.section.product': 'Matrix products are quaternion products',
    'matrices.withValues':
      'For the current q: n is its axis, and α = 2φ is the rotation it makes (φ is the quaternion angle). R(q) is the same rotation computed from the four components of q instead.',
    'matrices.applyIntro': 'The matrix turns vec p exactly as the conjugation q p q⁻¹ does:',
    'matrices.productIntro':
      'Multiply the matrix of q by the matrix of p, and you get the matrix of qp: entry by entry, up to rounding.',
    'matrices.largestDifference': 'Largest difference:',
    'matrices.check.rotation': 'M(n, 2φ) against R(q)',
    'matrices.check.apply': 'M·vec p against q p q⁻¹',
    'matrices.check.complex': '2×2: [q][p] against [qp]',
    'matrices.check.real': '4×4: [q][p] against [qp]',
    'matrices.checksNote':
      'Each is the largest difference of any entry. Around 10⁻¹⁶ is the rounding of double-precision numbers: the two ways agree exactly.',
    'matrices.try':
      'Drag φ and θ, or turn the axes, and watch every entry change while the four differences stay at rounding level.',
    'matrices.predict':
      'Before you try it: set φ = 180°, so that q = −1. What do the 3×3, the 2×2 and the 4×4 matrices become?',
    'matrices.reveal': 'Show the answer',
    'matrices.answer':
      'The 3×3 matrix is the identity: a rotation by 2φ = 360° does nothing. The 2×2 and 4×4 matrices are minus the identity. The rotation matrix cannot tell q from −q; the other two can.',
    'matrices.notice':
      'Nine numbers of the 3×3 matrix come from four numbers of q. The first column of the 4×4 form is q itself, and every other column is q multiplied by i, j or k. The determinant of the 2×2 form is |q|², which is 1 here.',
    'matrices.why':
      'The 4×4 matrix is what multiplying by q on the left does to the four components of p, so multiplying two such matrices is multiplying the quaternions. The 2×2 form packs the same numbers into complex entries. The 3×3 matrix describes v ↦ q v q⁻¹ instead, which uses q twice: that is where the angle 2φ comes from, and why q and −q give the same matrix.',
  },
  {
    'chapter.matrices.title': 'Матрицы',
    'chapter.matrices.short': 'то же произведение в матрицах',
    'chapter.matrices.cite': 'преамбула, (6.4)–(6.6)',
    'chapter.matrices.alt':
      'Три матричные формы q с текущими числами: матрица поворота 3×3, комплексная матрица 2×2 и вещественная матрица 4×4, и произведения матриц, равные qp.',
    'matrices.citePreamble': 'преамбула',
    'matrices.section.rotation': 'Матрица поворота M(n, α), где α = 2φ',
    'matrices.section.complex': 'Комплексная форма 2×2',
    'matrices.section.real': 'Вещественная форма 4×4',
    'matrices.section.product': 'Произведение матриц — это произведение кватернионов',
    'matrices.withValues':
      'Для текущего q: n — его ось, а α = 2φ — угол поворота, который он делает (φ — угол кватерниона). R(q) — тот же поворот, вычисленный по четырём компонентам q.',
    'matrices.applyIntro': 'Матрица поворачивает vec p точно так же, как сопряжение q p q⁻¹:',
    'matrices.productIntro':
      'Умножьте матрицу q на матрицу p — получится матрица qp: элемент за элементом, с точностью до округления.',
    'matrices.largestDifference': 'Наибольшее расхождение:',
    'matrices.check.rotation': 'M(n, 2φ) и R(q)',
    'matrices.check.apply': 'M·vec p и q p q⁻¹',
    'matrices.check.complex': '2×2: [q][p] и [qp]',
    'matrices.check.real': '4×4: [q][p] и [qp]',
    'matrices.checksNote':
      'Каждое число — наибольшее расхождение среди всех элементов. Около 10⁻¹⁶ — это ошибка округления чисел двойной точности: оба способа совпадают точно.',
    'matrices.try':
      'Двигайте φ и θ или поворачивайте оси и смотрите, как меняется каждый элемент, а четыре расхождения остаются на уровне округления.',
    'matrices.predict':
      'Прежде чем попробовать: поставьте φ = 180°, чтобы q = −1. Во что превратятся матрицы 3×3, 2×2 и 4×4?',
    'matrices.reveal': 'Показать ответ',
    'matrices.answer':
      'Матрица 3×3 станет единичной: поворот на 2φ = 360° ничего не меняет. Матрицы 2×2 и 4×4 станут минус единичными. Матрица поворота не отличает q от −q, а две другие отличают.',
    'matrices.notice':
      'Девять чисел матрицы 3×3 получаются из четырёх чисел q. Первый столбец формы 4×4 — это сам q, а остальные столбцы — q, умноженный на i, j или k. Определитель формы 2×2 равен |q|², здесь это 1.',
    'matrices.why':
      'Матрица 4×4 описывает, что умножение на q слева делает с четырьмя компонентами p, поэтому перемножить две такие матрицы — значит перемножить кватернионы. Форма 2×2 упаковывает те же числа в комплексные элементы. А матрица 3×3 описывает v ↦ q v q⁻¹, где q участвует дважды: отсюда угол 2φ и то, что q и −q дают одну и ту же матрицу.',
  },
);
