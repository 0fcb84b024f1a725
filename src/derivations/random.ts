// A small seeded random generator, so "new values" and the tests draw reproducible inputs.
import type { Derivation, Inputs } from './types';

/** mulberry32: a fast 32-bit seeded generator returning numbers in [0, 1). */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Draws one set of inputs for derivation d, each uniform in its range, then normalized if d says so. */
export function drawInputs(d: Derivation, random: () => number): Inputs {
  const v: Record<string, number> = {};
  for (const input of d.inputs) v[input.name] = input.min + (input.max - input.min) * random();
  return d.normalizeInputs ? d.normalizeInputs(v) : v;
}
