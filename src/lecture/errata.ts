// The lecture's errata, as the project's own data: where a slide is wrong or incomplete, what it
// has and what is correct. Which derivation steps show each one is not listed here: a step names
// its erratum (`Step.erratum.number`, src/derivations), and `stepsShowing` collects them, so the
// two can never disagree. The page's Errata section and each section's notes are built from this.
import type { Derivation, Step } from '../derivations/types';
import type { Section } from './types';

const tex = String.raw;

/** One place where a slide is wrong or incomplete. */
export interface SlideErratum {
  /** Its number: "Erratum 4". */
  readonly number: number;
  /** The slide titles it concerns, exactly as in the lecture text. */
  readonly slides: readonly string[];
  /** What the slide has, read after "The slide has"; $…$ is inline TeX. */
  readonly has: string;
  /** What is correct, read after "correct is"; $…$ is inline TeX. */
  readonly correct: string;
}

/** A derivation step that shows an erratum: its panel has the slide's version, which fails its check. */
export interface ErratumStep {
  readonly derivation: Derivation;
  readonly step: Step;
  /** The step's position in its panel, from 0. */
  readonly index: number;
}

/** The nine errata of the lecture, in order. */
export const errata: readonly SlideErratum[] = [
  {
    number: 1,
    slides: ['Vector Multiplication'],
    has: tex`the $j$-term $(0 - x_1z_2 - 0 - z_1x_2)$, the $k$-term $(0 - x_1y_2 - y_1x_2 - 0)$ and the scalar $-x_1x_2 - y_2y_2 - z_1z_2$ in its middle lines`,
    correct: tex`$z_1x_2 - x_1z_2$, $x_1y_2 - y_1x_2$ and $-x_1x_2 - y_1y_2 - z_1z_2$. The slide's final line $(-\vec v_1 \cdot \vec v_2, \vec v_1 \times \vec v_2)$ is right.`,
  },
  {
    number: 2,
    slides: ['Properties'],
    has: tex`$(pq)^* = q^*p^*$ under the name anti-commutativity`,
    correct: tex`that this is the rule for the conjugate of a product, and quaternion multiplication is non-commutative ($pq \ne qp$ in general), not anti-commutative ($pq = -qp$ fails too, e.g. $1 \cdot i = i \cdot 1$).`,
  },
  {
    number: 3,
    slides: ['Lemma 1'],
    has: tex`$\vec v = (x, y, z)/\sin\theta$ with no condition`,
    correct: tex`that this needs $\sin\theta \ne 0$. When $\sin\theta = 0$, $q = \pm 1$ is the identity rotation and any unit axis $\vec v$ will do.`,
  },
  {
    number: 4,
    slides: ['Uniqueness'],
    has: tex`"the *only* unit quaternion that gives the specified rotation"`,
    correct: tex`that $q$ and $-q$ give the same rotation, $(-q)p(-q)^{-1} = qpq^{-1}$, so the unit quaternions cover the rotations twice.`,
  },
  {
    number: 5,
    slides: ['Right-Multiplication'],
    has: tex`$q^{-1} = (xi - yj - zk + w)$, and ends the $k$-term with $+ wp_z + wp_w$`,
    correct: tex`$q^{-1} = q^* = (-xi - yj - zk + w)$ for a unit $q$, and the $k$-term ends $+ wp_z - zp_w$. The slide's final matrix is right.`,
  },
  {
    number: 6,
    slides: ['Rot. Matrix to Quaternion'],
    has: tex`$a_{32} - a_{23} = (yz + wx) - (yz - wx) = 2wx$, so $x = (a_{32} - a_{23})/(2w)$`,
    correct: tex`that the entries are $2(yz + wx)$ and $2(yz - wx)$, so $a_{32} - a_{23} = 4wx$ and $x = (a_{32} - a_{23})/(4w)$, and likewise $4w$ for $y$ and $z$. Near a 180° turn ($w \to 0$) this divides by almost nothing: robust code first finds the largest of $w, x, y, z$ (Shepperd's method).`,
  },
  {
    number: 7,
    slides: ['2D to 3D'],
    has: tex`$u'_x = 2.0 - u_x/(0.5w)$ and $u'_y = 2.0 - u_y/(0.5h)$, which map $[0, w]$ and $[0, h]$ to $[2, 0]$`,
    correct: tex`$u'_x = u_x/(0.5w) - 1$ and $u'_y = 1 - u_y/(0.5h)$ (screen $y$ grows downward), and then points outside the unit circle are pushed onto it.`,
  },
  {
    number: 8,
    slides: ['Computing a Quaternion'],
    has: tex`$q = \sqrt{-q_vq_u} = \sqrt{-q_v}\sqrt{q_u}$, and checks $qq_uq$`,
    correct: tex`that $\sqrt{ab} \ne \sqrt{a}\sqrt{b}$ for quaternions that do not commute, and the check is $qq_uq^{-1} = q_v$. The formula $q = \sqrt{-q_vq_u}$ itself is right.`,
  },
  {
    number: 9,
    slides: ['Spatial Interpretation', 'What about Theta?'],
    has: tex`$\theta = \arctan(b/a)$, and divides by $a_1a_2$`,
    correct: tex`$\theta = \operatorname{atan2}(b, a)$, which also works when $a \le 0$ (the slide's $b/a$ needs $a > 0$, and dividing by $a_1a_2$ needs $a_1a_2 \ne 0$), and $\theta_3 = \theta_1 + \theta_2$ holds only up to a multiple of $2\pi$.`,
  },
];

/** How an erratum is named on screen, everywhere: "Erratum 4". */
export function erratumName(n: number): string {
  return `Erratum ${n}`;
}

/** DOM id (and deep link) of an erratum's entry in the Errata section: `erratum-<n>`. */
export function erratumDomId(n: number): string {
  return `erratum-${n}`;
}

/** The visible note of an erratum in its section: "The slide has …; correct is …". */
export function erratumNote(e: SlideErratum): string {
  return `The slide has ${e.has}; correct is ${e.correct}`;
}

/** The steps whose slide version is erratum n, in page order. */
export function stepsShowing(n: number, derivations: readonly Derivation[]): ErratumStep[] {
  return derivations.flatMap((derivation) =>
    derivation.steps.flatMap((step, index) =>
      step.erratum?.number === n ? [{ derivation, step, index }] : [],
    ),
  );
}

/** The section that notes erratum e: the first one that holds one of its slides. */
export function sectionNoting(e: SlideErratum, sections: readonly Section[]): Section | undefined {
  return sections.find((s) => e.slides.some((t) => s.slides.includes(t)));
}
