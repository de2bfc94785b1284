/**
 * What the js-fetched step needs to know about the requests of one visit: when each finished,
 * whether the page or its service worker made it, when the network went quiet, which scripts
 * index.html names, and what a chunk holds.
 */
import type { BrowserContext, Request } from '@playwright/test';
import { CannotMeasure } from './browser';

/** One fetched script, sized. */
export interface Chunk {
  /** Its path inside the build, e.g. assets/katex-BFzh8nUN.js. */
  readonly file: string;
  readonly rawBytes: number;
  readonly gzipBytes: number;
  /** The libraries recognised in it (see contents), or ''. */
  readonly contents: string;
}

export interface FinishedRequest {
  readonly request: Request;
  /** Made by the service worker (its precache), not by the page. */
  readonly byWorker: boolean;
  /** When its response had fully arrived, ms since 1970. */
  readonly finishedEpochMs: number;
}

export interface Timeline {
  readonly finished: readonly FinishedRequest[];
  /** Resolves once no request has been in flight for `quietMs`, counted from the call. */
  idle(quietMs: number, timeoutMs: number): Promise<void>;
}

/** Records every request of the context's pages and service workers from now on. */
export function timeline(context: BrowserContext): Timeline {
  const inFlight = new Set<Request>();
  const finished: FinishedRequest[] = [];
  let lastActivity = Date.now();
  context.on('request', (request) => {
    inFlight.add(request);
    lastActivity = Date.now();
  });
  context.on('requestfailed', (request) => {
    inFlight.delete(request);
    lastActivity = Date.now();
  });
  context.on('requestfinished', (request) => {
    inFlight.delete(request);
    lastActivity = Date.now();
    const { startTime, responseEnd } = request.timing();
    // The browser's own figure; when it has none (-1), the moment the event reached us.
    const finishedEpochMs = responseEnd >= 0 ? startTime + responseEnd : Date.now();
    finished.push({ request, byWorker: request.serviceWorker() !== null, finishedEpochMs });
  });
  return {
    finished,
    async idle(quietMs, timeoutMs) {
      const start = Date.now();
      while (inFlight.size > 0 || Date.now() - Math.max(lastActivity, start) < quietMs) {
        if (Date.now() - start > timeoutMs) {
          const pending = [...inFlight].map((r) => r.url()).join(', ');
          throw new CannotMeasure(`the network never went quiet; in flight: ${pending || '–'}`);
        }
        await new Promise((done) => setTimeout(done, 100));
      }
    },
  };
}

/** Tags named `tag` in `html`, each as its source text up to `>`. */
const tags = (html: string, tag: string) =>
  [...html.matchAll(new RegExp(`<${tag}\\b[^>]*>`, 'gi'))].map((m) => m[0]);

/** The value of attribute `name` in one tag's source text, if it has one. */
const attribute = (tag: string, name: string) =>
  new RegExp(`\\b${name}\\s*=\\s*["']([^"']+)["']`, 'i').exec(tag)?.[1];

/**
 * The scripts index.html itself makes the browser fetch, as paths inside the build: every
 * <script type="module" src> and every <link rel="modulepreload" href>.
 */
export function indexHtmlScripts(html: string): string[] {
  const entries = tags(html, 'script')
    .filter((t) => attribute(t, 'type') === 'module')
    .map((t) => attribute(t, 'src'));
  const preloads = tags(html, 'link')
    .filter((t) => (attribute(t, 'rel') ?? '').split(/\s+/).includes('modulepreload'))
    .map((t) => attribute(t, 'href'));
  return [...entries, ...preloads]
    .filter((path): path is string => path !== undefined)
    .map((path) => path.replace(/^\.?\//, ''));
}

/**
 * Libraries recognised by a message string each keeps through minification, so that a chunk
 * Rolldown named after one of its modules (events-….esm-….js) can be told apart.
 */
const MARKERS: ReadonlyArray<readonly [string, string]> = [
  ['three.js', 'THREE.WebGLRenderer'],
  ['react-three-fiber', 'R3F: '],
  ['KaTeX', 'KaTeX parse error'],
];

/** The libraries of MARKERS that a chunk's code contains, comma-separated, or ''. */
export function contents(code: string): string {
  return MARKERS.filter(([, marker]) => code.includes(marker))
    .map(([name]) => name)
    .join(', ');
}
