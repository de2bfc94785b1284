/**
 * Small timing helpers shared by the Node benchmarks. Benchmarks measure budgets; tests never
 * time anything (DESIGN.md, Budgets), so all the timing logic lives here and nowhere else.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root, found from this file so that the bench runs from any directory. */
export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

/**
 * A kernel runs its workload `reps` times and returns a checksum of every result, so that
 * the JIT cannot prove the work dead. The loop lives inside the kernel, not in the harness:
 * each kernel keeps its own monomorphic type feedback and the call overhead is paid once.
 */
export type Kernel = (reps: number) => number;

/** The value at quantile `q` (0…1) of already sorted numbers, nearest-rank. */
export function quantile(sorted: readonly number[], q: number): number {
  if (sorted.length === 0) return Number.NaN;
  const index = Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1));
  return sorted[index] as number;
}

export function median(values: readonly number[]): number {
  return quantile(
    [...values].sort((a, b) => a - b),
    0.5,
  );
}

/** Anything the checksums add up to; printed once so that it is observably used. */
let sink = 0;
export function consume(value: number): void {
  sink += value;
}
export function sinkValue(): number {
  return sink;
}

export interface ThroughputOptions {
  /** Operations one call of the kernel does per rep (the size of the prebuilt arrays). */
  readonly opsPerRep: number;
  /** Wall time each kernel first runs untimed, so that it is optimised before timing. */
  readonly warmupMs: number;
  /** Wall time one timed round aims at; long enough that timer resolution does not matter. */
  readonly roundMs: number;
  readonly rounds: number;
}

export interface ThroughputResult {
  readonly name: string;
  /** Median over rounds, million operations per second. */
  readonly mopsMedian: number;
  readonly mopsMin: number;
  readonly mopsMax: number;
  readonly rounds: number;
  readonly repsPerRound: number;
}

/** How many reps of the kernel fill about `targetMs`, found by doubling. Also warms it up. */
function calibrate(kernel: Kernel, targetMs: number): number {
  let reps = 1;
  for (;;) {
    const start = performance.now();
    consume(kernel(reps));
    const elapsed = performance.now() - start;
    if (elapsed >= targetMs / 4 || reps >= 1 << 24) {
      return Math.max(1, Math.round((reps * targetMs) / Math.max(elapsed, 1e-3)));
    }
    reps *= 2;
  }
}

/**
 * Throughput of several kernels, measured round-robin: round r times every kernel once before
 * round r + 1 starts, so that a slow spell of the machine hits all of them alike.
 */
export function measureThroughput(
  kernels: ReadonlyArray<{ readonly name: string; readonly kernel: Kernel }>,
  options: ThroughputOptions,
): ThroughputResult[] {
  const reps = kernels.map(({ kernel }) => {
    const warmupEnd = performance.now() + options.warmupMs;
    while (performance.now() < warmupEnd) consume(kernel(64));
    return calibrate(kernel, options.roundMs);
  });
  const mops: number[][] = kernels.map(() => []);
  for (let round = 0; round < options.rounds; round++) {
    kernels.forEach(({ kernel }, k) => {
      const n = reps[k] as number;
      const start = performance.now();
      consume(kernel(n));
      const seconds = (performance.now() - start) / 1000;
      mops[k]?.push((n * options.opsPerRep) / seconds / 1e6);
    });
  }
  return kernels.map(({ name }, k) => {
    const samples = mops[k] ?? [];
    return {
      name,
      mopsMedian: median(samples),
      mopsMin: Math.min(...samples),
      mopsMax: Math.max(...samples),
      rounds: options.rounds,
      repsPerRound: reps[k] as number,
    };
  });
}

/** Prints rows as an aligned plain-text table; numbers are right-aligned. */
export function printTable(header: readonly string[], rows: ReadonlyArray<readonly string[]>) {
  const widths = header.map((h, c) => Math.max(h.length, ...rows.map((r) => (r[c] ?? '').length)));
  const line = (cells: readonly string[]) =>
    cells
      .map((cell, c) => (c === 0 ? cell.padEnd(widths[c] ?? 0) : cell.padStart(widths[c] ?? 0)))
      .join('  ');
  console.log(line(header));
  console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  for (const row of rows) console.log(line(row));
}

/** Writes figures to bench-results/<name>.json (gitignored), for CI and for comparison later. */
export function writeResults(name: string, data: unknown): string {
  const file = resolve(ROOT, 'bench-results', `${name}.json`);
  mkdirSync(dirname(file), { recursive: true });
  writeFileSync(file, `${JSON.stringify(data, null, 2)}\n`);
  return file;
}
