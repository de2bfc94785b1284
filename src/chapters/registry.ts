/**
 * The one ordered list of chapters. Everything the page knows about its chapters is built from
 * it: the chapter ids, the titles in the dictionaries, the navigation, the pager and where the
 * recap stands, the chapters' code and texts (each loaded the first time it is shown), and the
 * picture drawn without WebGL. Adding a chapter is one folder and one line in CHAPTERS.
 */
import algebra from './algebra';
import { buildRegistry } from './buildRegistry';
import complex from './complex';
import convert from './convert';
import cover from './cover';
import euler from './euler';
import example from './example';
import frames from './frames';
import left from './left';
import matrices from './matrices';
import planes from './planes';
import reciprocity from './reciprocity';
import right from './right';
import rotation from './rotation';
import slerp from './slerp';
import sphere from './sphere';
import unit from './unit';

/** The chapters in the article's order. */
export const CHAPTERS = [
  complex,
  algebra,
  left,
  right,
  reciprocity,
  frames,
  planes,
  rotation,
  unit,
  matrices,
  example,
  sphere,
  cover,
  slerp,
  convert,
  euler,
] as const;

type RegisteredId = (typeof CHAPTERS)[number]['id'];

declare module '../state/chapters' {
  interface KnownChapters extends Record<RegisteredId, true> {}
}

/**
 * The page's chapters. A bare link opens the welcome page, which leads to the first of them,
 * complex numbers. The 2+2 planes lend their figure to chapters that have none of their own
 * when WebGL cannot start.
 */
export const registry = buildRegistry(CHAPTERS, { planesFigure: 'planes' });
