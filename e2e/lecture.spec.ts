import { degToRad, fromPolar, mul, vec3 } from '../src/quaternion';
import { chapterNav, expect, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

const STATE = 'v=1&ch=left&lang=en&phi=40&n=0,0,1&theta=90&m=1,0,0';

test('the state is written to the link without flooding the history, and a reload restores it', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}`);
  const before = await page.evaluate(() => history.length);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 20; i++) await slider.press('ArrowRight');
  await expect(page).toHaveURL(/phi=60(&|$)/);
  expect(await page.evaluate(() => history.length)).toBe(before);
  const shown = await page.getByTestId('readout-qp').getAttribute('data-quat');
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.getByTestId('readout-qp')).toHaveAttribute('data-quat', shown ?? '');
});

test('a mangled link names what it ignored and keeps the rest', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&phi=abc&theta=30&n=0,0,0&m=1,0,0&bogus=1');
  const notice = page.getByRole('status').filter({ hasText: 'Ignored from the link' });
  await expect(notice).toContainText('phi');
  await expect(notice).toContainText('n (the zero axis has no direction)');
  await expect(notice).toContainText('bogus');
  await expect(page.getByRole('slider', { name: 'Quaternion angle θ of p' })).toHaveValue('30');
});

test('Space plays and pauses, and ? opens the list of shortcuts', async ({ page }) => {
  await gotoApp(page, `?${STATE}`);
  await page.locator('body').press('Space');
  const play = page.getByRole('button', { name: /φ$/ }).filter({ hasText: /Pause φ/ });
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  await page.locator('body').press('Space');
  await expect(page.getByRole('button', { name: 'Play φ' }).first()).toHaveAttribute(
    'aria-pressed',
    'false',
  );
  await page.locator('body').press('?');
  const dialog = page.getByRole('dialog', { name: 'How to use the page' });
  await expect(dialog).toBeVisible();
  await expect(dialog.getByRole('heading', { name: 'Keyboard shortcuts' })).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
});

test('the arrow keys step φ when no control has focus', async ({ page }) => {
  await gotoApp(page, `?${STATE}`);
  await page.locator('body').press('ArrowRight');
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('41');
});

test('presenter mode steps through the lecture with a clicker, animating to each state', async ({
  page,
}) => {
  const steps = [
    'v=1&ch=left&phi=10&n=0,0,1&theta=90&m=1,0,0',
    'v=1&ch=left&phi=80&n=0,0,1&theta=90&m=1,0,0',
  ];
  await gotoApp(page, `?${STATE}&seq=${encodeURIComponent(steps.join('|'))}`);
  await page.locator('body').press('p');
  const bar = page.getByRole('toolbar', { name: 'Lecture' });
  await expect(bar).toBeVisible();
  // Presenter mode starts the lecture on its first step: the count and the picture agree.
  for (const [key, step, phi] of [
    [null, 1, 10],
    ['PageDown', 2, 80],
    ['PageUp', 1, 10],
  ] as const) {
    if (key) await page.keyboard.press(key);
    await expect(bar.getByRole('status')).toHaveText(`Step ${step} of 2`);
    const expected = mul(
      fromPolar(vec3(0, 0, 1), degToRad(phi)),
      fromPolar(vec3(1, 0, 0), degToRad(90)),
    );
    await expect
      .poll(async () => (await readQuat(page.getByTestId('readout-qp'))).w)
      .toBeCloseTo(expected.w, 6);
  }
  await page.keyboard.press('Escape');
  await expect(bar).toBeHidden();
});

test('autoplay from a link waits when the reader prefers less motion', async ({
  browser,
  baseURL,
}) => {
  const context = await browser.newContext({ reducedMotion: 'reduce' });
  const page = await context.newPage();
  await page.goto(`${baseURL}?${STATE}&play=phi`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.getByRole('button', { name: 'Play φ' }).first()).toHaveAttribute(
    'aria-pressed',
    'false',
  );
  await context.close();
});

test('each chapter’s own choices are written to the link and restored by a reload', async ({
  page,
}) => {
  // Algebra: the picked cell, the rotated-basis view and how far it has turned.
  await gotoApp(page, '?v=1&ch=algebra&lang=en');
  await page.getByRole('button', { name: 'k · j = −i' }).click();
  await page.getByRole('radio', { name: 'the rotated basis i′, j′, k′ (4.1.7–4.1.10)' }).check();
  const turn = page.getByRole('slider', { name: 'Turn i, j, k towards i′, j′, k′' });
  await turn.focus();
  await turn.press('Home');
  for (let i = 0; i < 25; i++) await turn.press('ArrowRight');
  await expect(page).toHaveURL(/view=basis&cell=kj&turn=25(&|$)/);
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(
    page.getByRole('radio', { name: 'the rotated basis i′, j′, k′ (4.1.7–4.1.10)' }),
  ).toBeChecked();
  await expect(page.getByRole('slider', { name: 'Turn i, j, k towards i′, j′, k′' })).toHaveValue(
    '25',
  );
  await expect(page.getByTestId('algebra-turned-distance')).toContainText('At 25% of the turn');
  await expect(page.getByTestId('algebra-pick')).toHaveText('k · j = \u2212i');

  // Complex numbers: the zoom and the helpers drawn.
  await gotoApp(page, '?v=1&ch=complex&lang=en');
  await page.getByRole('button', { name: 'Zoom out' }).click();
  await page.getByRole('checkbox', { name: 'conjugates z̄₁, z̄₂' }).uncheck();
  await expect(page).toHaveURL(/zoom=2&conj=0(&|$)/);
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.getByRole('checkbox', { name: 'conjugates z̄₁, z̄₂' })).not.toBeChecked();
  // Zoomed out twice more reaches the widest view: one step, not three, was left.
  await page.getByRole('button', { name: 'Zoom out' }).click();
  await page.getByRole('button', { name: 'Zoom out' }).click();
  await expect(page.getByRole('button', { name: 'Zoom out' })).toBeDisabled();

  // The worked example: the 35° switch.
  await gotoApp(page, '?v=1&ch=example&lang=en');
  await page.getByRole('radio', { name: 'φ = 35°: the 70° rotation that was meant' }).check();
  await expect(page).toHaveURL(/ex=meant(&|$)/);
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(
    page.getByRole('radio', { name: 'φ = 35°: the 70° rotation that was meant' }),
  ).toBeChecked();
});

test('the lecture builder collects, titles, reorders and presents steps, never by hand', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}`);
  const phi = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  const openBuilder = async () => {
    await page.getByText('Share', { exact: true }).click();
    await page.getByRole('button', { name: 'Edit the lecture…' }).click();
  };
  await openBuilder();
  const builder = page.getByRole('dialog', { name: 'The lecture' });
  await expect(builder).toContainText('No steps yet');
  // The Share menu closed behind it.
  await expect(page.getByRole('button', { name: 'Copy link' })).toBeHidden();
  await builder.getByRole('button', { name: 'Add this view' }).click();
  await builder.getByRole('button', { name: 'Close' }).click();
  // A second view, in another chapter.
  await phi.focus();
  await phi.press('PageUp');
  await expect(phi).toHaveValue('76');
  await chapterNav(page).getByRole('button', { name: 'Right multiplication' }).click();
  await openBuilder();
  await builder.getByRole('button', { name: 'Add this view' }).click();
  await expect(builder.getByRole('listitem')).toHaveCount(2);
  await expect(builder.getByRole('listitem').nth(0)).toContainText('Left multiplication');
  await expect(builder.getByRole('listitem').nth(1)).toContainText('Right multiplication');

  // Titles are typed as words, with their blanks; a note keeps its line break.
  await builder
    .getByRole('textbox', { name: 'Title of step 1' })
    .pressSequentially('The cylinder of qp');
  await builder
    .getByRole('textbox', { name: 'Note for step 1' })
    .fill('Drag φ.\nWatch the red arrow.');
  await builder.getByRole('textbox', { name: 'Title of step 2' }).fill('θ turns the other way');
  // Step 2 goes first; its button keeps the focus.
  await builder.getByRole('button', { name: 'Move step 2 up' }).click();
  await expect(builder.getByRole('listitem').nth(0)).toContainText('Right multiplication');
  await expect(builder.getByRole('textbox', { name: 'Title of step 1' })).toHaveValue(
    'θ turns the other way',
  );
  await expect(builder.getByRole('button', { name: 'Move step 1 down' })).toBeFocused();

  // The link carries the lecture: reopened, it holds both steps in the new order with their words.
  // The link is written a moment after a change: wait for the new order, not only two steps.
  await expect
    .poll(async () =>
      (new URL(page.url()).searchParams.get('seq')?.split('|') ?? []).map((step) =>
        new URLSearchParams(step).get('ch'),
      ),
    )
    .toEqual(['right', 'left']);
  const seq = new URL(page.url()).searchParams.get('seq')?.split('|') ?? [];
  expect(new URLSearchParams(seq[0]).get('ch')).toBe('right');
  expect(new URLSearchParams(seq[0]).get('title')).toBe('θ turns the other way');
  expect(new URLSearchParams(seq[1]).get('ch')).toBe('left');
  expect(new URLSearchParams(seq[1]).get('title')).toBe('The cylinder of qp');
  expect(new URLSearchParams(seq[1]).get('note')).toBe('Drag φ.\nWatch the red arrow.');

  // Presenting starts on step 1 and shows its title; step 2 shows its own and its note.
  await builder.getByRole('button', { name: 'Present it' }).click();
  await expect(builder).toBeHidden();
  const bar = page.getByRole('toolbar', { name: 'Lecture' });
  await expect(bar).toContainText('Step 1 of 2');
  await expect(bar).toContainText('θ turns the other way');
  await bar.getByRole('button', { name: /Next/ }).click();
  await expect(bar).toContainText('Step 2 of 2');
  await expect(bar).toContainText('The cylinder of qp');
  await expect(bar).toContainText('Watch the red arrow.');
  // Step 2 is now the first view, taken on Left before φ was moved.
  await expect(phi).toHaveValue('40');
  await bar.getByRole('button', { name: 'Leave presenter mode' }).click();

  // The embed of the lecture carries it, and removing a step leaves the other.
  await openBuilder();
  await builder.getByRole('button', { name: 'Embed the lecture…' }).click();
  const embed = page.getByRole('dialog', { name: 'Embed this figure' });
  await expect(embed).toBeVisible();
  await expect(builder).toBeHidden();
  await expect(
    embed.getByRole('textbox', { name: 'HTML to paste into a slide or a page' }),
  ).toHaveValue(/seq=/);
  await embed.getByRole('button', { name: 'Close' }).click();
  await openBuilder();
  await builder.getByRole('button', { name: 'Remove step 1' }).click();
  await expect(builder.getByRole('listitem')).toHaveCount(1);
  await expect(builder.getByRole('listitem')).toContainText('Left multiplication');
});
