import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { algebraState } from '../../src/chapters/algebra/state';
import { complexState } from '../../src/chapters/complex/state';
import { registry } from '../../src/chapters/registry';
import { translate } from '../../src/i18n';
import { degToRad, normalizeVec3, vec3 } from '../../src/quaternion';
import { offeredFrames, openingFrame } from '../../src/state/chapters';
import { type Choices, DEFAULT_TOGGLES, defaultChoices } from '../../src/state/store';
import { choicesFromLink, opensWelcome, parseUrl, serializeUrl } from '../../src/state/url';

const base = defaultChoices('en');
const complexDefaults = complexState.defaults;

describe('parseUrl', () => {
  it('reads a complete version-1 link', () => {
    const { values, issues, lang } = parseUrl(
      '?v=1&ch=left&lang=ru&phi=70&n=-1,1,1&theta=90&m=1,2,3&speed=45&play=1&hide=path,axes&show=compare',
      DEFAULT_TOGGLES,
    );
    expect(issues).toEqual([]);
    expect(lang).toBe('ru');
    expect(values.phi).toBeCloseTo(degToRad(70), 12);
    expect(values.theta).toBeCloseTo(degToRad(90), 12);
    expect(values.n?.x).toBeCloseTo(-1 / Math.sqrt(3), 12);
    expect(values.m?.z).toBeCloseTo(3 / Math.sqrt(14), 12);
    expect(values.speed).toBeCloseTo(degToRad(45), 12);
    expect(values.playing).toEqual({ phi: true, theta: false });
    expect(values.show).toEqual({ ...DEFAULT_TOGGLES, path: false, axes: false, compare: true });
  });

  it('wraps angles outside (−180°, 180°]', () => {
    expect(parseUrl('phi=540', DEFAULT_TOGGLES).values.phi).toBeCloseTo(Math.PI, 12);
    expect(parseUrl('phi=-190', DEFAULT_TOGGLES).values.phi).toBeCloseTo(degToRad(170), 12);
  });

  it('ignores each malformed value, names it, and keeps the rest', () => {
    const { values, issues } = parseUrl(
      'phi=abc&theta=30&n=0,0,0&m=1,x,2&lang=de&ch=nope&speed=1e999&play=yes&hide=sun',
      DEFAULT_TOGGLES,
    );
    expect(values).toEqual({ theta: degToRad(30) });
    expect(issues.map((i) => i.param).sort()).toEqual([
      'ch',
      'hide',
      'lang',
      'm',
      'n',
      'phi',
      'play',
      'speed',
    ]);
    expect(issues.find((i) => i.param === 'n')?.reason).toBe('url.zeroAxis');
  });

  it('reads the frame, the steps and the complex factors, and refuses them out of range', () => {
    const good = parseUrl('frame=p&step=3&cstep=2&neg=1&z1=2,90&play=theta', DEFAULT_TOGGLES);
    expect(good.issues).toEqual([]);
    expect(good.values.frame).toBe('p');
    // Each chapter's own choices go to that chapter's slice, over its defaults.
    expect(good.values.slices).toMatchObject({
      frames: { step: 3 },
      rotation: { step: 2 },
      unit: { negate: true },
    });
    expect(good.values.playing).toEqual({ phi: false, theta: true });
    expect(complexState.of({ slices: good.values.slices ?? {} }).z1.im).toBeCloseTo(2, 12);
    const badOnes = parseUrl('frame=x&step=4&cstep=-1&neg=2&z1=9,0&z2=1&play=psi', DEFAULT_TOGGLES);
    expect(badOnes.values).toEqual({});
    expect(badOnes.issues.map((i) => i.param)).toEqual([
      'frame',
      'step',
      'cstep',
      'neg',
      'z1',
      'z2',
      'play',
    ]);
  });

  it('reads one chapter choice over the defaults of the others, and refuses bad ones by name', () => {
    const one = parseUrl('ch=algebra&turn=50', DEFAULT_TOGGLES);
    expect(one.issues).toEqual([]);
    expect(one.values.slices).toEqual({ algebra: { ...algebraState.defaults, turn: 0.5 } });
    const badOnes = parseUrl(
      'view=cube&cell=ix&turn=101&inv=0.1&zoom=5&conj=yes&euler=2&ex=42&phi=10',
      DEFAULT_TOGGLES,
    );
    expect(badOnes.issues.map((i) => i.param)).toEqual([
      'view',
      'cell',
      'turn',
      'inv',
      'zoom',
      'conj',
      'euler',
      'ex',
    ]);
    expect(badOnes.issues[0]?.reason).toBe('url.notOneOf');
    expect(badOnes.issues[1]?.reason).toBe('url.notCell');
    expect(badOnes.values.slices).toBeUndefined();
    expect(badOnes.values.phi).toBeCloseTo(degToRad(10), 12);
    // A cell of three letters, or of one, is not a cell.
    expect(parseUrl('cell=ijk', DEFAULT_TOGGLES).issues[0]?.reason).toBe('url.notCell');
    expect(parseUrl('cell=i', DEFAULT_TOGGLES).issues[0]?.reason).toBe('url.notCell');
  });

  it('reads the reader’s conventions, writes them only when not the default, and refuses others', () => {
    const { values, issues } = parseUrl('order=xyzw&product=jpl&sense=passive', DEFAULT_TOGGLES);
    expect(issues).toEqual([]);
    expect(values).toMatchObject({ order: 'xyzw', product: 'jpl', sense: 'passive' });
    const link = serializeUrl({ ...base, order: 'xyzw', product: 'jpl', sense: 'passive' });
    expect(new URLSearchParams(link).get('order')).toBe('xyzw');
    expect(new URLSearchParams(link).get('product')).toBe('jpl');
    expect(new URLSearchParams(link).get('sense')).toBe('passive');
    const plain = new URLSearchParams(serializeUrl(base));
    expect(['order', 'product', 'sense'].filter((name) => plain.has(name))).toEqual([]);
    const bad = parseUrl('order=wzyx&product=Hamilton&sense=both&phi=10', DEFAULT_TOGGLES);
    expect(bad.issues.map((issue) => [issue.param, issue.reason])).toEqual([
      ['order', 'url.notOneOf'],
      ['product', 'url.notOneOf'],
      ['sense', 'url.notOneOf'],
    ]);
    expect(bad.values.order).toBeUndefined();
    expect(bad.values.phi).toBeCloseTo(degToRad(10), 12);
  });

  it('uses the first of duplicated parameters and says so', () => {
    const { values, issues } = parseUrl('phi=10&phi=20', DEFAULT_TOGGLES);
    expect(values.phi).toBeCloseTo(degToRad(10), 12);
    expect(issues).toEqual([{ param: 'phi', reason: 'url.duplicate' }]);
  });

  it('names unknown parameters, such as one mangled by a mail client', () => {
    const { issues } = parseUrl('phi%3D70&theta=10', DEFAULT_TOGGLES);
    expect(issues).toEqual([{ param: 'phi=70', reason: 'url.unknownParam' }]);
  });

  it('survives a 100 KB link without reading its huge values', () => {
    const huge = `theta=20&phi=${'9'.repeat(100_000)}`;
    const { values, issues } = parseUrl(huge, DEFAULT_TOGGLES);
    expect(values.theta).toBeCloseTo(degToRad(20), 12);
    expect(issues).toEqual([{ param: 'phi', reason: 'url.tooLong' }]);
  });

  it('never throws and never yields a non-finite number, whatever the input', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 300 }), (text) => {
        const { values } = parseUrl(text, DEFAULT_TOGGLES);
        for (const value of [values.phi, values.theta, values.speed, values.n?.x, values.m?.y]) {
          if (value !== undefined) expect(Number.isFinite(value)).toBe(true);
        }
      }),
      { numRuns: 1000 },
    );
  });
});

