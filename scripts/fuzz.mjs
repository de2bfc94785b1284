#!/usr/bin/env node
// `npm run fuzz [-- --seed N] [--actions N]`: the seeded UI fuzz (e2e/uifuzz.spec.ts) with a
// fresh seed each run, unless one is given to replay. The seed is printed first and last.
import { spawnSync } from 'node:child_process';
import { randomInt } from 'node:crypto';

const args = process.argv.slice(2);
const option = (name) => {
  const at = args.indexOf(`--${name}`);
  return at >= 0 ? args[at + 1] : undefined;
};
const seed = option('seed') ?? process.env.QG_FUZZ_SEED ?? String(randomInt(2 ** 31));
const actions = option('actions') ?? process.env.QG_FUZZ_ACTIONS ?? '3000';
if (!/^\d+$/.test(seed) || !/^\d+$/.test(actions)) {
  console.error('usage: npm run fuzz -- [--seed <integer>] [--actions <integer>]');
  process.exit(2);
}
console.log(`fuzz: seed ${seed}, ${actions} actions`);
const env = { ...process.env, QG_FUZZ_SEED: seed, QG_FUZZ_ACTIONS: actions };
const build = spawnSync('node', ['scripts/build-test.mjs', '--if-stale'], {
  stdio: 'inherit',
  env,
});
if (build.status !== 0) process.exit(build.status ?? 1);
const run = spawnSync('npx', ['playwright', 'test', 'e2e/uifuzz.spec.ts', '--reporter=line'], {
  stdio: 'inherit',
  env,
});
console.log(
  `fuzz: seed ${seed} ${run.status === 0 ? 'passed' : 'FAILED'} (replay: npm run fuzz -- --seed ${seed})`,
);
process.exit(run.status ?? 1);
