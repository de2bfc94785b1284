/**
 * `npm run bench -- --only core`: the pure math core, in Node.
 * 1. Throughput of quaternion multiply and vector rotate: ours against gl-matrix and three.js
 *    (information only; ours allocates a fresh object per call, by design).
 * 2. One slider change of the first chapter: derive + the trace buffer + the full ellipse,
 *    against DESIGN.md's budget "recomputing everything one slider change derives ≤ 0.5 ms".
 * Exits 1 when a budget is missed, 2 when a kernel computes the wrong thing.
 */
import {
  type AngleRange,
  derive,
  extendRange,
  leftActionTraceInto,
  startRange,
  vec3,
} from '../../src/quaternion';
import {
  consume,
  measureThroughput,
  printTable,
  quantile,
  sinkValue,
  writeResults,
} from './harness';
import { buildKernels, checkKernelsAgree } from './kernels';

/** DESIGN.md, Budgets: one slider change, median. */
const SLIDER_BUDGET_MS = 0.5;
/** Samples of each curve, as the scene draws them. */
const SAMPLES = 256;
const ARRAY_SIZE = 1024;
const SLIDER_ITERATIONS = 20_000;
const SLIDER_WARMUP = 2_000;
const ROUNDS = 15;

function fmt(value: number, digits: number): string {
  return value.toFixed(digits);
}

function benchThroughput() {
  const entries = buildKernels(ARRAY_SIZE);
  const problems = checkKernelsAgree(entries);
  const results = measureThroughput(
    entries.map((e) => ({ name: `${e.op}/${e.library}`, kernel: e.kernel })),
    { opsPerRep: ARRAY_SIZE, warmupMs: 300, roundMs: 40, rounds: ROUNDS },
  );
  return {
    problems,
    rows: entries.map((e, k) => {
      const r = results[k];
      if (r === undefined) throw new Error(`No result for ${e.op}/${e.library}`);
      return { op: e.op, library: e.library, call: e.call, ...r };
    }),
  };
}

/**
 * Everything one change of φ recomputes in the first chapter (left multiplication): the
 * derived record, the range of angles the trace has seen, the trace over that range, and the
 * whole ellipse over [−π, π]. The buffers are preallocated, as the scene keeps them.
 */
function sliderChange(
  phi: number,
  range: AngleRange,
  trace: Float32Array,
  ellipse: Float32Array,
): AngleRange {
  const next = extendRange(range, phi);
  const d = derive({ n: vec3(0.3, -0.5, 0.8), phi, m: vec3(0.9, 0.2, -0.4), theta: 0.7 });
  leftActionTraceInto(trace, d.n, d.p, next.from, next.to, SAMPLES);
  leftActionTraceInto(ellipse, d.n, d.p, -Math.PI, Math.PI, SAMPLES);
  consume(d.qp.w + d.leftCylinder.radius + (trace[SAMPLES] as number) + (ellipse[7] as number));
  return next;
}

function benchSliderChange() {
  const trace = new Float32Array(3 * SAMPLES);
  const ellipse = new Float32Array(3 * SAMPLES);
  // φ moves by small steps, as a dragged slider or a playing angle does, and sweeps past ±π
  // so that the range bookkeeping wraps too.
  const step = 0.0137;
  let range = startRange(0);
  for (let i = 0; i < SLIDER_WARMUP; i++) range = sliderChange(i * step, range, trace, ellipse);
  const times = new Float64Array(SLIDER_ITERATIONS);
  range = startRange(0.25);
  for (let i = 0; i < SLIDER_ITERATIONS; i++) {
    const phi = 0.25 + i * step;
    const start = performance.now();
    range = sliderChange(phi, range, trace, ellipse);
    times[i] = performance.now() - start;
  }
  const sorted = Array.from(times).sort((a, b) => a - b);
  const medianMs = quantile(sorted, 0.5);
  return {
    iterations: SLIDER_ITERATIONS,
    samplesPerCurve: SAMPLES,
    medianMs,
    p95Ms: quantile(sorted, 0.95),
    maxMs: quantile(sorted, 1),
    meanMs: sorted.reduce((s, t) => s + t, 0) / sorted.length,
    budgetMs: SLIDER_BUDGET_MS,
    pass: medianMs <= SLIDER_BUDGET_MS,
  };
}

function main(): number {
  console.log(`core bench: Node ${process.version}, ${process.platform}/${process.arch}`);
  const throughput = benchThroughput();
  console.log(
    `\nThroughput, ${ARRAY_SIZE} prebuilt unit inputs, median of ${ROUNDS} rounds (Mops/s)`,
  );
  printTable(
    ['op', 'library', 'call', 'median', 'min', 'max', 'vs ours'],
    throughput.rows.map((r) => {
      const ours = throughput.rows.find((o) => o.op === r.op && o.library === 'ours');
      return [
        r.op,
        r.library,
        r.call,
        fmt(r.mopsMedian, 1),
        fmt(r.mopsMin, 1),
        fmt(r.mopsMax, 1),
        ours ? `${fmt(r.mopsMedian / ours.mopsMedian, 2)}×` : '',
      ];
    }),
  );
  for (const problem of throughput.problems) console.log(`ERROR ${problem}`);

  const slider = benchSliderChange();
  console.log(
    `\nOne slider change, chapter 1 (derive + trace ${SAMPLES} + ellipse ${SAMPLES}), ${slider.iterations} iterations`,
  );
  printTable(
    ['figure', 'median ms', 'p95 ms', 'max ms', 'budget ms', 'result'],
    [
      [
        'slider change',
        fmt(slider.medianMs, 4),
        fmt(slider.p95Ms, 4),
        fmt(slider.maxMs, 3),
        `≤ ${SLIDER_BUDGET_MS} (median)`,
        slider.pass ? 'PASS' : 'FAIL',
      ],
    ],
  );

  const file = writeResults('core', {
    bench: 'core',
    date: new Date().toISOString(),
    node: process.version,
    platform: `${process.platform}/${process.arch}`,
    throughput: { unit: 'Mops/s', arraySize: ARRAY_SIZE, rows: throughput.rows },
    sliderChange: slider,
    kernelProblems: throughput.problems,
    checksum: sinkValue(),
  });
  // Printing the sink makes every consumed result observable, once, outside the timed loops.
  console.log(`\nWrote ${file} (checksum ${sinkValue().toExponential(6)})`);
  if (throughput.problems.length > 0) return 2;
  return slider.pass ? 0 : 1;
}

process.exitCode = main();
