// "Exponential Solution" and "Interpolation Hack": a step r with rⁿ = q, so that applying r n times
// applies q. Values are quaternions as tuples [w, x, y, z].
import * as I from '../math/interpolation';
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { pq, vecEdge, vecIn, vecInputs, withUnitVec } from './action-common';
import { chain, qmul, qt, WXYZ } from './helpers';
import type { Derivation, InputSpec, Inputs } from './types';

const theta = (v: Inputs): number => v['theta'] ?? 0;
const n = (v: Inputs): number => v['n'] ?? 1;
const axis = (v: Inputs): V.Vec3 => vecIn(v, 'v');
/** The whole rotation q = (cos θ, v sin θ). */
const q = (v: Inputs): Q.Quat => pq(Math.cos(theta(v)), V.scale(axis(v), Math.sin(theta(v))));
const P = (v: Inputs): Q.Quat => Q.fromVector(vecIn(v, 'p'));
/** r · r ⋯ r (n copies) p r⁻¹ ⋯ r⁻¹ (n copies), multiplied left to right as written. */
function nCopies(r: Q.Quat, count: number, p: Q.Quat): Q.Quat {
  const rInv = Q.inverse(r);
  const factors = [...Array<Q.Quat>(count).fill(r), p, ...Array<Q.Quat>(count).fill(rInv)];
  return qmul(...factors);
}
/** aⁿ by repeated squaring (a different order of products from nCopies). */
function power(a: Q.Quat, count: number): Q.Quat {
  let result = Q.IDENTITY;
  let base = a;
  for (let k = count; k > 0; k >>= 1) {
    if (k & 1) result = Q.multiply(result, base);
    base = Q.multiply(base, base);
  }
  return result;
}
const sandwich = (v: Inputs): number[] => qt(qmul(q(v), P(v), Q.inverse(q(v))));
/** r = (cos θ/n, v sin θ/n), as the hack writes it. */
const hackR = (v: Inputs): Q.Quat =>
  pq(Math.cos(theta(v) / n(v)), V.scale(axis(v), Math.sin(theta(v) / n(v))));
const rootR = (v: Inputs): Q.Quat => I.nthRoot(q(v), n(v));

const INPUTS: InputSpec[] = [
  { name: 'theta', tex: '\\theta', min: -Math.PI, max: Math.PI },
  ...vecInputs('v', '\\vec{v}'),
  { name: 'n', tex: 'n', min: 1, max: 12 },
  ...vecInputs('p', '\\vec{p}', -2, 2),
];
/** v a unit vector, n a whole number of steps (at least 1). */
const normalizeInputs = (v: Inputs): Record<string, number> => ({
  ...withUnitVec(v, 'v'),
  n: Math.max(1, Math.round(n(v))),
});
const EDGES = [
  { theta: 0, ...vecEdge('v', 0, 0, 1), n: 4, ...vecEdge('p', 1, 0, 0) },
  { theta: Math.PI / 2, ...vecEdge('v', 0, 0, 1), n: 1, ...vecEdge('p', 1, 0, 0) },
  { theta: Math.PI, ...vecEdge('v', 0, 1, 0), n: 3, ...vecEdge('p', 1, 1, 0) },
  { theta: -Math.PI, ...vecEdge('v', 1, 0, 0), n: 2, ...vecEdge('p', 0, 1, 0) },
  { theta: 1, ...vecEdge('v', 0.6, 0, 0.8), n: 100, ...vecEdge('p', 0, 0, 0) },
];
const COPIES_TEX =
  '\\underbrace{rrrr \\dots rrr}_{n \\text{ copies}} p \\underbrace{r^{-1} r^{-1} r^{-1} r^{-1} \\dots r^{-1} r^{-1} r^{-1}}_{n \\text{ copies}} = qpq^{-1}';

