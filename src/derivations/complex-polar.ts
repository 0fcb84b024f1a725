// "Polar Multiplication" (r3 = r1 r2) and "What about Theta?" (θ3 = θ1 + θ2, with the atan2
// caveat of Erratum 9). p1 = a1 + b1 i, p2 = a2 + b2 i, p3 = p1 p2 = a3 + b3 i.
import * as C from '../math/complex';
import { chain, ct, edge, inputs, num, productByParts } from './helpers';
import type { Assumption, Derivation, Inputs } from './types';

const NAMES = ['a1', 'b1', 'a2', 'b2'] as const;
const p1 = (v: Inputs): C.Complex => C.complex(num(v, 'a1'), num(v, 'b1'));
const p2 = (v: Inputs): C.Complex => C.complex(num(v, 'a2'), num(v, 'b2'));
/** p3 = p1 p2, computed with src/math/complex. */
const p3 = (v: Inputs): C.Complex => C.multiply(p1(v), p2(v));
const inputSpecs = inputs(-2, 2, ['a1', 'a_1'], ['b1', 'b_1'], ['a2', 'a_2'], ['b2', 'b_2']);
/** Where the slides assume things away: a zero factor, a1 = 0, a2 = 0, a3 = 0, a < 0, b = 0. */
const edges = [
  edge(NAMES, { a2: 1.5, b2: -0.5 }), // p1 = 0: no angle at all
  edge(NAMES, { a1: 1, b1: 1, a2: 1, b2: 1 }), // a3 = 0: p3 on the imaginary axis
  edge(NAMES, { a1: 0, b1: 1.5, a2: 0.5, b2: 1 }), // a1 = 0, so a1a2 = 0
  edge(NAMES, { a1: 1, b1: -0.5, a2: 0, b2: -2 }), // a2 = 0
  edge(NAMES, { a1: -1, b1: 0.5, a2: 1.5, b2: 1 }), // a1 < 0: arctan(b/a) is off by π
  edge(NAMES, { a1: -1.5, b1: -1, a2: -0.5, b2: 2 }), // a1, a2 < 0
  edge(NAMES, { a1: 2, b1: 0, a2: -1, b2: 0 }), // both real
  edge(NAMES, { a1: -1, b1: 1e-12, a2: -1, b2: 1e-12 }), // θ1, θ2 near π: the sum wraps past 2π
];

