#!/usr/bin/env node
// `node scripts/check-snippets.mjs [--cases N]`: runs the SciPy and Eigen "copy as code"
// snippets (src/quaternion/codeSnippets.ts) for real, when Debian's python3-scipy or
// libeigen3-dev (with g++) is installed, and compares each answer with the core to 1e−12.
// With glslang-tools it also compiles the GLSL snippets (type-checked, not run).
// Optional: neither CI nor `npm test` needs it (the unit tests run the three.js and gl-matrix
// snippets, and check the others' mapping). Prints what it could not run, and why.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createServer } from 'vite';

const at = process.argv.indexOf('--cases');
const cases = at >= 0 ? Number(process.argv[at + 1]) : 50;
const TOLERANCE = 1e-12;

const server = await createServer({
  server: { middlewareMode: true },
  appType: 'custom',
  logLevel: 'error',
});
const core = await server.ssrLoadModule('/src/quaternion/index.ts');
await server.close();

// A fixed LCG, so that a failure can be replayed.
let state = 12345;
const random = () => {
  state = (state * 1103515245 + 12345) % 2 ** 31;
  return (state / 2 ** 31) * 2 - 1;
};
const unit = () => core.normalize(core.quat(random(), random(), random(), random()));
const vector = () => core.vec3(3 * random(), 3 * random(), 3 * random());

/** Each case: an operation, and the core's answer as numbers (quaternions x, y, z, w). */
function makeCases() {
  const out = [];
  for (let n = 0; n < cases; n++) {
    const q = unit();
    let p = unit();
    if (Math.abs(core.dotQuat(q, p)) > 0.999) p = core.quat(p.w, -p.x, p.z, p.y);
    const v = vector();
    const axis = vector();
    const angle = 6 * random();
    const t = (random() + 1) / 2;
    const xyzw = (r) => [r.x, r.y, r.z, r.w];
    for (const convention of ['hamilton', 'jpl'])
      out.push({
        op: { kind: 'product', q, p, convention },
        want: xyzw(core.product(q, p, convention)),
        quat: true,
      });
    for (const sense of ['active', 'passive']) {
      const r = core.rotateVector(q, v, sense);
      out.push({ op: { kind: 'rotate', q, v, sense }, want: [r.x, r.y, r.z], quat: false });
    }
    out.push({
      op: { kind: 'axisAngle', axis, angle },
      want: xyzw(core.fromAxisAngle(axis, angle)),
      quat: true,
    });
    out.push({ op: { kind: 'slerp', q, p, t }, want: xyzw(core.slerpShort(q, p, t)), quat: true });
  }
  return out;
}

/** Largest component difference; for quaternions, to the nearer of ±want (SciPy may flip). */
function gap(got, want, quat) {
  const d = (sign) => Math.max(...want.map((w, k) => Math.abs(got[k] - sign * w)));
  return quat ? Math.min(d(1), d(-1)) : d(1);
}

function check(name, run) {
  const all = makeCases();
  const results = run(all);
  if (results === null) return true;
  let worst = 0;
  all.forEach((c, k) => {
    worst = Math.max(worst, gap(results[k], c.want, c.quat));
  });
  const ok = worst <= TOLERANCE;
  console.log(
    `${name}: ${all.length} snippets, largest difference ${worst.toExponential(2)} ${ok ? 'ok' : 'FAILED'}`,
  );
  return ok;
}

const dir = mkdtempSync(join(tmpdir(), 'qg-snippets-'));
const python = spawnSync('python3', ['-c', 'import scipy, numpy'], { encoding: 'utf8' });
const scipyOk = check('SciPy', (all) => {
  if (python.status !== 0) {
    console.log('SciPy: not run (python3 with scipy and numpy is not installed)');
    return null;
  }
  const body = all.map((c, k) => {
    const s = core.codeSnippet('scipy', c.op);
    const indented = s.code
      .split('\n')
      .map((l) => `    ${l}`)
      .join('\n');
    return `def case${k}():\n${indented}\n    return list(map(float, ${s.result}))\nout.append(case${k}())`;
  });
  const file = join(dir, 'snippets.py');
  writeFileSync(file, `import json\nout = []\n${body.join('\n')}\nprint(json.dumps(out))\n`);
  const run = spawnSync('python3', [file], { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(run.stderr);
  return JSON.parse(run.stdout);
});

const eigenOk = check('Eigen', (all) => {
  const include = '/usr/include/eigen3';
  if (!existsSync(include) || spawnSync('g++', ['--version']).status !== 0) {
    console.log('Eigen: not run (libeigen3-dev or g++ is not installed)');
    return null;
  }
  const body = all.map((c) => {
    const s = core.codeSnippet('eigen', c.op);
    const code = s.code.replace('#include <Eigen/Geometry>\n', '');
    const print = c.quat
      ? `print(${s.result}.coeffs())` // coeffs() is x, y, z, w
      : `print(${s.result})`;
    return `{\n${code}\n${print};\n}`;
  });
  const file = join(dir, 'snippets.cpp');
  writeFileSync(
    file,
    `#include <Eigen/Geometry>\n#include <cstdio>\ntemplate <class V> void print(const V& v) {\n  for (int k = 0; k < v.size(); ++k) std::printf("%s%.17g", k ? "," : "[", v[k]);\n  std::printf("]\\n");\n}\nint main() {\n${body.join('\n')}\n}\n`,
  );
  const exe = join(dir, 'snippets');
  const build = spawnSync('g++', ['-std=c++17', `-I${include}`, file, '-o', exe], {
    encoding: 'utf8',
  });
  if (build.status !== 0) throw new Error(build.stderr);
  const run = spawnSync(exe, { encoding: 'utf8' });
  return run.stdout
    .trim()
    .split('\n')
    .map((line) => JSON.parse(line));
});

/** GLSL cannot run here: with glslang-tools each snippet is compiled as a fragment shader. */
function compileGlsl() {
  if (spawnSync('glslangValidator', ['--version']).status !== 0) {
    console.log('GLSL: not compiled (glslang-tools is not installed)');
    return true;
  }
  const all = makeCases();
  const failures = [];
  all.forEach((c, k) => {
    const s = core.codeSnippet('glsl', c.op);
    const [helpers, statements] = s.code.split('// In a function:\n');
    const shown = c.quat ? s.result : `vec4(${s.result}, 1.0)`;
    const file = join(dir, `snippet${k}.frag`);
    writeFileSync(
      file,
      `#version 300 es\nprecision highp float;\nout vec4 color;\n${helpers}\nvoid main() {\n${statements}\ncolor = ${shown};\n}\n`,
    );
    const run = spawnSync('glslangValidator', [file], { encoding: 'utf8' });
    if (run.status !== 0) failures.push(`${s.code}\n${run.stdout}`);
  });
  console.log(`GLSL: ${all.length} snippets compiled (not run), ${failures.length} failed`);
  if (failures.length > 0) console.log(failures[0]);
  return failures.length === 0;
}
const glslOk = compileGlsl();

rmSync(dir, { recursive: true, force: true });
process.exit(scipyOk && eigenOk && glslOk ? 0 : 1);
