import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { degToRad } from '../../src/quaternion';
import { chapterIds } from '../../src/state/chapters';
import { advancePlayhead } from '../../src/state/playhead';
import { usePageStatus } from '../../src/state/status';
import {
  applyChoices,
  defaultChoices,
  setChapter,
  setLang,
  setPhi,
  setPlaying,
  useStore,
} from '../../src/state/store';
import { flushLink, linkOver, startUrlSync } from '../../src/state/sync';
import { chooseTheme, shownTheme } from '../../src/state/theme';

const LANG_KEY = 'quaternion-geometry.lang';
const THEME_KEY = 'quaternion-geometry.theme';

interface BrowserOptions {
  /** The page's query string, with its "?". */
  readonly search?: string;
  readonly languages?: readonly string[];
  /** Storage that throws on every use, as in a sandboxed iframe or some private modes. */
  readonly storageBlocked?: boolean;
  /** What was stored by an earlier visit. */
  readonly stored?: Readonly<Record<string, string>>;
  readonly reducedMotion?: boolean;
  /** The link written into a one-file copy (its `<meta name="qg-link">`). */
  readonly written?: string;
}

/**
 * The few browser globals sync.ts touches, as plain objects: a location that replaceState
 * updates (as a browser's does), a localStorage, navigator.languages, matchMedia and <html>.
 * `window` and `document` are event targets, so the page's events (pagehide, popstate, …) can
 * be dispatched on them.
 */
function stubBrowser(options: BrowserOptions = {}) {
  const location = { pathname: '/sub/path/', search: options.search ?? '', hash: '#top' };
  const stored = new Map(Object.entries(options.stored ?? {}));
  const blocked = () => {
    throw new DOMException('The operation is insecure.', 'SecurityError');
  };
  const localStorage = options.storageBlocked
    ? { getItem: blocked, setItem: blocked }
    : {
        getItem: (key: string) => stored.get(key) ?? null,
        setItem: (key: string, value: string) => void stored.set(key, value),
      };
  // Both show the new address, as a browser's do.
  const showAddress = (_state: unknown, _title: string, url: string) => {
    const next = new URL(url, 'https://example.test');
    Object.assign(location, { pathname: next.pathname, search: next.search, hash: next.hash });
  };
  const history = {
    state: { fromPage: true },
    pushState: vi.fn(showAddress),
    replaceState: vi.fn(showAddress),
  };
  const html = { lang: '' };
  const win = Object.assign(new EventTarget(), { location, history, localStorage });
  const doc = Object.assign(new EventTarget(), {
    documentElement: html,
    visibilityState: 'visible' as DocumentVisibilityState,
    querySelector: (selector: string) =>
      options.written !== undefined && selector === 'meta[name="qg-link"]'
        ? { content: options.written }
        : null,
  });
  vi.stubGlobal('window', win);
  vi.stubGlobal('document', doc);
  vi.stubGlobal('navigator', { languages: options.languages ?? ['en-US'] });
  vi.stubGlobal('matchMedia', (query: string) => ({
    matches: !!options.reducedMotion && query.includes('prefers-reduced-motion: reduce'),
  }));
  /** What the browser does on Back or Forward: the entry's address is shown, then popstate. */
  const traverseTo = (search: string) => {
    location.search = search;
    win.dispatchEvent(new Event('popstate'));
  };
  const hide = () => {
    doc.visibilityState = 'hidden';
    doc.dispatchEvent(new Event('visibilitychange'));
  };
  return { location, history, stored, html, win, traverseTo, hide };
}

/** The query the address bar holds now, as parameters. */
const paramsOf = (location: { search: string }) => new URLSearchParams(location.search);

let stop: (() => void) | undefined;

beforeEach(() => {
  applyChoices(defaultChoices('en'));
  vi.useFakeTimers();
});

