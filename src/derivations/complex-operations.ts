// "Complex Operations": multiplication and conjugation of complex numbers, line by line.
// Values are complex numbers as tuples [re, im]; i and i² are computed with src/math/complex.
import * as C from '../math/complex';
import { CI, C1, chain, csum, ct, cterm, edge, inputs, num, productByParts } from './helpers';
import type { Derivation, Inputs } from './types';

const NAMES2 = ['a1', 'b1', 'a2', 'b2'] as const;
const p1 = (v: Inputs): C.Complex => C.complex(num(v, 'a1'), num(v, 'b1'));
const p2 = (v: Inputs): C.Complex => C.complex(num(v, 'a2'), num(v, 'b2'));
/** i² computed as i·i, so a line that still says i² is evaluated as the product, not as −1. */
const iSquared = (): C.Complex => C.multiply(CI, CI);
/** a1a2 + a1b2 i + b1a2 i + b1b2 i², the product multiplied out, with the value of i² given. */
const expanded = ({ a1, b1, a2, b2 }: Inputs, i2: C.Complex): C.Complex =>
  csum(cterm(a1 * a2, C1), cterm(a1 * b2, CI), cterm(b1 * a2, CI), cterm(b1 * b2, i2));

/** (a1 + b1 i)(a2 + b2 i) = (a1a2 − b1b2) + (a1b2 + b1a2)i ("Complex Operations": multiplication). */
export const complexMultiplication: Derivation = {
  id: 'complex-multiplication',
  title: 'Multiplying complex numbers',
  slide: 'Complex Operations',
  inputs: inputs(-3, 3, ['a1', 'a_1'], ['b1', 'b_1'], ['a2', 'a_2'], ['b2', 'b_2']),
  steps: chain(
    (v) => ct(C.multiply(p1(v), p2(v))),
    [
      {
        id: 'expand',
        name: 'a₁a₂ + a₁b₂i + b₁a₂i + b₁b₂i²',
        tex: '(a_1 + b_1i)(a_2 + b_2i) = \\hl{a_1a_2 + a_1b_2i + b_1a_2i + b_1b_2i^2}',
        why: 'multiply out: each term of the first factor times each term of the second',
        value: (v) => ct(expanded(v, iSquared())),
      },
      {
        id: 'i-squared',
        name: 'a₁a₂ + a₁b₂i + b₁a₂i + b₁b₂(−1)',
        tex: '= a_1a_2 + a_1b_2i + b_1a_2i + b_1b_2\\hl{(-1)}',
        why: '$i^2 = -1$',
        value: (v) => ct(expanded(v, C.complex(-1, 0))),
      },
      {
        id: 'collect',
        name: '(a₁a₂ − b₁b₂) + (a₁b₂ + b₁a₂)i',
        tex: '= \\hl{(a_1a_2 - b_1b_2) + (a_1b_2 + b_1a_2)i}',
        why: 'collect the real terms and the $i$ terms',
        value: (v) => ct(productByParts(v)),
      },
    ],
    '(a₁ + b₁i)(a₂ + b₂i)',
  ),
  edgeNames: ['p₁ = p₂ = 0', 'both real', 'both imaginary', 'p₂ = 0', 'p₂ = p₁*'],
  edges: [
    edge(NAMES2, {}),
    edge(NAMES2, { a1: 1.5, a2: -2 }),
    edge(NAMES2, { b1: 1.5, b2: -2 }),
    edge(NAMES2, { a1: 0.5, b1: -1.25 }),
    edge(NAMES2, { a1: 2, b1: 1, a2: 2, b2: -1 }),
  ],
};

/** (a + bi)* = a − bi and (a + bi)(a + bi)* = a² + b² ("Complex Operations": conjugation). */
export const complexConjugation: Derivation = {
  id: 'complex-conjugation',
  title: 'The complex conjugate',
  slide: 'Complex Operations',
  inputs: inputs(-3, 3, ['a', 'a'], ['b', 'b']),
  steps: chain(
    (v) => ct(C.conjugate(C.complex(num(v, 'a'), num(v, 'b')))),
    [
      {
        id: 'definition',
        name: 'a − bi',
        tex: '(a + bi)^* = \\hl{a - bi}',
        why: 'conjugation flips the sign of the imaginary part',
        value: (v) => ct(csum(cterm(num(v, 'a'), C1), cterm(-num(v, 'b'), CI))),
      },
      {
        id: 'product',
        name: '(a + bi)(a − bi)',
        fromName: '(a + bi)(a + bi)*',
        tex: '(a + bi)(a + bi)^* = (a + bi)\\hl{(a - bi)}',
        why: 'substitute the conjugate',
        from: (v) => {
          const p = C.complex(num(v, 'a'), num(v, 'b'));
          return ct(C.multiply(p, C.conjugate(p)));
        },
        value: (v) => {
          const { a, b } = v;
          return ct(
            C.multiply(csum(cterm(a, C1), cterm(b, CI)), csum(cterm(a, C1), cterm(-b, CI))),
          );
        },
      },
      {
        id: 'multiply',
        name: '(aa − b(−b)) + (ab + (−b)a)i',
        tex: '= \\hl{(aa - b(-b)) + (ab + (-b)a)i}',
        why: 'the multiplication rule with $a_1 = a,\\ b_1 = b,\\ a_2 = a,\\ b_2 = -b$',
        value: (v) => {
          const { a, b } = v;
          return ct(csum(cterm(a * a - b * -b, C1), cterm(a * b + -b * a, CI)));
        },
      },
      {
        id: 'simplify',
        name: 'a² + b²',
        tex: '= \\hl{a^2 + b^2}',
        why: '$ab - ba = 0$: the product is real, the squared distance from $0$',
        value: (v) => {
          const { a, b } = v;
          return ct(cterm(a ** 2 + b ** 2, C1));
        },
      },
    ],
    '(a + bi)*',
  ),
  edgeNames: ['a = b = 0', 'b = 0', 'a = 0'],
  edges: [edge(['a', 'b'], {}), edge(['a', 'b'], { a: 2 }), edge(['a', 'b'], { b: -1.5 })],
};
