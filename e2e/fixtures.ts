import {
  test as base,
  type ConsoleMessage,
  expect,
  type Locator,
  type Page,
} from '@playwright/test';

export { expect };

export interface AppFixtures {
  /**
   * Console errors matching one of these are tolerated (use sparingly, with a comment):
   * `test.use({ allowedConsoleErrors: [/some known message/] })`.
   */
  allowedConsoleErrors: RegExp[];
  /**
   * Automatic fixture: fails the test on any console error, uncaught page error, or request to
   * an origin other than localhost / 127.0.0.0/8 / [::1]. Such requests are also aborted.
   * Problems found so far are in `pageProblems` (tests may assert on it earlier if they like).
   */
  pageProblems: string[];
}

const LOCAL_HOSTS = new Set(['localhost', '[::1]']);
// Schemes that never touch the network.
const LOCAL_SCHEMES = new Set(['data:', 'blob:', 'about:', 'javascript:']);

export function isLocalUrl(raw: string): boolean {
  let url: URL;
  try {
    url = new URL(raw);
  } catch {
    return false;
  }
  if (LOCAL_SCHEMES.has(url.protocol)) return true;
  const host = url.hostname.toLowerCase();
  return LOCAL_HOSTS.has(host) || host.endsWith('.localhost') || /^127(\.\d{1,3}){3}$/.test(host);
}

function describeConsole(msg: ConsoleMessage): string {
  const { url, lineNumber } = msg.location();
  const where = url ? ` (${url}:${lineNumber})` : '';
  return `console.${msg.type()}: ${msg.text()}${where}`;
}

export const test = base.extend<AppFixtures>({
  allowedConsoleErrors: [[], { option: true }],
  pageProblems: [
    async ({ context, allowedConsoleErrors }, use) => {
      const problems: string[] = [];
      await context.route(
        (url) => !isLocalUrl(url.href),
        (route) => route.abort('blockedbyclient'),
      );
      context.on('request', (request) => {
        if (!isLocalUrl(request.url())) {
          problems.push(`request to non-localhost origin: ${request.method()} ${request.url()}`);
        }
      });
      context.on('console', (msg) => {
        if (msg.type() !== 'error') return;
        const text = msg.text();
        if (allowedConsoleErrors.some((re) => re.test(text))) return;
        problems.push(describeConsole(msg));
      });
      context.on('weberror', (webError) => {
        const error = webError.error();
        problems.push(`pageerror: ${error.stack ?? error.message}`);
      });

      await use(problems);

      if (problems.length > 0) {
        throw new Error(
          `Page reported ${problems.length} problem(s):\n${problems.map((p) => `  - ${p}`).join('\n')}`,
        );
      }
    },
    { auto: true },
  ],
});

export interface GotoAppOptions {
  /** How long to wait for `<html data-ready="true">` (first WebGL frame drawn). */
  timeout?: number;
}

/**
 * Opens the app relative to `baseURL` (the served sub-path) and waits until it has drawn its first
 * WebGL frame (`<html data-ready="true">`).
 * `query` may be '', '?ch=left', 'ch=left' or a relative URL such as './?ch=left'.
 */
export async function gotoApp(page: Page, query = '', options: GotoAppOptions = {}): Promise<void> {
  let target: string;
  if (query === '' || query === '.' || query === './') target = './';
  else if (query.startsWith('?') || query.startsWith('#')) target = `./${query}`;
  else if (query.startsWith('./')) target = query;
  else if (/^[\w.~%-]+=/.test(query)) target = `./?${query}`;
  else throw new Error(`gotoApp: expected a query like '?ch=left' or './?ch=left', got ${query}`);

  const response = await page.goto(target);
  expect(response?.ok(), `GET ${page.url()} -> ${response?.status()}`).toBeTruthy();
  const timeout = options.timeout ?? 30_000;
  try {
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, {
      timeout,
    });
  } catch (error) {
    throw new Error(
      `gotoApp: ${page.url()} did not set <html data-ready="true"> within ${timeout} ms ` +
        `(no first WebGL frame?): ${error instanceof Error ? error.message : error}`,
    );
  }
}

/**
 * Waits until the canvas has drawn the last change: it renders on demand, in the animation frame
 * after a change, so two frames later that drawing is on screen.
 */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

/** The header's list of chapters (not the pager at the end of a chapter's text). */
export function chapterNav(page: Page): Locator {
  return page.getByRole('navigation', { name: 'Chapters', exact: true });
}

/**
 * The chapter's figure: its 3D view, or its own 2D figure, or what stands in for them without
 * WebGL. Its name is the chapter's title (followed by the article's section).
 */
export function chapterFigure(page: Page, title: string): Locator {
  const startsWithTitle = new RegExp(`^${title.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}`);
  return page.getByRole('main').getByRole('region', { name: startsWithTitle });
}

/** The current chapter's title, the heading of its panel. */
export function chapterTitle(page: Page): Locator {
  return page.getByRole('main').getByRole('heading', { level: 2 });
}

/**
 * Waits until every formula in `scope` is typeset: KaTeX loads lazily, and until then each
 * formula shows itself as plain text (`formula-text`). At least one formula must be there.
 */
export async function expectFormulasTypeset(scope: Locator): Promise<void> {
  await expect(scope.getByRole('math').first()).toBeAttached();
  await expect(scope.getByTestId('formula-text')).toHaveCount(0);
}
