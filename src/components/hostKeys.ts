/**
 * Which keys an embedded figure keeps, and which go to the page around it (a slide deck).
 *
 * A lecturer's clicker sends PageDown/PageUp (most of them), the arrows, Space, "." and "b". Once
 * a click or a drag has put the focus inside the figure's iframe, those keys reach the figure,
 * not the deck. So in an embed the figure keeps a clicker key only when it needs it right now: a
 * focused slider takes its arrows, a focused button its Space, a lecture its steps until its last
 * (or first) one. Every other clicker key is handed to the host: it is sent to `window.parent`
 * in reveal.js's postMessage form, `'{"method":"next","args":[]}'`, and as a structured event,
 * `{ source: 'quaternion-geometry', type: 'key', key, method }`, for any other host.
 */

/** What a clicker key asks of the slides, named as reveal.js's API names it. */
export type HostMethod = 'next' | 'prev' | 'left' | 'right' | 'up' | 'down' | 'togglePause';

/** The method a clicker key stands for, or null for a key that is not a clicker's. */
export function clickerMethod(key: string, shiftKey: boolean): HostMethod | null {
  switch (key) {
    case 'PageDown':
      return 'next';
    case 'PageUp':
      return 'prev';
    case ' ':
      return shiftKey ? 'prev' : 'next';
    case 'ArrowRight':
      return 'right';
    case 'ArrowLeft':
      return 'left';
    case 'ArrowDown':
      return 'down';
    case 'ArrowUp':
      return 'up';
    case '.':
    case 'b':
    case 'B':
      return 'togglePause';
    default:
      return null;
  }
}

export interface KeyContext {
  /** The page is an embed (`embed=1`); outside an embed the page keeps every key. */
  readonly embed: boolean;
  /** `keys=host`: every clicker key goes to the host, always. */
  readonly hostKeys: boolean;
  /** The parameters are locked (`lock=1`). */
  readonly locked: boolean;
  /** Only the figure is shown (`controls=0`). */
  readonly figureOnly: boolean;
  /** The lecture sequence, if the link carries one: its length and the step shown (−1: none). */
  readonly lecture: { readonly length: number; readonly index: number } | null;
  /** The focused control takes this key (a slider its arrows, a button its Space, a text field). */
  readonly targetUses: boolean;
}

export type KeyRoute =
  | { readonly to: 'host'; readonly method: HostMethod }
  | { readonly to: 'lecture'; readonly step: 1 | -1 }
  | { readonly to: 'page' };

const FORWARD: ReadonlySet<HostMethod> = new Set(['next', 'right', 'down']);
const BACK: ReadonlySet<HostMethod> = new Set(['prev', 'left', 'up']);

/** Where a key goes: to the host (with the method to ask for), a lecture step, or the page. */
export function routeKey(key: string, shiftKey: boolean, c: KeyContext): KeyRoute {
  const method = clickerMethod(key, shiftKey);
  if (!method || !c.embed) return { to: 'page' };
  if (c.hostKeys) return { to: 'host', method };
  const interactive = !c.locked && !c.figureOnly;
  const arrow = key.startsWith('Arrow');
  const space = key === ' ';
  if (interactive && c.targetUses && (arrow || space)) return { to: 'page' };
  if (c.lecture && c.lecture.length > 0) {
    const { length, index } = c.lecture;
    if (FORWARD.has(method) && index < length - 1) return { to: 'lecture', step: 1 };
    if (BACK.has(method) && index > 0) return { to: 'lecture', step: -1 };
  }
  return { to: 'host', method };
}

/** Hands a key to the page around the figure; nothing happens when there is none. */
export function sendToHost(method: HostMethod, key: string): void {
  if (window.parent === window) return;
  try {
    window.parent.postMessage(JSON.stringify({ method, args: [] }), '*');
    window.parent.postMessage({ source: 'quaternion-geometry', type: 'key', key, method }, '*');
  } catch {
    // A parent that cannot be reached (a detached frame) simply gets no key.
  }
}
