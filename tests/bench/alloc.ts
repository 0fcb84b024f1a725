// Bytes allocated per call, measured in a child process started by run.ts with
//   node --expose-gc --min-semi-space-size=64 --max-semi-space-size=64 --import tsx alloc.ts
// Each kernel is first run until optimized, then: gc(), read the heap's used size, make ~1e6
// calls, read it again (code spaces left out: a late optimization is not an allocation by the
// call; the least of three windows is kept, as background work only ever adds). The young generation is 64 MB, so no scavenge runs inside the window (a GC
// observed there is reported and the window shrunk), and anything allocated is still counted.
// The same window around an empty pass is subtracted. Prints one JSON object on stdout.
import { PerformanceObserver, performance } from 'node:perf_hooks';
import { getHeapSpaceStatistics } from 'node:v8';
import { LIBRARIES, makeOperations, sink, type Library } from './cases';
import { N, rawInputs } from './inputs';

declare const gc: (() => void) | undefined;

/** What the parent reads: bytes per call by operation and library. */
export type AllocReport = Record<string, Record<Library, number | null>>;

if (typeof gc !== 'function')
  throw new Error('alloc.ts needs node --expose-gc (run it through `npm run bench`)');
const collect = gc;

const gcTimes: number[] = [];
const observer = new PerformanceObserver((list) => {
  for (const entry of list.getEntries()) gcTimes.push(entry.startTime);
});
observer.observe({ entryTypes: ['gc'] });
const tick = () => new Promise<void>((resolve) => setImmediate(resolve));

/** Bytes in use on the JS heap, leaving out the spaces that hold compiled code. */
function heapUsed(): number {
  let used = 0;
  for (const s of getHeapSpaceStatistics()) {
    if (!s.space_name.startsWith('code')) used += s.space_used_size;
  }
  return used;
}

/** Heap growth over `passes` passes of `kernel` (N calls each), and the window's time span. */
function window(kernel: () => void, passes: number): { bytes: number; start: number; end: number } {
  collect();
  collect();
  const start = performance.now();
  const before = heapUsed();
  for (let p = 0; p < passes; p++) kernel();
  const after = heapUsed();
  const end = performance.now();
  return { bytes: after - before, start, end };
}

/** Least bytes per call over three windows, or null when a GC ran inside every window tried. */
async function bytesPerCall(kernel: () => void): Promise<number | null> {
  for (let p = 0; p < 400; p++) kernel(); // warm up: measure the optimized code, not the interpreter
  for (const passes of [1024, 64, 8]) {
    let least = Infinity;
    for (let attempt = 0; attempt < 3; attempt++) {
      const w = window(kernel, passes);
      await tick(); // let the observer deliver this window's GC entries
      if (gcTimes.some((t) => t > w.start && t < w.end)) continue; // a scavenge hid allocations
      least = Math.min(least, w.bytes / (passes * N));
    }
    if (least < Infinity) return least;
  }
  return null;
}

async function main(): Promise<void> {
  const empty = () => {
    for (let i = 0; i < N; i++) sink[0]! += i;
  };
  const baseline = (await bytesPerCall(empty)) ?? 0;
  const report: AllocReport = {};
  for (const op of makeOperations(rawInputs())) {
    const row = {} as Record<Library, number | null>;
    for (const lib of LIBRARIES) {
      const b = await bytesPerCall(op.sides[lib].kernel);
      row[lib] = b === null ? null : Math.max(0, b - baseline);
    }
    report[op.name] = row;
  }
  observer.disconnect();
  process.stdout.write(JSON.stringify({ report, sink: sink[0] }) + '\n');
}

await main();
