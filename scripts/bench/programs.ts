/**
 * `npm run bench -- --only programs`: the shader programs the left chapter's first frame needs.
 * Software WebGL (SwiftShader) spends 20–25 ms compiling each before the first frame can show,
 * so the scene keeps to few: one for every thick line, one per kind of surface. Budget: at most
 * 4 after the first frame.
 *
 * The left chapter is opened in a fresh context and, once <html data-ready="true"> is set,
 * window.__qgDebug.programs() is read: three's list of the programs compiled so far, each as
 * `material type:cache key`. The hook exists only in builds made with VITE_QG_DEBUG=1, which is
 * what buildApp makes. Exits 1 when the budget is missed, 2 when it could not measure.
 */
import { loadavg } from 'node:os';
import {
  appUrl,
  buildApp,
  CannotMeasure,
  launchChromium,
  newContext,
  openReady,
  runStep,
  serve,
} from './browser';
import { printTable, writeResults } from './harness';

const BUDGET_PROGRAMS = 4;
const CHAPTER = 'left';

/**
 * A short label for one program, `name:cache key`. three's cache key starts with the built-in
 * shader's id (basic, lambert, …) or, for a ShaderMaterial, two numeric ids of its custom
 * shaders; its last fields hold the flag words in which two programs of one shader differ.
 */
function label(program: string): string {
  const key = program.slice(program.indexOf(':') + 1);
  const shader = key.split(',', 1)[0] ?? '';
  const kind = /^\d+$/.test(shader) ? 'custom shader' : shader;
  return `${kind.padEnd(13)} …${key.split(',').slice(-5, -2).join(',')}…`;
}

async function main(): Promise<boolean> {
  const site = await serve(buildApp());
  const browser = await launchChromium();
  let programs: string[] | null;
  try {
    const context = await newContext(browser);
    const page = await context.newPage();
    await openReady(page, appUrl(site, { ch: CHAPTER }));
    programs = await page.evaluate(() => {
      type Debug = { programs?: () => string[] };
      return (window as unknown as { __qgDebug?: Debug }).__qgDebug?.programs?.() ?? null;
    });
    await context.close();
  } finally {
    await browser.close();
    await site.close();
  }
  if (programs === null) {
    throw new CannotMeasure('no window.__qgDebug.programs(): the build is not instrumented');
  }

  const met = programs.length <= BUDGET_PROGRAMS;
  console.log(
    `Shader programs compiled by the ${CHAPTER} chapter's first frame (full keys in the JSON):`,
  );
  for (const [i, program] of programs.entries()) console.log(`  ${i + 1}. ${label(program)}`);
  console.log('');
  printTable(
    ['figure', 'programs', 'budget', 'result'],
    [
      [
        `${CHAPTER} chapter, first frame`,
        String(programs.length),
        `≤ ${BUDGET_PROGRAMS}`,
        met ? 'PASS' : 'FAIL',
      ],
    ],
  );
  const file = writeResults('programs', {
    bench: 'programs',
    date: new Date().toISOString(),
    loadAverage: loadavg(),
    chapter: CHAPTER,
    programs,
    budgetPrograms: BUDGET_PROGRAMS,
    pass: met,
  });
  console.log(`\nWrote ${file}`);
  return met;
}

runStep('programs', main);
