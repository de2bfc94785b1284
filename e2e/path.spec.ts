import { registry } from '../src/chapters/registry';
import { LANGS } from '../src/i18n';
import { allMessages } from '../tests/messages';
import { chapterTitle, expect, gotoApp, test } from './fixtures';

const CHAPTER_IDS = registry.ids;

const dictionaries = await allMessages();

// The "done when": a student who has never met quaternions starts at complex numbers and
// reaches q p q⁻¹ through the chapters, in either language, then on to the last chapter.
for (const lang of LANGS) {
  const words = dictionaries[lang];
  test(`a reader goes through every chapter in order with “${words['app.nextChapter']}”, and back (${lang})`, async ({
    page,
  }) => {
    test.slow(); // every chapter, forwards and back
    await gotoApp(page, `?v=1&ch=${CHAPTER_IDS[0]}&lang=${lang}`);
    const title = chapterTitle(page);
    const panel = page.getByRole('complementary', { name: words['app.panel'] });
    const next = page.getByRole('button', { name: words['app.nextChapter'] });
    const previous = page.getByRole('button', { name: words['app.previousChapter'] });
    await expect(title).toContainText(words['chapter.complex.title']);
    await expect(previous).toHaveCount(0);
    for (const id of CHAPTER_IDS.slice(1)) {
      await expect(next).toContainText(words[`chapter.${id}.title`]);
      await next.click();
      await expect(title).toContainText(words[`chapter.${id}.title`]);
      await expect(page).toHaveURL(new RegExp(`[?&]ch=${id}(&|$)`));
      // The new chapter is read from its top, with its title focused.
      await expect(title).toBeFocused();
      await expect.poll(() => panel.evaluate((el) => el.scrollTop)).toBe(0);
      // Its words are there, in this language, and no number on screen is broken.
      await expect(page.getByRole('region', { name: words['app.explanation'] })).not.toBeEmpty();
      await expect(panel, id).not.toContainText(/NaN|undefined|Infinity/);
    }
    await expect(next).toHaveCount(0);
    const beforeLast = CHAPTER_IDS[CHAPTER_IDS.length - 2] ?? 'complex';
    await previous.click();
    await expect(title).toContainText(words[`chapter.${beforeLast}.title`]);
    await expect(page).toHaveURL(new RegExp(`[?&]ch=${beforeLast}(&|$)`));
  });
}

test('the article’s last chapter ends with its four ideas, each a way back to its chapter', async ({
  page,
}) => {
  // The recap follows the end of the reading path, before the chapters beyond the article.
  const last = registry.pathEnd;
  expect(last).toBeDefined();
  const { en } = dictionaries;
  await gotoApp(page, `?v=1&ch=${last}&lang=en`);
  const recap = page.getByRole('region', { name: en['recap.title'] });
  await expect(recap.getByRole('listitem')).toHaveCount(4);
  for (const id of ['frames', 'unit', 'planes', 'reciprocity'] as const) {
    await gotoApp(page, `?v=1&ch=${last}&lang=en`);
    await recap.getByRole('button', { name: en[`chapter.${id}.title`] }).click();
    await expect(chapterTitle(page)).toContainText(en[`chapter.${id}.title`]);
    await expect(chapterTitle(page)).toBeFocused();
    // Only the path's last chapter has it.
    await expect(page.getByRole('region', { name: en['recap.title'] })).toHaveCount(0);
  }
});

test('the way on is a link in the text, not in an embed', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&lang=en&embed=1');
  await expect(page.getByRole('navigation', { name: 'Chapters in order' })).toHaveCount(0);
});
