// Small stand-ins for the registry and the derivations, so the renderer and the stepper are tested
// on known data (the real registry has its own test, tests/lecture/sections.test.ts).
import type { Derivation } from '../../src/derivations/types';
import type { SlideErratum } from '../../src/lecture/errata';
import type { Part, Section } from '../../src/lecture/types';

export const fixtureParts: Part[] = [
  { id: 'shortcomings', title: 'Shortcomings of other rotation methods' },
  { id: 'operations', title: 'Quaternion operations' },
  { id: 'rotations', title: 'Rotations with quaternions' },
];

/** (a1 + b1 i)(a2 + b2 i), with a deliberately wrong "slide" version on step 3. */
export const fixtureDerivation: Derivation = {
  id: 'complex-multiplication',
  title: 'Complex multiplication',
  slide: 'Complex Operations',
  inputs: [
    { name: 'a1', tex: 'a_1', min: -2, max: 2 },
    { name: 'b1', tex: 'b_1', min: -2, max: 2 },
  ],
  steps: [
    {
      id: 'start',
      tex: '(a_1 + b_1 i)^2',
      why: 'the product',
      check: (v) => [v.a1 ** 2 - v.b1 ** 2, v.a1 ** 2 - v.b1 ** 2],
    },
    {
      id: 'expand',
      tex: '= a_1^2 + 2a_1b_1 i + b_1^2 \\hl{i^2}',
      why: 'expand',
      check: (v) => [
        [v.a1 ** 2 - v.b1 ** 2, 2 * v.a1 * v.b1],
        [v.a1 ** 2 - v.b1 ** 2, 2 * v.a1 * v.b1],
      ],
    },
    {
      id: 'i-squared',
      tex: '= (a_1^2 \\hl{- b_1^2}) + 2a_1b_1 i',
      why: '$i^2 = -1$',
      check: (v) => [v.a1 ** 2 - v.b1 ** 2, v.a1 * v.a1 - v.b1 * v.b1],
      sides: ['a₁² + b₁²i²', 'a₁² − b₁²'],
      erratum: {
        sides: ['a₁² + b₁²i²', 'the slide’s a₁² + b₁²'],
        number: 9,
        slideTex: '= (a_1^2 + b_1^2) + 2a_1b_1 i',
        note: 'the slide has $+b_1^2$; correct is $-b_1^2$.',
        check: (v) => [v.a1 ** 2 - v.b1 ** 2, v.a1 ** 2 + v.b1 ** 2],
      },
    },
    {
      id: 'ratio',
      tex: '\\frac{b_1}{a_1}',
      why: 'divide',
      check: (v) => [v.b1 / v.a1, v.b1 / v.a1],
      compare: 'angle',
      assumes: { tex: 'a_1 \\neq 0', holds: (v) => v.a1 !== 0 },
    },
  ],
  edges: [{ a1: 0, b1: 1 }],
  edgeNames: ['a₁ = 0'],
};

export const fixtureSections: Section[] = [
  {
    id: 'euler-angles',
    title: 'Euler angles',
    part: 'shortcomings',
    slides: ['Euler Angles'],
    prose: ['Three turns about $x$, $y$ and $z$ in *some* order.', 'Costs < 1 & "more".'],
    formulas: ['R = R_z R_y R_x', 'R_y(90^\\circ)'],
    scene: {
      id: 'gimbal-lock',
      title: 'Euler angles and gimbal lock',
      about: 'Three angles turn an aeroplane; at 90° two of them do the same.',
    },
    derivations: [],
    deck: {
      lead: 'At $90^\\circ$ two angles turn alike.',
      formula: 1,
      sceneStart: [{ pitch: 1.5 }],
    },
  },
  {
    id: 'complex-operations',
    title: 'Complex operations',
    part: 'operations',
    slides: ['Quaternions', 'Complex Operations'],
    prose: ['Multiply like polynomials.'],
    formulas: [],
    scene: {
      id: 'complex-plane',
      title: 'The complex plane',
      about: 'Drag two points: adding moves, multiplying turns.',
    },
    derivations: ['complex-multiplication'],
    deck: { lead: 'Multiply like polynomials.' },
  },
  {
    id: 'uniqueness',
    title: 'Uniqueness',
    part: 'rotations',
    slides: ['Uniqueness'],
    prose: ['$q$ and $-q$.'],
    formulas: [],
    derivations: [],
    deck: { lead: '$q$ and $-q$ are one rotation.' },
  },
];

/** Two errata: #2 is on a slide of the fixture sections, #9 is the slide version of the fixture derivation's step 3. */
export const fixtureErrata: SlideErratum[] = [
  {
    number: 2,
    slides: ['Complex Operations'],
    has: '$pq = -qp$',
    correct: '$pq \\ne qp$ in general.',
  },
  {
    number: 9,
    slides: ['What about Theta?'],
    has: '$+b_1^2$',
    correct: '$-b_1^2$.',
  },
];
