// Live timing for the why-quaternions lab: each case runs in short chunks with a pause between them,
// so the page stays responsive; the clock and the pause are passed in, so tests can drive it.
// The cases use the app's own src/math hot paths (with `out`, no allocation); the quaternion cases
// use the unchecked forms, which check no more than the matrix products they are compared with.
import { fromAxisRotationAngle, rotateVectorUnchecked } from '../../math/action';
import * as M from '../../math/mat3';
import * as Q from '../../math/quaternion';
import { toRotationMatrix } from '../../math/rotation-matrix';
import { DRIFT_AXIS } from './drift';

/** One timed case: `run(n)` does the operation n times and returns something so it is not optimized away. */
export interface TimedCase {
  readonly id: 'compose-quat' | 'compose-matrix' | 'rotate-quat-fast' | 'rotate-matrix';
  readonly label: string;
  run(n: number): number;
}

/** The four cases: compose two rotations, rotate a point; quaternion against matrix. */
export function timedCases(): TimedCase[] {
  const q = fromAxisRotationAngle(DRIFT_AXIS, 0.01);
  const m = toRotationMatrix(q);
  const qa: Q.MutableQuat = { ...q };
  const ma = [...m] as M.MutableMat3;
  const p = { x: 1, y: 2, z: 3 };
  const out = { x: 0, y: 0, z: 0 };
  return [
    {
      id: 'compose-quat',
      label: 'compose: quaternion product',
      run(n) {
        for (let i = 0; i < n; i++) Q.multiplyUnchecked(q, qa, qa);
        const r = qa.w;
        Object.assign(qa, q);
        return r;
      },
    },
    {
      id: 'compose-matrix',
      label: 'compose: 3×3 matrix product',
      run(n) {
        for (let i = 0; i < n; i++) M.multiply(m, ma, ma);
        const r = ma[0];
        for (let i = 0; i < 9; i++) ma[i] = m[i]!;
        return r;
      },
    },
    {
      id: 'rotate-quat-fast',
      label: 'rotate a point: quaternion (fast form)',
      run(n) {
        let acc = 0;
        for (let i = 0; i < n; i++) acc += rotateVectorUnchecked(q, p, out).x;
        return acc;
      },
    },
    {
      id: 'rotate-matrix',
      label: 'rotate a point: matrix',
      run(n) {
        let acc = 0;
        for (let i = 0; i < n; i++) acc += M.apply(m, p, out).x;
        return acc;
      },
    },
  ];
}

/** A timing result: nanoseconds per operation, from `operations` runs over `elapsedMs`. */
export interface Timing {
  readonly id: TimedCase['id'];
  readonly label: string;
  readonly operations: number;
  readonly elapsedMs: number;
  readonly nsPerOp: number;
}

/** What the runner needs from its surroundings. */
export interface TimingEnv {
  now(): number;
  /** Gives the page a turn (e.g. a setTimeout(0) promise). */
  pause(): Promise<void>;
  /** Called after each round with how far the run is, 0 to 1. */
  progress?(fraction: number): void;
  /** Returns true to stop early (the scene was disposed). */
  cancelled?(): boolean;
}

/** The first chunk's size, the warm-up and measured time per case, and the time one chunk should take (ms). */
export interface TimingBudget {
  readonly chunk: number;
  readonly warmupMs: number;
  readonly budgetMs: number;
  /** A chunk faster than this doubles that case's next one (fewer pauses; a timer pause can cost 4 ms). */
  readonly chunkMs: number;
}

export const DEFAULT_BUDGET: TimingBudget = {
  chunk: 2_000,
  warmupMs: 40,
  budgetMs: 150,
  chunkMs: 8,
};
/** The largest chunk: one chunk never blocks the page for long. */
export const MAX_CHUNK = 1 << 20;

