/**
 * Build-time plugins for a self-contained site: a Content-Security-Policy in index.html, and a
 * service worker that precaches every file of the build so the explorer works offline once it
 * has loaded. Both apply to `vite build` only: the dev server injects inline scripts of its own.
 */
import { createHash } from 'node:crypto';
import type { Plugin } from 'vite';

/**
 * Same-origin only. Style sheets come from the site; inline styles only as style attributes,
 * which KaTeX's HTML needs (React sets its style props through the CSSOM, which no policy
 * blocks). No inline <style> element or script is allowed.
 */
export const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "style-src-attr 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "worker-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

/**
 * The headers a host should send with every file, which a <meta> tag cannot set
 * (frame-ancestors, in particular, is ignored there). Written to the build as `_headers`, the
 * file Netlify and Cloudflare Pages read; README says what to set on other hosts. Framing is
 * allowed from anywhere, as the explorer is made to be embedded in slides and course pages.
 */
export const HOST_HEADERS = `/*
  Content-Security-Policy: ${CSP}; frame-ancestors *
  X-Content-Type-Options: nosniff
  Referrer-Policy: no-referrer
  Permissions-Policy: camera=(), microphone=(), geolocation=()
`;

/** The name of the headers file in the build; it is not a file of the site itself. */
export const HEADERS_FILE = '_headers';

export function contentSecurityPolicy(): Plugin {
  return {
    name: 'qg-csp',
    apply: 'build',
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: HEADERS_FILE, source: HOST_HEADERS });
    },
    transformIndexHtml(html) {
      return html.replace(
        '<head>',
        `<head>\n    <meta http-equiv="Content-Security-Policy" content="${CSP}" />`,
      );
    },
  };
}

/** The worker's code; ASSETS and VERSION are filled in at build time. */
const WORKER = `/* Quaternion Geometry service worker: precache the build, then serve it offline. */
const VERSION = __VERSION__;
const ASSETS = __ASSETS__;
const CACHE = 'qg-' + VERSION;

/** Is this navigation's response the app's index.html (the scope itself, or index.html in it)? */
function isAppPage(request, response) {
  const path = new URL(request.url).pathname;
  const scope = new URL(self.registration.scope).pathname;
  const type = response.headers.get('content-type') || '';
  return response.ok && response.type === 'basic' && type.startsWith('text/html') &&
    (path === scope || path === scope + 'index.html');
}

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(['./', ...ASSETS])).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((key) => key.startsWith('qg-') && key !== CACHE).map((key) => caches.delete(key))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  if (request.mode === 'navigate') {
    // The page itself: the network first, so a new deploy is seen at once; the cache offline.
    // Only the app's own index.html is kept as the page: any other file of the site opened as
    // a page (this worker, an asset) must not take its place.
    event.respondWith(
      fetch(request)
        .then((response) => {
          if (isAppPage(request, response)) {
            const copy = response.clone();
            caches.open(CACHE).then((cache) => cache.put('./', copy));
          }
          return response;
        })
        .catch(() => caches.match('./', { ignoreSearch: true }).then((hit) => hit || Response.error())),
    );
    return;
  }
  // Hashed assets never change: the cache first.
  event.respondWith(caches.match(request).then((hit) => hit || fetch(request)));
});
`;

export function serviceWorker(): Plugin {
  return {
    name: 'qg-service-worker',
    apply: 'build',
    // After Vite's own plugins, which drop the empty JS chunks of CSS-only imports: a precache
    // list naming a file that is not written would make the worker's install fail.
    enforce: 'post',
    generateBundle(_options, bundle) {
      const assets = Object.keys(bundle)
        .filter((name) => name !== 'sw.js' && name !== HEADERS_FILE && !name.endsWith('.map'))
        .filter((name) => {
          const item = bundle[name];
          return item?.type === 'asset' || (item?.type === 'chunk' && item.code.trim().length > 0);
        })
        .sort()
        .map((name) => `./${name}`);
      const version = createHash('sha256').update(assets.join('\n')).digest('hex').slice(0, 12);
      this.emitFile({
        type: 'asset',
        fileName: 'sw.js',
        source: WORKER.replace('__VERSION__', JSON.stringify(version)).replace(
          '__ASSETS__',
          JSON.stringify(assets),
        ),
      });
    },
  };
}
