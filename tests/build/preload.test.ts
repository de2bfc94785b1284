import type { IndexHtmlTransformContext, IndexHtmlTransformHook } from 'vite';
import { describe, expect, it } from 'vitest';
import { preloadScene } from '../../build/preload';

type Chunk = {
  type: 'chunk';
  fileName: string;
  facadeModuleId: string | null;
  imports: string[];
  isEntry: boolean;
};

const chunk = (
  fileName: string,
  imports: string[],
  facade: string | null = null,
  isEntry = false,
) => ({ type: 'chunk', fileName, facadeModuleId: facade, imports, isEntry }) satisfies Chunk;

function run(bundle: Record<string, Chunk | { type: 'asset'; fileName: string }>) {
  const hook = preloadScene().transformIndexHtml as { handler: IndexHtmlTransformHook };
  const ctx = {
    bundle,
    path: '/index.html',
    filename: 'index.html',
  } as unknown as IndexHtmlTransformContext;
  return hook.handler.call({} as never, '<html><head></head><body></body></html>', ctx) as string;
}

describe('preloadScene', () => {
  it('preloads the scene chunk and what it imports, but not what the entry loads already', () => {
    const html = run({
      'index.js': chunk('assets/index.js', ['assets/runtime.js'], '/app/src/main.tsx', true),
      'runtime.js': chunk('assets/runtime.js', []),
      'scene.js': chunk(
        'assets/SceneCanvas.js',
        ['assets/three.js', 'assets/runtime.js'],
        '/app/src/scene/SceneCanvas.tsx',
      ),
      'three.js': chunk('assets/three.js', ['assets/runtime.js']),
      'left.js': chunk('assets/left.js', ['assets/three.js'], '/app/src/chapters/left/index.ts'),
      'style.css': { type: 'asset', fileName: 'assets/style.css' },
    });
    const links = [...html.matchAll(/<link rel="modulepreload" crossorigin href="([^"]+)"/g)].map(
      (m) => m[1],
    );
    expect(links).toEqual(['./assets/SceneCanvas.js', './assets/three.js']);
    expect(html.indexOf('modulepreload')).toBeLessThan(html.indexOf('</head>'));
  });

  it('fails the build when the scene chunk is missing, rather than silently preloading nothing', () => {
    expect(() =>
      run({ 'index.js': chunk('assets/index.js', [], '/app/src/main.tsx', true) }),
    ).toThrow(/SceneCanvas/);
  });
});