/**
 * Times the cases in rounds, one chunk of each per round with a pause after every chunk, so all
 * cases meet the same conditions (JIT tier, other load). First every case runs `warmupMs` uncounted,
 * then rounds go on until every case has `budgetMs` of measured time. A chunk shorter than `chunkMs`
 * doubles that case's next chunk (up to MAX_CHUNK). Returns [] if cancelled.
 */
export async function timeCases(
  cases: readonly TimedCase[],
  env: TimingEnv,
  budget = DEFAULT_BUDGET,
): Promise<Timing[]> {
  const chunk = cases.map(() => budget.chunk);
  const elapsed = cases.map(() => 0);
  const operations = cases.map(() => 0);
  const warm = cases.map(() => 0);
  let sink = 0;
  const total = budget.warmupMs + budget.budgetMs;
  for (;;) {
    let busy = false;
    for (let i = 0; i < cases.length; i++) {
      const warming = warm[i]! < budget.warmupMs;
      if (!warming && elapsed[i]! >= budget.budgetMs) continue;
      busy = true;
      if (env.cancelled?.()) return [];
      const t0 = env.now();
      sink += cases[i]!.run(chunk[i]!);
      const took = env.now() - t0;
      if (warming) warm[i]! += took;
      else {
        elapsed[i]! += took;
        operations[i]! += chunk[i]!;
      }
      if (took < budget.chunkMs) chunk[i] = Math.min(MAX_CHUNK, 2 * chunk[i]!);
      await env.pause();
    }
    if (!busy) break;
    const done = cases.reduce(
      (a, _, i) => a + Math.min(warm[i]!, budget.warmupMs) + Math.min(elapsed[i]!, budget.budgetMs),
      0,
    );
    env.progress?.(Math.min(1, done / (total * cases.length)));
  }
  if (sink === 0.123456789) env.progress?.(1); // keeps `sink` observable, so no loop is optimized away
  return cases.map((c, i) => ({
    id: c.id,
    label: c.label,
    operations: operations[i]!,
    elapsedMs: elapsed[i]!,
    nsPerOp: (elapsed[i]! * 1e6) / operations[i]!,
  }));
}

/** A time per operation in readable units: "12.3 ns", "1.20 µs". */
export function formatTime(ns: number): string {
  if (!Number.isFinite(ns) || ns < 0) return '—';
  if (ns < 1000) return `${ns.toFixed(ns < 10 ? 2 : 1)} ns`;
  return `${(ns / 1000).toFixed(2)} µs`;
}

/** One side of a timing comparison: its measured time and its counted operations (× plus ±). */
export interface Timed {
  readonly nsPerOp: number;
  readonly arithmetic: number;
}

/**
 * The sentence comparing a quaternion and a matrix timing, naming the faster one as "X took r× as
 * long as Y" (r ≥ 1, never "0.49× less"); a ratio that rounds to 1.0 is a tie. When the measured
 * winner needs more operations than the loser, it says so: the count does not decide it here.
 */
export function compareTimings(what: string, quat: Timed, mat: Timed): string {
  const { nsPerOp: q, arithmetic: qOps } = quat;
  const { nsPerOp: m, arithmetic: mOps } = mat;
  if (!(q > 0) || !(m > 0) || !Number.isFinite(q) || !Number.isFinite(m)) return '';
  const fewer = qOps < mOps ? 'quaternions' : qOps > mOps ? 'matrices' : undefined;
  const r = Math.max(q, m) / Math.min(q, m);
  const ratio = r.toFixed(1);
  if (ratio === '1.0') {
    return `${what}: quaternions and matrices took about the same time here${
      fewer ? `, though ${fewer} need fewer operations` : ''
    }. `;
  }
  const [slow, fast] = q > m ? ['quaternions', 'matrices'] : ['matrices', 'quaternions'];
  const against =
    fewer === slow
      ? `, although ${slow} need fewer operations: in JavaScript, call and memory costs can outweigh the operation count`
      : '';
  return `${what}: here ${slow} took ${ratio}× as long as ${fast}${against}. `;
}
