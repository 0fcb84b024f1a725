// The self-test ending part "Rotations with quaternions": concept and numeric items mixed.
import type { SelfTest } from './types';

const tex = String.raw;

/** The self-test of part 'rotations' (Rotations with quaternions). */
export const rotationsSelfTest: SelfTest = {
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
};
