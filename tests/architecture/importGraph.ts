/**
 * The import graph of src/, read from the source text: every `import … from`, `export … from`,
 * side-effect `import '…'` and dynamic `import('…')`, with type-only imports counted too (they
 * are dependencies all the same). TypeScript's own pre-processor finds them, so imports in
 * comments and strings are not mistaken for real ones.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, posix } from 'node:path';
import ts from 'typescript';

/** The repository's root, so that every path below reads "src/…". */
export const ROOT = join(dirname(new URL(import.meta.url).pathname), '..', '..');

/** One import: the importing file, what it imports (a src/ path or a package), and how. */
export interface ImportEdge {
  /** The importing file, relative to the root: "src/chapters/left/LeftScene.tsx". */
  readonly from: string;
  /** The imported file ("src/scene/Arrow.tsx") or, for a package, its name ("react"). */
  readonly to: string;
  /** True when `to` is a package rather than a file of src/. */
  readonly isPackage: boolean;
  /** The specifier as written: "../../scene/Arrow". */
  readonly specifier: string;
}

/** Every .ts and .tsx file under `dir` (relative to the root), sorted. */
export function sourceFiles(dir = 'src'): string[] {
  const out: string[] = [];
  const walk = (path: string) => {
    for (const name of readdirSync(join(ROOT, path))) {
      const child = posix.join(path, name);
      if (statSync(join(ROOT, child)).isDirectory()) walk(child);
      else if (/\.tsx?$/.test(name)) out.push(child);
    }
  };
  walk(dir);
  return out.sort();
}

/** The module specifiers of one source text, in order. */
export function importSpecifiers(source: string): string[] {
  return ts.preProcessFile(source, true, true).importedFiles.map((f) => f.fileName);
}

/** What a relative specifier names from `from`: the file itself, or X.ts(x), or X/index.ts(x). */
export function resolveRelative(from: string, specifier: string): string | undefined {
  const base = posix.normalize(posix.join(posix.dirname(from), specifier));
  const candidates = [base, `${base}.ts`, `${base}.tsx`, `${base}/index.ts`, `${base}/index.tsx`];
  return candidates.find((c) => existsSync(join(ROOT, c)) && statSync(join(ROOT, c)).isFile());
}

/** The package a bare specifier names: "react", "@react-three/fiber", "katex" for "katex/x". */
export function packageName(specifier: string): string {
  const parts = specifier.split('/');
  return specifier.startsWith('@') ? parts.slice(0, 2).join('/') : (parts[0] ?? specifier);
}

/**
 * The edges of `from`, whose text is `source`. A relative specifier that names no file is
 * kept with `to` set to the unresolved path, so that a test can see it and fail.
 */
export function edgesOf(from: string, source: string): ImportEdge[] {
  return importSpecifiers(source).map((specifier) => {
    if (!specifier.startsWith('.')) {
      return { from, to: packageName(specifier), isPackage: true, specifier };
    }
    const to =
      resolveRelative(from, specifier) ??
      `unresolved:${posix.normalize(posix.join(posix.dirname(from), specifier))}`;
    return { from, to, isPackage: false, specifier };
  });
}

/** The whole graph of src/ as it is on disk. */
export function importGraph(files = sourceFiles()): ImportEdge[] {
  return files.flatMap((file) => edgesOf(file, readFileSync(join(ROOT, file), 'utf8')));
}