describe('serializeUrl', () => {
  it('round-trips the choices through parseUrl', () => {
    const choices: Choices = {
      ...base,
      lang: 'ru',
      phi: degToRad(-123.25),
      theta: degToRad(12.5),
      n: normalizeVec3(vec3(-1, 1, 1)),
      m: normalizeVec3(vec3(1, 2, 3)),
      playing: { phi: true, theta: true },
      frame: 'q',
      chapter: 'complex',
      slices: { complex: { ...complexDefaults, z1: { re: 0, im: 2 } } },
      show: { ...DEFAULT_TOGGLES, trace: false },
    };
    const { values, issues } = parseUrl(serializeUrl(choices), DEFAULT_TOGGLES);
    expect(issues).toEqual([]);
    expect(values.lang).toBe('ru');
    expect(values.phi).toBeCloseTo(choices.phi, 6);
    expect(values.theta).toBeCloseTo(choices.theta, 6);
    expect(values.n?.y).toBeCloseTo(choices.n.y, 6);
    expect(values.m?.z).toBeCloseTo(choices.m.z, 6);
    expect(values.playing).toEqual({ phi: true, theta: true });
    expect(values.show).toEqual(choices.show);
    expect(values.frame).toBe('q');
    const { z1 } = complexState.of({ slices: values.slices ?? {} });
    expect(z1.re).toBeCloseTo(0, 6);
    expect(z1.im).toBeCloseTo(2, 6);
    // Each chapter with steps of its own carries them the same way.
    for (const [chapter, slice] of [
      ['frames', { step: 2 }],
      ['rotation', { step: 1 }],
      ['unit', { negate: true }],
    ] as const) {
      const link = serializeUrl({ ...choices, chapter, slices: { [chapter]: slice } });
      expect(parseUrl(link, DEFAULT_TOGGLES).values.slices).toEqual({ [chapter]: slice });
    }
  });

  it('carries each chapter’s own choices, for that chapter only and only when not default', () => {
    const algebra: Choices = {
      ...base,
      chapter: 'algebra',
      slices: { algebra: { view: 'basis', row: 'k', column: '1', turn: 0.37, scale: 0.65 } },
    };
    const text = serializeUrl(algebra);
    expect(text).toContain('view=basis&cell=k1&turn=37&inv=0.65');
    const read = parseUrl(text, DEFAULT_TOGGLES);
    expect(read.issues).toEqual([]);
    expect(read.values.slices).toEqual(algebra.slices);
    // The same choices in another chapter are not written: that link shows the other chapter.
    expect(serializeUrl({ ...algebra, chapter: 'left' })).not.toMatch(/view=|cell=|turn=|inv=/);
    expect(serializeUrl({ ...base, chapter: 'algebra' })).not.toMatch(/view=|cell=|turn=|inv=/);

    const view = { zoom: 4, conjugates: false, euler: true };
    const complex: Choices = {
      ...base,
      chapter: 'complex',
      slices: { complex: { ...complexDefaults, ...view } },
    };
    const complexText = serializeUrl(complex);
    expect(complexText).toContain('zoom=4&conj=0&euler=1');
    expect(parseUrl(complexText, DEFAULT_TOGGLES).values.slices?.complex).toMatchObject(view);

    const example = serializeUrl({
      ...base,
      chapter: 'example',
      slices: { example: { angle: 'meant' } },
    });
    expect(example).toContain('ex=meant');
    expect(parseUrl(example, DEFAULT_TOGGLES).values.slices).toEqual({
      example: { angle: 'meant' },
    });
    expect(serializeUrl({ ...base, chapter: 'example' })).not.toContain('ex=');
  });

  it('writes a versioned, readable link', () => {
    const text = serializeUrl({ ...base, phi: degToRad(70), n: vec3(0, 0, 1) });
    expect(text).toMatch(/^v=1&ch=complex&lang=en&phi=70&n=0,0,1&/);
  });

  it('names no chapter for the welcome page, except in an embed, which shows the chapter', () => {
    const welcome: Choices = { ...base, welcome: true };
    const text = serializeUrl(welcome);
    expect(text).toMatch(/^v=1&lang=en&phi=40&/);
    const read = parseUrl(text, DEFAULT_TOGGLES);
    expect(read.issues).toEqual([]);
    expect(opensWelcome(read.values)).toBe(true);
    expect(serializeUrl({ ...welcome, embed: true })).toMatch(/^v=1&ch=complex&/);
  });
});

