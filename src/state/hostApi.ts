/**
 * The host API: a page that embeds the figure in an iframe drives it with `postMessage` and hears
 * what it does. `public/host/quaternion-geometry.js` wraps it for hosts (with types beside it);
 * README, "Host API", lists every message.
 *
 * In: `{ target: 'quaternion-geometry', id?, method, ...arguments }`, with `method` one of
 *   setState { query }      any link state, such as "ch=left&phi=30"; applied as a link is
 *   play { angle? }         "phi" (the default) or "theta"
 *   pause { angle? }        one angle, or every playing angle without one
 *   next, prev              the lecture's next or previous step
 *   goto { step }           a lecture step, counted from 1
 * Each is answered `{ source: 'quaternion-geometry', type: 'reply', id, ok, error? }`. A message
 * is checked as strictly as a link: an unknown method, an unknown field or a bad value is named
 * in `error` and changes nothing. A locked figure (`lock=1`) refuses `setState`; it still plays,
 * pauses and steps its lecture.
 * Out: `{ source: 'quaternion-geometry', type: 'event', event, ... }`: `ready` (first frame drawn,
 * with `query`), `statechange` (`query`, when the link's state changes), `step` (`step` from 1 and
 * `count`) and `resize` (`height`, the content's height in CSS pixels).
 */
import { translate } from '../i18n';
import { ANGLE_IDS, type AngleId, choicesOf } from './choices';
import { goToStep, nextStep, previousStep, usePresenter } from './presenter';
import { commitPlayhead, DEFAULT_TOGGLES, setPlaying, useStore } from './store';
import { animateTo } from './tween';
import { choicesFromLink, parseUrl, serializeUrl } from './url';

export const SOURCE = 'quaternion-geometry';
/** How long the state must be still before `statechange` tells it: the link's write delay. */
const STATE_EVENT_MS = 250;

type Fields = Readonly<Record<string, unknown>>;
type Outcome = { readonly ok: true } | { readonly ok: false; readonly error: string };

const ok: Outcome = { ok: true };
const refuse = (error: string): Outcome => ({ ok: false, error });

/** The fields each method takes (beyond target, id and method). */
const FIELDS: Readonly<Record<string, readonly string[]>> = {
  setState: ['query'],
  play: ['angle'],
  pause: ['angle'],
  next: [],
  prev: [],
  goto: ['step'],
};

/** How the figure is embedded: set by the iframe's link, never by a state. */
const EMBEDDING: ReadonlySet<string> = new Set(['embed', 'controls', 'lock', 'keys', 'bg']);

const isAngle = (value: unknown): value is AngleId =>
  typeof value === 'string' && (ANGLE_IDS as readonly string[]).includes(value);

function applyState(query: unknown): Outcome {
  if (typeof query !== 'string') return refuse('setState: query must be a string such as "phi=30"');
  const s = useStore.getState();
  if (s.locked) return refuse('setState: this figure is locked (lock=1)');
  const text = query.replace(/^\?/, '');
  const embedding = [...new URLSearchParams(text).keys()].filter((name) => EMBEDDING.has(name));
  if (embedding.length > 0)
    return refuse(`setState: ${embedding.join(', ')} belong to the iframe's own link`);
  const parsed = parseUrl(text, DEFAULT_TOGGLES);
  if (parsed.issues.length > 0) {
    const named = parsed.issues
      .map((issue) => `${issue.param}: ${translate('en', issue.reason, issue.vars)}`)
      .join('; ');
    return refuse(`setState: ${named}`);
  }
  const base = choicesOf(s);
  animateTo({
    ...choicesFromLink(parsed.values, parsed.values.lang ?? s.lang),
    palette: parsed.values.palette ?? s.palette,
    theme: parsed.values.theme ?? s.theme,
    transparent: base.transparent,
    scale: parsed.values.scale ?? base.scale,
    embed: base.embed,
    embedControls: base.embedControls,
    locked: base.locked,
    hostKeys: base.hostKeys,
    sequence: parsed.values.sequence ?? base.sequence,
  });
  return ok;
}

function applyPlay(method: 'play' | 'pause', angle: unknown): Outcome {
  if (angle !== undefined && !isAngle(angle))
    return refuse(`${method}: angle must be "phi" or "theta"`);
  if (method === 'play') setPlaying(angle ?? 'phi', true);
  else for (const id of angle ? [angle] : ANGLE_IDS) setPlaying(id, false);
  return ok;
}

