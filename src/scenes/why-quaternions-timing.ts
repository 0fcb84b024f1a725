// Live timing for the why-quaternions lab: each case runs in short chunks with a pause between them,
// so the page stays responsive; the clock and the pause are passed in, so tests can drive it.
// The cases use the app's own src/math hot paths (with `out`, no allocation).
import { fromAxisRotationAngle, rotateVector } from '../math/action';
import * as M from '../math/mat3';
import * as Q from '../math/quaternion';
import { toRotationMatrix } from '../math/rotation-matrix';
import { DRIFT_AXIS } from './why-quaternions-drift';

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
        for (let i = 0; i < n; i++) Q.multiply(q, qa, qa);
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
        for (let i = 0; i < n; i++) acc += rotateVector(q, p, out).x;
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
  /** Called after each case with the results so far. */
  progress?(done: readonly Timing[], total: number): void;
  /** Returns true to stop early (the scene was disposed). */
  cancelled?(): boolean;
}

/** The first chunk's size, the measured time per case, and the time one chunk should take (ms). */
export interface TimingBudget {
  readonly chunk: number;
  readonly budgetMs: number;
  /** A chunk faster than this doubles the next one (fewer pauses; a timer pause can cost 4 ms). */
  readonly chunkMs: number;
}

export const DEFAULT_BUDGET: TimingBudget = { chunk: 2_000, budgetMs: 150, chunkMs: 8 };
/** The largest chunk: one chunk never blocks the page for long. */
export const MAX_CHUNK = 1 << 20;

/**
 * Times each case: a warm-up chunk, then chunks of runs until `budgetMs` of measured time, pausing
 * between chunks; a chunk shorter than `chunkMs` doubles the next (up to MAX_CHUNK). Only the time
 * inside the chunks counts. Returns [] if cancelled.
 */
export async function timeCases(cases: readonly TimedCase[], env: TimingEnv, budget = DEFAULT_BUDGET): Promise<Timing[]> {
  const results: Timing[] = [];
  let sink = 0;
  for (const c of cases) {
    sink += c.run(budget.chunk); // warm-up, not counted
    await env.pause();
    let elapsed = 0;
    let operations = 0;
    let chunk = budget.chunk;
    while (elapsed < budget.budgetMs) {
      if (env.cancelled?.()) return [];
      const t0 = env.now();
      sink += c.run(chunk);
      const took = env.now() - t0;
      elapsed += took;
      operations += chunk;
      if (took < budget.chunkMs) chunk = Math.min(MAX_CHUNK, 2 * chunk);
      await env.pause();
    }
    results.push({ id: c.id, label: c.label, operations, elapsedMs: elapsed, nsPerOp: (elapsed * 1e6) / operations });
    env.progress?.(results, cases.length);
  }
  if (sink === 0.123456789) results.push(...[]); // keeps `sink` observable
  return results;
}

/** A time per operation in readable units: "12.3 ns", "1.20 µs". */
export function formatTime(ns: number): string {
  if (!Number.isFinite(ns) || ns < 0) return '—';
  if (ns < 1000) return `${ns.toFixed(ns < 10 ? 2 : 1)} ns`;
  return `${(ns / 1000).toFixed(2)} µs`;
}
