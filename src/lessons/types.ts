// Lessons are data, like the derivations: checkpoints that ask the reader to predict before a scene
// shows the answer, numeric exercises drawn from seeded random numbers, and one self-test a part.
// The page renders them at build time (src/lecture/render-lessons.ts); src/ui/lessons grades them.
import type { PartId } from '../lecture/types';
import type { SceneId } from '../scenes/index';

/** Where an answer is shown to hold: a derivation step (`#<derivation>-<step>`), or a section. */
export type ProofRef =
  { readonly derivation: string; readonly step: string } | { readonly section: string };

/**
 * Mistakes students really make, each answered by name where it shows up:
 * - 'half-angle': using the rotation angle where q holds half of it (cos φ instead of cos φ/2), or the reverse;
 * - 'ij-sign': ij = −k, the order of the units reversed;
 * - 'theta-for-2theta': expecting q p q⁻¹ (or the arcball) to turn by θ, not 2θ;
 * - 'w-last': reading (x, y, z, w) as (w, x, y, z), or the reverse;
 * - 'commutes': treating pq and qp as the same;
 * - 'long-way': slerping to q₁ when −q₁ is nearer;
 * - 'sign-of-q': thinking −q is a different rotation.
 */
export type KnownMistake =
  'half-angle' | 'ij-sign' | 'theta-for-2theta' | 'w-last' | 'commutes' | 'long-way' | 'sign-of-q';

/** One answer of a multiple-choice question. Text and feedback are prose: `$…$` is inline TeX. */
export interface Choice {
  readonly text: string;
  readonly correct?: true;
  /** Why this answer is right, or where the reasoning that leads to it goes wrong. */
  readonly feedback: string;
  /** The known mistake this answer comes from, when it is one. */
  readonly mistake?: KnownMistake;
}

/** A question with numbered choices, exactly one of them right. */
export interface ChoiceQuestion {
  /** Unique on the page; the radio group's name. */
  readonly id: string;
  readonly question: string;
  readonly choices: readonly Choice[];
}

/** A predict-then-see checkpoint beside a scene: commit to an answer, then see and read why. */
export interface Checkpoint extends ChoiceQuestion {
  /** The scene it belongs to; the checkpoint opens that scene's section, so it is asked before the prose and the scene. */
  readonly scene: SceneId;
  /** One or two sentences: what the scene shows, and why. */
  readonly reveal: string;
  /** What to do in the scene to see it for yourself. */
  readonly tryIt: string;
  readonly proof: ProofRef;
}

/** One generated exercise: the numbers given, and what counts as the answer. */
export interface ExerciseInstance {
  /** The given numbers, as plain text (it is rewritten at run time, without TeX). */
  readonly given: string;
  /** What to type, e.g. "q₁q₂ as (w, x, y, z)". */
  readonly ask: string;
  /** How many numbers the answer has. */
  readonly size: number;
  /** Every accepted answer (a quaternion and its negative, where both give the rotation asked for). */
  readonly answers: readonly (readonly number[])[];
  /** The largest difference, component by component, that still counts as right. */
  readonly tolerance: number;
  /** Degrees: compared modulo 360°. */
  readonly angle?: true;
  /** Wrong answers that come from a known slip, each with what to say. */
  readonly mistakes: readonly ExerciseMistake[];
  /** The worked answer, plain text, shown once the reader has checked. */
  readonly worked: string;
}

/** A wrong answer a generator predicts, and its feedback. */
export interface ExerciseMistake {
  readonly answer: readonly number[];
  readonly mistake: KnownMistake | 'other';
  readonly feedback: string;
}

/** A kind of exercise: one idea, drawn afresh with new numbers. */
export interface ExerciseKind {
  /** Unique; the DOM id is `exercise-<id>`. */
  readonly id: string;
  readonly title: string;
  /** The section it appears in (src/lecture/sections.ts). */
  readonly section: string;
  /** Where the hint points: the step that shows how. */
  readonly hint: ProofRef;
  /** Draws one exercise; the same random sequence gives the same exercise. */
  generate(random: () => number): ExerciseInstance;
}

/** What a self-test covers; together the three tests cover them all. */
export type Topic =
  | 'double-cover'
  | 'action-2theta'
  | 'arcball-doubling'
  | 'slerp-short-way'
  | 'gimbal-lock'
  | 'matrix-recovery'
  | 'non-commutativity'
  | 'conventions';

/** One item of a self-test: a concept question, or a numeric exercise at a fixed seed. */
export type QuizItem =
  | (ChoiceQuestion & {
      readonly kind: 'choice';
      readonly covers: readonly Topic[];
      readonly proof: ProofRef;
    })
  | {
      readonly kind: 'number';
      readonly id: string;
      readonly exercise: string;
      readonly seed: number;
      readonly covers: readonly Topic[];
    };

/** The self-test that ends a part of the lecture. */
export interface SelfTest {
  readonly part: PartId;
  readonly title: string;
  readonly items: readonly QuizItem[];
}
