// Types for ./serve-dist.mjs (plain ESM so that Node runs it without a loader), for the
// TypeScript benchmarks in scripts/bench/ that import it.
import type { Server } from 'node:http';

export declare const MIME_TYPES: Readonly<Record<string, string>>;

/** '/sub/path' | 'sub/path/' | '' -> '/sub/path/' ; '/' stays '/'. */
export declare function normalizeBase(base?: string): string;

export interface StartServerOptions {
  /** 0 picks a free port; default 4173. */
  port?: number;
  host?: string;
  /** Sub-path the site is mounted under, e.g. '/sub/path/'. */
  base?: string;
  /** Directory to serve, relative to the repository root or absolute; default 'dist'. */
  dir?: string;
  quiet?: boolean;
}

export interface RunningServer {
  server: Server;
  /** The site's root URL, ending in '/'. */
  url: string;
  base: string;
  dir: string;
  close: () => Promise<void>;
}

export declare function startServer(options?: StartServerOptions): Promise<RunningServer>;
