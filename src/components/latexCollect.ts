/**
 * The page's formulas as the LaTeX export takes them: every display formula in document order,
 * each with the paragraph that leads to it (the sentence that says, for example, that the
 * numbers below are in q's frame). Read from what the Formulas record (shownFormulas.ts), so
 * the numbers are the ones shown, whether KaTeX has loaded or not.
 */
import type { LatexBlock, LatexRun } from './latexExport';
import { shownFormula } from './shownFormulas';

/** Elements whose text leads to the formulas after them. */
const LEADS = new Set(['P', 'H2', 'H3', 'H4', 'DT', 'LEGEND', 'FIGCAPTION']);

/** The element just before `formula`, or before the first of the wrappers it opens. */
function leadOf(formula: Element, root: Element): Element | null {
  let at: Element = formula;
  while (!at.previousElementSibling && at.parentElement && at.parentElement !== root) {
    at = at.parentElement;
  }
  const before = at.previousElementSibling;
  return before && LEADS.has(before.tagName) ? before : null;
}

/** An equation number, a glossary term's definition, or anything hidden. */
const NOT_TEXT = (element: Element): boolean =>
  element.classList.contains('eq-number') ||
  element.getAttribute('role') === 'tooltip' ||
  element.hasAttribute('hidden') ||
  element.getAttribute('aria-hidden') === 'true';

/** A paragraph's words and inline formulas, in order; an equation number is not text. */
function runsOf(node: Node, runs: LatexRun[]): LatexRun[] {
  for (const child of node.childNodes) {
    if (child.nodeType === 3) {
      runs.push({ text: child.textContent ?? '' });
    } else if (child.nodeType === 1) {
      const element = child as Element;
      const formula = shownFormula(element);
      if (formula) runs.push({ math: formula.tex });
      // A glossary term's words belong to the sentence; its definition (a tooltip) does not.
      else if (!NOT_TEXT(element)) runsOf(element, runs);
    }
  }
  return runs;
}

/** The display formulas under `root` and the paragraphs that lead to them. */
export function collectLatexBlocks(root: Element): LatexBlock[] {
  const blocks: LatexBlock[] = [];
  const leads = new Set<Element>();
  for (const element of root.querySelectorAll('.formula.display')) {
    const formula = shownFormula(element);
    if (!formula) continue;
    const lead = leadOf(element, root);
    if (lead && !leads.has(lead)) {
      leads.add(lead);
      const runs = runsOf(lead, []);
      if (runs.some((r) => 'math' in r || r.text.trim())) blocks.push({ kind: 'paragraph', runs });
    }
    blocks.push(
      formula.cite
        ? { kind: 'formula', tex: formula.tex, cite: formula.cite }
        : { kind: 'formula', tex: formula.tex },
    );
  }
  return blocks;
}