/** r3 = r1 r2: the moduli multiply ("Polar Multiplication", both slides). */
export const polarMultiplication: Derivation = {
  id: 'polar-multiplication',
  title: 'Lengths multiply: $r_3 = r_1 r_2$',
  slide: 'Polar Multiplication',
  inputs: inputSpecs,
  steps: [
    ...chain(
      (v) => ct(p3(v)),
      [
        {
          id: 'product',
          name: '(a₁a₂ − b₁b₂) + (a₁b₂ + b₁a₂)i',
          tex: 'p_3 = p_1p_2 = (a_1 + b_1i)(a_2 + b_2i) = \\hl{(a_1a_2 - b_1b_2) + (a_1b_2 + b_1a_2)i}',
          why: 'multiply (Complex Operations); so $a_3 = a_1a_2 - b_1b_2,\\ b_3 = a_1b_2 + b_1a_2$',
          value: (v) => ct(productByParts(v)),
        },
      ],
      'p₁p₂',
    ),
    ...chain(
      (v) => C.modulus(p3(v)),
      [
        {
          id: 'r3',
          name: '√(a₃² + b₃²)',
          tex: 'r_3 = \\hl{\\sqrt{a_3^2 + b_3^2}}',
          why: 'the length of $p_3$ (Spatial Interpretation)',
          value: (v) => {
            const { re: a3, im: b3 } = p3(v);
            return Math.sqrt(a3 ** 2 + b3 ** 2);
          },
        },
        {
          id: 'substitute',
          name: '√((a₁a₂ − b₁b₂)² + (a₁b₂ + b₁a₂)²)',
          tex: '= \\sqrt{(\\hl{a_1a_2 - b_1b_2})^2 + (\\hl{a_1b_2 + b_1a_2})^2}',
          why: 'substitute $a_3$ and $b_3$',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt((a1 * a2 - b1 * b2) ** 2 + (a1 * b2 + b1 * a2) ** 2);
          },
        },
        {
          id: 'expand',
          name: '√(a₁²a₂² − 2a₁a₂b₁b₂ + … + a₂²b₁²)',
          tex: '= \\sqrt{\\hl{a_1^2a_2^2 - 2a_1a_2b_1b_2 + b_1^2b_2^2 + a_1^2b_2^2 + 2a_1a_2b_1b_2 + a_2^2b_1^2}}',
          why: 'expand both squares',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt(
              a1 ** 2 * a2 ** 2 -
                2 * a1 * a2 * b1 * b2 +
                b1 ** 2 * b2 ** 2 +
                a1 ** 2 * b2 ** 2 +
                2 * a1 * a2 * b1 * b2 +
                a2 ** 2 * b1 ** 2,
            );
          },
        },
        {
          id: 'cancel',
          name: '√(a₁²a₂² + b₁²b₂² + a₁²b₂² + a₂²b₁²)',
          tex: '= \\sqrt{a_1^2a_2^2 + b_1^2b_2^2 + a_1^2b_2^2 + a_2^2b_1^2}',
          why: 'the $\\mp 2a_1a_2b_1b_2$ terms cancel',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt(
              a1 ** 2 * a2 ** 2 + b1 ** 2 * b2 ** 2 + a1 ** 2 * b2 ** 2 + a2 ** 2 * b1 ** 2,
            );
          },
        },
        {
          id: 'reorder',
          name: '√(a₁²a₂² + a₁²b₂² + b₁²a₂² + b₂²b₁²)',
          tex: '= \\sqrt{a_1^2a_2^2 + \\hl{a_1^2b_2^2 + b_1^2a_2^2} + b_2^2b_1^2}',
          why: 'reorder: the $a_1^2$ terms first, then the $b_1^2$ terms',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt(
              a1 ** 2 * a2 ** 2 + a1 ** 2 * b2 ** 2 + b1 ** 2 * a2 ** 2 + b2 ** 2 * b1 ** 2,
            );
          },
        },
        {
          id: 'factor-each',
          name: '√(a₁²(a₂² + b₂²) + b₁²(a₂² + b₂²))',
          tex: '= \\sqrt{\\hl{a_1^2(a_2^2 + b_2^2) + b_1^2(a_2^2 + b_2^2)}}',
          why: 'factor $a_1^2$ out of the first pair, $b_1^2$ out of the second',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt(a1 ** 2 * (a2 ** 2 + b2 ** 2) + b1 ** 2 * (a2 ** 2 + b2 ** 2));
          },
        },
        {
          id: 'factor',
          name: '√((a₁² + b₁²)(a₂² + b₂²))',
          tex: '= \\sqrt{\\hl{(a_1^2 + b_1^2)(a_2^2 + b_2^2)}}',
          why: 'factor out the common $(a_2^2 + b_2^2)$',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt((a1 ** 2 + b1 ** 2) * (a2 ** 2 + b2 ** 2));
          },
        },
        {
          id: 'split-root',
          name: '√(a₁² + b₁²)·√(a₂² + b₂²)',
          tex: '= \\hl{\\sqrt{(a_1^2 + b_1^2)}\\sqrt{(a_2^2 + b_2^2)}}',
          why: '$\\sqrt{xy} = \\sqrt{x}\\sqrt{y}$ for $x, y \\geq 0$',
          value: (v) => {
            const { a1, b1, a2, b2 } = v;
            return Math.sqrt(a1 ** 2 + b1 ** 2) * Math.sqrt(a2 ** 2 + b2 ** 2);
          },
        },
        {
          id: 'r1r2',
          tex: '= \\hl{r_1r_2}',
          why: '$r = \\sqrt{a^2 + b^2}$ for $p_1$ and $p_2$',
          value: (v) => C.modulus(p1(v)) * C.modulus(p2(v)),
          name: 'r₁r₂',
        },
      ],
      'r₃',
    ),
  ],
  edgeNames: [
    'p₁ = p₂ = 0',
    'p₁ = 0',
    'a₃ = 0',
    'a₁ = 0',
    'a₂ = 0',
    'a₁ < 0',
    'a₁, a₂ < 0',
    'both real',
    'θ₁, θ₂ near π',
  ],
  edges: [edge(NAMES, {}), ...edges],
};

// ---- "What about Theta?" ----
// The slide writes θ = arctan(b/a) on every line and ends with arctan(tan(θ1 + θ2)) = θ1 + θ2. The
// correct version takes θ = atan2(b, a), works with tangents (tan θ = b/a holds in every quadrant),
// and lets the signs of a3 and b3 settle the multiple of π that equal tangents leave open.

