/**
 * DESIGN.md (Architecture): scenes and readouts never compute quaternions of their own; they
 * draw what a derive or model function returns. So no React component (.tsx) in src/ imports
 * the core's quaternion arithmetic; pure model files (.ts) do, and are unit-tested.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { ROOT, sourceFiles } from './importGraph';

/** The core's functions that make a quaternion (or its norm) from others. */
const QUATERNION_ARITHMETIC = new Set([
  'mul',
  'inv',
  'conj',
  'neg',
  'normalize',
  'scaleQuat',
  'norm',
  'normSquared',
  'dotQuat',
  'rotate',
  'turnQuat',
  'inFrame',
  'sandwichProduct',
  'specialFormOfProduct',
  'partialFrameRotation',
  'fromPolar',
  'fromAxisAngle',
  'derive',
]);

/** True for a specifier that names the core: "../../quaternion" or "../quaternion/quat". */
function namesTheCore(specifier: string): boolean {
  return /(^|\/)quaternion(\/[^/]+)?$/.test(specifier) && specifier.startsWith('.');
}

/**
 * The quaternion arithmetic that `source` imports from the core, by the name it is exported
 * as; a namespace import (`* as Q`) counts as "*", since it can reach all of it.
 */
function quaternionArithmeticImports(source: string): string[] {
  const file = ts.createSourceFile('x.tsx', source, ts.ScriptTarget.Latest, false);
  const found: string[] = [];
  for (const statement of file.statements) {
    if (!ts.isImportDeclaration(statement) || !ts.isStringLiteral(statement.moduleSpecifier)) {
      continue;
    }
    if (!namesTheCore(statement.moduleSpecifier.text)) continue;
    const bindings = statement.importClause?.namedBindings;
    if (bindings && ts.isNamespaceImport(bindings)) found.push('*');
    if (bindings && ts.isNamedImports(bindings)) {
      for (const element of bindings.elements) {
        const name = (element.propertyName ?? element.name).text;
        if (QUATERNION_ARITHMETIC.has(name)) found.push(name);
      }
    }
  }
  return found;
}

describe('quaternionArithmeticImports', () => {
  it('finds arithmetic imported from the core, renamed or not, and through a namespace', () => {
    const fixture = [
      "import { dot, mul, vectorPart } from '../../quaternion';",
      "import { inv as invert } from '../quaternion/quat';",
      "import * as Q from '../../quaternion';",
      "import { mul as glMul } from 'gl-matrix';",
      "import { conj } from './model';",
    ].join('\n');
    expect(quaternionArithmeticImports(fixture)).toEqual(['mul', 'inv', '*']);
  });

  it('lets drawing code import what it draws with: types, vector parts, angles', () => {
    const fixture = "import { type Derived, dot, vectorPart, wrapAngle } from '../../quaternion';";
    expect(quaternionArithmeticImports(fixture)).toEqual([]);
  });
});

describe('React components in src/', () => {
  const components = sourceFiles().filter((f) => f.endsWith('.tsx'));

  it('are found', () => {
    expect(components).toContain('src/chapters/algebra/InverseReadouts.tsx');
  });

  it('import no quaternion arithmetic from the core', () => {
    const offenders = components.flatMap((file) =>
      quaternionArithmeticImports(readFileSync(join(ROOT, file), 'utf8')).map(
        (name) => `${file}: ${name}`,
      ),
    );
    expect(offenders).toEqual([]);
  });
});
