/**
 * The layer rules of DESIGN.md (Architecture) as a pure function over import edges.
 *
 * Layers, low to high: quaternion → i18n → state → scene → components → chapters → app.
 * A file may import its own layer and the layers below it, never one above. In particular:
 * - src/quaternion/ imports nothing outside itself, not even a package: it is pure maths.
 * - src/scene/ (three.js building blocks) sits below src/components/ (DOM building blocks):
 *   a DOM control may use the scene's palette or view (resetView, exportPng), but nothing in
 *   the scene imports a DOM component. That is the graph as it stands, made a rule.
 * - src/chapters/ holds one folder per chapter plus the shared registry.ts and types.ts. A
 *   chapter's folder imports no other chapter's folder, and not the registry that lists it
 *   (that would be a cycle); what two chapters share moves down into a lower layer.
 * - The app shell is the files directly in src/ (App.tsx, main.tsx, offline.ts), the page's
 *   base styles in src/styles/, and a future src/app/ folder.
 * A file of src/ in none of these places is reported too, so a new folder is given its layer.
 */
import type { ImportEdge } from './importGraph';

export const LAYERS = [
  'quaternion',
  'i18n',
  'state',
  'scene',
  'components',
  'chapters',
  'app',
] as const;
export type Layer = (typeof LAYERS)[number];

/** The layer of a file of src/, or undefined for a path in none of them. */
export function layerOf(path: string): Layer | undefined {
  if (/^src\/[^/]+$/.test(path) || /^src\/(app|styles)\//.test(path)) return 'app';
  const top = /^src\/([^/]+)\//.exec(path)?.[1];
  return LAYERS.find((layer) => layer === top && layer !== 'app');
}

/** The chapter whose folder holds `path` ("left" for src/chapters/left/x.ts), if any. */
export function chapterOf(path: string): string | undefined {
  return /^src\/chapters\/([^/]+)\//.exec(path)?.[1];
}

/** One broken rule: the edge, and which rule it breaks. */
export interface LayerViolation {
  readonly from: string;
  readonly to: string;
  readonly rule: string;
}

/** The rule, if any, that `edge` breaks. */
function ruleBrokenBy(edge: ImportEdge): string | undefined {
  const fromLayer = layerOf(edge.from);
  if (fromLayer === undefined) return 'every file of src/ belongs to a layer';
  if (edge.isPackage) {
    return fromLayer === 'quaternion' ? 'src/quaternion imports nothing outside itself' : undefined;
  }
  const toLayer = layerOf(edge.to);
  if (toLayer === undefined) return 'an import names a file of a layer';
  if (fromLayer === 'quaternion' && toLayer !== 'quaternion') {
    return 'src/quaternion imports nothing outside itself';
  }
  const fromChapter = chapterOf(edge.from);
  if (fromChapter !== undefined) {
    const toChapter = chapterOf(edge.to);
    if (toChapter !== undefined && toChapter !== fromChapter) {
      return 'a chapter imports no other chapter';
    }
    if (edge.to === 'src/chapters/registry.ts') return 'a chapter does not import the registry';
  }
  if (LAYERS.indexOf(toLayer) > LAYERS.indexOf(fromLayer)) {
    return `a lower layer imports no higher one (${fromLayer} → ${toLayer})`;
  }
  return undefined;
}

/** The edges that break a layer rule, each with the rule it breaks. */
export function layerViolations(edges: readonly ImportEdge[]): LayerViolation[] {
  return edges.flatMap((edge) => {
    const rule = ruleBrokenBy(edge);
    return rule === undefined ? [] : [{ from: edge.from, to: edge.to, rule }];
  });
}