afterEach(() => {
  stop?.();
  stop = undefined;
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('startUrlSync', () => {
  it('applies the link it starts with to the store, and names what it could not use', () => {
    const { html } = stubBrowser({ search: '?v=1&ch=right&lang=ru&phi=30&theta=-45&n=0,0,2' });
    stop = startUrlSync();
    const s = useStore.getState();
    expect(s.chapter).toBe('right');
    expect(s.lang).toBe('ru');
    expect(html.lang).toBe('ru');
    expect(s.phi).toBeCloseTo(degToRad(30), 12);
    expect(s.theta).toBeCloseTo(degToRad(-45), 12);
    expect(s.n).toBeVec3CloseTo({ x: 0, y: 0, z: 1 });
    expect(s.urlIssues).toEqual([]);

    stop();
    stubBrowser({ search: '?v=1&phi=abc&ch=nope' });
    stop = startUrlSync();
    const issues = useStore.getState().urlIssues.map((issue) => issue.param);
    expect(issues.sort()).toEqual(['ch', 'phi']);
    expect(useStore.getState().chapter).toBe(defaultChoices('en').chapter);
  });

  it('opens a bare link on the welcome before the first chapter, and a link with ch= on it', () => {
    const bare = stubBrowser({ search: '' });
    stop = startUrlSync();
    expect(useStore.getState().welcome).toBe(true);
    expect(useStore.getState().chapter).toBe(chapterIds()[0]);
    expect(chapterIds()[0]).toBe('complex');
    // The link the page writes for the welcome names no chapter, so a reload shows it again.
    expect(paramsOf(bare.location).has('ch')).toBe(false);
    expect(paramsOf(bare.location).get('v')).toBe('1');
    stop();

    stubBrowser({ search: '?v=1&lang=en' });
    stop = startUrlSync();
    expect(useStore.getState().welcome).toBe(true);
    stop();

    stubBrowser({ search: '?v=1&ch=left' });
    stop = startUrlSync();
    expect(useStore.getState().welcome).toBe(false);
    expect(useStore.getState().chapter).toBe('left');
  });

  it('opens an embed without ch= on the first chapter, never on the welcome', () => {
    const { location } = stubBrowser({ search: '?v=1&embed=1' });
    stop = startUrlSync();
    expect(useStore.getState().welcome).toBe(false);
    expect(useStore.getState().chapter).toBe('complex');
    expect(paramsOf(location).get('ch')).toBe('complex');
  });

  it('adds one history entry on leaving the welcome, so that Back returns to it', () => {
    const { location, history, traverseTo } = stubBrowser({ search: '?v=1&lang=en' });
    stop = startUrlSync();
    const welcomeLink = location.search;
    setChapter('complex');
    vi.advanceTimersByTime(10_000);
    expect(history.pushState).toHaveBeenCalledTimes(1);
    expect(paramsOf(location).get('ch')).toBe('complex');
    setChapter('algebra');
    vi.advanceTimersByTime(10_000);
    expect(history.pushState).toHaveBeenCalledTimes(1);

    traverseTo(welcomeLink);
    expect(useStore.getState().welcome).toBe(true);
    // Forward again shows the chapter, and writes no new entry.
    traverseTo('?v=1&ch=complex&lang=en');
    vi.advanceTimersByTime(10_000);
    expect(useStore.getState().welcome).toBe(false);
    expect(history.pushState).toHaveBeenCalledTimes(1);
  });

  it('writes a change back with replaceState once its timers have run, never with pushState', () => {
    const { location, history } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    setPhi(degToRad(50));
    setChapter('rotation');
    vi.advanceTimersByTime(10_000);
    expect(history.replaceState).toHaveBeenCalled();
    expect(history.pushState).not.toHaveBeenCalled();
    // The page's own history entry state is kept, and so are its path and fragment.
    expect(history.replaceState.mock.calls.every(([state]) => state === history.state)).toBe(true);
    expect(location.pathname).toBe('/sub/path/');
    expect(location.hash).toBe('#top');
    expect(paramsOf(location).get('phi')).toBe('50');
    expect(paramsOf(location).get('ch')).toBe('rotation');
  });

  it('writes a link that, read at the next start, gives back the same choices', () => {
    const first = stubBrowser({ search: '?v=1&ch=planes&phi=-120&theta=33&m=1,2,3&hide=axes' });
    stop = startUrlSync();
    setPhi(degToRad(75));
    vi.advanceTimersByTime(10_000);
    const written = first.location.search;
    const before = useStore.getState();
    stop();

    applyChoices(defaultChoices('en'));
    stubBrowser({ search: written });
    stop = startUrlSync();
    const after = useStore.getState();
    expect(after.chapter).toBe('planes');
    expect(after.phi).toBeCloseTo(before.phi, 6);
    expect(after.theta).toBeCloseTo(before.theta, 6);
    expect(after.m).toBeVec3CloseTo(before.m, 1e-6);
    expect(after.show).toEqual(before.show);
    expect(after.show.axes).toBe(false);
  });

  it('stops writing once stopped', () => {
    const { location } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    vi.advanceTimersByTime(10_000);
    stop();
    setPhi(degToRad(-90));
    vi.advanceTimersByTime(10_000);
    expect(paramsOf(location).get('phi')).toBe('20');
  });

  it('does not start playing from a link when the reader asked for less motion', () => {
    stubBrowser({ search: '?v=1&ch=left&play=1', reducedMotion: true });
    stop = startUrlSync();
    expect(useStore.getState().playing).toEqual({ phi: false, theta: false });
    stop();
    stubBrowser({ search: '?v=1&ch=left&play=1' });
    stop = startUrlSync();
    expect(useStore.getState().playing.phi).toBe(true);
  });
});

describe('the link is written at once', () => {
  it('for a single change, so a reload at once reopens what was shown', () => {
    const { location } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    setPhi(degToRad(-33));
    expect(paramsOf(location).get('phi')).toBe('-33');
  });

  it('then, while changes follow each other, at most every 250 ms, ending on the last', () => {
    const { location, history } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    const atStart = history.replaceState.mock.calls.length;
    for (let deg = 30; deg <= 40; deg++) setPhi(degToRad(deg));
    expect(paramsOf(location).get('phi')).toBe('30');
    vi.advanceTimersByTime(249);
    expect(paramsOf(location).get('phi')).toBe('30');
    vi.advanceTimersByTime(1);
    expect(paramsOf(location).get('phi')).toBe('40');
    vi.advanceTimersByTime(10_000);
    expect(history.replaceState.mock.calls.length - atStart).toBe(2);
  });

  it('when the page is left, with a change that waited', () => {
    const { location, win } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    setPhi(degToRad(10)); // written at once: the next change waits
    setPhi(degToRad(-33));
    win.dispatchEvent(new Event('pagehide'));
    expect(paramsOf(location).get('phi')).toBe('-33');
  });

  it('when the page is hidden (a tab switch, a phone locked)', () => {
    const { location, hide } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    setPhi(degToRad(10));
    setPhi(degToRad(45));
    hide();
    expect(paramsOf(location).get('phi')).toBe('45');
  });

  it('when the fragment changes, so the new history entry holds the state', () => {
    const { location, history, win } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    setPhi(degToRad(10));
    setPhi(degToRad(60));
    location.hash = '#note';
    win.dispatchEvent(new Event('hashchange'));
    expect(paramsOf(location).get('phi')).toBe('60');
    expect(location.hash).toBe('#note');
    expect(history.pushState).not.toHaveBeenCalled();
  });

  it('when asked (Copy link, Embed), with a playing angle where it has got to', () => {
    const { location } = stubBrowser({ search: '?v=1&ch=left&phi=0&speed=90' });
    stop = startUrlSync();
    setPlaying('phi', true);
    // Ten frames of 0.05 s at 90°/s: φ has got to 45°.
    for (let i = 0; i < 10; i++) advancePlayhead(0.05);
    flushLink();
    expect(paramsOf(location).get('phi')).toBe('45');
    expect(paramsOf(location).get('play')).toBe('phi');
  });

  it('on none of these events once stopped', () => {
    const { location, win } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    stop();
    setPhi(degToRad(-90));
    win.dispatchEvent(new Event('pagehide'));
    win.dispatchEvent(new Event('hashchange'));
    expect(paramsOf(location).get('phi')).toBe('20');
  });
});

describe('Back and Forward', () => {
  it('restore the state their entry’s link holds, without a new history entry', () => {
    const { location, history, traverseTo } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    setPhi(degToRad(80));
    traverseTo('?v=1&ch=rotation&lang=en&phi=60&n=0,0,1&hide=axes');
    const s = useStore.getState();
    expect(s.phi).toBeCloseTo(degToRad(60), 12);
    expect(s.chapter).toBe('rotation');
    expect(s.show.axes).toBe(false);
    expect(s.n).toBeVec3CloseTo({ x: 0, y: 0, z: 1 });
    // Nothing the entry does not name is kept from before: θ is back to its default.
    expect(s.theta).toBeCloseTo(defaultChoices('en').theta, 12);
    vi.advanceTimersByTime(10_000);
    expect(history.pushState).not.toHaveBeenCalled();
    expect(paramsOf(location).get('phi')).toBe('60');
  });

  it('read the entry as a link is read on load, naming what cannot be used', () => {
    const { traverseTo } = stubBrowser({ search: '?v=1&ch=left&phi=20' });
    stop = startUrlSync();
    traverseTo('?v=1&ch=left&phi=abc&theta=10');
    const s = useStore.getState();
    expect(s.urlIssues.map((issue) => issue.param)).toEqual(['phi']);
    expect(s.phi).toBeCloseTo(defaultChoices('en').phi, 12);
    expect(s.theta).toBeCloseTo(degToRad(10), 12);
  });
});

describe('the remembered language', () => {
  it('is the browser’s at first, then the reader’s choice on the next visit', () => {
    const visit = stubBrowser({ search: '?v=1&ch=left', languages: ['ru-RU', 'en'] });
    stop = startUrlSync();
    expect(useStore.getState().lang).toBe('ru');
    setLang('en');
    expect(visit.stored.get(LANG_KEY)).toBe('en');
    expect(visit.html.lang).toBe('en');
    stop();

    const stored = Object.fromEntries(visit.stored);
    stubBrowser({ search: '?v=1&ch=left', languages: ['ru-RU'], stored });
    stop = startUrlSync();
    expect(useStore.getState().lang).toBe('en');
  });

  it('gives way to a link that names a language, without being overwritten by it', () => {
    const visit = stubBrowser({ search: '?v=1&lang=ru', stored: { [LANG_KEY]: 'en' } });
    stop = startUrlSync();
    expect(useStore.getState().lang).toBe('ru');
    vi.advanceTimersByTime(10_000);
    expect(visit.stored.get(LANG_KEY)).toBe('en');
  });

  it('falls back to the browser’s language, and switching still works, when storage is blocked', () => {
    const { html } = stubBrowser({ languages: ['ru'], storageBlocked: true });
    expect(() => {
      stop = startUrlSync();
    }).not.toThrow();
    expect(useStore.getState().lang).toBe('ru');
    expect(() => setLang('en')).not.toThrow();
    expect(useStore.getState().lang).toBe('en');
    expect(html.lang).toBe('en');
  });
});

describe('the remembered theme', () => {
  it('is auto at first, then the one the reader chose on the next visit', () => {
    const visit = stubBrowser({ search: '?v=1&ch=left' });
    stop = startUrlSync();
    expect(useStore.getState().theme).toBe('auto');
    chooseTheme('light');
    expect(visit.stored.get(THEME_KEY)).toBe('light');
    stop();

    stubBrowser({ search: '?v=1&ch=left', stored: Object.fromEntries(visit.stored) });
    stop = startUrlSync();
    expect(useStore.getState().theme).toBe('light');
  });

  it('gives way to a link that names a theme, which is not remembered', () => {
    const visit = stubBrowser({ search: '?v=1&theme=dark', stored: { [THEME_KEY]: 'light' } });
    stop = startUrlSync();
    expect(useStore.getState().theme).toBe('dark');
    vi.advanceTimersByTime(10_000);
    expect(visit.stored.get(THEME_KEY)).toBe('light');
  });

  it('ignores a remembered value that is no theme', () => {
    stubBrowser({ search: '?v=1', stored: { [THEME_KEY]: 'sepia' } });
    stop = startUrlSync();
    expect(useStore.getState().theme).toBe('auto');
  });

  it('is auto, and choosing one still works and is said once not to be kept, when storage is blocked', () => {
    usePageStatus.setState({ storageBlocked: 'no' });
    stubBrowser({ search: '?v=1', storageBlocked: true });
    expect(() => {
      stop = startUrlSync();
    }).not.toThrow();
    expect(useStore.getState().theme).toBe('auto');
    expect(() => chooseTheme('dark')).not.toThrow();
    expect(useStore.getState().theme).toBe('dark');
    expect(usePageStatus.getState().storageBlocked).toBe('say');
  });
});

describe('the theme shown', () => {
  it('follows the system for auto, is the one chosen otherwise, and is light while presenting', () => {
    expect(shownTheme('auto', true, false)).toBe('light');
    expect(shownTheme('auto', false, false)).toBe('dark');
    expect(shownTheme('dark', true, false)).toBe('dark');
    expect(shownTheme('light', false, false)).toBe('light');
    expect(shownTheme('dark', false, true)).toBe('light');
  });
});

describe('a one-file copy’s written link', () => {
  it('is the link a copy opens on when its address has no query', () => {
    const { location } = stubBrowser({ search: '', written: 'v=1&ch=right&lang=ru&phi=30' });
    stop = startUrlSync();
    expect(useStore.getState().chapter).toBe('right');
    expect(useStore.getState().phi).toBeCloseTo(degToRad(30), 12);
    // And it is written to the address, as any link is.
    expect(paramsOf(location).get('phi')).toBe('30');
  });

  it('lies under the address’s own query, parameter by parameter', () => {
    stubBrowser({ search: '?phi=-60&embed=1', written: 'v=1&ch=right&lang=ru&phi=30' });
    stop = startUrlSync();
    const s = useStore.getState();
    expect(s.chapter).toBe('right');
    expect(s.phi).toBeCloseTo(degToRad(-60), 12);
    expect(s.embed).toBe(true);
    expect(s.urlIssues).toEqual([]);
  });
});

describe('linkOver', () => {
  it('keeps the address’s query as it is when nothing is written', () => {
    expect(linkOver('', '?v=1&phi=abc&phi=2')).toBe('?v=1&phi=abc&phi=2');
  });

  it('replaces each written parameter the address names, and keeps the others', () => {
    expect(linkOver('v=1&ch=left&phi=40', '?phi=10&lock=1')).toBe('v=1&ch=left&phi=10&lock=1');
  });
});
