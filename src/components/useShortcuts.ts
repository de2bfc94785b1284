import { useEffect } from 'react';
import { degToRad } from '../quaternion';
import { resetView } from '../scene/view';
import { chapterIds } from '../state/chapters';
import { chooseLanguage } from '../state/language';
import { nextStep, previousStep, setPresenting, usePresenter } from '../state/presenter';
import {
  clearTraces,
  resetChoices,
  setChapter,
  setPlaying,
  stepAngle,
  useStore,
} from '../state/store';
import { routeKey, sendToHost } from './hostKeys';

/** Is the key meant for the focused element (typing, a slider, a button, a list)? */
function ownedByTarget(event: KeyboardEvent): boolean {
  const el = event.target as HTMLElement | null;
  if (!el || el === document.body) return false;
  const tag = el.tagName;
  if (tag === 'TEXTAREA' || tag === 'SELECT' || el.isContentEditable) return true;
  if (tag === 'INPUT') {
    const type = (el as HTMLInputElement).type;
    // A checkbox only takes Space; everything else typed or slid belongs to the field.
    return type !== 'checkbox' || event.key === ' ';
  }
  if (el.getAttribute('role') === 'slider')
    return event.key.startsWith('Arrow') || event.key.startsWith('Page');
  if (tag === 'BUTTON' || tag === 'SUMMARY' || tag === 'A')
    return event.key === ' ' || event.key === 'Enter';
  return false;
}

/**
 * The page's keyboard shortcuts (listed in `shortcuts.ts` and in the overlay opened with `?`).
 * Keys meant for the focused control are left to it; modifiers are left to the browser. In an
 * embed, a clicker key the figure does not need goes to the host page (./hostKeys.ts).
 */
export function useShortcuts(openHelp: () => void, mainAngle: 'phi' | 'theta'): void {
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (event.ctrlKey || event.metaKey || event.altKey || event.defaultPrevented) return;
      // An open dialog (the shortcut list, Embed) owns the keyboard; Escape closes it natively.
      if (document.querySelector('dialog[open]')) return;
      const s = useStore.getState();
      const route = routeKey(event.key, event.shiftKey, {
        embed: s.embed,
        hostKeys: s.hostKeys,
        locked: s.locked,
        figureOnly: !s.embedControls,
        lecture:
          s.sequence.length > 0
            ? { length: s.sequence.length, index: usePresenter.getState().index }
            : null,
        targetUses: ownedByTarget(event),
      });
      if (route.to !== 'page') {
        event.preventDefault();
        if (route.to === 'host') sendToHost(route.method, event.key);
        else if (route.step > 0) nextStep();
        else previousStep();
        return;
      }
      if (ownedByTarget(event)) return;
      const presenting = usePresenter.getState().active;
      const locked = s.locked;
      const handled = (() => {
        switch (event.key) {
          case ' ':
            if (locked) return false;
            setPlaying(mainAngle, !s.playing[mainAngle]);
            return true;
          case 'ArrowRight':
          case 'ArrowLeft': {
            const forward = event.key === 'ArrowRight';
            if (presenting && s.sequence.length > 0) {
              if (forward) nextStep();
              else previousStep();
              return true;
            }
            if (locked) return false;
            stepAngle(mainAngle, degToRad(forward ? 1 : -1));
            return true;
          }
          case 'PageDown':
            nextStep();
            return s.sequence.length > 0;
          case 'PageUp':
            previousStep();
            return s.sequence.length > 0;
          case ']':
          case '[': {
            if (s.embed) return false;
            const ids = chapterIds();
            // From the welcome page, ] opens the first chapter and [ the last.
            const from = s.welcome ? (event.key === ']' ? -1 : ids.length) : ids.indexOf(s.chapter);
            const i = from + (event.key === ']' ? 1 : -1);
            const next = ids[(i + ids.length) % ids.length];
            if (next) setChapter(next);
            return true;
          }
          case 'r':
          case 'R':
            if (locked) return false;
            resetChoices();
            return true;
          case 'v':
          case 'V':
            resetView();
            return true;
          case 'c':
          case 'C':
            clearTraces();
            return true;
          case 'l':
          case 'L':
            void chooseLanguage(s.lang === 'en' ? 'ru' : 'en').catch(() => {});
            return true;
          case 'p':
          case 'P':
            setPresenting(!presenting);
            return true;
          case '?':
            openHelp();
            return true;
          case 'Escape':
            if (!presenting) return false;
            setPresenting(false);
            return true;
          default:
            return false;
        }
      })();
      if (handled) event.preventDefault();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [openHelp, mainAngle]);
}
