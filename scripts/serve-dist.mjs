#!/usr/bin/env node
// Minimal static server for the built site, mounted under a sub-path to prove that the relative
// Vite `base` works. Node's http module only.
//
//   node scripts/serve-dist.mjs [--port 4173] [--base /sub/path/] [--dir dist] [--host 127.0.0.1]
//                               [--quiet]
//
// - serves <dir> under <base>; `<base>` without its trailing slash redirects to `<base>`;
// - everything outside <base>, missing files, and path traversal attempts are 404;
// - directories serve their index.html; no SPA fallback (unknown paths are real 404s);
// - `Cache-Control: no-store` and no ETag/Last-Modified, so a rebuilt dist/ is always picked up;
// - `Access-Control-Allow-Origin: *` on files, as GitHub Pages sends: a page in a sandboxed
//   iframe has an opaque origin, so its module scripts and their CSS are cross-origin requests;
// - GET and HEAD only.
// Also importable: `startServer({ port: 0 })` resolves to { server, url, close } (port 0 = free).
import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname, isAbsolute, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));

const TEXT = 'charset=utf-8';
export const MIME_TYPES = Object.freeze({
  '.html': `text/html; ${TEXT}`,
  '.htm': `text/html; ${TEXT}`,
  '.js': `text/javascript; ${TEXT}`,
  '.mjs': `text/javascript; ${TEXT}`,
  '.cjs': `text/javascript; ${TEXT}`,
  '.css': `text/css; ${TEXT}`,
  '.json': `application/json; ${TEXT}`,
  '.map': `application/json; ${TEXT}`,
  '.webmanifest': `application/manifest+json; ${TEXT}`,
  '.txt': `text/plain; ${TEXT}`,
  '.md': `text/markdown; ${TEXT}`,
  '.xml': `application/xml; ${TEXT}`,
  '.svg': `image/svg+xml; ${TEXT}`,
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.avif': 'image/avif',
  '.ico': 'image/x-icon',
  '.bmp': 'image/bmp',
  '.wasm': 'application/wasm',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
  '.otf': 'font/otf',
  '.eot': 'application/vnd.ms-fontobject',
  '.glb': 'model/gltf-binary',
  '.gltf': `model/gltf+json; ${TEXT}`,
  '.bin': 'application/octet-stream',
  '.hdr': 'image/vnd.radiance',
  '.ktx2': 'image/ktx2',
  '.mp4': 'video/mp4',
  '.webm': 'video/webm',
  '.mp3': 'audio/mpeg',
  '.wav': 'audio/wav',
  '.ogg': 'audio/ogg',
  '.pdf': 'application/pdf',
});

/** '/sub/path' | 'sub/path/' | '' -> '/sub/path/' ; '/' stays '/'. */
export function normalizeBase(base = '/') {
  const trimmed = String(base).replace(/^\/+|\/+$/g, '');
  return trimmed ? `/${trimmed}/` : '/';
}

function send(res, status, body, headers = {}) {
  res.writeHead(status, {
    'Content-Type': `text/plain; ${TEXT}`,
    'Content-Length': Buffer.byteLength(body),
    'Cache-Control': 'no-store',
    ...headers,
  });
  res.end(res.req.method === 'HEAD' ? undefined : body);
}

async function statOrNull(path) {
  try {
    return await stat(path);
  } catch {
    return null;
  }
}

/**
 * @param {{ port?: number, host?: string, base?: string, dir?: string, quiet?: boolean }} [options]
 * @returns {Promise<{ server: import('node:http').Server, url: string, base: string,
 *   dir: string, close: () => Promise<void> }>}
 */