describe('opensWelcome', () => {
  it('is true for the page’s own link when it names no chapter, and never for an embed', () => {
    const opens = (query: string) => opensWelcome(parseUrl(query, DEFAULT_TOGGLES).values);
    expect(opens('')).toBe(true);
    expect(opens('v=1&lang=ru&phi=30')).toBe(true);
    // A chapter that does not exist is named in a notice, and the welcome is shown.
    expect(opens('v=1&ch=nope')).toBe(true);
    expect(opens('v=1&ch=left')).toBe(false);
    expect(opens('v=1&ch=complex')).toBe(false);
    expect(opens('v=1&embed=1')).toBe(false);
    expect(opens('v=1&embed=1&controls=0&seq=phi%3D10')).toBe(false);
  });
});

describe('angles in a link: any size, reduced exactly, and 180 never written as −180', () => {
  it('reads huge angles as their true residue', () => {
    expect(parseUrl('phi=1e20', DEFAULT_TOGGLES).values.phi).toBe(degToRad(-80));
    expect(parseUrl('theta=360e12', DEFAULT_TOGGLES).values.theta).toBe(0);
    expect(parseUrl('phi=1e300', DEFAULT_TOGGLES).values.phi).toBe(degToRad(-80));
    const complex = parseUrl('ch=complex&z1=1,1e20', DEFAULT_TOGGLES).values.slices?.complex as {
      z1: { re: number; im: number };
    };
    expect(Math.atan2(complex.z1.im, complex.z1.re)).toBeCloseTo(degToRad(-80), 14);
  });

  it('reads a lecture state’s huge angle the same way', () => {
    const { values, issues } = parseUrl(
      `seq=${encodeURIComponent('phi=1e20|phi=20')}`,
      DEFAULT_TOGGLES,
    );
    expect(issues).toEqual([]);
    expect(values.sequence?.[0]).toBe('phi=1e20');
    const state = parseUrl(values.sequence?.[0] ?? '', DEFAULT_TOGGLES);
    expect(state.values.phi).toBe(degToRad(-80));
  });

  it('writes a half turn as 180, also when it is stored just above −π', () => {
    for (const phi of [Math.PI, -Math.PI + 1e-12]) {
      const text = serializeUrl({ ...base, phi, theta: phi });
      expect(text).toContain('phi=180&');
      expect(text).toContain('theta=180&');
      expect(parseUrl(text, DEFAULT_TOGGLES).values.phi).toBe(Math.PI);
    }
  });

  it('writes z = −1 (also with a negative zero or tiny negative imaginary part) at 180', () => {
    for (const z of [
      { re: -1, im: -0 },
      { re: -1, im: -1e-17 },
    ]) {
      const text = serializeUrl({
        ...base,
        chapter: 'complex',
        slices: { complex: { ...complexDefaults, z1: z } },
      });
      expect(text).toContain('z1=1,180&');
    }
  });

  it('keeps the typed angle of a zero modulus', () => {
    const { values, issues } = parseUrl('ch=complex&z1=0,45', DEFAULT_TOGGLES);
    expect(issues).toEqual([]);
    const text = serializeUrl({ ...base, ...values });
    expect(text).toContain('z1=0,45&');
  });
});

