// Live timing, driven by a fake clock: chunks until the budget, pauses between chunks, results in
// ns per operation with units, stops when cancelled. The cases do what their labels say.
import { describe, expect, it } from 'vitest';
import { formatTime, timeCases, timedCases, type TimedCase } from '../../src/scenes/why-quaternions-timing';

describe('timeCases', () => {
  it('runs chunks until the budget and reports ns per operation', async () => {
    let clock = 0;
    let pauses = 0;
    const runs: number[] = [];
    const c: TimedCase = {
      id: 'compose-quat',
      label: 'x',
      run(n) {
        runs.push(n);
        clock += n * 1e-5; // 10 ns per op
        return n;
      },
    };
    const progress: number[] = [];
    const out = await timeCases([c], { now: () => clock, pause: async () => void pauses++, progress: (d) => progress.push(d.length) }, { chunk: 1000, budgetMs: 0.05, chunkMs: 0.001 });
    expect(out).toHaveLength(1);
    expect(out[0]!.operations).toBe(5000); // 1000 ops = 0.01 ms; five chunks reach 0.05 ms
    expect(out[0]!.nsPerOp).toBeCloseTo(10, 9);
    expect(runs).toEqual([1000, 1000, 1000, 1000, 1000, 1000]); // a warm-up, then five
    expect(pauses).toBe(6);
    expect(progress).toEqual([1]);
  });
  it('doubles a chunk that is too quick, so pauses stay few', async () => {
    let clock = 0;
    const runs: number[] = [];
    const c: TimedCase = { id: 'rotate-matrix', label: 'x', run: (n) => (runs.push(n), (clock += n * 1e-6), n) };
    const out = await timeCases([c], { now: () => clock, pause: async () => {} }, { chunk: 1000, budgetMs: 0.02, chunkMs: 0.0035 });
    // warm-up 1000; then 1000 (0.001 ms), 2000, then 4000s (0.004 ms: no more doubling) until 0.02 ms
    expect(runs).toEqual([1000, 1000, 2000, 4000, 4000, 4000, 4000, 4000]);
    expect(out[0]!.operations).toBe(23000);
    expect(out[0]!.nsPerOp).toBeCloseTo(1, 9);
  });
  it('returns nothing once cancelled', async () => {
    let clock = 0;
    const cases = timedCases().map((c) => ({ ...c, run: (n: number) => ((clock += 1), c.run(Math.min(n, 10))) }));
    const out = await timeCases(cases, { now: () => clock, pause: async () => {}, cancelled: () => true }, { chunk: 10, budgetMs: 5, chunkMs: 0 });
    expect(out).toEqual([]);
  });
  it('the four cases run and return finite numbers', () => {
    const cases = timedCases();
    expect(cases.map((c) => c.id)).toEqual(['compose-quat', 'compose-matrix', 'rotate-quat-fast', 'rotate-matrix']);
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
