// `npm run bench`: ops/s of src/math against gl-matrix (default Float32 build) and three.js,
// side by side, with the ratio of ours to each peer, the bytes allocated per call, and the
// goals of issue 2 §4 marked PASS/FAIL. Not part of `npm test`: timings are not tests.
//   npm run bench -- --rounds 7 --time 300     (defaults: 5 rounds of 200 ms per task)
//   npm run bench -- --only slerp              (the operations whose name contains "slerp")
import { spawnSync } from 'node:child_process';
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import { Bench } from 'tinybench';
import type { AllocReport } from './alloc';
import { LIBRARIES, makeOperations, sink, type Library } from './cases';
import { crossCheck } from './check';
import { N, rawInputs } from './inputs';

const THREE_GOAL = 0.9;
/** Bytes per call below this count as zero (a real allocation is ≥ 16 B, so 1 in 300 calls). */
const ZERO_BYTES = 0.05;

function option(name: string, fallback: number): number {
  const i = process.argv.indexOf(`--${name}`);
  const v = i >= 0 ? Number(process.argv[i + 1]) : fallback;
  if (!(v > 0)) throw new Error(`--${name} needs a positive number`);
  return v;
}
const rounds = option('rounds', 5);
const time = option('time', 200);

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};
const mega = (hz: number) => `${(hz / 1e6).toFixed(1)} M`;
const pad = (s: string, n: number) => s.padEnd(n);
const lpad = (s: string, n: number) => s.padStart(n);

// 1. The three libraries must compute the same thing on the same inputs.
const problems = crossCheck(rawInputs());
if (problems.length > 0) {
  const lines = problems.map((p) => '  ' + p).join('\n');
  throw new Error(
    `The libraries disagree, so the timings would not compare like with like:\n${lines}`,
  );
}

// 2. Throughput: every task is one pass of N calls; rounds interleave the libraries, and the
//    order rotates each round, so a busy moment on the machine hits all three alike.
const onlyAt = process.argv.indexOf('--only');
const only = onlyAt >= 0 ? (process.argv[onlyAt + 1] ?? '') : '';
const ops = makeOperations(rawInputs()).filter((op) => op.name.includes(only));
if (ops.length === 0) throw new Error(`--only ${only}: no operation has that in its name`);
const hz = new Map<string, Record<Library, number[]>>(
  ops.map((op) => [op.name, { ours: [], 'gl-matrix': [], 'three.js': [] }]),
);
console.log(
  `Benchmark: ${N} seeded inputs cycled per task, ${rounds} rounds × ${time} ms per task · ` +
    `node ${process.version} · ${os.cpus()[0]?.model ?? 'unknown CPU'} × ${os.cpus().length} · ` +
    `load ${os.loadavg()[0]!.toFixed(2)}`,
);
for (let r = 0; r < rounds; r++) {
  for (const op of ops) {
    const bench = new Bench({ time, warmupTime: r === 0 ? 300 : 50, iterations: 20, throws: true });
    for (let j = 0; j < LIBRARIES.length; j++) {
      const lib = LIBRARIES[(j + r) % LIBRARIES.length]!;
      bench.add(lib, op.sides[lib].kernel);
    }
    for (const task of bench.runSync()) {
      const result = task.result;
      if (result.state !== 'completed') throw new Error(`${op.name}/${task.name}: ${result.state}`);
      // Median latency of one pass, so a stall on the shared machine does not drag the figure.
      hz.get(op.name)![task.name as Library].push((N * 1000) / result.latency.p50);
    }
  }
  process.stdout.write(`  round ${r + 1}/${rounds} done\r`);
}
process.stdout.write(' '.repeat(30) + '\r');

