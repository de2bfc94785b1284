import * as glMatrix from 'gl-matrix';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { refusalText } from '../../src/chapters/convert/ConvertControls';
import { convertModel } from '../../src/chapters/convert/model';
import { convertState, DEFAULT_TEXT, MAX_TEXT } from '../../src/chapters/convert/state';
import { type MessageKey, translate } from '../../src/i18n';
import { parseRotation, REFUSAL_CODES, type RefusalReason } from '../../src/quaternion';
import { allMessages } from '../messages';

await allMessages();

const param = (name: string) => {
  const p = convertState.params.find((x) => x.name === name);
  if (!p) throw new Error(`no parameter ${name}`);
  return p;
};

describe('the converter’s slice and link', () => {
  it('opens on the issue’s example, three.js’s constructor, and reads it w last', () => {
    const model = convertModel(convertState.defaults);
    expect(model).not.toBeNull();
    const three = new Quaternion(0.1, 0.2, 0.3, 0.927).normalize();
    expect(model?.rotation.w).toBeCloseTo(three.w, 12);
    expect(model?.rotation.x).toBeCloseTo(three.x, 12);
    expect(model?.rotation.z).toBeCloseTo(three.z, 12);
    expect(param('paste').write(convertState.defaults)).toBeUndefined();
  });

  it('reads a pasted text from the link, and refuses one that is not a rotation', () => {
    const text = 'axis 0 0 1 angle 90';
    expect(param('paste').read(text)).toEqual({ ok: true, value: { text } });
    expect(param('paste').read('hello')).toEqual({ ok: false, reason: 'url.notRotation' });
    expect(param('paste').read('1 '.repeat(MAX_TEXT))).toEqual({
      ok: false,
      reason: 'url.tooLong',
    });
    expect(param('paste').write({ text, order: 'auto' })).toBe(text);
  });

  it('keeps only texts that read as rotations', () => {
    const clamp = convertState.clamp;
    if (!clamp) throw new Error('the slice clamps');
    expect(clamp({ text: 'not a rotation', order: 'auto' }).text).toBe(DEFAULT_TEXT);
    expect(clamp({ text: '0 0 0 0', order: 'wxyz' })).toEqual({
      text: DEFAULT_TEXT,
      order: 'wxyz',
    });
    expect(clamp({ text: '1 0 0 0', order: 'nonsense' as 'auto' }).order).toBe('auto');
  });

  it('switches four bare numbers between w first and w last; a constructor call keeps its order', () => {
    const bare = '0.1 0.2 0.3 0.927';
    const wFirst = convertModel({ text: bare, order: 'wxyz' });
    const wLast = convertModel({ text: bare, order: 'xyzw' });
    expect(wFirst?.rotation.w).toBeCloseTo(0.1 / Math.hypot(0.1, 0.2, 0.3, 0.927), 12);
    expect(wLast?.rotation.w).toBeCloseTo(0.927 / Math.hypot(0.1, 0.2, 0.3, 0.927), 12);
    // three.js's constructor says w is last whatever the switch says.
    const call = convertModel({ text: DEFAULT_TEXT, order: 'wxyz' });
    expect(call?.rotation.w).toBeCloseTo(wLast?.rotation.w ?? Number.NaN, 12);
  });

  it('writes the same rotation as code in six libraries', () => {
    const model = convertModel(convertState.defaults);
    expect(model?.snippets.map((s) => s.library)).toEqual([
      'three',
      'gl-matrix',
      'unity',
      'eigen',
      'scipy',
      'glsl',
    ]);
  });
});

