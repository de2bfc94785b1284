import type { FrameLocator, Page } from '@playwright/test';
import { expect, test } from './fixtures';

// Hosts that restrict the figure: LMSs and note tools put it in `sandbox="allow-scripts"`
// (an opaque origin: reading navigator.serviceWorker or localStorage throws SecurityError),
// browsers that block third-party storage, and a full disk (QuotaExceededError). In each the
// figure draws and works, and says at most once what it cannot do.

const STATE = 'v=1&ch=left&lang=en&phi=40&n=0,0,1&theta=90&m=1,0,0&embed=1';

function hostPage(src: string, sandbox: string | null): string {
  const attribute = sandbox === null ? '' : ` sandbox="${sandbox}"`;
  return `<!doctype html><html><head><link rel="icon" href="data:,"></head><body style="margin:0">
    <iframe id="figure" src="${src}"${attribute} width="900" height="560" style="border:0"
      title="Quaternion Geometry"></iframe></body></html>`;
}

/**
 * Opens `appUrl` in an iframe of a host page. The host is served from the app's own origin:
 * the sandbox gives the figure an opaque origin of its own anyway, and Chromium refuses a
 * fulfilled page on another loopback name (Local Network Access checks).
 */
async function openHosted(
  page: Page,
  appUrl: string,
  sandbox: string | null,
): Promise<FrameLocator> {
  const hostUrl = new URL('/host.html', appUrl).href;
  await page.route(hostUrl, (route) =>
    route.fulfill({ contentType: 'text/html', body: hostPage(appUrl, sandbox) }),
  );
  await page.goto(hostUrl);
  return page.frameLocator('#figure');
}

/** The page's notices that say something (the Share menu keeps an empty live region). */
const notices = (scope: Page | FrameLocator) => scope.getByRole('status').filter({ hasText: /\S/ });

/** The figure drew its first frame, and φ's slider moves what the readout says. */
async function expectWorkingFigure(frame: Page | FrameLocator): Promise<void> {
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  await expect(frame.locator('canvas')).toBeVisible();
  const slider = frame.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await expect(slider).toHaveValue('40');
  await slider.focus();
  await slider.press('ArrowRight');
  await expect(slider).toHaveValue('41');
  await expect(frame.getByRole('textbox', { name: /φ/ }).first()).toHaveValue(/^41(\.0)?$/);
}

test('in a sandbox="allow-scripts" iframe the figure draws and works', async ({
  page,
  baseURL,
}) => {
  const frame = await openHosted(page, `${baseURL}?${STATE}`, 'allow-scripts');
  await expectWorkingFigure(frame);
  // No service worker is possible in an opaque origin: nothing says so, since the embed does
  // not need one; but nothing has thrown either (the fixture fails the test on a page error).
  await expect(notices(frame)).toHaveCount(0);
});

test('with storage that throws on every access, the figure works and says once that it cannot remember the language', async ({
  page,
  baseURL,
}) => {
  await page.addInitScript(() => {
    const blocked = () => {
      throw new DOMException('The operation is insecure.', 'SecurityError');
    };
    Object.defineProperty(window, 'localStorage', { get: blocked, configurable: true });
    Object.defineProperty(window, 'sessionStorage', { get: blocked, configurable: true });
    Object.defineProperty(Navigator.prototype, 'serviceWorker', {
      get: blocked,
      configurable: true,
    });
  });
  await page.goto(`${baseURL}?${STATE.replace('&embed=1', '')}`);
  await expectWorkingFigure(page);
  await expect(notices(page)).toHaveCount(0);

  // Choosing a language works for this page; that it will not be remembered is said once.
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ru');
  const notice = notices(page).filter({ hasText: 'язык' });
  await expect(notice).toHaveCount(1);
  await notice.getByRole('button').click();
  await expect(notice).toHaveCount(0);
  await page.getByRole('button', { name: 'English' }).click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(notices(page)).toHaveCount(0);
});

test('with a full disk (QuotaExceededError on every write), the language still changes', async ({
  page,
  baseURL,
}) => {
  await page.addInitScript(() => {
    Storage.prototype.setItem = () => {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await page.goto(`${baseURL}?${STATE.replace('&embed=1', '')}`);
  await expectWorkingFigure(page);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ru');
  await expect(notices(page).filter({ hasText: 'язык' })).toHaveCount(1);
});

test.describe('a host that keeps the scripts from running', () => {
  // For example a sandboxed frame on a host that sends no Access-Control-Allow-Origin: the
  // browser refuses every module script, and logs each refusal.
  test.use({ allowedConsoleErrors: [/net::ERR_FAILED/] });

  test('leaves the page saying what to do, not blank', async ({ page, baseURL }) => {
    await page.route(/\/assets\/.*\.js$/, (route) => route.abort('failed'));
    await page.goto(`${baseURL}?${STATE}`);
    await expect(page.getByText('open it in a tab of its own')).toBeVisible();
    await expect(page.getByText('откройте её в отдельной вкладке')).toBeVisible();
  });
});
