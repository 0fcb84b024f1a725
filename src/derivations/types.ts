// Derivations are data: each step is { id, tex, why, check }, and check evaluates both sides
// of the step at given numbers. Shared by the panels (live numbers) and the test suite.

/** What a side of a step evaluates to: a number, or a tuple such as (w, x, y, z). */
export type Value = number | readonly number[];

/** The numbers a derivation is evaluated at, by input name (e.g. { a1: 0.5, b1: -2 }). */
export type Inputs = Readonly<Record<string, number>>;

/** One input the reader can change or draw at random. */
export interface InputSpec {
  /** Key in Inputs, e.g. 'a1'. */
  readonly name: string;
  /** How the input is typeset, e.g. 'a_1'. */
  readonly tex: string;
  /** Range for random draws ("new values"). */
  readonly min: number;
  readonly max: number;
}

/** How two sides are compared: as numbers/tuples, or as angles modulo 2π. */
export type Comparison = 'value' | 'angle';

/** A condition a step needs, e.g. a₁a₂ ≠ 0; where it fails, the step says so instead of checking. */
export interface Assumption {
  readonly tex: string;
  readonly holds: (v: Inputs) => boolean;
}

/** The slide's own (wrong) version of a step (src/lecture/errata.ts lists the errata); its check must fail. */
export interface Erratum {
  /** The erratum's number in src/lecture/errata.ts. */
  readonly number: number;
  /** What the slide has, typeset. */
  readonly slideTex: string;
  /** One sentence: "the slide has …; correct is …". */
  readonly note: string;
  /** Both sides of the slide's version; these differ where the slide is wrong. */
  readonly check: (v: Inputs) => readonly [Value, Value];
  /** The step's reason as the slide's line has it ("divide by 2w"), where the step's own `why` would not fit it. */
  readonly why?: string;
  /**
   * Where the slide's version fails: at most inputs (when absent), or only at the derivation's edge
   * values ('edges'), for a case the slide assumes away, such as sin θ = 0.
   */
  readonly failsAt?: 'edges';
  /** What the slide version's two sides are, where its left is not the step's own (see Step.sides). */
  readonly sides?: readonly [string, string];
}

/** One line of a derivation. */
export interface Step {
  /** Unique within its derivation; the deep link is `#<derivation id>-<step id>`. */
  readonly id: string;
  /** The line, typeset. `\hl{…}` marks what changed since the previous step. */
  readonly tex: string;
  /** A one-line reason: "expand", "i² = −1", "by Lemma 3". */
  readonly why: string;
  /** Both sides of this step's equality, evaluated at v; they agree within tolerance. */
  readonly check: (v: Inputs) => readonly [Value, Value];
  readonly compare?: Comparison;
  readonly assumes?: Assumption;
  readonly erratum?: Erratum;
  /** Names of a tuple value's components in order, e.g. ['x', 'y', 'z', 'w']; overrides the derivation's. */
  readonly components?: readonly string[];
  /**
   * What the check's two sides are, as its line names them (plain text): ['r₃', 'this line'],
   * ['the line before', 'r₁r₂']. Without it the line says "left" and "right".
   */
  readonly sides?: readonly [string, string];
  /** When both sides are n×n matrices (n² entries by rows, as src/math stores them): n. The check prints them as matrices. */
  readonly matrix?: number;
}

/** A derivation from one slide (or a run of slides), step by step. */
export interface Derivation {
  /** Unique id, also its embed id and deep-link prefix, e.g. 'polar-multiplication'. */
  readonly id: string;
  readonly title: string;
  /** Title of the lecture slide it comes from, exactly as in the lecture text. */
  readonly slide: string;
  readonly inputs: readonly InputSpec[];
  /** Random draws outside this set are redrawn (e.g. unit quaternions only). */
  readonly normalizeInputs?: (v: Inputs) => Inputs;
  readonly steps: readonly Step[];
  /** Edge values the slide assumes away, checked by the tests and offered in the panel. */
  readonly edges: readonly Inputs[];
  /** Each edge's short name on its button, in the step's terms ('θ = 0', 'a₁a₂ = 0'), as many as `edges`. */
  readonly edgeNames?: readonly string[];
  /**
   * Names of the components of its tuple values of this length, in order: ['w', 'x', 'y', 'z'] for
   * quaternions as the lecture writes them, ['x', 'y', 'z', 'w'] for the matrix slides'
   * p = (px, py, pz, pw). The checks print them, so the order of the numbers is never a guess.
   */
  readonly components?: readonly string[];
}
