import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { registry } from '../src/chapters/registry';
import { LANGS } from '../src/i18n';
import { allMessages } from '../tests/messages';
import {
  chapterFigure,
  chapterTitle,
  expect,
  expectFormulasTypeset,
  gotoApp,
  test,
} from './fixtures';

// The bare link opens a welcome page before the first chapter; a link with ch= opens its chapter.
const dictionaries = await allMessages();
const { en } = dictionaries;
const FIRST = registry.ids[0] ?? 'complex';

/** The link's parameter `name` now, or null. */
const linkParam = (page: Page, name: string) => new URL(page.url()).searchParams.get(name);

const welcomeOf = (page: Page, lang: (typeof LANGS)[number]) =>
  page.getByRole('main', { name: dictionaries[lang]['welcome.title'] });

const startButton = (page: Page, lang: (typeof LANGS)[number]) => {
  const words = dictionaries[lang];
  const name = words['welcome.start'].replace('{chapter}', words[`chapter.${FIRST}.title`]);
  return page.getByRole('button', { name });
};

for (const lang of LANGS) {
  test(`the bare link opens the welcome page, with no 3D canvas (${lang})`, async ({ page }) => {
    const words = dictionaries[lang];
    await gotoApp(page, lang === 'en' ? '' : `?lang=${lang}`);
    const welcome = welcomeOf(page, lang);
    await expect(welcome).toBeVisible();
    await expect(page).toHaveTitle(`${words['welcome.name']} — ${words['app.title']}`);
    // What a quaternion is, w-first, typeset; the article, its author and a plain link.
    await expect(welcome.getByRole('heading', { name: words['welcome.whatTitle'] })).toBeVisible();
    await expectFormulasTypeset(welcome);
    // Its MathML reads q, q0, q1, q2, q3 in that order (KaTeX's thin spaces taken out).
    const spoken = await welcome
      .getByRole('math')
      .first()
      .evaluate((el) => (el.textContent ?? '').replace(/\s/g, ''));
    expect(spoken).toContain('q=q0+iq1+jq2+kq3');
    await expect(welcome).toContainText(words['welcome.articleTitle']);
    await expect(welcome).toContainText('vivkvv');
    await expect(welcome.getByRole('link', { name: 'QuaternionsGeometry' })).toHaveAttribute(
      'href',
      'https://vivkvv.github.io/QuaternionsGeometry/',
    );
    // Start, and every chapter with its one-line description: the article's, then, under their
    // own heading, those beyond it.
    await expect(startButton(page, lang)).toBeVisible();
    const chapters = welcome.getByRole('navigation', { name: words['welcome.chapters'] });
    const end = registry.pathEnd ? registry.ids.indexOf(registry.pathEnd) : registry.ids.length - 1;
    await expect(chapters.getByRole('button')).toHaveText(
      registry.ids.map((id) => `${words[`chapter.${id}.title`]}${words[`chapter.${id}.short`]}`),
    );
    const beyond = chapters.getByRole('list', { name: words['welcome.beyond'] });
    await expect(beyond.getByRole('button')).toHaveText(
      registry.ids
        .slice(end + 1)
        .map((id) => `${words[`chapter.${id}.title`]}${words[`chapter.${id}.short`]}`),
    );
    // No tab is the current chapter, and no WebGL canvas was made for the welcome.
    const nav = page.getByRole('navigation', { name: words['app.chapters'], exact: true });
    await expect(nav.locator('[aria-current="page"]')).toHaveCount(0);
    await expect(page.locator('canvas')).toHaveCount(0);
    expect(linkParam(page, 'ch')).toBeNull();
  });

  test(`the welcome page passes axe (${lang})`, async ({ page }) => {
    await gotoApp(page, `?v=1&lang=${lang}`);
    await expectFormulasTypeset(welcomeOf(page, lang));
    const results = await new AxeBuilder({ page })
      .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
      .analyze();
    const serious = results.violations.filter(
      (v) => v.impact === 'serious' || v.impact === 'critical',
    );
    expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target).join(', ')}`)).toEqual([]);
  });
}

test('the English welcome shows Russian only in the article’s title, marked as Russian', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&lang=en');
  await expectFormulasTypeset(welcomeOf(page, 'en'));
  const foreign = await welcomeOf(page, 'en').evaluate((root) => {
    const out: string[] = [];
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const text = node.textContent ?? '';
      if (/[а-яё]/i.test(text) && !node.parentElement?.closest('[lang="ru"]')) out.push(text);
    }
    return out;
  });
  expect(foreign).toEqual([]);
});

test('Start, reached with the keyboard, opens Complex numbers and writes ch= into the link', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&lang=en');
  const start = startButton(page, 'en');
  // Tab reaches Start from the top of the page, past the header.
  for (let i = 0; i < 40 && !(await start.evaluate((el) => el === document.activeElement)); i++)
    await page.keyboard.press('Tab');
  await expect(start).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(chapterTitle(page)).toContainText(en[`chapter.${FIRST}.title`]);
  await expect(chapterTitle(page)).toBeFocused();
  await expect.poll(() => linkParam(page, 'ch')).toBe(FIRST);
  await expect(welcomeOf(page, 'en')).toHaveCount(0);

  // Back returns to the welcome; Forward to the chapter.
  await page.goBack();
  await expect(welcomeOf(page, 'en')).toBeVisible();
  expect(linkParam(page, 'ch')).toBeNull();
  await page.goForward();
  await expect(chapterTitle(page)).toContainText(en[`chapter.${FIRST}.title`]);

  // Before the first chapter, the pager leads back to the welcome, whose heading takes the focus.
  const back = page.getByRole('button', { name: en['welcome.name'] });
  await back.click();
  const heading = page.getByRole('heading', { level: 2, name: en['welcome.title'] });
  await expect(heading).toBeFocused();
  await expect.poll(() => linkParam(page, 'ch')).toBeNull();
});

test('a chapter picked on the welcome page opens with its title focused', async ({ page }) => {
  await gotoApp(page, '?v=1&lang=ru');
  const words = dictionaries.ru;
  const chapters = welcomeOf(page, 'ru').getByRole('navigation', {
    name: words['welcome.chapters'],
  });
  await chapters
    .getByRole('button', { name: new RegExp(`^${words['chapter.rotation.title']}`) })
    .click();
  await expect(chapterTitle(page)).toContainText(words['chapter.rotation.title']);
  await expect(chapterTitle(page)).toBeFocused();
  await expect.poll(() => linkParam(page, 'ch')).toBe('rotation');
  // A chapter with a 3D scene makes the canvas that the welcome did without.
  await expect(page.locator('canvas')).toBeVisible();
});

test('] on the welcome page opens the first chapter', async ({ page }) => {
  await gotoApp(page, '?v=1&lang=en');
  await page.locator('body').press(']');
  await expect(chapterTitle(page)).toContainText(en[`chapter.${FIRST}.title`]);
  await expect.poll(() => linkParam(page, 'ch')).toBe(FIRST);
});

test('a link with ch=left still opens Left directly', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await expect(chapterTitle(page)).toContainText(en['chapter.left.title']);
  await expect(welcomeOf(page, 'en')).toHaveCount(0);
  await expect(page.locator('canvas')).toBeVisible();
});

test('an embed without ch= opens the first chapter, never the welcome', async ({ page }) => {
  await gotoApp(page, '?v=1&lang=en&embed=1');
  await expect(welcomeOf(page, 'en')).toHaveCount(0);
  await expect(chapterFigure(page, en[`chapter.${FIRST}.title`])).toBeVisible();
  await expect.poll(() => linkParam(page, 'ch')).toBe(FIRST);
});

test('the welcome fits one desktop screen, and scrolls to its last chapter on a phone', async ({
  page,
}) => {
  const lastTitle = `chapter.${registry.ids.at(-1) ?? 'example'}.title` as const;
  for (const lang of LANGS) {
    await page.setViewportSize({ width: 1280, height: 800 });
    await gotoApp(page, `?v=1&lang=${lang}`);
    const welcome = welcomeOf(page, lang);
    await expectFormulasTypeset(welcome);
    const fits = await welcome.evaluate((el) => el.scrollHeight <= el.clientHeight);
    expect(fits, `${lang}: the welcome needs no scrolling at 1280×800`).toBe(true);
    await expect(page.locator('html')).toHaveJSProperty('scrollHeight', 800);

    await page.setViewportSize({ width: 390, height: 844 });
    const last = welcome.getByRole('button', {
      name: new RegExp(`^${dictionaries[lang][lastTitle]}`),
    });
    await expect(last).not.toBeInViewport();
    await last.scrollIntoViewIfNeeded();
    await expect(last).toBeInViewport();
    // Nothing is wider than the phone: no sideways scrolling.
    expect(await welcome.evaluate((el) => el.scrollWidth <= el.clientWidth)).toBe(true);
  }
});

test('the ? overlay says how to use the page, beside its keys', async ({ page }) => {
  await gotoApp(page, '?v=1&lang=en');
  await page.getByRole('button', { name: en['help.title'] }).click();
  const dialog = page.getByRole('dialog', { name: en['help.title'] });
  await expect(dialog).toBeVisible();
  for (const key of ['help.orbit', 'help.handle', 'help.controls', 'help.play'] as const)
    await expect(dialog).toContainText(en[key]);
  await expect(dialog.getByRole('heading', { name: en['keys.title'] })).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
});

test('the welcome page loads no three.js; the first 3D chapter does', async ({ page }) => {
  // three.js is most of the code: the welcome page, which draws nothing in 3D, must not wait
  // for it. Its renderer's class name marks the script that holds it.
  const scripts: Promise<string>[] = [];
  page.on('response', (response) => {
    if (response.request().resourceType() === 'script') scripts.push(response.text());
  });
  const holdsThree = async () =>
    (await Promise.all(scripts)).some((text) => text.includes('WebGLRenderer'));
  await gotoApp(page, '?v=1&lang=en');
  await expect(welcomeOf(page, 'en')).toBeVisible();
  expect(await holdsThree()).toBe(false);
  await welcomeOf(page, 'en')
    .getByRole('navigation', { name: en['welcome.chapters'] })
    .getByRole('button', { name: en['chapter.left.title'] })
    .click();
  await expect(chapterFigure(page, en['chapter.left.title'])).toBeVisible();
  await expect.poll(holdsThree).toBe(true);
});
