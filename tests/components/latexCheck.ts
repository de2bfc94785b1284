/**
 * Checks for exported LaTeX: a strict parse (balanced braces and environments, only commands of
 * an allow-list, the maths accepted by KaTeX with strict: 'error'), and a run of pdfLaTeX when
 * one is installed. In CI (CI set) a missing pdfLaTeX is an error, not a skip.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import katex from 'katex';

/** Every command the export may write: LaTeX's, amsmath's, amssymb's, xcolor's and beamer's. */
const ALLOWED = new Set(
  `documentclass usepackage begin end section frametitle tag textcolor small url
  alpha beta gamma delta varepsilon theta lambda mu pi sigma varphi phi psi omega Delta
  vec overrightarrow bar perp parallel sin cos arg max det operatorname sqrt frac times cdot circ
  quad qquad to mapsto pm equiv angle left right big bigl bigr allowbreak text displaystyle
  approx neq leq geq in surd infty mathbb dots textbackslash textasciicircum textasciitilde
  guillemotleft guillemotright foreignlanguage S checkmark`.split(/\s+/),
);
const ENVIRONMENTS = new Set(['document', 'equation', 'aligned', 'pmatrix', 'matrix', 'frame']);

/** Problems of a strict parse of `tex`; none for a good file. */
export function strictProblems(tex: string): string[] {
  const problems: string[] = [];
  // Comments (the link) are not parsed; an escaped % is not a comment.
  const code = tex.replace(/(?<!\\)%.*$/gm, '');
  for (const [, name] of code.matchAll(/\\([a-zA-Z]+)/g)) {
    if (name && !ALLOWED.has(name)) problems.push(`unknown command \\${name}`);
  }
  let depth = 0;
  for (const [i, c] of [...code.replace(/\\[\\{}]/g, '  ')].entries()) {
    if (c === '{') depth++;
    if (c === '}' && --depth < 0) problems.push(`unbalanced } at ${i}`);
  }
  if (depth > 0) problems.push(`${depth} unclosed {`);
  const open: string[] = [];
  for (const [, kind, name = ''] of code.matchAll(/\\(begin|end)\{([^}]*)\}/g)) {
    if (!ENVIRONMENTS.has(name)) problems.push(`unknown environment ${name}`);
    if (kind === 'begin') open.push(name);
    else if (open.pop() !== name) problems.push(`\\end{${name}} closes another environment`);
  }
  if (open.length) problems.push(`unclosed ${open.join(', ')}`);
  for (const c of code) {
    if (c > '~' && !/[\u0400-\u04ff]/u.test(c))
      problems.push(`character ${c} outside ASCII and Cyrillic`);
  }
  for (const math of mathParts(code)) {
    // KaTeX writes colours as {#rrggbb}, xcolor as [HTML]{RRGGBB}.
    const katexTex = math.replace(/\\textcolor\[HTML\]\{([0-9A-F]{6})\}/g, '\\textcolor{#$1}');
    try {
      katex.renderToString(katexTex, { strict: 'error', throwOnError: true, displayMode: true });
    } catch (error) {
      problems.push(`KaTeX: ${(error as Error).message} in ${math.slice(0, 80)}`);
    }
  }
  return problems;
}

/** The maths of the file: display formulas (without \tag) and inline $…$. */
export function mathParts(code: string): string[] {
  const display = [
    ...code.matchAll(/\\\[([\s\S]*?)\\\]|\\begin\{equation\}([\s\S]*?)\\end\{equation\}/g),
  ].map((m) => (m[1] ?? m[2] ?? '').replace(/\\tag\{[^}]*\}/, ''));
  const rest = code.replace(/\\\[[\s\S]*?\\\]|\\begin\{equation\}[\s\S]*?\\end\{equation\}/g, '');
  const inline = [...rest.replace(/\\\$/g, '').matchAll(/\$([^$]+)\$/g)].map((m) => m[1] ?? '');
  return [...display, ...inline];
}

/** True when pdflatex runs; in CI its absence throws, so the compile tests cannot be skipped. */
export function hasPdflatex(): boolean {
  const found = spawnSync('pdflatex', ['--version'], { stdio: 'ignore' }).status === 0;
  if (!found && process.env.CI) {
    throw new Error(
      'pdflatex is missing in CI: .ci/run installs texlive-latex-base, -latex-recommended, -pictures and -lang-cyrillic',
    );
  }
  return found;
}

/**
 * The environment for pdflatex: without Vite's MODE=test, which kpathsea's mktextfm would take for
 * a METAFONT mode when it makes the metrics of a Cyrillic (lh) font for the first time.
 */
function texEnv(): NodeJS.ProcessEnv {
  const env = { ...process.env };
  delete env.MODE;
  return env;
}

/** Compiles `tex` with pdflatex; resolves to the log when it fails, else null. */
export function pdflatexError(tex: string, name = 'export'): string | null {
  const dir = mkdtempSync(join(tmpdir(), 'qg-latex-'));
  try {
    writeFileSync(join(dir, `${name}.tex`), tex);
    try {
      execFileSync(
        'pdflatex',
        ['-halt-on-error', '-interaction=nonstopmode', '-no-shell-escape', `${name}.tex`],
        {
          cwd: dir,
          env: texEnv(),
          stdio: 'pipe',
          timeout: 120_000,
        },
      );
    } catch {
      return (
        readFileSync(join(dir, `${name}.log`), 'utf8')
          .split('\n')
          .filter((l) => l.startsWith('!') || l.startsWith('l.'))
          .join('\n') || 'pdflatex failed'
      );
    }
    return readFileSync(join(dir, `${name}.pdf`))
      .subarray(0, 4)
      .toString() === '%PDF'
      ? null
      : 'no PDF';
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
