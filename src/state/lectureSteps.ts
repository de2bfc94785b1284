/**
 * A lecture's steps (`seq=` in the link): each step is a state's link, optionally with the
 * lecturer's title and note for it (`title=`, `note=`), which belong to the step and are shown
 * while it is, in presenter mode and in a lecture embed. They are plain text, never HTML.
 */

/** The longest title and note kept, in characters: a title is a line, a note a few sentences. */
export const MAX_STEP_TITLE = 80;
export const MAX_STEP_NOTE = 400;

export interface LectureStep {
  /** The state's own link (a query string without "?"), with no title or note. */
  readonly state: string;
  readonly title: string;
  readonly note: string;
}

const ANNOTATIONS = ['title', 'note'] as const;

/**
 * Control characters other than a line break are dropped, and the text is cut at `max`. With
 * `tidy` (what is read and shown) runs of blanks in a title are one, and both ends are trimmed;
 * while a title is typed its last blank must stay, or no second word could be begun.
 */
function clean(text: string, max: number, oneLine: boolean, tidy = true): string {
  // \p{Cc}: the control characters; a note keeps its line breaks.
  let kept = oneLine ? text.replace(/\p{Cc}/gu, ' ') : text.replace(/[^\P{Cc}\n]/gu, '');
  if (tidy) kept = oneLine ? kept.replace(/\s+/g, ' ').trim() : kept.trim();
  return [...kept].slice(0, max).join('');
}

/** Splits a step's link into the state and its title and note. */
export function readStep(link: string): LectureStep {
  const params = new URLSearchParams(link);
  const title = clean(params.get('title') ?? '', MAX_STEP_TITLE, true);
  const note = clean(params.get('note') ?? '', MAX_STEP_NOTE, false);
  for (const name of ANNOTATIONS) params.delete(name);
  return { state: params.toString().replace(/%2C/g, ','), title, note };
}

/** Whether a step's raw title and note are within their lengths (a link is read strictly). */
export function stepFits(link: string): boolean {
  const params = new URLSearchParams(link);
  return (
    [...(params.get('title') ?? '')].length <= MAX_STEP_TITLE &&
    [...(params.get('note') ?? '')].length <= MAX_STEP_NOTE
  );
}

/**
 * A step's link: the state, then its title and note where they are not empty. `tidy: false`
 * keeps the blanks at the ends, for a title or note being typed.
 */
export function writeStep(step: LectureStep, tidy = true): string {
  const params = new URLSearchParams(step.state);
  for (const name of ANNOTATIONS) params.delete(name);
  const title = clean(step.title, MAX_STEP_TITLE, true, tidy);
  const note = clean(step.note, MAX_STEP_NOTE, false, tidy);
  if (title) params.set('title', title);
  if (note) params.set('note', note);
  return params.toString().replace(/%2C/g, ',');
}

/** Moves the item at `from` to `to` (both clamped into the list); a new array. */
export function moveItem<T>(items: readonly T[], from: number, to: number): T[] {
  const out = [...items];
  if (from < 0 || from >= out.length) return out;
  const [item] = out.splice(from, 1) as [T];
  out.splice(Math.max(0, Math.min(to, out.length)), 0, item);
  return out;
}
