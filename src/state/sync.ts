/**
 * Keeps the store and the address bar in step: reads the link once at start, then writes the
 * state back with history.replaceState (never pushState, so the history is not flooded),
 * at most four times a second (once a second while an angle plays). The language is also remembered across visits.
 */
import { browserLang, isLang, type Lang } from '../i18n';
import { applyChoices, choicesOf, DEFAULT_TOGGLES, defaultChoices, useStore } from './store';
import { parseUrl, serializeUrl } from './url';

const LANG_KEY = 'quaternion-geometry.lang';
const WRITE_DELAY_MS = 250;
/** While an angle plays the state changes every frame; the link follows once a second. */
const PLAYING_WRITE_DELAY_MS = 1000;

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
    // Nothing to do: the language then simply is not remembered.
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
    timer = undefined;
    const query = serializeUrl(choicesOf(useStore.getState()));
    if (query === written) return;
    written = query;
    const url = `${window.location.pathname}?${query}${window.location.hash}`;
    window.history.replaceState(window.history.state, '', url);
  };
  write();
  const unsubscribe = useStore.subscribe((state, previous) => {
    if (state.lang !== previous.lang) {
      rememberLang(state.lang);
      document.documentElement.lang = state.lang;
    }
    if (timer !== undefined) return;
    const playing = state.playing.phi || state.playing.theta;
    timer = setTimeout(write, playing ? PLAYING_WRITE_DELAY_MS : WRITE_DELAY_MS);
  });
  return () => {
    unsubscribe();
    if (timer !== undefined) clearTimeout(timer);
  };
}
