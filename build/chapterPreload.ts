/**
 * Early fetches of the linked chapter's code. A link that names a chapter (`?ch=left`) needs
 * that chapter's chunks (its parts and what they import: three.js and react-three-fiber for a 3D
 * chapter) before its first frame, but main.tsx can only ask for them once the entry chunk has
 * arrived and run, and the network is idle meanwhile. A small script of its own, named in
 * index.html beside the entry and `async` (it runs as soon as it has come, not after the
 * entry), reads `ch` from the address and adds a `<link rel="modulepreload">` for each of
 * those chunks, so that they arrive beside the entry.
 *
 * It only fetches, and only what main.tsx loads first in any browser (`registry.load`): what
 * runs, and when, is still main.tsx's choice. The 3D canvas's own chunk (SceneCanvas), which
 * main.tsx loads only where WebGL can start, is left to it. The welcome page (no `ch`) and an
 * unknown chapter fetch nothing more.
 */
import type { Plugin } from 'vite';

/** The chunk of a chapter's parts: src/chapters/<id>/parts.ts (vite.config names it <id>-…). */
const PARTS = /\/src\/chapters\/(\w+)\/parts\.tsx?$/;

/** The script, with the chapters' files filled in; no imports, so it is one small request. */
const SCRIPT = `/* Quaternion Geometry: fetch the linked chapter's code beside the entry (build/chapterPreload.ts). */
const FILES = __FILES__;
const id = new URLSearchParams(location.search).get('ch');
const files = id !== null && Object.hasOwn(FILES, id) ? FILES[id] : [];
for (const file of files) {
  const link = document.createElement('link');
  link.rel = 'modulepreload';
  link.href = new URL(file, document.baseURI).href;
  document.head.append(link);
}
`;

export function chapterPreload(): Plugin {
  let script = '';
  return {
    name: 'qg-chapter-preload',
    apply: 'build',
    generateBundle(_options, bundle) {
      const chunks = Object.values(bundle).filter((item) => item.type === 'chunk');
      const byName = new Map(chunks.map((chunk) => [chunk.fileName, chunk]));
      // A chunk and every chunk it imports statically, but not the entry, which index.html
      // names itself.
      const closure = (name: string, found: Set<string>) => {
        const item = byName.get(name);
        if (!item || item.isEntry || found.has(name)) return;
        found.add(name);
        for (const imported of item.imports) closure(imported, found);
      };
      const files: Record<string, string[]> = {};
      for (const chunk of chunks) {
        const id = chunk.facadeModuleId?.match(PARTS)?.[1];
        if (!id || chunk.isEntry) continue;
        const found = new Set<string>();
        closure(chunk.fileName, found);
        files[id] = [...found].map((name) => `./${name}`);
      }
      const ref = this.emitFile({
        type: 'asset',
        name: 'chapter-preload.js',
        source: SCRIPT.replace('__FILES__', JSON.stringify(files)),
      });
      script = this.getFileName(ref);
    },
    transformIndexHtml: {
      order: 'post',
      handler() {
        if (!script) return;
        return [
          {
            tag: 'script',
            attrs: { type: 'module', async: true, src: `./${script}` },
            injectTo: 'head',
          },
        ];
      },
    },
  };
}
