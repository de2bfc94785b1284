/**
 * Keeps the store and the address bar in step: reads the link at start, and again when Back or
 * Forward shows another history entry; writes the state back with history.replaceState (pushState
 * only on leaving the welcome page, so the history is not flooded): a change at once, then at most four times a second
 * while changes follow each other, and at once when the page is left or hidden, when its
 * fragment changes, and before the link is shared. A playing
 * angle does not write the store (playhead.ts), so the link holds where it was when playback
 * started, and where it got to once playback pauses or the link is written at once.
 * The language is also remembered across visits, and so is the theme (./theme.ts).
 */
import { browserLang, isLang, type Lang } from '../i18n';
import { noteStorageBlocked } from './status';
import { applyChoices, choicesOf, commitPlayhead, DEFAULT_TOGGLES, useStore } from './store';
import { rememberedTheme } from './theme';
import { choicesFromLink, opensWelcome, parseUrl, serializeUrl } from './url';

const LANG_KEY = 'quaternion-geometry.lang';
/** The name of the meta tag that carries a one-file copy's link. */
export const WRITTEN_LINK_META = 'qg-link';
const WRITE_DELAY_MS = 250;

/** Writes the link of the store's state now; set while the link is kept in step. */
let writeNow: (() => void) | null = null;

/**
 * Writes the link of the state as it is this moment to the address bar at once (before it is
 * shared or the page is left): a playing angle's value is written to the store first.
 */
export function flushLink(): void {
  commitPlayhead();
  writeNow?.();
}

/** The link of the state as it is this moment (for Copy link), written to the address bar. */
export function currentLink(): string {
  flushLink();
  return window.location.href;
}

function rememberedLang(): Lang | undefined {
  try {
    const value = window.localStorage.getItem(LANG_KEY);
    return isLang(value) ? value : undefined;
  } catch {
    return undefined; // storage can be blocked (private mode, sandboxed iframes)
  }
}

function rememberLang(lang: Lang): void {
  try {
    window.localStorage.setItem(LANG_KEY, lang);
  } catch {
    noteStorageBlocked(); // the language is used, only not remembered
  }
}

/**
 * The link written into a downloaded one-file copy (`<meta name="qg-link">`), which it opens on
 * (under its address's own query); empty when there is none.
 */
export function writtenInLink(): string {
  const meta = document.querySelector<HTMLMetaElement>(`meta[name="${WRITTEN_LINK_META}"]`);
  return meta?.content ?? '';
}

/**
 * The link a page opens on: `search` (the address's query) over `written` (the link written into
 * a one-file copy): each parameter the address names takes the place of the written one, so
 * `quaternion-left.html?embed=1&lock=1` is the saved state, embedded and locked. Without a
 * written link, `search` as it is.
 */
export function linkOver(written: string, search: string): string {
  if (!written) return search;
  const merged = new URLSearchParams(written.replace(/^\?/, ''));
  const over = new URLSearchParams(search.replace(/^\?/, ''));
  for (const name of new Set(over.keys())) merged.delete(name);
  for (const [name, value] of over) merged.append(name, value);
  return merged.toString();
}

/**
 * Applies the address bar's link (over the link written into the page, if any) to the store,
 * over the defaults: what it names, and what it could not use as notices.
 */
function applyLink(): void {
  const search = linkOver(writtenInLink(), window.location.search);
  const parsed = parseUrl(search, DEFAULT_TOGGLES);
  const lang = parsed.lang ?? rememberedLang() ?? browserLang(navigator.languages);
  const welcome = opensWelcome(parsed.values);
  const theme = parsed.values.theme ?? rememberedTheme() ?? 'auto';
  const choices = { ...choicesFromLink(parsed.values, lang), theme, welcome };
  // Autoplay from a link waits for a person to press play when they asked for less motion.
  const calm =
    typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  applyChoices(
    calm ? { ...choices, playing: { phi: false, theta: false } } : choices,
    parsed.issues,
  );
  document.documentElement.lang = lang;
}

/** Applies the current link to the store and starts writing the state back. Returns a stop function. */
export function startUrlSync(): () => void {
  applyLink();

  // A change is written at once, and opens a window of WRITE_DELAY_MS in which further changes
  // (a slider being dragged) wait: the last of them is written when the window closes.
  let timer: ReturnType<typeof setTimeout> | undefined;
  let waiting = false;
  let written = '';
  // Leaving the welcome page is the one step that gets a history entry of its own, so that Back
  // returns to the welcome; it is written with the next write.
  let leftWelcome = false;
  const write = () => {
    waiting = false;
    const query = serializeUrl(choicesOf(useStore.getState()));
    if (query === written) return;
    written = query;
    const url = `${window.location.pathname}?${query}${window.location.hash}`;
    if (leftWelcome) window.history.pushState(null, '', url);
    else window.history.replaceState(window.history.state, '', url);
    leftWelcome = false;
  };
  const changed = () => {
    if (timer !== undefined) {
      waiting = true;
      return;
    }
    write();
    timer = setTimeout(() => {
      timer = undefined;
      if (waiting) changed();
    }, WRITE_DELAY_MS);
  };
  write();
  writeNow = write;
  let restoring = false;
  const unsubscribe = useStore.subscribe((state, previous) => {
    if (previous.welcome && !state.welcome && !restoring) leftWelcome = true;
    if (state.lang !== previous.lang) {
      rememberLang(state.lang);
      document.documentElement.lang = state.lang;
    }
    changed();
  });
  // Back and Forward: the entry's link is read as on load and written back to the same entry.
  const restore = () => {
    restoring = true;
    leftWelcome = false;
    applyLink();
    restoring = false;
    write();
  };
  const onHidden = () => {
    if (document.visibilityState === 'hidden') flushLink();
  };
  window.addEventListener('popstate', restore);
  window.addEventListener('pagehide', flushLink);
  window.addEventListener('hashchange', flushLink);
  document.addEventListener('visibilitychange', onHidden);
  return () => {
    unsubscribe();
    window.removeEventListener('popstate', restore);
    window.removeEventListener('pagehide', flushLink);
    window.removeEventListener('hashchange', flushLink);
    document.removeEventListener('visibilitychange', onHidden);
    writeNow = null;
    if (timer !== undefined) clearTimeout(timer);
  };
}
