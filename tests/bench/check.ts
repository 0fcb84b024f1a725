// The cross-check run before timing: the three libraries must compute the same results from
// the same inputs, or the benchmark would not compare like with like.
import { LIBRARIES, makeOperations } from './cases';
import { N, type RawInputs } from './inputs';

/**
 * Runs every kernel once on fresh inputs and checks the three libraries agree (to Float32
 * precision), so the timings compare the same computation. Returns the problems found.
 */
export function crossCheck(raw: RawInputs): string[] {
  const problems: string[] = [];
  for (const op of makeOperations(raw)) {
    for (const lib of LIBRARIES) op.sides[lib].kernel();
    for (let i = 0; i < N; i++) {
      const ours = op.sides.ours.result(i);
      for (const peer of ['gl-matrix', 'three.js'] as const) {
        const theirs = op.sides[peer].result(i);
        const err = (s: number) => Math.max(...ours.map((c, j) => Math.abs(c - s * theirs[j]!)));
        const e = op.signFree ? Math.min(err(1), err(-1)) : err(1);
        if (!(e <= 2e-6)) {
          problems.push(
            `${op.name} #${i}: ours ${ours.join(', ')} vs ${peer} ${theirs.join(', ')}`,
          );
          break;
        }
      }
      if (problems.length > 0 && problems.at(-1)!.startsWith(op.name)) break;
    }
  }
  return problems;
}