export async function startServer(options = {}) {
  const port = options.port ?? 4173;
  const host = options.host ?? '127.0.0.1';
  const base = normalizeBase(options.base ?? '/');
  const dir = resolve(ROOT, options.dir ?? 'dist');
  const log = options.quiet ? () => {} : (line) => process.stdout.write(`${line}\n`);

  const index = await statOrNull(join(dir, 'index.html'));
  if (!index?.isFile()) {
    throw new Error(`${join(dir, 'index.html')} not found: build the site first (npm run build).`);
  }

  const server = createServer(async (req, res) => {
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') {
        send(res, 405, 'Method Not Allowed\n', { Allow: 'GET, HEAD' });
        return;
      }
      const url = new URL(req.url ?? '/', 'http://localhost');
      let pathname;
      try {
        pathname = decodeURIComponent(url.pathname);
      } catch {
        send(res, 400, 'Bad Request\n');
        return;
      }
      if (base !== '/' && `${pathname}/` === base) {
        // `/sub/path` -> `/sub/path/`: relative asset URLs only resolve with the trailing slash.
        res.writeHead(301, { Location: `${base}${url.search}`, 'Cache-Control': 'no-store' });
        res.end();
        return;
      }
      if (!pathname.startsWith(base) || pathname.includes('\0')) {
        log(`404 ${req.method} ${req.url} (outside ${base})`);
        send(res, 404, 'Not Found\n');
        return;
      }
      let file = resolve(dir, `.${sep}${pathname.slice(base.length)}`);
      const rel = relative(dir, file);
      if (rel.startsWith('..') || isAbsolute(rel)) {
        send(res, 404, 'Not Found\n');
        return;
      }
      let info = await statOrNull(file);
      if (info?.isDirectory()) {
        if (!pathname.endsWith('/')) {
          res.writeHead(301, {
            Location: `${url.pathname}/${url.search}`,
            'Cache-Control': 'no-store',
          });
          res.end();
          return;
        }
        file = join(file, 'index.html');
        info = await statOrNull(file);
      }
      if (!info?.isFile()) {
        log(`404 ${req.method} ${req.url}`);
        send(res, 404, 'Not Found\n');
        return;
      }
      res.writeHead(200, {
        'Content-Type': MIME_TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream',
        'Content-Length': info.size,
        'Cache-Control': 'no-store',
        'X-Content-Type-Options': 'nosniff',
        'Access-Control-Allow-Origin': '*',
      });
      if (req.method === 'HEAD') {
        res.end();
        return;
      }
      const stream = createReadStream(file);
      stream.on('error', () => res.destroy());
      stream.pipe(res);
    } catch (error) {
      process.stderr.write(`serve-dist: ${req.method} ${req.url}: ${error}\n`);
      if (!res.headersSent) send(res, 500, 'Internal Server Error\n');
      else res.destroy();
    }
  });

  await new Promise((resolveListen, rejectListen) => {
    server.once('error', rejectListen);
    server.listen(port, host, () => {
      server.off('error', rejectListen);
      resolveListen(undefined);
    });
  });
  const address = server.address();
  const actualPort = typeof address === 'object' && address ? address.port : port;
  const hostForUrl = host.includes(':') ? `[${host}]` : host;
  return {
    server,
    url: `http://${hostForUrl}:${actualPort}${base}`,
    base,
    dir,
    close: () =>
      new Promise((resolveClose) => {
        server.close(() => resolveClose());
        server.closeAllConnections();
      }),
  };
}

function parseArgs(argv) {
  const options = {};
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const [flag, inline] = arg.split(/=(.*)/s, 2);
    const value = () => {
      const v = inline ?? argv[++i];
      if (v === undefined) throw new Error(`${flag} needs a value`);
      return v;
    };
    switch (flag) {
      case '--port':
      case '-p': {
        const port = Number(value());
        if (!Number.isInteger(port) || port < 0 || port > 65535) throw new Error('bad --port');
        options.port = port;
        break;
      }
      case '--base':
        options.base = value();
        break;
      case '--dir':
        options.dir = value();
        break;
      case '--host':
        options.host = value();
        break;
      case '--quiet':
      case '-q':
        options.quiet = true;
        break;
      case '--help':
      case '-h':
        process.stdout.write(
          'usage: node scripts/serve-dist.mjs [--port 4173] [--base /sub/path/] [--dir dist] ' +
            '[--host 127.0.0.1] [--quiet]\n',
        );
        process.exit(0);
        break;
      default:
        throw new Error(`unknown argument: ${arg}`);
    }
  }
  return options;
}

async function main() {
  let handle;
  try {
    const options = parseArgs(process.argv.slice(2));
    handle = await startServer(options);
    process.stdout.write(`serve-dist: serving ${handle.dir} at ${handle.url}\n`);
  } catch (error) {
    const message =
      error?.code === 'EADDRINUSE'
        ? `port already in use (${error.address}:${error.port}); pick another with --port`
        : (error?.message ?? String(error));
    process.stderr.write(`serve-dist: ${message}\n`);
    process.exit(1);
  }
  const stop = () => {
    handle.close().then(() => process.exit(0));
    setTimeout(() => process.exit(0), 2000).unref();
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  await main();
}
