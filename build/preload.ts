/**
 * Build-time plugin: <link rel="modulepreload"> in index.html for the 3D scene's chunks
 * (three.js, react-three-fiber, SceneCanvas). The page imports them lazily, so without this
 * the browser learns of them only once the entry script has run and React has rendered; with it,
 * they download and compile while the entry script runs. About 100 ms off the first frame.
 */
import type { Plugin } from 'vite';

/** The source module whose chunk, with the chunks it imports statically, is preloaded. */
const SCENE_ENTRY = /src\/scene\/SceneCanvas\.tsx$/;

export function preloadScene(): Plugin {
  return {
    name: 'qg-preload-scene',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        const bundle = ctx.bundle;
        if (!bundle) return html;
        const chunks = Object.values(bundle).filter((item) => item.type === 'chunk');
        const scene = chunks.find((c) => c.facadeModuleId && SCENE_ENTRY.test(c.facadeModuleId));
        if (!scene) throw new Error('qg-preload-scene: no chunk for src/scene/SceneCanvas.tsx');
        const files = new Set<string>();
        const visit = (fileName: string) => {
          if (files.has(fileName)) return;
          files.add(fileName);
          const chunk = chunks.find((c) => c.fileName === fileName);
          for (const dep of chunk?.imports ?? []) visit(dep);
        };
        visit(scene.fileName);
        // The entry and what it imports are loaded by the page's own script tag already.
        const entry = chunks.find((c) => c.isEntry);
        const present = new Set([entry?.fileName, ...(entry?.imports ?? [])]);
        const links = [...files]
          .filter((f) => !present.has(f))
          .map((f) => `    <link rel="modulepreload" crossorigin href="./${f}" />`)
          .join('\n');
        return html.replace('</head>', `${links}\n  </head>`);
      },
    },
  };
}
