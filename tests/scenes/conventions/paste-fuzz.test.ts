// Fuzz: parsePaste never throws and never returns NaN or ±Infinity anywhere in its result, for
// random text, mutations of every fixture, and numbers at the ends of the double range.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parsePaste } from '../../../src/scenes/conventions/paste';
import { SEED } from '../../support/close';
import { BAD_PASTES, BARE_FIXTURES, FIXTURES } from './fixtures';

/** Every number in a result, however deep: all must be finite. */
function numbers(value: unknown, out: number[] = []): number[] {
  if (typeof value === 'number') out.push(value);
  else if (value !== null && typeof value === 'object')
    for (const v of Object.values(value)) numbers(v, out);
  return out;
}

/** Every { length, lengthText } in a result, however deep: a non-zero length is never written 0. */
function sizes(value: unknown, out: { length: number; lengthText: string }[] = []) {
  if (value !== null && typeof value === 'object') {
    if ('lengthText' in value) out.push(value as { length: number; lengthText: string });
    for (const v of Object.values(value)) sizes(v, out);
  }
  return out;
}

/** parsePaste's promise for one text: no throw, every number finite, failures placed and explained. */
function check(text: string): void {
  const r = parsePaste(text);
  const bad = numbers(r).filter((x) => !Number.isFinite(x));
  if (bad.length > 0)
    throw new Error(`${JSON.stringify(text)} gave ${bad.join(', ')}: ${JSON.stringify(r)}`);
  for (const s of sizes(r))
    if (s.length !== 0 && /^[−-]?0$/.test(s.lengthText))
      throw new Error(`${JSON.stringify(text)}: |q| = ${s.length} written ${s.lengthText}`);
  if (!r.ok) {
    expect(r.message).toMatch(/^Expected /);
    expect(r.at).toBeGreaterThanOrEqual(0);
    expect(r.at).toBeLessThanOrEqual(text.length);
  }
}

const SEEDS = [
  ...FIXTURES.map((f) => f.text),
  ...BARE_FIXTURES.map((f) => f.text),
  ...BAD_PASTES.map((b) => b.text),
];

/** A fixture with characters deleted, inserted or swapped. */
const mutated = fc
  .tuple(
    fc.constantFrom(...SEEDS),
    fc.array(
      fc.tuple(
        fc.nat(),
        fc.nat(),
        fc.constantFrom('del', 'ins', 'swap'),
        fc.string({ minLength: 1, maxLength: 3 }),
      ),
      { minLength: 1, maxLength: 6 },
    ),
  )
  .map(([text, edits]) =>
    edits.reduce((t, [i, j, op, s]) => {
      const a = t.length === 0 ? 0 : i % t.length;
      if (op === 'del') return t.slice(0, a) + t.slice(a + 1);
      if (op === 'ins') return t.slice(0, a) + s + t.slice(a);
      const b = t.length === 0 ? 0 : j % t.length;
      const c = [...t];
      [c[a], c[b]] = [c[b]!, c[a]!];
      return c.join('');
    }, text),
  );

const EXTREME = [
  '1e308',
  '-1e308',
  '1.7976931348623157e308',
  '1e-320',
  '5e-324',
  '1e400',
  '-1e400',
  '0',
  '1e-300',
  '2e308*pi',
];

/** A fixture with each of its numbers replaced by an extreme one. */
const extreme = fc
  .tuple(fc.constantFrom(...SEEDS), fc.infiniteStream(fc.constantFrom(...EXTREME)))
  .map(([text, values]) => text.replace(/\d+(\.\d+)?/g, () => values.next().value as string));

describe('parsePaste fuzz', () => {
  it('survives random text', () => {
    fc.assert(fc.property(fc.string({ maxLength: 80 }), check), { seed: SEED, numRuns: 2000 });
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 40 }), check), {
      seed: SEED,
      numRuns: 1000,
    });
  });

  it("survives random text built from the pastes' own characters", () => {
    const alphabet = [...new Set(SEEDS.join(''))];
    fc.assert(
      fc.property(
        fc.array(fc.constantFrom(...alphabet), { maxLength: 60 }).map((a) => a.join('')),
        check,
      ),
      { seed: SEED, numRuns: 2000 },
    );
  });

  it('survives mutations of every fixture', () => {
    fc.assert(fc.property(mutated, check), { seed: SEED, numRuns: 4000 });
  });

  it('survives huge and tiny numbers in every fixture', () => {
    fc.assert(fc.property(extreme, check), { seed: SEED, numRuns: 2000 });
    for (const text of SEEDS) for (const x of EXTREME) check(text.replace(/\d+(\.\d+)?/g, x));
  });
});