function applyStep(method: 'next' | 'prev' | 'goto', step: unknown): Outcome {
  const count = useStore.getState().sequence.length;
  if (count === 0) return refuse(`${method}: this figure has no lecture (seq=)`);
  if (method === 'next') nextStep();
  else if (method === 'prev') previousStep();
  else {
    if (typeof step !== 'number' || !Number.isInteger(step) || step < 1 || step > count)
      return refuse(`goto: step must be a whole number from 1 to ${count}`);
    goToStep(step - 1);
  }
  return ok;
}

/** Carries out one message from the host; exported for the unit tests. */
export function handleHostMessage(message: Fields): Outcome {
  const method = message.method;
  if (typeof method !== 'string' || !Object.hasOwn(FIELDS, method))
    return refuse(`unknown method: ${String(method)}`);
  const allowed = new Set(['target', 'id', 'method', ...(FIELDS[method] ?? [])]);
  const unknown = Object.keys(message).filter((key) => !allowed.has(key));
  if (unknown.length > 0) return refuse(`${method}: unknown field ${unknown.join(', ')}`);
  switch (method) {
    case 'setState':
      return applyState(message.query);
    case 'play':
    case 'pause':
      return applyPlay(method, message.angle);
    default:
      return applyStep(method as 'next' | 'prev' | 'goto', message.step);
  }
}

const isForUs = (data: unknown): data is Fields =>
  typeof data === 'object' && data !== null && (data as Fields).target === SOURCE;

/**
 * Listens to the host and tells it what happens, when the page is in a frame. Returns a stop
 * function (nothing to stop outside a frame).
 */
export function startHostApi(win: Window = window): () => void {
  const host = win.parent;
  if (!host || host === win) return () => {};
  const send = (message: Fields) => {
    try {
      host.postMessage({ source: SOURCE, ...message }, '*');
    } catch {
      // A host that is gone hears nothing.
    }
  };
  const queryOf = () => serializeUrl(choicesOf(useStore.getState()));

  const onMessage = (event: MessageEvent) => {
    if (event.source !== host || !isForUs(event.data)) return;
    const id = event.data.id;
    const outcome = handleHostMessage(event.data);
    send({ type: 'reply', ...(id === undefined ? {} : { id }), ...outcome });
  };
  win.addEventListener('message', onMessage);

  // ready: once the first frame is drawn (<html data-ready="true">).
  const root = win.document.documentElement;
  let readySent = false;
  const sendReady = () => {
    if (readySent || root.dataset.ready !== 'true') return;
    readySent = true;
    commitPlayhead();
    send({ type: 'event', event: 'ready', query: queryOf() });
  };
  const readyWatch = new MutationObserver(sendReady);
  readyWatch.observe(root, { attributes: true, attributeFilter: ['data-ready'] });
  sendReady();

  // statechange: when the state that a link holds has changed and has been still for
  // STATE_EVENT_MS (an animation to a lecture step or a new state is told once it has settled,
  // not per frame), and at least once a second while it keeps changing.
  let lastQuery = queryOf();
  let timer: ReturnType<typeof setTimeout> | undefined;
  const tellState = () => {
    timer = undefined;
    const query = queryOf();
    if (query === lastQuery) return;
    lastQuery = query;
    send({ type: 'event', event: 'statechange', query });
  };
  let waitingSince = 0;
  const unsubscribeStore = useStore.subscribe(() => {
    const now = Date.now();
    if (timer === undefined) waitingSince = now;
    clearTimeout(timer);
    // Quiet for STATE_EVENT_MS, or changing for a whole second (a long drag): tell it.
    timer = setTimeout(tellState, now - waitingSince >= 1000 ? 0 : STATE_EVENT_MS);
  });
  const unsubscribeSteps = usePresenter.subscribe((state, previous) => {
    if (state.index === previous.index || state.index < 0) return;
    send({
      type: 'event',
      event: 'step',
      step: state.index + 1,
      count: useStore.getState().sequence.length,
    });
  });

  // resize: the content's height, so that a host can size the iframe to it.
  let lastHeight = -1;
  const sizeWatch =
    typeof ResizeObserver === 'function'
      ? new ResizeObserver(() => {
          const height = Math.ceil(root.scrollHeight);
          if (height === lastHeight) return;
          lastHeight = height;
          send({ type: 'event', event: 'resize', height });
        })
      : null;
  sizeWatch?.observe(root);
  if (win.document.body) sizeWatch?.observe(win.document.body);

  return () => {
    win.removeEventListener('message', onMessage);
    readyWatch.disconnect();
    unsubscribeStore();
    clearTimeout(timer);
    unsubscribeSteps();
    sizeWatch?.disconnect();
  };
}
