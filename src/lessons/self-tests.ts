// The self-test that ends each part of the lecture: concept questions and numeric items mixed.
// Together the three cover every Topic (tests/lessons/self-tests.test.ts checks it).
import type { SelfTest } from './types';

const tex = String.raw;

/** The three self-tests, one a part, in the lecture's order. */
export const selfTests: readonly SelfTest[] = [
  {
    part: 'shortcomings',
    title: 'Self-test: shortcomings of other rotation methods',
    items: [
      {
        kind: 'choice',
        id: 'quiz-lock-freedom',
        covers: ['gimbal-lock'],
        proof: { section: 'euler-angles' },
        question: tex`At gimbal lock ($\beta = 90^\circ$), how many independent directions of turning do the three angles still give?`,
        choices: [
          {
            text: 'Three',
            feedback: tex`Two of the three axes coincide, so two sliders do the same thing.`,
          },
          {
            text: 'Two',
            correct: true,
            feedback: tex`Only $\alpha - \gamma$ and $\beta$ still matter: one degree of freedom is lost.`,
          },
          {
            text: 'One',
            feedback: tex`The middle angle still turns about its own axis, and $\alpha - \gamma$ about the other.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-order',
        covers: ['non-commutativity'],
        proof: { section: 'cardan-angles' },
        question: tex`Is $R_y(90^\circ)R_x(90^\circ) = R_x(90^\circ)R_y(90^\circ)$?`,
        choices: [
          {
            text: 'Yes: the same two turns',
            mistake: 'commutes',
            feedback: tex`Rotations about different axes do not commute: the order changes where the object lands.`,
          },
          {
            text: 'No',
            correct: true,
            feedback: tex`They differ, which is why Cardan angles must fix an order.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-euler-names',
        covers: ['conventions'],
        proof: { section: 'cardan-interpolation' },
        question: tex`Two libraries both take "XYZ Euler angles". Do the same three numbers give the same pose in both?`,
        choices: [
          {
            text: 'Yes: XYZ fixes everything',
            feedback: tex`XYZ names the axes, not whether they are turned about fixed axes (extrinsic) or the object's own (intrinsic), nor which turn comes first.`,
          },
          {
            text: 'Not necessarily',
            correct: true,
            feedback: tex`Intrinsic XYZ is extrinsic ZYX: the same letters can mean opposite orders. Check the convention.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-interpolate-names',
        covers: ['gimbal-lock'],
        proof: { section: 'cardan-interpolation' },
        question: tex`Why does sliding Euler angles between two keys take detours?`,
        choices: [
          {
            text: 'It interpolates names, not orientations',
            correct: true,
            feedback: tex`One pose has several angle triples; close poses can have names far apart.`,
          },
          {
            text: 'Floating-point rounding',
            feedback: tex`The detour is there in exact arithmetic: $(n, n, 0)$ is simply not a steady turn.`,
          },
          {
            text: 'The keys are too far apart',
            feedback: tex`Even a $2^\circ$ turn from $179^\circ$ to $-179^\circ$ slides $358^\circ$ the long way.`,
          },
        ],
      },
      {
        kind: 'number',
        id: 'quiz-lock-angle',
        exercise: 'gimbal-lock-angle',
        seed: 7,
        covers: ['gimbal-lock'],
      },
      {
        kind: 'number',
        id: 'quiz-turn-order',
        exercise: 'turn-order',
        seed: 3,
        covers: ['non-commutativity'],
      },
      {
        kind: 'number',
        id: 'quiz-great-circle',
        exercise: 'great-circle-angle',
        seed: 5,
        covers: [],
      },
    ],
  },
  {
    part: 'operations',
    title: 'Self-test: quaternion operations',
    items: [
      {
        kind: 'choice',
        id: 'quiz-ij',
        covers: ['conventions', 'non-commutativity'],
        proof: { derivation: 'fourth-coordinate', step: 'ji' },
        question: tex`In the lecture's convention, what is $ji$?`,
        choices: [
          {
            text: tex`$k$`,
            mistake: 'ij-sign',
            feedback: tex`That is $ij$. Backwards round $i \to j \to k$ gives a minus: $ji = -k$.`,
          },
          {
            text: tex`$-k$`,
            correct: true,
            feedback: tex`$ji = -ij = -k$: the opposite signs cancel the cross terms.`,
          },
          {
            text: tex`$-1$`,
            feedback: tex`$-1$ is $i^2$ or $j^2$; a product of two different units is the third unit, with a sign.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-which-part',
        covers: ['non-commutativity'],
        proof: { derivation: 'quaternion-properties', step: 'commutator' },
        question: tex`Which part of $pq = (w_pw_q - \vec v_p \cdot \vec v_q,\ w_p\vec v_q + w_q\vec v_p + \vec v_p \times \vec v_q)$ changes when the order turns round?`,
        choices: [
          {
            text: 'The dot product',
            feedback: tex`$\vec v_p \cdot \vec v_q = \vec v_q \cdot \vec v_p$: the dot product does not care about order.`,
          },
          {
            text: 'The cross product',
            correct: true,
            feedback: tex`$\vec v_q \times \vec v_p = -\vec v_p \times \vec v_q$, so $pq - qp = (0, 2\,\vec v_p \times \vec v_q)$.`,
          },
          {
            text: 'Nothing',
            mistake: 'commutes',
            feedback: tex`$ij = k$ but $ji = -k$: quaternion multiplication is not commutative.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-storage',
        covers: ['conventions'],
        proof: { derivation: 'full-action', step: 'unit' },
        question: tex`A library stores $[x, y, z, w] = [0, 0, 0, 1]$. As the lecture writes it, $(w, x, y, z)$, it is:`,
        choices: [
          {
            text: tex`$(1, 0, 0, 0)$, the identity`,
            correct: true,
            feedback: tex`$w = 1$ sits last in storage and first on the page: no rotation at all.`,
          },
          {
            text: tex`$(0, 0, 0, 1) = k$, a half-turn about $z$`,
            mistake: 'w-last',
            feedback: tex`That reads the stored order as the lecture's. Move $w$ from last to first.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-norm',
        covers: [],
        proof: { derivation: 'norm-and-inverse', step: 'components' },
        question: tex`What is the lecture's norm $N(q)$ of $q = (1, 1, 1, 1)$?`,
        choices: [
          {
            text: tex`$2$`,
            feedback: tex`$2$ is the length $|q| = \sqrt{N(q)}$. The norm $N(q) = qq^*$ has no square root.`,
          },
          {
            text: tex`$4$`,
            correct: true,
            feedback: tex`$N(q) = qq^* = w^2 + x^2 + y^2 + z^2 = 4$.`,
          },
          { text: tex`$0$`, feedback: tex`$qq^*$ adds squares; only $q = 0$ has norm $0$.` },
        ],
      },
      {
        kind: 'number',
        id: 'quiz-product',
        exercise: 'quaternion-product',
        seed: 11,
        covers: ['non-commutativity'],
      },
      {
        kind: 'number',
        id: 'quiz-units',
        exercise: 'unit-product',
        seed: 4,
        covers: ['conventions'],
      },
      { kind: 'number', id: 'quiz-inverse', exercise: 'inverse', seed: 2, covers: [] },
    ],
  },
  {
    part: 'rotations',
    title: 'Self-test: rotations with quaternions',
    items: [
      {
        kind: 'choice',
        id: 'quiz-double-cover',
        covers: ['double-cover'],
        proof: { derivation: 'minus-q', step: 'extra-turn' },
        question: tex`How many unit quaternions give one and the same rotation?`,
        choices: [
          {
            text: 'One',
            mistake: 'sign-of-q',
            feedback: tex`The slide says "the only one" (Erratum 4), but $-q$ gives the same rotation.`,
          },
          {
            text: tex`Two: $q$ and $-q$`,
            correct: true,
            feedback: tex`$(-q)p(-q)^{-1} = qpq^{-1}$: the unit quaternions cover the rotations twice.`,
          },
          {
            text: 'Infinitely many',
            feedback: tex`Only non-unit multiples $sq$ add more; among unit quaternions there are exactly two.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-action',
        covers: ['action-2theta'],
        proof: { derivation: 'interpretation', step: 'angle' },
        question: tex`To turn by $90^\circ$ about $\vec n$, which $q$ do you use?`,
        choices: [
          {
            text: tex`$(\cos 90^\circ, \vec n\sin 90^\circ) = (0, \vec n)$`,
            mistake: 'half-angle',
            feedback: tex`That turns by $180^\circ$: $q$ holds half the angle.`,
          },
          {
            text: tex`$(\cos 45^\circ, \vec n\sin 45^\circ)$`,
            correct: true,
            feedback: tex`$\theta = 45^\circ$, and $qpq^{-1}$ turns by $2\theta = 90^\circ$.`,
          },
          {
            text: tex`$(\cos 22.5^\circ, \vec n\sin 22.5^\circ)$`,
            feedback: tex`That turns by $45^\circ$: halve the angle once, not twice.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-arcball-use',
        covers: ['arcball-doubling'],
        proof: { derivation: 'arcball-version', step: 'closed-loop' },
        question: tex`Why is Shoemake's doubling useful?`,
        choices: [
          {
            text: 'The object turns faster, so you drag less',
            feedback: tex`It does turn twice as far, but the point is what that buys: the turn depends only on where the drag starts and ends.`,
          },
          {
            text: 'The turn does not depend on the path',
            correct: true,
            feedback: tex`Any drag from $\vec u$ to $\vec v$ gives the same turn, so a closed loop of the cursor brings the object back exactly.`,
          },
          {
            text: 'It avoids gimbal lock',
            feedback: tex`Every quaternion method avoids gimbal lock; the doubling gives path independence.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-slerp',
        covers: ['slerp-short-way'],
        proof: { section: 'spherical-interpolation' },
        question: tex`Slerp from $q_0$ to $q_1$ with $q_0 \cdot q_1 < 0$: what does a careful program do first?`,
        choices: [
          {
            text: tex`Replace $q_1$ by $-q_1$`,
            correct: true,
            feedback: tex`The same pose, now with $q_0 \cdot q_1 > 0$: the short arc.`,
          },
          {
            text: tex`Nothing: slerp is always the shortest path`,
            mistake: 'long-way',
            feedback: tex`Slerp follows the great arc to the $q_1$ it is given; with a negative dot product that arc turns the long way round.`,
          },
          {
            text: tex`Normalize $q_1$`,
            feedback: tex`$q_1$ is a unit quaternion already; its sign is the issue.`,
          },
        ],
      },
      {
        kind: 'choice',
        id: 'quiz-recovery',
        covers: ['matrix-recovery'],
        proof: { derivation: 'matrix-to-quaternion', step: 'robust' },
        question: tex`Which way of reading $q$ back from a rotation matrix fails near $180^\circ$?`,
        choices: [
          {
            text: tex`The trace formula for $w$, then divide by $4w$`,
            correct: true,
            feedback: tex`Near $180^\circ$, $w \to 0$ and dividing by $4w$ blows up (Erratum 6).`,
          },
          {
            text: 'Shepperd’s method (start from the largest diagonal term)',
            feedback: tex`Shepperd's method always divides by the largest of $|w|, |x|, |y|, |z|$, at least $\tfrac12$.`,
          },
          {
            text: 'Neither: the matrix holds the quaternion exactly',
            feedback: tex`It holds $\pm q$, but the trace formula loses it near $180^\circ$.`,
          },
        ],
      },
      {
        kind: 'number',
        id: 'quiz-quaternion-of-turn',
        exercise: 'quaternion-of-turn',
        seed: 9,
        covers: ['action-2theta', 'conventions'],
      },
      {
        kind: 'number',
        id: 'quiz-rotation-angle',
        exercise: 'rotation-angle',
        seed: 6,
        covers: ['action-2theta'],
      },
      {
        kind: 'number',
        id: 'quiz-arcball-turn',
        exercise: 'arcball-turn',
        seed: 8,
        covers: ['arcball-doubling'],
      },
    ],
  },
];
