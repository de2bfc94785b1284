import { expect, test } from './fixtures';

// The host API example page (public/host/example.html) drives a figure through
// public/host/quaternion-geometry.js and lists what the figure sends back.

test.use({ serviceWorkers: 'block' });

test('the example page drives the figure and hears its events', async ({ page }) => {
  await page.goto('./host/example.html');
  const log = page.getByLabel('Events and replies');
  const frame = page.frameLocator('#figure');
  const phi = frame.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await expect(log).toContainText('ready "v=1&ch=left', { timeout: 30_000 });
  // A lecture embed opens on its first step (φ = 10°).
  await expect(phi).toHaveValue('10');
  // The iframe was sized from the figure's resize event.
  await expect.poll(() => page.locator('#figure').evaluate((el) => el.style.height)).toMatch(/px$/);

  await page.getByRole('button', { name: 'φ = 30°' }).click();
  await expect(log).toContainText('setState: ok');
  await expect(phi).toHaveValue('30');
  await expect(log).toContainText(/statechange ".*phi=30/);

  await page.getByRole('button', { name: 'A bad state' }).click();
  await expect(log).toContainText('refused: setState: phi:');
  await expect(log).toContainText('frame: no such frame');
  await expect(phi).toHaveValue('30');

  await page.getByRole('button', { name: 'Step ▶' }).click();
  await expect(log).toContainText('step 2');
  await expect(phi).toHaveValue('80');
  await page.getByRole('button', { name: 'Step ▶' }).click();
  await expect(log).toContainText('next: ok');
  await page.getByRole('button', { name: '◀ Step' }).click();
  await expect(log).toContainText('step 1');
  await expect(phi).toHaveValue('10');

  await page.getByRole('button', { name: 'Play φ' }).click();
  await expect(log).toContainText(/statechange ".*play=phi/);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(log).toContainText('pause: ok');
  await expect.poll(async () => Number(await phi.inputValue())).not.toBe(10);
});

test('a message is checked as strictly as a link, and a locked figure refuses a new state', async ({
  page,
}) => {
  await page.goto('./host/example.html');
  await expect(page.getByLabel('Events and replies')).toContainText('ready', { timeout: 30_000 });
  const replies = await page.evaluate(async () => {
    const iframe = document.getElementById('figure') as HTMLIFrameElement;
    const ask = (message: object) =>
      new Promise<unknown>((resolve) => {
        const id = Math.random();
        const onReply = (event: MessageEvent) => {
          if (event.data?.type === 'reply' && event.data.id === id) {
            window.removeEventListener('message', onReply);
            resolve(event.data);
          }
        };
        window.addEventListener('message', onReply);
        iframe.contentWindow?.postMessage({ target: 'quaternion-geometry', id, ...message }, '*');
      });
    return [
      await ask({ method: 'fly' }),
      await ask({ method: 'play', angle: 'psi' }),
      await ask({ method: 'goto', step: 7 }),
      await ask({ method: 'pause', speed: 3 }),
    ];
  });
  expect(replies).toMatchObject([
    { ok: false, error: 'unknown method: fly' },
    { ok: false, error: 'play: angle must be "phi" or "theta"' },
    { ok: false, error: 'goto: step must be a whole number from 1 to 2' },
    { ok: false, error: 'pause: unknown field speed' },
  ]);
  await expect(
    page.frameLocator('#figure').getByRole('slider', { name: 'Quaternion angle φ of q' }),
  ).toHaveValue('10');

  // The same page with a locked figure.
  await page.locator('#figure').evaluate((el: HTMLIFrameElement) => {
    el.src = '../?v=1&ch=left&phi=40&embed=1&lock=1';
  });
  await expect(page.getByLabel('Events and replies')).toContainText(/ready ".*phi=40/, {
    timeout: 30_000,
  });
  const refused = await page.evaluate(async () => {
    const module = './quaternion-geometry.js'; // served beside the example page
    const { connect } = await import(module);
    const figure = connect(document.getElementById('figure') as HTMLIFrameElement);
    const reason = await figure.setState('phi=70').then(
      () => 'accepted',
      (error: Error) => error.message,
    );
    await figure.play();
    return reason;
  });
  expect(refused).toBe('setState: this figure is locked (lock=1)');
  await expect(page.getByLabel('Events and replies')).toContainText(/statechange ".*play=phi/);
});
