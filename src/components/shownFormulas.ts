/**
 * What each Formula on the page shows, by its element: the TeX as typeset (palette colours,
 * the page's decimal separator), whether it is a display formula and its article number. The
 * LaTeX export reads it in document order (latexCollect.ts), so it needs no KaTeX output.
 */
export interface ShownFormula {
  readonly tex: string;
  readonly display: boolean;
  readonly cite?: string;
}

const shown = new WeakMap<Element, ShownFormula>();

/** Records what `element` (a Formula's box) shows now. */
export function recordFormula(element: Element, formula: ShownFormula): void {
  shown.set(element, formula);
}

/** What `element` shows, if it is a Formula's box. */
export function shownFormula(element: Element): ShownFormula | undefined {
  return shown.get(element);
}
