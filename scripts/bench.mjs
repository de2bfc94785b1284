#!/usr/bin/env node
/**
 * `npm run bench`: runs each bench step in its own process and fails if any misses a budget.
 *
 * Usage: node scripts/bench.mjs [--only NAME[,NAME…]] [--list]
 *   NAME is a step (core, js-fetched, first-frame, phone, programs, fps, latency) or a group of
 *   them (load: every measurement of loading, without the frame rate or latency).
 *
 * A step is a command that prints its figures against its budgets, writes them to
 * bench-results/<name>.json, and exits 0 when every budget is met, 1 when one is missed, and
 * anything else when it could not measure. Each runs in a fresh process so that one step's JIT
 * state, heap or browser cannot skew the next. To add a step, append it to STEPS below. The
 * browser steps (all but core) launch headless Chromium with software WebGL; they serve the
 * instrumented build in dist-test/ and make it first (VITE_QG_DEBUG=1 vite build) when it is
 * missing or older than its sources. docs/benchmarks.md describes every step and its options.
 */
import { spawnSync } from 'node:child_process';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/** Runs a TypeScript file with Node; Node 20 cannot strip types, so tsx is loaded as a hook. */
const typescript = (file) => [process.execPath, ['--import', 'tsx', file]];

/** @type {ReadonlyArray<{ name: string, what: string, command: [string, string[]] }>} */
const STEPS = [
  {
    name: 'core',
    what: 'quaternion core: throughput vs gl-matrix and three.js; one slider change ≤ 0.5 ms',
    command: typescript('scripts/bench/core.ts'),
  },
  {
    name: 'js-fetched',
    what: 'JS a first visit fetches, gzip: before the first frame, in all, by chunk; index.html ≤ 350 KiB',
    command: typescript('scripts/bench/js-fetched.ts'),
  },
  {
    name: 'first-frame',
    what: 'navigation start to first WebGL frame ≤ 1000 ms, median of 5, headless Chromium',
    command: typescript('scripts/bench/first-frame.ts'),
  },
  {
    name: 'phone',
    what: 'first frame at 1.6 Mbit/s, 150 ms, CPU ÷4: ≤ 1.25× an empty R3F canvas, medians of 5',
    command: typescript('scripts/bench/phone.ts'),
  },
  {
    name: 'programs',
    what: "shader programs after the left chapter's first frame ≤ 4",
    command: typescript('scripts/bench/programs.ts'),
  },
  {
    name: 'fps',
    what: 'φ playing, every chapter, software WebGL 1280×800: ≥ 55 fps with vsync',
    command: typescript('scripts/bench/fps.ts'),
  },
  {
    name: 'latency',
    what: 'φ slider input event to the frame that shows it ≤ 1 frame',
    command: typescript('scripts/bench/latency.ts'),
  },
];

/** Names that stand for several steps in --only. */
const GROUPS = {
  load: ['js-fetched', 'first-frame', 'phone', 'programs'],
};

function parseArgs(argv) {
  const options = { only: null, list: false };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--list') options.list = true;
    else if (arg === '--only' || arg.startsWith('--only=')) {
      const value = arg === '--only' ? argv[++i] : arg.slice('--only='.length);
      if (!value) throw new Error('--only needs a step name, e.g. --only core');
      options.only = value
        .split(',')
        .map((s) => s.trim())
        .filter(Boolean);
    } else
      throw new Error(`Unknown argument ${arg}. Usage: bench.mjs [--only NAME[,NAME…]] [--list]`);
  }
  return options;
}

/** The steps `--only` names, groups expanded, in the order of STEPS. */
function selectSteps(only) {
  if (only === null) return STEPS;
  const names = only.flatMap((name) => GROUPS[name] ?? [name]);
  const unknown = names.filter((name) => !STEPS.some((s) => s.name === name));
  if (unknown.length > 0) {
    const known = [...STEPS.map((s) => s.name), ...Object.keys(GROUPS)].join(', ');
    throw new Error(`Unknown bench step ${unknown.join(', ')}; the steps and groups are: ${known}`);
  }
  return STEPS.filter((s) => names.includes(s.name));
}

/** What a step's exit status means for the summary. */
function verdict(status, signal) {
  if (status === 0) return 'PASS';
  if (status === 1) return 'FAIL (budget missed)';
  return `ERROR (${signal ? `signal ${signal}` : `exit ${status}`})`;
}

/** Step names are padded to the longest, so that the listing and the summary line up. */
const NAME_WIDTH = Math.max(...STEPS.map((s) => s.name.length)) + 1;

function main() {
  const options = parseArgs(process.argv.slice(2));
  if (options.list) {
    for (const step of STEPS) console.log(`${step.name.padEnd(NAME_WIDTH)} ${step.what}`);
    for (const [group, names] of Object.entries(GROUPS))
      console.log(`${group.padEnd(NAME_WIDTH)} group: ${names.join(', ')}`);
    return 0;
  }
  const summary = [];
  for (const step of selectSteps(options.only)) {
    console.log(`\n=== bench ${step.name}: ${step.what}\n`);
    const [command, args] = step.command;
    const started = performance.now();
    const result = spawnSync(command, args, { cwd: ROOT, stdio: 'inherit' });
    if (result.error) console.error(`bench ${step.name}: could not start: ${result.error.message}`);
    const seconds = (performance.now() - started) / 1000;
    summary.push({
      name: step.name,
      status: result.error ? 'ERROR' : verdict(result.status, result.signal),
      seconds,
    });
  }
  console.log('\n=== bench summary');
  for (const s of summary)
    console.log(`${s.name.padEnd(NAME_WIDTH)} ${s.status.padEnd(22)} ${s.seconds.toFixed(1)} s`);
  return summary.every((s) => s.status === 'PASS') ? 0 : 1;
}

try {
  process.exitCode = main();
} catch (error) {
  console.error(`bench: ${error instanceof Error ? error.message : error}`);
  process.exitCode = 2;
}
