import { createElement } from 'react';
import { renderToString } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { buildRegistry } from '../../src/chapters/buildRegistry';
import { defineChapter } from '../../src/chapters/manifest';
import { CHAPTERS, registry } from '../../src/chapters/registry';
import { ChapterNav } from '../../src/components/ChapterNav';
import { flatPicture } from '../../src/components/flatPicture';
import { type MessageKey, translate } from '../../src/i18n';
import type { ChapterId } from '../../src/state/chapters';
import { selectDerived } from '../../src/state/derived';
import { ok } from '../../src/state/params';
import { defineSlice } from '../../src/state/slices';
import { DEFAULT_TOGGLES, defaultChoices, useStore } from '../../src/state/store';
import { parseUrl, serializeUrl } from '../../src/state/url';
import fixture from './fixture';

const fixtureId = 'fixture' as ChapterId;

describe('the registry', () => {
  it('lists the chapters in the article’s order, each with a title in both languages', () => {
    expect(registry.ids).toEqual(CHAPTERS.map((c) => c.id));
    expect(registry.ids[0]).toBe('complex');
    for (const { id, title } of registry.list) {
      for (const lang of ['en', 'ru'] as const)
        expect(translate(lang, title)).toBe(CHAPTERS.find((c) => c.id === id)?.meta[lang].title);
    }
  });

  it('labels each tab with its title, or with the shorter label its manifest names', () => {
    for (const { id, tab } of registry.list) {
      const meta = CHAPTERS.find((c) => c.id === id)?.meta;
      for (const lang of ['en', 'ru'] as const)
        expect(translate(lang, tab)).toBe(meta?.[lang].tab ?? meta?.[lang].title);
    }
    expect(translate('ru', registry.tab('cover'))).toBe('q и −q');
    expect(translate('en', registry.tab('left'))).toBe('Left multiplication');
    const nav = renderToString(
      createElement(ChapterNav, { chapters: registry.list, preload: () => {} }),
    );
    // The shorter label shows on the tab; the whole title is its tooltip.
    expect(nav).toContain('title="q and −q: the double cover"');
    expect(nav).toContain('>q and −q</button>');
  });

  it('puts the recap after the chapter that ends the reading path', () => {
    expect(registry.pathEnd).toBe('example');
    expect(registry.neighbours('complex').previous).toBeUndefined();
    expect(registry.neighbours('complex').next?.id).toBe('algebra');
    // The pager leads on past the article's end to the chapters beyond it.
    expect(registry.neighbours('example').next?.id).toBe(
      registry.ids[registry.ids.indexOf('example') + 1],
    );
    expect(
      registry.neighbours(registry.ids[registry.ids.length - 1] as ChapterId).next,
    ).toBeUndefined();
  });

  it('refuses two chapters with one id, and an id a link cannot carry', () => {
    expect(() => buildRegistry([fixture, fixture], { start: 'fixture' })).toThrow(/Two chapters/);
    expect(() => buildRegistry([{ ...fixture, id: 'Bad id' }], { start: 'Bad id' })).toThrow(
      /lower-case/,
    );
  });
});

/** The 3D scene of a made-up chapter. */
function Spin() {
  return null;
}

describe('a twelfth chapter, added by one folder and one line', () => {
  const withFixture = buildRegistry([...CHAPTERS, fixture], { start: 'left' });

  it('appears in the navigation, after the others', () => {
    expect(withFixture.list.map((c) => c.id)).toEqual([...registry.ids, 'fixture']);
    const html = renderToString(
      createElement(ChapterNav, { chapters: withFixture.list, preload: () => {} }),
    );
    expect(html).toContain('Fixture chapter');
    const last = registry.ids[registry.ids.length - 1] as ChapterId;
    expect(withFixture.neighbours(last).next?.id).toBe('fixture');
  });

  it('has its title and its texts in the dictionaries of both languages', async () => {
    expect(translate('ru', withFixture.title(fixtureId))).toBe('Проверочная глава');
    const chapter = await withFixture.load(fixtureId);
    expect(chapter.Controls).toBeTypeOf('function');
    expect(translate('en', 'fixture.alt' as MessageKey)).toBe('The fixture’s arrows.');
  });

  it('loads its 3D scene apart from its panel, and has none to load without one', async () => {
    expect(await withFixture.loadScene(fixtureId)).toBeUndefined();
    expect(withFixture.loadedScene(fixtureId)).toBeUndefined();
    const spinning = defineChapter({
      ...fixture,
      id: 'spinning',
      state: undefined,
      scene: () => Promise.resolve({ Scene: Spin }),
    });
    const both = buildRegistry([fixture, spinning], { start: 'fixture' });
    const spinId = 'spinning' as ChapterId;
    expect(both.loadedScene(spinId)).toBeUndefined();
    const loading = both.loadScene(spinId);
    // Asked twice, it is loaded once.
    expect(both.loadScene(spinId)).toBe(loading);
    expect((await loading)?.Scene).toBe(Spin);
    expect(both.loadedScene(spinId)?.Scene).toBe(Spin);
    expect(both.loaded(spinId)).toBeUndefined();
  });

  it('is read from a link and written to one, with its own parameter', () => {
    const read = parseUrl('v=1&ch=fixture&fx=7', DEFAULT_TOGGLES);
    expect(read.issues).toEqual([]);
    expect(read.values.chapter).toBe('fixture');
    // Read, then clamped by the slice's own rule.
    expect(read.values.slices).toEqual({ fixture: { turns: 5 } });
    const choices = {
      ...defaultChoices('en'),
      chapter: fixtureId,
      slices: { fixture: { turns: 3 } },
    };
    expect(serializeUrl(choices)).toMatch(/(^|&)ch=fixture&.*fx=3(&|$)/);
    // The default is not written, and no other chapter writes the fixture's parameter.
    expect(serializeUrl({ ...choices, slices: {} })).not.toContain('fx=');
    expect(serializeUrl({ ...choices, chapter: 'left' })).not.toContain('fx=');
    expect(parseUrl('fx=x', DEFAULT_TOGGLES).issues).toEqual([
      { param: 'fx', reason: 'url.outOfRange', vars: { min: '0', max: '9' } },
    ]);
  });

  it('may not take a link parameter that another chapter or the page uses', () => {
    const clash = defineChapter({ ...fixture, id: 'clash' });
    expect(() => buildRegistry([fixture, clash], { start: 'fixture' })).toThrow(
      /Two link parameters are named "fx"/,
    );
    const shared = defineChapter({
      ...fixture,
      state: defineSlice('fixture', {
        defaults: {},
        params: [{ name: 'phi', read: () => ok({}), write: () => undefined }],
      }),
    });
    expect(() => buildRegistry([shared], { start: 'fixture' })).toThrow(/"phi"/);
  });

  it('is drawn flat without WebGL, as its manifest declares', () => {
    const spec = withFixture.flat(fixtureId);
    expect(spec).toEqual({ product: 'qp', traces: ['right'] });
    const picture = flatPicture(
      spec ?? { product: 'qp', traces: [] },
      selectDerived(useStore.getState()),
    );
    expect(picture.traces).toHaveLength(1);
    expect(picture.arrows.map((a) => a.name)).toEqual(['q', 'p', 'qp']);
  });
});
