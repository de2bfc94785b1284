import type { Translation } from '../../i18n';
import type { texts as en } from './texts.en';

/** Русские тексты главы: те же ключи, что в texts.en.ts (пропущенный ключ не скомпилируется). */
export const texts: Translation<typeof en> = {
  'chapter.convert.alt':
    'Игральный кубик с точками на гранях, повёрнутый вставленным поворотом; сквозь него зелёной линией проведена ось поворота; видны оси координат.',
  'convert.label.axis': 'ось поворота',
  'convert.box.label': 'Поворот в любой форме',
  'convert.box.read': 'Прочитать',
  'convert.box.hint':
    'Кватернион (четыре числа или вызов конструктора из three.js, Unity, Eigen, gl-matrix или SciPy), ось и угол, вектор поворота, матрица 3×3 или углы Эйлера с указанием порядка. Enter — прочитать, Shift+Enter — новая строка.',
  'convert.order.legend': 'Четыре числа без пояснений — это',
  'convert.order.auto': 'как прочитано',
  'convert.order.wxyz': 'w первым (w, x, y, z)',
  'convert.order.xyzw': 'w последним (x, y, z, w)',
  'convert.order.hint':
    'В четырёх числах без пояснений ничто не говорит, какое из них w. Это сказали бы вызов конструктора или подписи. «Как прочитано» берёт их в порядке, выбранном в «Соглашениях»: {order}.',
  'convert.examples': 'Попробуйте',
  'convert.readAs.library.three':
    'Прочитано как three.js: new Quaternion(x, y, z, w), w последним.',
  'convert.readAs.library.threeOrUnity':
    'Прочитано как new Quaternion(x, y, z, w), w последним: у three.js и Unity порядок один и тот же.',
  'convert.readAs.library.unity': 'Прочитано как Unity: new Quaternion(x, y, z, w), w последним.',
  'convert.readAs.library.eigen':
    'Прочитано как Eigen: Quaternion(w, x, y, z), w первым (а coeffs() хранит x, y, z, w).',
  'convert.readAs.library.glMatrix':
    'Прочитано как gl-matrix: quat.fromValues(x, y, z, w), w последним.',
  'convert.readAs.library.scipy':
    'Прочитано как SciPy: Rotation.from_quat([x, y, z, w]), w последним.',
  'convert.readAs.library.scipyScalarFirst':
    'Прочитано как SciPy с scalar_first=True: [w, x, y, z], w первым.',
  'convert.readAs.quaternion.labelled': 'Прочитано как кватернион с подписанными компонентами.',
  'convert.readAs.quaternion.identity':
    'Прочитано как тождественный поворот: если ±1 — это w, числа означают «никакого поворота», а именно это печатает программа, пока ничего не повёрнуто. При другом порядке это поворот на пол-оборота.',
  'convert.readAs.quaternion.ambiguous':
    'Четыре числа без пояснений: ничто не говорит, какое из них w. Порядок — {order}: так выбрано в соглашениях или переключателем ниже; переключите его, чтобы увидеть другое прочтение.',
  'convert.readAs.axisAngle': 'Прочитано как ось и угол.',
  'convert.readAs.rotationVector':
    'Прочитано как вектор поворота: его направление — ось, а длина — угол в радианах.',
  'convert.readAs.matrix':
    'Прочитано как матрица поворота 3×3 (по строкам); проверено, что она ортонормирована и её определитель равен +1.',
  'convert.readAs.euler': 'Прочитано как углы Эйлера {order}, {frame}.',
  'convert.frame.intrinsic': 'внутренние',
  'convert.frame.extrinsic': 'внешние',
  'convert.normalised': 'Длина этих чисел была {norm}; они приведены к единичному кватерниону.',
  'convert.form.read': 'q, как он прочитан',
  'convert.form.hamilton':
    'q⁻¹: этот поворот так, как его понимает любая библиотека (по Гамильтону, активный)',
  'convert.meaning.jpl':
    'В произведении JPL эти числа поворачивают вектор как q ⊗ v ⊗ q⁻¹, то есть как q⁻¹ v q по Гамильтону: ось та же, угол противоположный. Кубик, матрица, углы Эйлера и код показывают этот поворот; библиотеке, которая умножает по Гамильтону, для него нужен q⁻¹ = (−x, −y, −z, w).',
  'convert.meaning.passive':
    'При пассивном прочтении эти числа поворачивают систему координат, и координаты вектора в повёрнутой системе равны q⁻¹ v q: это активный поворот кватернионом q⁻¹, то есть вокруг той же оси на противоположный угол. Кубик, матрица, углы Эйлера и код показывают это преобразование координат; библиотеке для него нужен q⁻¹ = (−x, −y, −z, w).',
  'convert.meaning.both':
    'Произведение JPL и пассивный поворот вместе действуют на вектор так же, как активный поворот q v q⁻¹ по Гамильтону: пассивное q⁻¹ ⊗ v ⊗ q в JPL — это q v q⁻¹ по Гамильтону. Две перестановки компенсируют друг друга, и формы ниже — формы самого q.',
  'convert.form.wxyzInverse': 'q⁻¹, w первым',
  'convert.form.xyzwInverse': 'q⁻¹, w последним',
  'convert.form.negatedInverse': '−q⁻¹, тот же поворот',
  'convert.form.wxyz': 'q, w первым',
  'convert.form.xyzw': 'q, w последним',
  'convert.form.negated': '−q, тот же поворот',
  'convert.form.axisAngle': 'ось и угол',
  'convert.form.axisAngleValue': 'ось {axis}, угол {angle}°',
  'convert.form.matrix': 'матрица (по строкам)',
  'convert.euler.caption':
    'Углы Эйлера во всех порядках, в градусах с точностью до 0,1° (первый, второй, третий)',
  'convert.euler.axes': 'оси',
  'convert.euler.angles': 'углы',
  'convert.euler.order': 'порядок',
  'convert.euler.lock':
    'складывание рамок: первый и третий углы по отдельности не определены, и третий взят равным 0',
  'convert.refuse.empty': 'Сначала вставьте что-нибудь: поле пусто.',
  'convert.refuse.notNumbers': '«{fragment}» — не число и не знакомое этому полю слово.',
  'convert.refuse.nonFinite': '«{fragment}» — не конечное число.',
  'convert.refuse.wrongCount.quaternion': 'Кватернион — это четыре числа, а здесь чисел: {count}.',
  'convert.refuse.wrongCount.axisAngle':
    'Ось и угол — это четыре числа, три для оси и одно для угла, а здесь чисел: {count}.',
  'convert.refuse.wrongCount.rotationVector':
    'Вектор поворота — это три числа, а здесь чисел: {count}.',
  'convert.refuse.wrongCount.matrix': 'Матрица 3×3 — это девять чисел, а здесь чисел: {count}.',
  'convert.refuse.wrongCount.euler': 'Углы Эйлера — это три числа, а здесь чисел: {count}.',
  'convert.refuse.wrongCount.any':
    'Четыре числа — это кватернион, девять — матрица, а здесь чисел: {count}.',
  'convert.refuse.bareTriple':
    'Три числа без пояснений могут быть и углами Эйлера, и вектором поворота: напишите «euler XYZ …» с порядком или «rotvec …».',
  'convert.refuse.ambiguousComma':
    'Запятые между цифрами и пробелы между числами: это десятичные запятые? Пишите дробные числа через точку.',
  'convert.refuse.mixedUnits': 'В одном тексте и градусы, и радианы: выберите что-то одно.',
  'convert.refuse.zeroQuaternion':
    'Нулевой кватернион — не поворот: у него нет направления, его нельзя нормировать.',
  'convert.refuse.zeroAxis': 'У нулевой оси нет направления.',
  'convert.refuse.unknownOrder': '«{given}» — не порядок углов Эйлера. Известные порядки: {known}.',
  'convert.refuse.noOrder':
    'Для углов Эйлера нужен порядок, например ZYX. Известные порядки: {known}.',
  'convert.refuse.notOrthonormal':
    'Это не матрица поворота: её строки отличаются от ортонормированных на {error}, а на округление допускается {tolerance}.',
  'convert.refuse.reflection':
    'Эта матрица — зеркальное отражение (определитель {determinant}), а его не даёт ни один поворот.',
  'convert.refuse.tooLong': 'Текст длиннее {max} символов.',
  'convert.try':
    'Вставьте кватернион прямо из своего кода, например `new THREE.Quaternion(0.1, 0.2, 0.3, 0.927)`, и посмотрите, как он поворачивает кубик. Потом переключите порядок четырёх чисел или попробуйте примеры: тот же поворот в порядке Eigen, матрица, углы Эйлера.',
  'convert.order':
    'Одни и те же четыре числа в разных библиотеках означают разные повороты. three.js, Unity, gl-matrix и SciPy (по умолчанию) хранят x, y, z, w — w последним; конструктор Eigen и эта страница принимают w первым. Вызов конструктора сам говорит свой порядок, и числа читаются в нём; четыре числа без пояснений — не говорят.',
  'convert.sign':
    'q и −q — один и тот же поворот: все формы ниже у них совпадают, кроме четырёх чисел, которые меняют знак. Библиотека может выдать любой из двух.',
  'convert.code.title': 'Тот же поворот в коде',
  'convert.code.hint':
    'Каждый фрагмент строит этот поворот по оси и углу, с комментарием о подвохе своей библиотеки. Фрагменты для three.js и gl-matrix в тестах выполняются настоящими библиотеками.',
};
