import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { edgesOf, type ImportEdge, importGraph, importSpecifiers, ROOT } from './importGraph';
import { chapterOf, layerOf, layerViolations } from './layers';

const key = (from: string, to: string) => `${from} → ${to}`;
const edge = (from: string, to: string): ImportEdge => ({
  from,
  to,
  isPackage: !to.startsWith('src/'),
  specifier: to,
});

/** The graph of src/ as it is on disk. */
const graph = importGraph();

describe('the import graph', () => {
  it('finds static, re-exported, side-effect and dynamic imports, and none in comments', () => {
    const source = [
      "import type { A } from './a';",
      "import './look.css';",
      "export { b } from '../b';",
      "export * from './c';",
      "const later = () => import('./d');",
      "// import { not } from './comment';",
      'const text = "import(\'./string\')";',
    ].join('\n');
    expect(importSpecifiers(source)).toEqual(['./a', './look.css', '../b', './c', './d']);
  });

  it('resolves a folder to its index and a bare name to its package', () => {
    const edges = edgesOf(
      'src/chapters/left/LeftScene.tsx',
      "import { dot } from '../../quaternion';\nimport { Line } from '@react-three/drei/core/Line';",
    );
    expect(edges.map((e) => [e.to, e.isPackage])).toEqual([
      ['src/quaternion/index.ts', false],
      ['@react-three/drei', true],
    ]);
  });

  it('is read from the real source: hundreds of edges, among them a known one', () => {
    expect(graph.length).toBeGreaterThan(500);
    expect(graph.map((e) => key(e.from, e.to))).toContain(
      key('src/chapters/left/LeftScene.tsx', 'src/scene/Arrow.tsx'),
    );
  });

  it('resolves every relative import of src/ to a file', () => {
    expect(graph.filter((e) => e.to.startsWith('unresolved:'))).toEqual([]);
  });
});

describe('layerViolations', () => {
  it('places files in their layer and chapter', () => {
    expect(layerOf('src/quaternion/quat.ts')).toBe('quaternion');
    expect(layerOf('src/chapters/registry.ts')).toBe('chapters');
    expect(layerOf('src/App.tsx')).toBe('app');
    expect(layerOf('src/app/Shell.tsx')).toBe('app');
    expect(layerOf('src/widgets/X.tsx')).toBeUndefined();
    expect(chapterOf('src/chapters/left/LeftScene.tsx')).toBe('left');
    expect(chapterOf('src/chapters/manifest.ts')).toBeUndefined();
  });

  it('allows imports of the same layer and of the layers below', () => {
    const allowed = [
      edge('src/quaternion/derive.ts', 'src/quaternion/quat.ts'),
      edge('src/state/store.ts', 'src/i18n/index.ts'),
      edge('src/scene/Arrow.tsx', 'src/state/store.ts'),
      edge('src/components/QuatControls.tsx', 'src/scene/palette.ts'),
      edge('src/chapters/left/LeftScene.tsx', 'src/chapters/left/formulas.ts'),
      edge('src/chapters/left/index.ts', 'src/chapters/manifest.ts'),
      edge('src/chapters/registry.ts', 'src/chapters/left/index.ts'),
      edge('src/App.tsx', 'src/chapters/registry.ts'),
      edge('src/scene/SceneCanvas.tsx', 'three'),
    ];
    expect(layerViolations(allowed)).toEqual([]);
  });

  it('fails each seeded violation, with the rule it breaks', () => {
    const seeded = [
      edge('src/quaternion/quat.ts', 'src/state/store.ts'),
      edge('src/quaternion/quat.ts', 'gl-matrix'),
      edge('src/chapters/reciprocity/ReciprocityText.tsx', 'src/chapters/right/model.ts'),
      edge('src/chapters/left/LeftScene.tsx', 'src/chapters/registry.ts'),
      edge('src/state/store.ts', 'src/components/format.ts'),
      edge('src/components/ChapterNav.tsx', 'src/chapters/registry.ts'),
      edge('src/scene/Arrow.tsx', 'src/components/format.ts'),
      edge('src/widgets/X.tsx', 'src/quaternion/quat.ts'),
    ];
    expect(layerViolations(seeded).map((v) => v.rule)).toEqual([
      'src/quaternion imports nothing outside itself',
      'src/quaternion imports nothing outside itself',
      'a chapter imports no other chapter',
      'a chapter does not import the registry',
      'a lower layer imports no higher one (state → components)',
      'a lower layer imports no higher one (components → chapters)',
      'a lower layer imports no higher one (scene → components)',
      'every file of src/ belongs to a layer',
    ]);
  });

  it('finds no violation in src/', () => {
    const found = layerViolations(graph);
    expect(found.map((v) => `${key(v.from, v.to)}: ${v.rule}`)).toEqual([]);
  });
});

describe('biome.json', () => {
  interface Override {
    readonly includes?: readonly string[];
    readonly linter?: { readonly rules?: { readonly style?: Record<string, unknown> } };
  }
  const config = JSON.parse(readFileSync(join(ROOT, 'biome.json'), 'utf8')) as {
    readonly overrides?: readonly Override[];
  };
  const restricting = (config.overrides ?? []).filter(
    (o) => o.linter?.rules?.style?.noRestrictedImports !== undefined,
  );

  it('restricts the imports of src/quaternion and of each chapter folder', () => {
    const includes = restricting.map((o) => o.includes?.[0]);
    expect(includes).toEqual(['src/quaternion/**', 'src/chapters/*/**']);
  });

  it('leaves no file out of its rules', () => {
    const leftOut = restricting.flatMap((o) => (o.includes ?? []).filter((g) => g.startsWith('!')));
    expect(leftOut).toEqual([]);
  });
});
