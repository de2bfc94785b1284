import { describe, expect, it } from 'vitest';
import { type BundleChunk, chapterFiles } from '../../build/chapterPreload';

/** A chunk of a made-up bundle: its file, the modules in it and the chunks it imports. */
function chunk(
  fileName: string,
  modules: readonly string[],
  imports: readonly string[] = [],
  isEntry = false,
): BundleChunk {
  return { fileName, isEntry, imports, facadeModuleId: modules[0] ?? null, moduleIds: modules };
}

const THREE = '/app/node_modules/three/build/three.module.js';
const entry = chunk('assets/index.js', ['/app/src/main.tsx'], [], true);
const three = chunk('assets/three.js', [THREE, '/app/node_modules/@react-three/fiber/x.js']);
const shared = chunk(
  'assets/QuatReadout.js',
  ['/app/src/components/QuatReadout.tsx'],
  ['assets/index.js'],
);
const canvas = chunk(
  'assets/SceneCanvas.js',
  ['/app/src/scene/SceneCanvas.tsx'],
  ['assets/three.js'],
);
const texts = [
  chunk('assets/spin-texts.en.js', ['/app/src/chapters/spin/texts.en.ts']),
  chunk('assets/spin-texts.ru.js', ['/app/src/chapters/spin/texts.ru.ts']),
];
const scene = chunk(
  'assets/spin-scene.js',
  ['/app/src/chapters/spin/scene.ts'],
  ['assets/three.js', 'assets/QuatReadout.js'],
);
const refuse = (message: string): never => {
  throw new Error(message);
};

describe('build/chapterPreload', () => {
  it('fetches the panel, the texts, the scene, three.js and the canvas, each once', () => {
    const panel = chunk(
      'assets/spin.js',
      ['/app/src/chapters/spin/parts.ts'],
      ['assets/QuatReadout.js', 'assets/index.js'],
    );
    const files = chapterFiles([entry, three, shared, canvas, panel, scene, ...texts], refuse);
    // Shared chunks are named once; the entry is index.html's.
    expect([...(files.spin ?? [])].sort()).toEqual(
      [
        './assets/spin.js',
        './assets/QuatReadout.js',
        './assets/spin-texts.en.js',
        './assets/spin-texts.ru.js',
        './assets/spin-scene.js',
        './assets/three.js',
        './assets/SceneCanvas.js',
      ].sort(),
    );
  });

  it('fetches neither three.js nor the canvas for a chapter without a scene', () => {
    const panel = chunk('assets/flat.js', ['/app/src/chapters/flat/parts.ts'], ['assets/index.js']);
    const files = chapterFiles([entry, three, canvas, panel], refuse);
    expect(files.flat).toEqual(['./assets/flat.js']);
  });

  it('fails the build when a panel imports three.js, naming the chapter and the chunk', () => {
    const panel = chunk(
      'assets/spin.js',
      ['/app/src/chapters/spin/parts.ts'],
      ['assets/QuatReadout.js'],
    );
    const leaky = chunk(
      'assets/QuatReadout.js',
      ['/app/src/components/QuatReadout.tsx'],
      ['assets/three.js'],
    );
    expect(() =>
      chapterFiles([entry, three, leaky, canvas, panel, scene, ...texts], refuse),
    ).toThrow(/spin chapter's parts\.ts imports three\.js \(through assets\/three\.js\)/);
  });
});
