/**
 * The one-file copy of the site: after the site's own build, a second build of the same app
 * with everything inlined (scripts, the lazy chapters, styles, KaTeX's fonts) into one HTML file,
 * `quaternion-geometry.html` next to index.html. A lecturer downloads it from the Share menu
 * (with the state written in) and opens it from disk, where there is no service worker and no
 * network. vite-plugin-singlefile does the inlining; with Rolldown it turns code splitting off,
 * so the dynamic imports are in the one script.
 */

import { writeFile } from 'node:fs/promises';
import { join, resolve } from 'node:path';
import react from '@vitejs/plugin-react';
import { build, type Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';

/** Its name in the build; the app fetches it from its own base (components/singleFile.ts). */
export const SINGLE_FILE = 'quaternion-geometry.html';

/**
 * No network at all: inline code and styles (everything is inline), data: fonts and images,
 * blob: images (the exports draw through them), no connection, no frame, no form.
 */
export const SINGLE_FILE_CSP = [
  "default-src 'none'",
  "script-src 'unsafe-inline'",
  "style-src 'unsafe-inline'",
  'img-src data: blob:',
  'font-src data:',
  "connect-src 'none'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

function singleFileCsp(): Plugin {
  return {
    name: 'qg-single-file-csp',
    transformIndexHtml(html) {
      return html.replace(
        '<head>',
        `<head>\n    <meta http-equiv="Content-Security-Policy" content="${SINGLE_FILE_CSP}" />`,
      );
    },
  };
}

/**
 * KaTeX's style sheet names each font three times (woff2, woff, ttf); every browser that runs
 * the app reads woff2, so the one file inlines only that and is a third of the size.
 */
function woff2Only(): Plugin {
  return {
    name: 'qg-single-file-woff2',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css$/.test(id)) return null;
      return code.replace(/,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\("(?:woff|truetype)"\)/g, '');
    },
  };
}

/** Builds the one-file copy into the site's output folder once the site itself is written. */
export function singleFileCopy(): Plugin {
  let outDir = 'dist';
  let root = process.cwd();
  return {
    name: 'qg-single-file',
    apply: 'build',
    configResolved(config) {
      root = config.root;
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle() {
      const output = await build({
        configFile: false,
        root,
        base: './',
        logLevel: 'warn',
        mode: 'production',
        plugins: [
          woff2Only(),
          react(),
          singleFileCsp(),
          viteSingleFile({ removeViteModuleLoader: true }),
        ],
        build: { target: 'es2022', write: false, chunkSizeWarningLimit: 8000 },
      });
      const outputs = Array.isArray(output) ? output : [output];
      for (const result of outputs) {
        if (!('output' in result)) continue;
        const page = result.output.find((item) => item.fileName === 'index.html');
        if (page?.type === 'asset') {
          await writeFile(join(outDir, SINGLE_FILE), page.source);
          return;
        }
      }
      throw new Error('qg-single-file: the one-file build wrote no index.html');
    },
  };
}
