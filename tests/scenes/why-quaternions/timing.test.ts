// Live timing, driven by a fake clock: chunks until the budget, pauses between chunks, results in
// ns per operation with units, stops when cancelled. The cases do what their labels say.
import { describe, expect, it } from 'vitest';
import {
  compareTimings,
  formatTime,
  timeCases,
  timedCases,
  type TimedCase,
} from '../../../src/scenes/why-quaternions/timing';

describe('timeCases', () => {
  const fake = (
    id: TimedCase['id'],
    nsPerOp: number,
    clock: { t: number },
    runs: number[],
  ): TimedCase => ({
    id,
    label: id,
    run(n) {
      runs.push(n);
      clock.t += (n * nsPerOp) / 1e6;
      return n;
    },
  });
  it('warms up, then measures until the budget, and reports ns per operation', async () => {
    const clock = { t: 0 };
    const runs: number[] = [];
    let pauses = 0;
    const progress: number[] = [];
    const out = await timeCases(
      [fake('compose-quat', 10, clock, runs)],
      { now: () => clock.t, pause: async () => void pauses++, progress: (f) => progress.push(f) },
      { chunk: 1000, warmupMs: 0.02, budgetMs: 0.05, chunkMs: 0.001 },
    );
    // 1000 ops take 0.01 ms: two warm-up chunks, then five measured ones
    expect(runs).toEqual(Array(7).fill(1000));
    expect(pauses).toBe(7);
    expect(out).toHaveLength(1);
    expect(out[0]!.operations).toBe(5000);
    expect(out[0]!.nsPerOp).toBeCloseTo(10, 9);
    expect(progress[progress.length - 1]).toBe(1);
    expect(progress.every((f, i) => i === 0 || f >= progress[i - 1]!)).toBe(true);
  });
  it('interleaves the cases (one chunk each per round) and doubles a chunk that is too quick', async () => {
    const clock = { t: 0 };
    const order: string[] = [];
    const a = fake('compose-quat', 1, clock, []);
    const b = fake('compose-matrix', 2, clock, []);
    const log = (c: TimedCase): TimedCase => ({
      ...c,
      run: (n) => (order.push(`${c.id[8]}${n}`), c.run(n)),
    });
    const out = await timeCases(
      [log(a), log(b)],
      { now: () => clock.t, pause: async () => {} },
      { chunk: 1000, warmupMs: 0, budgetMs: 0.006, chunkMs: 0.0035 },
    );
    // a: 1000 (0.001 ms) → 2000 (0.002) → 4000 (0.004, kept); b takes twice as long per op
    expect(order).toEqual(['q1000', 'm1000', 'q2000', 'm2000', 'q4000']);
    expect(out.map((r) => r.operations)).toEqual([7000, 3000]);
    expect(out[0]!.nsPerOp).toBeCloseTo(1, 9);
    expect(out[1]!.nsPerOp).toBeCloseTo(2, 9);
  });
  it('returns nothing once cancelled', async () => {
    const clock = { t: 0 };
    const out = await timeCases([fake('rotate-matrix', 1, clock, [])], {
      now: () => clock.t,
      pause: async () => {},
      cancelled: () => true,
    });
    expect(out).toEqual([]);
  });
  it('the four cases run and return finite numbers', () => {
    const cases = timedCases();
    expect(cases.map((c) => c.id)).toEqual([
      'compose-quat',
      'compose-matrix',
      'rotate-quat-fast',
      'rotate-matrix',
    ]);
    for (const c of cases) expect(Number.isFinite(c.run(100))).toBe(true);
  });
});

describe('formatTime', () => {
  it('says the unit', () => {
    expect(formatTime(3.456)).toBe('3.46 ns');
    expect(formatTime(12.34)).toBe('12.3 ns');
    expect(formatTime(2500)).toBe('2.50 µs');
    expect(formatTime(Number.NaN)).toBe('—');
  });
});

describe('compareTimings', () => {
  // composing: quaternion 16 × + 12 ± = 28, matrix 27 × + 18 ± = 45
  const quat = (ns: number) => ({ nsPerOp: ns, arithmetic: 28 });
  const mat = (ns: number) => ({ nsPerOp: ns, arithmetic: 45 });
  it('names the slower one as taking r× as long, r ≥ 1, and says when it goes against the count', () => {
    const s = compareTimings('Composing', quat(58), mat(28.2));
    expect(s).toMatch(/^Composing: here quaternions took 2\.1× as long as matrices/);
    expect(s).toMatch(/although quaternions need fewer operations/);
    expect(s).toMatch(/call and memory costs can outweigh the operation count/);
    expect(s).not.toMatch(/less|0\.\d×/);
  });
  it('when the one with fewer operations wins, no caveat', () => {
    const s = compareTimings('Composing', quat(10), mat(16));
    expect(s).toBe('Composing: here matrices took 1.6× as long as quaternions. ');
  });
  it('a ratio that rounds to 1.0 is a tie', () => {
    expect(compareTimings('Composing', quat(20), mat(20.5))).toBe(
      'Composing: quaternions and matrices took about the same time here, though quaternions need fewer operations. ',
    );
    expect(compareTimings('X', { nsPerOp: 5, arithmetic: 9 }, { nsPerOp: 5, arithmetic: 9 })).toBe(
      'X: quaternions and matrices took about the same time here. ',
    );
  });
  it('rotating a point: the matrix needs fewer operations, so a slower matrix gets the caveat', () => {
    const s = compareTimings(
      'Rotating a point',
      { nsPerOp: 4, arithmetic: 30 },
      { nsPerOp: 8, arithmetic: 15 },
    );
    expect(s).toMatch(
      /^Rotating a point: here matrices took 2\.0× as long as quaternions, although matrices need fewer/,
    );
  });
  it('says nothing for missing or broken times', () => {
    expect(compareTimings('X', quat(Number.NaN), mat(1))).toBe('');
    expect(compareTimings('X', quat(0), mat(1))).toBe('');
  });
});