// 3. Allocation, in a child process with gc exposed and a 64 MB young generation.
const child = spawnSync(
  process.execPath,
  [
    '--expose-gc',
    '--min-semi-space-size=64',
    '--max-semi-space-size=64',
    '--import',
    'tsx',
    fileURLToPath(new URL('./alloc.ts', import.meta.url)),
  ],
  { encoding: 'utf8' },
);
if (child.status !== 0) {
  console.error(child.stderr);
  throw new Error('the allocation measurement failed');
}
const alloc = (JSON.parse(child.stdout.trim().split('\n').at(-1)!) as { report: AllocReport })
  .report;

// 4. The table.
let failures = 0;
const verdict = (ok: boolean) => {
  if (!ok) failures++;
  return ok ? 'PASS' : 'FAIL';
};
const spread = (xs: readonly number[]) =>
  `±${((100 * (Math.max(...xs) - Math.min(...xs))) / (2 * median(xs))).toFixed(0)}%`;
/** Median of the per-round ratios, with their range. */
function ratio(ours: readonly number[], peer: readonly number[]) {
  const rs = ours.map((o, i) => o / peer[i]!);
  return { mid: median(rs), lo: Math.min(...rs), hi: Math.max(...rs) };
}

const W = [22, 15, 15, 15, 19, 19];
console.log('\nThroughput (ops/s, median of rounds, ± half the range across rounds)');
console.log(
  pad('operation', W[0]!) +
    ['ours', 'gl-matrix', 'three.js'].map((s) => lpad(s, W[1]!)).join('') +
    lpad('ours/gl-matrix', W[4]!) +
    lpad('ours/three.js', W[5]!) +
    '   goals',
);
const goalLines: string[] = [];
for (const op of ops) {
  const h = hz.get(op.name)!;
  const cell = (lib: Library) => lpad(`${mega(median(h[lib]))} ${spread(h[lib])}`, W[1]!);
  const vsGl = ratio(h.ours, h['gl-matrix']);
  const vsThree = ratio(h.ours, h['three.js']);
  const fmt = (x: { mid: number; lo: number; hi: number }) =>
    `${x.mid.toFixed(2)}× (${x.lo.toFixed(2)}–${x.hi.toFixed(2)})`;
  const goals = op.extraWork
    ? [`no goal: ${op.extraWork}`]
    : [`≥ ${THREE_GOAL}× three.js ${verdict(vsThree.mid >= THREE_GOAL)}`];
  if (op.glGoal !== undefined)
    goals.push(`≥ ${op.glGoal}× gl-matrix ${verdict(vsGl.mid >= op.glGoal)}`);
  console.log(
    pad(op.name, W[0]!) +
      LIBRARIES.map(cell).join('') +
      lpad(fmt(vsGl), W[4]!) +
      lpad(fmt(vsThree), W[5]!) +
      '   ' +
      goals.join(', '),
  );
  goalLines.push(`  ${pad(op.name, W[0]! - 2)} ${LIBRARIES.map((l) => op.calls[l]).join('  |  ')}`);
}

const bytes = (b: number | null) => (b === null ? 'n/a (GC)' : `${b.toFixed(2)} B`);
console.log('\nBytes allocated per call (steady state, after warm-up; goal for ours: 0)');
console.log(
  pad('operation', W[0]!) +
    ['ours', 'gl-matrix', 'three.js'].map((s) => lpad(s, W[1]!)).join('') +
    '   goal',
);
for (const op of ops) {
  const a = alloc[op.name]!;
  const ok = a.ours !== null && a.ours < ZERO_BYTES;
  console.log(
    pad(op.name, W[0]!) +
      LIBRARIES.map((l) => lpad(bytes(a[l]), W[1]!)).join('') +
      `   0 B ${verdict(ok)}`,
  );
}

console.log('\nCalls compared (ours | gl-matrix | three.js):');
for (const line of goalLines) console.log(line);
console.log(
  `\n${failures === 0 ? 'All goals met.' : `${failures} goal(s) not met.`} (checksum ${sink[0]!.toExponential(3)})`,
);
process.exitCode = failures === 0 ? 0 : 1;
