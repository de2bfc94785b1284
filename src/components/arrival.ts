/**
 * Where the focus goes after a step the reader asked for (a pager button, the welcome's Start,
 * a chapter picked on the welcome page): to the new chapter's title, or to the welcome's
 * heading, once it has been drawn. A keyboard or screen-reader user starts reading there.
 */
import type { ChapterId } from '../state/chapters';
import { setChapter, showWelcome } from '../state/store';

/** What a step was asked for, until it has been drawn. */
let arriving: ChapterId | 'welcome' | null = null;

/** Opens chapter `id`; once drawn, its panel is at its top and its title has the focus. */
export function openChapter(id: ChapterId): void {
  arriving = id;
  setChapter(id);
}

/** Shows the welcome page; once drawn, its heading has the focus. */
export function openWelcome(): void {
  arriving = 'welcome';
  showWelcome();
}

/** True once, when `at` (now drawn) is what a step was asked for. */
export function arrivedAt(at: ChapterId | 'welcome'): boolean {
  if (arriving !== at) return false;
  arriving = null;
  return true;
}