describe('a lecture’s limit', () => {
  const states = (count: number) => Array.from({ length: count }, (_, i) => `phi=${i}`).join('|');

  it('reads 20 states, and refuses 21 naming the limit of a lecture, not of parameters', () => {
    expect(parseUrl(`seq=${encodeURIComponent(states(20))}`, DEFAULT_TOGGLES).issues).toEqual([]);
    const { issues } = parseUrl(`seq=${encodeURIComponent(states(21))}`, DEFAULT_TOGGLES);
    expect(issues).toEqual([
      { param: 'seq', reason: 'url.tooManyStates', vars: { max: '20', count: '21' } },
    ]);
    expect(translate('en', 'url.tooManyStates', issues[0]?.vars)).toBe(
      'a lecture holds at most 20 states, and this one has 21',
    );
  });

  it('names the length limit of a lecture’s states', () => {
    const { issues } = parseUrl(`seq=${'phi=1|'.repeat(1400)}`, DEFAULT_TOGGLES);
    expect(issues).toEqual([{ param: 'seq', reason: 'url.lectureTooLong', vars: { max: '8000' } }]);
  });
});

describe('the frame in a link', () => {
  it('writes the world frame of the 2+2 planes, which open in the q-frame', () => {
    const text = serializeUrl({ ...base, chapter: 'planes', frame: 'world' });
    expect(new URLSearchParams(text).get('frame')).toBe('world');
    expect(parseUrl(text, DEFAULT_TOGGLES).values.frame).toBe('world');
  });
});

describe('the frame of every chapter that offers a choice of frame', () => {
  const withFrames = registry.ids.filter((id) => offeredFrames(id).length > 0);

  it('are the chapters whose scene can turn into a frame', () => {
    expect(withFrames).toEqual(['left', 'right', 'reciprocity', 'frames', 'planes', 'rotation']);
    expect(openingFrame('planes')).toBe('q');
    expect(offeredFrames('rotation')).toEqual(['world', 'q']);
  });

  it('survives a link: written unless it is the chapter’s own, and read back the same', () => {
    for (const chapter of withFrames)
      for (const frame of offeredFrames(chapter)) {
        const text = serializeUrl({ ...base, chapter, frame });
        const written = new URLSearchParams(text).get('frame');
        expect(written).toBe(frame === openingFrame(chapter) ? null : frame);
        const { values, issues } = parseUrl(text, DEFAULT_TOGGLES);
        expect(issues).toEqual([]);
        expect(choicesFromLink(values, 'en').frame).toBe(frame);
      }
  });

  it('opens a link without a frame in the chapter’s own frame', () => {
    const { values } = parseUrl('ch=planes&phi=30', DEFAULT_TOGGLES);
    expect(choicesFromLink(values, 'en').frame).toBe('q');
    expect(choicesFromLink(parseUrl('ch=left', DEFAULT_TOGGLES).values, 'en').frame).toBe('world');
  });

  it('refuses by name a frame that the chapter does not offer, and keeps the rest', () => {
    const { values, issues } = parseUrl('frame=p&ch=rotation&phi=30', DEFAULT_TOGGLES);
    expect(issues).toEqual([
      { param: 'frame', reason: 'url.notOneOf', vars: { list: 'world, q' } },
    ]);
    expect(values.phi).toBeCloseTo(degToRad(30), 12);
    expect(choicesFromLink(values, 'en').frame).toBe('world');
    expect(translate('ru', 'url.notOneOf', issues[0]?.vars)).toContain('world, q');
  });
});