describe('the converter in the reader’s product and sense', () => {
  const three = new Quaternion(0.1, 0.2, 0.3, 0.927).normalize();

  it('draws the inverse turn under JPL or passive, and q itself when both', () => {
    const slice = convertState.defaults;
    const jpl = convertModel(slice, { order: 'wxyz', product: 'jpl', sense: 'active' });
    const passive = convertModel(slice, { order: 'wxyz', product: 'hamilton', sense: 'passive' });
    const both = convertModel(slice, { order: 'wxyz', product: 'jpl', sense: 'passive' });
    expect(jpl?.inverted).toBe(true);
    expect(passive?.inverted).toBe(true);
    expect(both?.inverted).toBe(false);
    // The inverse from three.js itself: invert() conjugates a unit quaternion.
    const inverse = three.clone().invert();
    for (const model of [jpl, passive]) {
      expect(model?.read.w).toBeCloseTo(three.w, 12);
      expect(model?.rotation.w).toBeCloseTo(inverse.w, 12);
      expect(model?.rotation.x).toBeCloseTo(inverse.x, 12);
      expect(model?.rotation.y).toBeCloseTo(inverse.y, 12);
      expect(model?.rotation.z).toBeCloseTo(inverse.z, 12);
    }
    expect(both?.rotation.x).toBeCloseTo(three.x, 12);
  });

  it('reads four bare numbers in the reader’s order, unless the reader switched them below', () => {
    const bare = { text: '0.1 0.2 0.3 0.927', order: 'auto' as const };
    const norm = Math.hypot(0.1, 0.2, 0.3, 0.927);
    const hamilton = { product: 'hamilton', sense: 'active' } as const;
    expect(convertModel(bare, { ...hamilton, order: 'wxyz' })?.read.w).toBeCloseTo(0.1 / norm, 12);
    expect(convertModel(bare, { ...hamilton, order: 'xyzw' })?.read.w).toBeCloseTo(
      0.927 / norm,
      12,
    );
    const switched = { ...bare, order: 'wxyz' as const };
    expect(convertModel(switched, { ...hamilton, order: 'xyzw' })?.read.w).toBeCloseTo(
      0.1 / norm,
      12,
    );
    // A constructor call names its order, whatever the reader's.
    const call = convertModel(convertState.defaults, { ...hamilton, order: 'wxyz' });
    expect(call?.read.w).toBeCloseTo(0.927 / norm, 12);
  });

  it('gives gl-matrix code that turns a vector as JPL’s q ⊗ v ⊗ q⁻¹ does (run against gl-matrix)', () => {
    const model = convertModel(convertState.defaults, {
      order: 'wxyz',
      product: 'jpl',
      sense: 'active',
    });
    const snippet = model?.snippets.find((s) => s.library === 'gl-matrix');
    if (!snippet) throw new Error('a gl-matrix snippet');
    // Doubles, as the snippet's comment advises, so that gl-matrix agrees to 1e−12.
    glMatrix.glMatrix.setMatrixArrayType(Array);
    // The snippet builds the rotation from its axis and angle; run it with the real library.
    const body = snippet.code.replace(
      /^import \{([^}]*)\} from '([^']+)';$/gm,
      (_l, names: string) => `const {${names}} = gl;`,
    );
    const built = new Function('gl', `${body}\nreturn ${snippet.result};`)(glMatrix) as number[];
    const v = [0.3, -0.7, 0.2] as const;
    const turned = glMatrix.vec3.transformQuat(glMatrix.vec3.create(), v, built);
    // JPL's q ⊗ v ⊗ q⁻¹ is Hamilton's q⁻¹ v q: three.js's applyQuaternion by the inverse.
    const want = new Vector3(...v).applyQuaternion(three.clone().invert());
    expect(turned[0]).toBeCloseTo(want.x, 12);
    expect(turned[1]).toBeCloseTo(want.y, 12);
    expect(turned[2]).toBeCloseTo(want.z, 12);
  });
});

describe('the converter’s refusals', () => {
  /** A text for each refusal code, refused by the parser with that code. */
  const TEXTS: Readonly<Record<RefusalReason['code'], string>> = {
    empty: '   ',
    notNumbers: 'hello',
    nonFinite: '1 2 1e999 4',
    wrongCount: '1 2 3 4 5',
    bareTriple: '1 2 3',
    ambiguousComma: '1,5 2,5',
    mixedUnits: 'axis 0 0 1 angle 90° 1 rad',
    zeroQuaternion: '0 0 0 0',
    zeroAxis: 'axis 0 0 0 angle 90',
    unknownOrder: 'euler XXY 1 2 3',
    notOrthonormal: '1.1 0 0 0 1 0 0 0 1',
    reflection: '-1 0 0 0 1 0 0 0 1',
  };

  it('has a message in both languages for every code, with its values filled in', () => {
    for (const code of REFUSAL_CODES) {
      const result = parseRotation(TEXTS[code]);
      expect(result.ok, code).toBe(false);
      if (result.ok) continue;
      expect(result.reason.code, TEXTS[code]).toBe(code);
      for (const lang of ['en', 'ru'] as const) {
        const t = (key: MessageKey, vars?: Record<string, string>) => translate(lang, key, vars);
        const text = refusalText(t, result.reason, lang);
        // A key with no text would come back as the key itself.
        expect(text, code).not.toMatch(/^convert\./);
        expect(text, code).not.toMatch(/[{}]|undefined|NaN/);
      }
      expect(refusalText((k) => translate('ru', k), result.reason, 'ru')).not.toBe(
        refusalText((k) => translate('en', k), result.reason, 'en'),
      );
    }
  });

  it('writes its numbers as the page’s language does: a decimal comma and a minus in Russian', () => {
    const say = (text: string, lang: 'en' | 'ru') => {
      const result = parseRotation(text);
      if (result.ok) throw new Error(`${text} was read`);
      return refusalText((k, vars) => translate(lang, k, vars), result.reason, lang);
    };
    expect(say('1.1 0 0 0 1 0 0 0 1', 'ru')).toContain('0,21');
    expect(say('1.1 0 0 0 1 0 0 0 1', 'ru')).toContain('0,002');
    expect(say('1.1 0 0 0 1 0 0 0 1', 'en')).toContain('0.21');
    expect(say('-1 0 0 0 1 0 0 0 1', 'ru')).toContain('\u22121,000');
    expect(say('-1 0 0 0 1 0 0 0 1', 'en')).toContain('\u22121.000');
  });
});
