/**
 * Keeps the store and the address bar in step: reads the link once at start, then writes the
 * state back with history.replaceState (never pushState, so the history is not flooded),
 * at most four times a second. A playing angle does not write the store (playhead.ts), so the
 * link holds where it was when playback started, and where it got to once playback pauses.
 * The language is also remembered across visits.
 */
import { browserLang, isLang, type Lang } from '../i18n';
import { noteStorageBlocked } from './status';
import {
  applyChoices,
  choicesOf,
  commitPlayhead,
  DEFAULT_TOGGLES,
  defaultChoices,
  useStore,
} from './store';
import { parseUrl, serializeUrl } from './url';

const LANG_KEY = 'quaternion-geometry.lang';
const WRITE_DELAY_MS = 250;

/** Writes the link of the store's state now; set while the link is kept in step. */
let writeNow: (() => void) | null = null;

/**
 * The link of the state as it is this moment, also written to the address bar at once (for
 * Copy link): a playing angle's value is written to the store first.
 */
export function currentLink(): string {
  commitPlayhead();
  writeNow?.();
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

/** Applies the current link to the store and starts writing the state back. Returns a stop function. */
export function startUrlSync(): () => void {
  const parsed = parseUrl(window.location.search, DEFAULT_TOGGLES);
  const lang = parsed.lang ?? rememberedLang() ?? browserLang(navigator.languages);
  const choices = { ...defaultChoices(lang), ...parsed.values, lang };
  // Autoplay from a link waits for a person to press play when they asked for less motion.
  const calm =
    typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  applyChoices(
    calm ? { ...choices, playing: { phi: false, theta: false } } : choices,
    parsed.issues,
  );
  document.documentElement.lang = lang;

  let timer: ReturnType<typeof setTimeout> | undefined;
  let written = '';
  const write = () => {
    clearTimeout(timer);
    timer = undefined;
    const query = serializeUrl(choicesOf(useStore.getState()));
    if (query === written) return;
    written = query;
    const url = `${window.location.pathname}?${query}${window.location.hash}`;
    window.history.replaceState(window.history.state, '', url);
  };
  write();
  writeNow = write;
  const unsubscribe = useStore.subscribe((state, previous) => {
    if (state.lang !== previous.lang) {
      rememberLang(state.lang);
      document.documentElement.lang = state.lang;
    }
    timer ??= setTimeout(write, WRITE_DELAY_MS);
  });
  return () => {
    unsubscribe();
    writeNow = null;
    if (timer !== undefined) clearTimeout(timer);
  };
}
