/**
 * Early fetches of the linked chapter's code. A link that names a chapter (`?ch=left`) needs
 * that chapter's chunks before its first frame, but main.tsx can only ask for them once the
 * entry chunk has arrived and run, and the network is idle meanwhile. A small script of its
 * own, named in index.html beside the entry and `async` (it runs as soon as it has come, not
 * after the entry), reads `ch` from the address and adds a `<link rel="modulepreload">` for
 * each of those chunks, so that they arrive beside the entry: the chapter's panel (its parts.ts
 * and what they import), its texts in both languages (which one the page shows is main.tsx's
 * to say), and, for a 3D chapter, its scene.ts and the canvas (scene/SceneCanvas.tsx), with
 * three.js and react-three-fiber.
 *
 * It only fetches, and only what main.tsx loads first where WebGL can start: what runs, and
 * when, is still main.tsx's choice. The welcome page (no `ch`) and an unknown chapter fetch
 * nothing more.
 *
 * The build fails when a chapter's panel or texts import three.js: the panel is drawn while
 * three.js is still on its way, and would otherwise wait for it.
 */
import type { Plugin } from 'vite';

/** What the preload needs to know of one of the bundle's chunks. */
export interface BundleChunk {
  readonly fileName: string;
  readonly isEntry: boolean;
  /** The chunks it imports statically. */
  readonly imports: readonly string[];
  /** The module that the chunk stands for (a dynamic import's target), if any. */
  readonly facadeModuleId: string | null;
  readonly moduleIds: readonly string[];
}

/** A chapter's chunk: src/chapters/<id>/<file>.ts (vite.config names it <id>-…). */
const CHAPTER_FILE = /\/src\/chapters\/(\w+)\/(parts|scene|texts\.en|texts\.ru)\.tsx?$/;
/** The canvas's chunk, which main.tsx loads beside a 3D chapter's scene. */
const CANVAS = /\/src\/scene\/SceneCanvas\.tsx$/;
const THREE = /\/node_modules\/three\//;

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

/**
 * The chunks that each chapter's link fetches first (not the entry, which index.html names),
 * from the bundle's chunks; `error` is called when a panel imports three.js.
 */
export function chapterFiles(
  chunks: readonly BundleChunk[],
  error: (message: string) => never,
): Record<string, readonly string[]> {
  const byName = new Map(chunks.map((chunk) => [chunk.fileName, chunk]));
  // A chunk and every chunk it imports statically, but not the entry, which index.html names.
  const closure = (name: string, found = new Set<string>()) => {
    const item = byName.get(name);
    if (!item || item.isEntry || found.has(name)) return found;
    found.add(name);
    for (const imported of item.imports) closure(imported, found);
    return found;
  };
  const canvas = chunks.find((chunk) => chunk.facadeModuleId && CANVAS.test(chunk.facadeModuleId));
  const canvasFiles = canvas ? closure(canvas.fileName) : new Set<string>();
  const byChapter = new Map<string, { panel: Set<string>; scene?: Set<string> }>();
  for (const chunk of chunks) {
    const match = chunk.facadeModuleId?.match(CHAPTER_FILE);
    if (!match || chunk.isEntry) continue;
    const [, id = '', file] = match;
    const entry = byChapter.get(id) ?? { panel: new Set<string>() };
    byChapter.set(id, entry);
    const found = closure(chunk.fileName);
    if (file === 'scene') {
      entry.scene = found;
      continue;
    }
    const three = [...found].find((name) =>
      byName.get(name)?.moduleIds.some((module) => THREE.test(module)),
    );
    if (three)
      error(
        `The ${id} chapter's ${file}.ts imports three.js (through ${three}): its panel would ` +
          'wait for the 3D code. Move what needs three.js into its scene.ts.',
      );
    for (const name of found) entry.panel.add(name);
  }
  const files: Record<string, readonly string[]> = {};
  for (const [id, { panel, scene }] of byChapter) {
    const all = new Set([...panel, ...(scene ? [...scene, ...canvasFiles] : [])]);
    files[id] = [...all].map((name) => `./${name}`);
  }
  return files;
}

export function chapterPreload(): Plugin {
  let script = '';
  return {
    name: 'qg-chapter-preload',
    apply: 'build',
    generateBundle(_options, bundle) {
      const chunks = Object.values(bundle).filter((item) => item.type === 'chunk');
      const files = chapterFiles(chunks, (message) => this.error(message));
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
