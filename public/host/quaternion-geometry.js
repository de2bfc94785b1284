// Drives an embedded Quaternion Geometry figure from the page around it (see README, "Host API").
//
//   import { connect } from './quaternion-geometry.js';
//   const figure = connect(document.querySelector('iframe'));
//   figure.on('ready', ({ query }) => console.log('drawn at', query));
//   await figure.setState('ch=left&phi=30');   // rejects with the figure's reason if refused
//   await figure.play();  await figure.pause();  await figure.goto(2);
//
// Plain ES module, no dependencies; types in quaternion-geometry.d.ts.

const SOURCE = 'quaternion-geometry';

/**
 * @param {HTMLIFrameElement} iframe the figure's iframe
 * @param {{ timeoutMs?: number }} [options] how long a command waits for its reply (default 5000)
 */
export function connect(iframe, options = {}) {
  const timeoutMs = options.timeoutMs ?? 5000;
  const pending = new Map();
  const listeners = new Map();
  let nextId = 1;

  const onMessage = (event) => {
    if (event.source !== iframe.contentWindow) return;
    const data = event.data;
    if (typeof data !== 'object' || data === null || data.source !== SOURCE) return;
    if (data.type === 'reply') {
      const waiting = pending.get(data.id);
      if (!waiting) return;
      pending.delete(data.id);
      clearTimeout(waiting.timer);
      if (data.ok) waiting.resolve();
      else waiting.reject(new Error(data.error));
    } else if (data.type === 'event' || data.type === 'key') {
      const name = data.type === 'key' ? 'key' : data.event;
      for (const listener of listeners.get(name) ?? []) listener(data);
    }
  };
  window.addEventListener('message', onMessage);

  const send = (method, fields = {}) =>
    new Promise((resolve, reject) => {
      const target = iframe.contentWindow;
      if (!target) {
        reject(new Error('the figure is not loaded'));
        return;
      }
      const id = nextId++;
      const timer = setTimeout(() => {
        pending.delete(id);
        reject(new Error(`${method}: no reply from the figure`));
      }, timeoutMs);
      pending.set(id, { resolve, reject, timer });
      target.postMessage({ target: SOURCE, id, method, ...fields }, '*');
    });

  return {
    setState: (query) => send('setState', { query }),
    play: (angle) => send('play', angle === undefined ? {} : { angle }),
    pause: (angle) => send('pause', angle === undefined ? {} : { angle }),
    next: () => send('next'),
    prev: () => send('prev'),
    goto: (step) => send('goto', { step }),
    on(event, listener) {
      if (!listeners.has(event)) listeners.set(event, new Set());
      listeners.get(event).add(listener);
      return () => listeners.get(event)?.delete(listener);
    },
    close() {
      window.removeEventListener('message', onMessage);
      for (const waiting of pending.values()) {
        clearTimeout(waiting.timer);
        waiting.reject(new Error('closed'));
      }
      pending.clear();
      listeners.clear();
    },
  };
}
