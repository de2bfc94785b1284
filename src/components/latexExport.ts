/**
 * A chapter's formulas as LaTeX that pdfLaTeX compiles as exported: the body to paste, a complete
 * `article`, or a `beamer` document of frames. Pure: the page's state comes in as a `LatexPage`
 * (latexCollect.ts reads it from what the page shows).
 */
import type { Lang } from '../i18n';
import { latexMath, latexText } from './latexText';

/** A run of a paragraph: words, or inline maths (KaTeX's TeX, colours as '#rrggbb'). */
export type LatexRun = { readonly text: string } | { readonly math: string };

/** What the page shows, in order: a paragraph that leads to formulas, or a display formula. */
export type LatexBlock =
  | { readonly kind: 'paragraph'; readonly runs: readonly LatexRun[] }
  | { readonly kind: 'formula'; readonly tex: string; readonly cite?: string };

export interface LatexPage {
  readonly lang: Lang;
  /** The chapter's title. */
  readonly title: string;
  /** The sentence that says which frame the figure and its numbers are in. */
  readonly frameNote: string;
  /** The link to this state of the page (kept in a comment, and printed in the article). */
  readonly link: string;
  readonly blocks: readonly LatexBlock[];
}

export type LatexShape = 'body' | 'article' | 'beamer';

/** The preamble's packages: maths (amsmath's aligned, pmatrix, \tag, \text), colours, fonts. */
function packages(lang: Lang): string[] {
  const fonts =
    lang === 'ru'
      ? [
          '\\usepackage[T2A]{fontenc}',
          '\\usepackage[utf8]{inputenc}',
          '\\usepackage[russian]{babel}',
        ]
      : [
          '\\usepackage[T2A,T1]{fontenc}',
          '\\usepackage[utf8]{inputenc}',
          '\\usepackage[russian,english]{babel}',
        ];
  return [...fonts, '\\usepackage{amsmath,amssymb}', '\\usepackage{xcolor}'];
}

function paragraph(runs: readonly LatexRun[], cyrillic: boolean): string {
  return runs
    .map((run) =>
      'math' in run ? `$${latexMath(run.math, cyrillic)}$` : latexText(run.text, cyrillic),
    )
    .join('')
    .trim();
}

/** A display formula: numbered with the article's number by \tag, else unnumbered. */
function formula(tex: string, cite: string | undefined, cyrillic: boolean): string {
  const math = latexMath(tex, cyrillic).trim();
  return cite
    ? `\\begin{equation}\n${math}\n\\tag{${latexText(cite, cyrillic)}}\n\\end{equation}`
    : `\\[\n${math}\n\\]`;
}

/** The blocks as LaTeX, one per paragraph or formula. */
function blocksLatex(page: LatexPage): string[] {
  const cyrillic = page.lang === 'ru';
  return page.blocks.map((block) =>
    block.kind === 'paragraph'
      ? paragraph(block.runs, cyrillic)
      : formula(block.tex, block.cite, cyrillic),
  );
}

/** The link as a LaTeX comment: a comment takes any character, so nothing needs escaping. */
function linkComment(page: LatexPage): string {
  return `% ${page.link.replace(/[\r\n]/g, '')}`;
}

/** The body to paste: needs amsmath, amssymb and xcolor in the preamble (as the comment says). */
export function latexBody(page: LatexPage): string {
  const cyrillic = page.lang === 'ru';
  return [
    `% ${packages(page.lang).slice(-2).join(' ')}`,
    linkComment(page),
    latexText(page.frameNote, cyrillic),
    ...blocksLatex(page),
  ].join('\n\n');
}

/** A complete `article`: the title, the frame note, the link, the paragraphs and formulas. */
export function latexArticle(page: LatexPage): string {
  const cyrillic = page.lang === 'ru';
  return [
    '\\documentclass[11pt]{article}',
    ...packages(page.lang),
    '\\usepackage{url}',
    linkComment(page),
    '\\begin{document}',
    `\\section*{${latexText(page.title, cyrillic)}}`,
    '',
    latexText(page.frameNote, cyrillic),
    '',
    ...blocksLatex(page).flatMap((b) => [b, '']),
    '\\end{document}',
    '',
  ].join('\n');
}

/**
 * A `beamer` document: one frame per paragraph and the formulas it leads to (a frame that is too
 * tall breaks onto the next slide), the frame note at the top of the first frame.
 */
export function latexBeamer(page: LatexPage): string {
  const cyrillic = page.lang === 'ru';
  const title = latexText(page.title, cyrillic);
  // A frame opens at a paragraph that follows a formula; the paragraphs before a formula share it.
  const groups: { readonly latex: string; readonly paragraph: boolean }[][] = [];
  const latex = blocksLatex(page);
  page.blocks.forEach((block, i) => {
    const last = groups[groups.length - 1];
    const paragraph = block.kind === 'paragraph';
    if (!last || (paragraph && last.some((b) => !b.paragraph))) groups.push([]);
    groups[groups.length - 1]?.push({ latex: latex[i] ?? '', paragraph });
  });
  if (groups.length === 0) groups.push([]);
  const note = `{\\small ${latexText(page.frameNote, cyrillic)}}`;
  groups[0]?.unshift({ latex: note, paragraph: true });
  const frames = groups.map((body) =>
    [
      '\\begin{frame}[allowframebreaks]',
      `\\frametitle{${title}}`,
      ...body.map((b) => b.latex),
      '\\end{frame}',
    ].join('\n'),
  );
  return [
    '\\documentclass{beamer}',
    ...packages(page.lang),
    linkComment(page),
    '\\begin{document}',
    ...frames,
    '\\end{document}',
    '',
  ].join('\n');
}

/** The page in the chosen shape. */
export function latexExport(page: LatexPage, shape: LatexShape): string {
  if (shape === 'article') return latexArticle(page);
  if (shape === 'beamer') return latexBeamer(page);
  return latexBody(page);
}