describe('the palette in a link', () => {
  it('writes palette=cb and reads it back, and leaves the default palette out of the link', () => {
    const link = serializeUrl({ ...base, palette: 'cb' });
    expect(new URLSearchParams(link).get('palette')).toBe('cb');
    expect(parseUrl(link, DEFAULT_TOGGLES)).toMatchObject({
      values: { palette: 'cb' },
      issues: [],
    });
    expect(new URLSearchParams(serializeUrl(base)).has('palette')).toBe(false);
    expect(parseUrl('palette=default', DEFAULT_TOGGLES).values.palette).toBe('default');
  });

  it('refuses an unknown palette by name and keeps the rest of the link', () => {
    const { values, issues } = parseUrl('palette=rainbow&phi=30', DEFAULT_TOGGLES);
    expect(issues).toEqual([{ param: 'palette', reason: 'url.unknownPalette' }]);
    expect(values).toEqual({ phi: degToRad(30) });
    expect(translate('ru', 'url.unknownPalette')).not.toBe(translate('en', 'url.unknownPalette'));
  });
});

describe('the theme, the background and the scale in a link', () => {
  it('writes theme=light and theme=dark and reads them back, and leaves auto out of the link', () => {
    for (const theme of ['light', 'dark'] as const) {
      const link = serializeUrl({ ...base, theme });
      expect(new URLSearchParams(link).get('theme')).toBe(theme);
      expect(parseUrl(link, DEFAULT_TOGGLES)).toMatchObject({ values: { theme }, issues: [] });
    }
    expect(new URLSearchParams(serializeUrl(base)).has('theme')).toBe(false);
    expect(parseUrl('theme=auto', DEFAULT_TOGGLES).values.theme).toBe('auto');
  });

  it('writes bg=transparent and reads it back', () => {
    const embedded = serializeUrl({ ...base, embed: true, transparent: true });
    expect(new URLSearchParams(embedded).get('bg')).toBe('transparent');
    expect(parseUrl(embedded, DEFAULT_TOGGLES)).toMatchObject({
      values: { embed: true, transparent: true },
      issues: [],
    });
    expect(new URLSearchParams(serializeUrl(base)).has('bg')).toBe(false);
  });

  it('writes the scale with two decimals at most, reads it back, and leaves 1 out', () => {
    const link = serializeUrl({ ...base, scale: 1.5 });
    expect(new URLSearchParams(link).get('scale')).toBe('1.5');
    expect(parseUrl(link, DEFAULT_TOGGLES)).toMatchObject({ values: { scale: 1.5 }, issues: [] });
    expect(parseUrl('scale=2', DEFAULT_TOGGLES).values.scale).toBe(2);
    expect(new URLSearchParams(serializeUrl(base)).has('scale')).toBe(false);
  });

  it('refuses a bad theme, background or scale by name and keeps the rest of the link', () => {
    const { values, issues } = parseUrl('theme=sepia&bg=white&scale=3&phi=30', DEFAULT_TOGGLES);
    expect(issues).toEqual([
      { param: 'theme', reason: 'url.unknownTheme', vars: { list: 'auto, dark, light' } },
      { param: 'bg', reason: 'url.unknownBg' },
      { param: 'scale', reason: 'url.outOfRange', vars: { min: '1', max: '2' } },
    ]);
    expect(values).toEqual({ phi: degToRad(30) });
    expect(parseUrl('scale=big', DEFAULT_TOGGLES).issues).toEqual([
      { param: 'scale', reason: 'url.notNumber' },
    ]);
    expect(parseUrl('scale=0.5', DEFAULT_TOGGLES).issues[0]?.reason).toBe('url.outOfRange');
    for (const key of ['url.unknownTheme', 'url.unknownBg'] as const)
      expect(translate('ru', key, { list: 'auto' })).not.toBe(
        translate('en', key, { list: 'auto' }),
      );
  });
});
