import { describe, expect, it } from 'vitest';
import { leftFrameTex } from '../../src/chapters/left/formulas';
import { texColumn, texRealMatrix } from '../../src/chapters/matrices/formulas';
import {
  type LatexPage,
  latexArticle,
  latexBeamer,
  latexBody,
} from '../../src/components/latexExport';
import { isKnownChar, latexMath, latexText } from '../../src/components/latexText';
import { pageTex } from '../../src/components/tex';
import { translate } from '../../src/i18n';
import { PALETTE, PALETTE_IDS } from '../../src/scene/palette';
import { selectDerived } from '../../src/state/derived';
import { useStore } from '../../src/state/store';
import { allMessages } from '../messages';
import { hasPdflatex, pdflatexError, strictProblems } from './latexCheck';

const LINK = 'https://example.org/?v=1&ch=left&phi=40%25#x';

/** A page of the left chapter, built by its own TeX builders, as Formula shows them. */
function leftPage(lang: 'en' | 'ru'): LatexPage {
  const state = useStore.getState();
  const shown = (tex: string) => pageTex(tex, PALETTE_IDS[0], lang);
  return {
    lang,
    title: translate(lang, 'chapter.left.title'),
    frameNote: translate(lang, 'latex.frameNote', { frame: translate(lang, 'latex.frame.q') }),
    link: LINK,
    blocks: [
      { kind: 'paragraph', runs: [{ text: translate(lang, 'left.frame') }] },
      ...leftFrameTex(selectDerived(state), state.phi).map((f) => ({
        kind: 'formula' as const,
        tex: shown(f.tex),
        cite: f.cite,
      })),
      {
        kind: 'paragraph',
        runs: [{ text: 'M(n, α) = ' }, { math: shown('M') }, { text: ' 50% & #1_x.' }],
      },
      {
        kind: 'formula',
        tex: shown(
          `${texRealMatrix(
            [
              [1, 0.5, 0],
              [0, 1, 0],
              [0, 0, 1],
            ],
            PALETTE.q,
          )}\\,${texColumn({ x: 1, y: 2.25, z: 3 }, PALETTE.p)}`,
        ),
        cite: lang === 'ru' ? 'преамбула' : 'preamble',
      },
      {
        kind: 'formula',
        tex: shown('\\operatorname{vec}(q) \\perp n \\allowbreak \\qquad \\text{—}'),
      },
    ],
  };
}

describe('latexText', () => {
  it('escapes what LaTeX reserves and sets the prose’s symbols as maths', () => {
    expect(latexText('50% & #1_x {a} ~ ^ \\', false)).toBe(
      '50\\% \\& \\#1\\_x \\{a\\} \\textasciitilde{} \\textasciicircum{} \\textbackslash{}',
    );
    expect(latexText('q⁻¹ p₀₃, φ = 70°, q̄', false)).toBe(
      'q$^{-1}$ p$_{03}$, $\\varphi$ = 70$^\\circ$, $\\bar{q}$',
    );
    expect(latexText('«ёлочки» — да', true)).toBe(
      '\\guillemotleft{}ёлочки\\guillemotright{} --- да',
    );
    expect(latexText('«Кватернионы, геометрия» ⊕', false)).toBe(
      '\\guillemotleft{}\\foreignlanguage{russian}{Кватернионы, геометрия}\\guillemotright{} ?',
    );
  });

  it('knows every character of every text of the page, outside its inline maths', async () => {
    const messages = await allMessages();
    for (const lang of ['en', 'ru'] as const) {
      const unknown = new Set<string>();
      for (const text of Object.values(messages[lang])) {
        for (const c of text.replace(/\$[^$]*\$/g, '')) if (!isKnownChar(c)) unknown.add(c);
      }
      expect([...unknown], lang).toEqual([]);
    }
  });
});

describe('latexMath', () => {
  it('writes KaTeX’s colours in xcolor’s HTML model and keeps the decimal comma', () => {
    expect(latexMath(pageTex(`\\textcolor{${PALETTE.q}}{0.5}`, PALETTE_IDS[0], 'ru'), true)).toBe(
      '\\textcolor[HTML]{3FCF6A}{0{,}5}',
    );
    expect(latexMath('\\text{— 50%} φ₀', false)).toBe('\\text{--- 50\\%} \\varphi _{0}');
  });
});

describe('the three shapes', () => {
  for (const lang of ['en', 'ru'] as const) {
    const page = leftPage(lang);
    it(`number the article’s equations with \\tag and keep the link in a comment (${lang})`, () => {
      const article = latexArticle(page);
      expect(article).toContain('\\begin{equation}');
      expect(article).toContain('\\tag{6.18}');
      expect(article).toContain(`% ${LINK}`);
      expect(article).toContain(latexText(page.frameNote, lang === 'ru'));
      expect(article.includes('\\usepackage[T2A]{fontenc}')).toBe(lang === 'ru');
      expect(latexBeamer(page)).toMatch(/^\\documentclass\{beamer\}/);
      expect(latexBody(page)).not.toContain('\\documentclass');
    });

    it(`pass the strict parse (${lang})`, () => {
      for (const tex of [latexArticle(page), latexBeamer(page), latexBody(page)]) {
        expect(strictProblems(tex)).toEqual([]);
      }
    });
  }

  it('the strict parse finds what pdfLaTeX would refuse', () => {
    expect(strictProblems('\\begin{document}\\htmlClass{x}{y} {\\end{equation}')).toEqual([
      'unknown command \\htmlClass',
      '1 unclosed {',
      '\\end{equation} closes another environment',
    ]);
    expect(strictProblems('\\[ \\frac{1} \\]')[0]).toMatch(/^KaTeX/);
  });
});

describe.skipIf(!hasPdflatex())(
  'pdfLaTeX compiles the exports (skipped locally without pdflatex; required in CI)',
  () => {
    for (const lang of ['en', 'ru'] as const) {
      it(`article and beamer (${lang})`, () => {
        const page = leftPage(lang);
        expect(pdflatexError(latexArticle(page))).toBeNull();
        expect(pdflatexError(latexBeamer(page))).toBeNull();
      }, 240_000);
    }

    it('pdfLaTeX refuses a broken file, so the check can fail', () => {
      expect(
        pdflatexError('\\documentclass{article}\\begin{document}\\htmlClass\\end{document}'),
      ).toContain('Undefined');
    });
  },
);