const a3NonZero: Assumption = {
  tex: 'a_3 = a_1a_2 - b_1b_2 \\neq 0',
  holds: (v) => p3(v).re !== 0,
};
const bothNonZero: Assumption = {
  tex: 'a_1a_2 \\neq 0,\\ a_3 \\neq 0',
  holds: (v) => num(v, 'a1') * num(v, 'a2') !== 0 && a3NonZero.holds(v),
};
/** θ = atan2(b, a): the angle of a point, right in every quadrant (Erratum 9). */
const theta = (p: C.Complex): number => C.argument(p);
/** The slide's angle of a point, arctan(b/a): off by π where a < 0. */
const slideTheta = (p: C.Complex): number => Math.atan(p.im / p.re);
const thetaSum = (v: Inputs): number => theta(p1(v)) + theta(p2(v));

/** θ3 = θ1 + θ2 (mod 2π): the angles add ("What about Theta?", with Erratum 9). */
export const whatAboutTheta: Derivation = {
  id: 'what-about-theta',
  title: 'Angles add: $\\theta_3 = \\theta_1 + \\theta_2$',
  slide: 'What about Theta?',
  inputs: inputSpecs,
  steps: chain(
    (v) => theta(p3(v)),
    [
      {
        id: 'start',
        name: 'atan2(b₃, a₃)',
        tex: '\\theta_3 = \\hl{\\operatorname{atan2}(b_3, a_3)}',
        why: 'the angle of $p_3$; $\\operatorname{atan2}$ reads the quadrant from the signs of $a_3$ and $b_3$, where $\\arctan(b_3/a_3)$ sees only $b_3/a_3$',
        compare: 'angle',
        value: (v) => Math.atan2(p3(v).im, p3(v).re),
        slide: {
          name: 'arctan(b/a) of p₁, p₂, p₃',
          number: 9,
          slideTex:
            '\\theta = \\hl{\\arctan\\left(\\frac{b}{a}\\right)} \\text{ for } p_1,\\ p_2 \\text{ and } p_3',
          why: 'the angle of each point, as the slide writes it: right only for $a > 0$',
          note:
            'The slide has $\\theta = \\arctan(b/a)$, which is off by $\\pi$ whenever $a < 0$ (and it divides by ' +
            '$a_1a_2$, so needs $a_1a_2 \\neq 0$); correct is $\\theta = \\operatorname{atan2}(b, a)$, and then ' +
            '$\\theta_3 = \\theta_1 + \\theta_2$ holds modulo $2\\pi$.',
          // The slide's angles of p1, p2, p3 against the points' true angles: they differ by π where a < 0.
          from: (v) => [p1(v), p2(v), p3(v)].map(theta),
          fromName: 'θ₁, θ₂, θ₃ by atan2',
          value: (v) => [p1(v), p2(v), p3(v)].map(slideTheta),
        },
      },
      {
        id: 'tangent',
        name: '(a₁b₂ + a₂b₁)/(a₁a₂ − b₁b₂)',
        fromName: 'tan θ₃',
        tex: '\\tan\\theta_3 = \\hl{\\frac{b_3}{a_3}} = \\frac{\\hl{a_1b_2 + a_2b_1}}{\\hl{a_1a_2 - b_1b_2}}',
        why: '$\\tan\\theta = b/a$ in every quadrant ($\\tan$ repeats every $\\pi$); substitute $a_3$ and $b_3$ (Polar Multiplication)',
        from: (v) => Math.tan(theta(p3(v))),
        assumes: a3NonZero,
        value: (v) => {
          const { a1, b1, a2, b2 } = v;
          return (a1 * b2 + a2 * b1) / (a1 * a2 - b1 * b2);
        },
      },
      {
        id: 'divide',
        name: 'the fraction with top and bottom over a₁a₂',
        tex:
          '= \\frac{\\hl{\\frac{a_1b_2}{a_1a_2}} + \\hl{\\frac{a_2b_1}{a_1a_2}}}' +
          '{\\hl{\\frac{a_1a_2}{a_1a_2}} - \\hl{\\frac{b_1b_2}{a_1a_2}}}',
        why: 'divide top and bottom by $a_1a_2$, which must not be $0$',
        assumes: bothNonZero,
        value: (v) => {
          const { a1, b1, a2, b2 } = v;
          const d = a1 * a2;
          return ((a1 * b2) / d + (a2 * b1) / d) / ((a1 * a2) / d - (b1 * b2) / d);
        },
      },
      {
        id: 'cancel',
        name: '(b₂/a₂ + b₁/a₁)/(1 − (b₁/a₁)(b₂/a₂))',
        tex: '= \\frac{\\hl{\\frac{b_2}{a_2}} + \\hl{\\frac{b_1}{a_1}}}{\\hl{1} - \\hl{\\frac{b_1}{a_1} \\frac{b_2}{a_2}}}',
        why: 'cancel $a_1$ or $a_2$ in each fraction',
        assumes: bothNonZero,
        value: (v) => {
          const { a1, b1, a2, b2 } = v;
          return (b2 / a2 + b1 / a1) / (1 - (b1 / a1) * (b2 / a2));
        },
      },
      {
        id: 'tangents',
        name: '(tan θ₁ + tan θ₂)/(1 − tan θ₁ tan θ₂)',
        tex: '= \\frac{\\hl{\\tan\\theta_1} + \\hl{\\tan\\theta_2}}{1 - \\hl{\\tan\\theta_1 \\tan\\theta_2}}',
        why: '$\\tan\\theta = b/a$ for $p_1$ and $p_2$ too',
        assumes: bothNonZero,
        value: (v) => {
          const t1 = Math.tan(theta(p1(v)));
          const t2 = Math.tan(theta(p2(v)));
          return (t1 + t2) / (1 - t1 * t2);
        },
      },
      {
        id: 'addition',
        name: 'tan(θ₁ + θ₂)',
        tex: '= \\hl{\\tan(\\theta_1 + \\theta_2)}',
        why: 'the tangent addition formula; equal tangents still leave $\\theta_3 = \\theta_1 + \\theta_2 + k\\pi$ open',
        assumes: bothNonZero,
        value: (v) => Math.tan(thetaSum(v)),
      },
      {
        id: 'polar',
        name: 'r₁r₂(cos(θ₁ + θ₂) + i sin(θ₁ + θ₂))',
        fromName: 'p₃',
        tex: 'p_3 = \\hl{r_1r_2\\bigl(\\cos(\\theta_1 + \\theta_2) + i\\sin(\\theta_1 + \\theta_2)\\bigr)}',
        why:
          'with $a = r\\cos\\theta,\\ b = r\\sin\\theta$: $a_3 = a_1a_2 - b_1b_2 = r_1r_2\\cos(\\theta_1 + \\theta_2)$ and ' +
          '$b_3 = r_1r_2\\sin(\\theta_1 + \\theta_2)$ (cosine and sine addition formulas)',
        from: (v) => ct(p3(v)),
        value: (v) => {
          const r = C.modulus(p1(v)) * C.modulus(p2(v));
          return [r * Math.cos(thetaSum(v)), r * Math.sin(thetaSum(v))];
        },
      },
      {
        id: 'sum',
        name: 'θ₁ + θ₂',
        fromName: 'θ₃ = atan2(b₃, a₃)',
        tex: '\\theta_3 = \\operatorname{atan2}(b_3, a_3) = \\hl{\\theta_1 + \\theta_2} \\pmod{2\\pi}',
        why: '$r_1r_2 > 0$, so $a_3$ and $b_3$ have the signs of $\\cos$ and $\\sin$ of $\\theta_1 + \\theta_2$: that settles $k$, up to whole turns',
        compare: 'angle',
        assumes: {
          tex: 'p_1 \\neq 0,\\ p_2 \\neq 0',
          holds: (v) => C.modulus(p1(v)) > 0 && C.modulus(p2(v)) > 0,
        },
        from: (v) => theta(p3(v)),
        value: thetaSum,
        slide: {
          name: 'θ₁ + θ₂',
          fromName: 'arctan(tan(θ₁ + θ₂))',
          number: 9,
          slideTex:
            '\\theta_3 = \\arctan(\\tan(\\theta_1 + \\theta_2)) = \\hl{\\theta_1 + \\theta_2}',
          why: 'the slide takes $\\arctan(\\tan x) = x$, true only for $|x| < \\pi/2$',
          note:
            'The slide ends with $\\arctan(\\tan(\\theta_1 + \\theta_2)) = \\theta_1 + \\theta_2$, but $\\arctan$ only ' +
            'returns angles in $(-\\pi/2, \\pi/2)$, so this loses $\\pi$ whenever $a_3 < 0$; correct is that the signs ' +
            'of $a_3$ and $b_3$ fix the angle: $\\operatorname{atan2}(b_3, a_3) = \\theta_1 + \\theta_2$ modulo $2\\pi$.',
          // The slide's last equality, arctan(tan(θ1 + θ2)) = θ1 + θ2: it fails exactly where a3 < 0.
          from: (v) => Math.atan(Math.tan(thetaSum(v))),
          value: thetaSum,
        },
      },
    ],
    'θ₃',
  ),
  edgeNames: [
    'p₁ = 0',
    'a₃ = 0',
    'a₁ = 0',
    'a₂ = 0',
    'a₁ < 0',
    'a₁, a₂ < 0',
    'both real',
    'θ₁, θ₂ near π',
  ],
  edges,
};
