/**
 * The site served as a static host serves it: scripts/serve-dist.mjs (no-store, the sub-path,
 * real 404s) behind a proxy that gzips text responses for a browser that accepts gzip, as
 * GitHub Pages does. The load steps need the compression: on the throttled phone-like link the
 * bytes that cross it decide the time, and a host sends about a quarter of the raw bytes of
 * JavaScript. Every text file of the build is compressed once at start (gzip level 9), so no
 * request waits for compression.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { createServer, request as forward } from 'node:http';
import { extname, join, relative, sep } from 'node:path';
import { gzipSync } from 'node:zlib';
import { startServer } from '../serve-dist.mjs';

/** What a static host compresses; images and fonts other than TrueType are compressed already. */
const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.svg', '.txt', '.ttf']);

export interface Served {
  /** The site's root URL, ending in '/'. */
  readonly url: string;
  readonly close: () => Promise<void>;
}

/** Every file under `dir`, as paths relative to it with forward slashes. */
function filesUnder(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile())
    .map((entry) => relative(dir, join(entry.parentPath, entry.name)).split(sep).join('/'));
}

/** Serves `dir` under `base` on a free local port, gzipped like a static host. */
export async function serveCompressed(dir: string, base: string): Promise<Served> {
  const origin = await startServer({ port: 0, base, dir, quiet: true });
  const originUrl = new URL(origin.url);
  // Keyed by URL path; the site's root is its index.html.
  const gzipped = new Map<string, Buffer>();
  for (const file of filesUnder(dir)) {
    if (!COMPRESSIBLE.has(extname(file).toLowerCase())) continue;
    const body = gzipSync(readFileSync(join(dir, file)), { level: 9 });
    gzipped.set(`${base}${file}`, body);
    if (file === 'index.html') gzipped.set(base, body);
  }

  const proxy = createServer((req, res) => {
    const upstream = forward(
      {
        host: originUrl.hostname,
        port: originUrl.port,
        method: req.method,
        path: req.url,
        headers: req.headers,
      },
      (reply) => {
        const path = new URL(req.url ?? '/', 'http://localhost').pathname;
        const body = gzipped.get(path);
        const accepts = /\bgzip\b/.test(String(req.headers['accept-encoding'] ?? ''));
        if (reply.statusCode !== 200 || !body || !accepts) {
          res.writeHead(reply.statusCode ?? 502, reply.headers);
          reply.pipe(res);
          return;
        }
        reply.resume();
        res.writeHead(200, {
          ...reply.headers,
          'content-encoding': 'gzip',
          'content-length': body.length,
          vary: 'Accept-Encoding',
        });
        res.end(req.method === 'HEAD' ? undefined : body);
      },
    );
    upstream.on('error', () => res.destroy());
    req.pipe(upstream);
  });
  await new Promise<void>((listening) => proxy.listen(0, '127.0.0.1', listening));
  const address = proxy.address();
  const port = typeof address === 'object' && address ? address.port : 0;
  return {
    url: `http://127.0.0.1:${port}${base}`,
    close: async () => {
      await new Promise<void>((closed) => {
        proxy.close(() => closed());
        proxy.closeAllConnections();
      });
      await origin.close();
    },
  };
}