/** rⁿ p (r⁻¹)ⁿ = q p q⁻¹ with r = ⁿ√q ("Exponential Solution"). */
export const exponentialSolution: Derivation = {
  id: 'exponential-solution',
  title: 'The exponential solution: r = ⁿ√q',
  slide: 'Exponential Solution',
  components: WXYZ,
  inputs: INPUTS,
  normalizeInputs,
  steps: [
    {
      id: 'n-copies',
      sides: ['r…r p r⁻¹…r⁻¹, n copies each', 'qpq⁻¹'],
      tex: COPIES_TEX,
      why: 'what we want: $n$ applications of $r$ add up to $q$ (here with $r = \\sqrt[n]{q}$)',
      check: (v) => [qt(nCopies(rootR(v), n(v), P(v))), sandwich(v)],
    },
    {
      id: 'powers',
      sides: ['rⁿp(r⁻¹)ⁿ', 'qpq⁻¹'],
      tex: 'r^n p (r^{-1})^n = qpq^{-1}',
      why: 'associativity: group the $n$ copies into powers',
      check: (v) => [
        qt(qmul(power(rootR(v), n(v)), P(v), power(Q.inverse(rootR(v)), n(v)))),
        sandwich(v),
      ],
    },
    {
      id: 'root',
      sides: ['rⁿ for r = ⁿ√q', 'q'],
      tex: 'r = \\sqrt[n]{q}',
      why: 'it is enough that $r^n = q$, since then $(r^{-1})^n = (r^n)^{-1} = q^{-1}$',
      check: (v) => [qt(power(rootR(v), n(v))), qt(q(v))],
    },
    {
      id: 'exp-log',
      sides: ['ⁿ√q and exp(log q / n)', 'exp(log q / n) and (cos θ/n, v sin θ/n)'],
      tex: '\\sqrt[n]{q} = \\exp\\left(\\tfrac{1}{n} \\log q\\right) = \\left(\\cos \\frac{\\theta}{n}, \\vec{v} \\sin \\frac{\\theta}{n}\\right)',
      why: 'the "messy" part: $\\log q = (0, \\theta\\vec v)$ for a unit $q$ with $-\\pi \\leq \\theta \\leq \\pi$',
      check: (v) => {
        const viaLog = I.exp(Q.scale(I.log(q(v)), 1 / n(v)));
        return [
          [...qt(rootR(v)), ...qt(viaLog)],
          [...qt(viaLog), ...qt(hackR(v))],
        ];
      },
    },
  ],
  edgeNames: ['θ = 0', 'n = 1', 'θ = π', 'θ = −π', 'n = 100, p = 0'],
  edges: EDGES,
};

/** r = (cos θ/n, v sin θ/n) gives rⁿ = q, without roots ("Interpolation Hack"). */
export const interpolationHack: Derivation = {
  id: 'interpolation-hack',
  title: 'The interpolation hack: r = (cos θ/n, v sin θ/n)',
  slide: 'Interpolation Hack',
  components: WXYZ,
  inputs: INPUTS,
  normalizeInputs,
  steps: [
    {
      id: 'r',
      sides: ['(cos θ/n, v sin θ/n) and |r|²', '1/n of q’s turn and 1'],
      tex: 'r = \\left(\\cos \\frac{\\theta}{n}, \\vec{v} \\sin \\frac{\\theta}{n} \\right)',
      why: 'a unit quaternion with the same axis and $1/n$ of the angle; it needs $\\theta$, from trig. functions or tables',
      components: ['w', 'x', 'y', 'z', '|r|²'],
      check: (v) => [
        [...qt(hackR(v)), Q.squaredNorm(hackR(v))],
        [...qt(I.nStep(q(v), n(v))), 1],
      ],
    },
    ...chain(
      (v) => qt(power(hackR(v), n(v))),
      [
        {
          id: 'de-moivre',
          name: '(cos n(θ/n), v sin n(θ/n))',
          tex: 'r^n = \\left(\\cos \\hl{n}\\frac{\\theta}{n}, \\vec{v} \\sin \\hl{n}\\frac{\\theta}{n} \\right)',
          why: 'powers of $(\\cos\\phi, \\vec v\\sin\\phi)$ add angles, as for complex numbers, since $\\vec v\\vec v = -1$',
          value: (v) =>
            qt(
              pq(
                Math.cos(n(v) * (theta(v) / n(v))),
                V.scale(axis(v), Math.sin(n(v) * (theta(v) / n(v)))),
              ),
            ),
        },
        {
          id: 'q',
          name: '(cos θ, v sin θ) = q',
          tex: '= (\\cos \\theta, \\vec{v} \\sin \\theta) = q',
          why: '$n \\cdot \\theta/n = \\theta$',
          value: (v) => qt(q(v)),
        },
      ],
      'rⁿ',
    ),
    {
      id: 'n-copies',
      sides: ['r…r p r⁻¹…r⁻¹, n copies each', 'qpq⁻¹'],
      tex: COPIES_TEX,
      why: "so applying $r$ $n$ times applies $q$: we're done",
      check: (v) => [qt(nCopies(hackR(v), n(v), P(v))), sandwich(v)],
    },
  ],
  edgeNames: ['θ = 0', 'n = 1', 'θ = π', 'θ = −π', 'n = 100, p = 0'],
  edges: EDGES,
};
