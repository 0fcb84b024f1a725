// The self-test ending part "Shortcomings of other rotation methods": concept and numeric items mixed.
import type { SelfTest } from './types';

const tex = String.raw;

/** The self-test of part 'shortcomings' (Shortcomings of other rotation methods). */
export const shortcomingsSelfTest: SelfTest = {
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
};
