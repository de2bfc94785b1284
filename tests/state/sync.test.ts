import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { degToRad } from '../../src/quaternion';
import {
  applyChoices,
  defaultChoices,
  setChapter,
  setLang,
  setPhi,
  useStore,
} from '../../src/state/store';
import { startUrlSync } from '../../src/state/sync';

const LANG_KEY = 'quaternion-geometry.lang';

interface BrowserOptions {
  /** The page's query string, with its "?". */
  readonly search?: string;
  readonly languages?: readonly string[];
  /** Storage that throws on every use, as in a sandboxed iframe or some private modes. */
  readonly storageBlocked?: boolean;
  /** What was stored by an earlier visit. */
  readonly stored?: Readonly<Record<string, string>>;
  readonly reducedMotion?: boolean;
}

/**
 * The few browser globals sync.ts touches, as plain objects: a location that replaceState
 * updates (as a browser's does), a localStorage, navigator.languages, matchMedia and <html>.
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
  const history = {
    state: { fromPage: true },
    pushState: vi.fn(),
    replaceState: vi.fn((_state: unknown, _title: string, url: string) => {
      const next = new URL(url, 'https://example.test');
      Object.assign(location, { pathname: next.pathname, search: next.search, hash: next.hash });
    }),
  };
  const html = { lang: '' };
  vi.stubGlobal('window', { location, history, localStorage });
  vi.stubGlobal('document', { documentElement: html });
  vi.stubGlobal('navigator', { languages: options.languages ?? ['en-US'] });
  vi.stubGlobal('matchMedia', (query: string) => ({
    matches: !!options.reducedMotion && query.includes('prefers-reduced-motion: reduce'),
  }));
  return { location, history, stored, html };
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
