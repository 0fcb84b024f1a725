// Predict-then-see checkpoints for the scenes of parts 1 and 2: the reader commits to an answer
// before the scene above shows it (Crouch et al. 2004: predicting first is what makes a
// demonstration teach).
import type { Checkpoint } from './types';

const tex = String.raw;

/** Checkpoints of part 1, "Shortcomings of other rotation methods". */
export const shortcomingsCheckpoints: readonly Checkpoint[] = [
  {
    id: 'gimbal-lock-pair',
    scene: 'gimbal-lock',
    question: tex`An aeroplane is posed by three turns in a row, each about its own axis (the scene below: yaw, then pitch, then roll). Set the middle angle to $90^\circ$. Which two of the three angles now turn the aeroplane about the same axis?`,
    choices: [
      {
        text: 'The first and the last',
        correct: true,
        feedback: tex`The middle turn swings the first axis onto the last, so only the difference of the first and last angles still matters (their sum, at $-90^\circ$).`,
      },
      {
        text: 'The first and the middle',
        feedback: tex`The middle angle is the one that causes the lock; it still turns about its own axis. It is the first axis that is swung onto the last.`,
      },
      {
        text: 'The middle and the last',
        feedback: tex`The middle axis stays where it is. The first and the last line up.`,
      },
      {
        text: 'None: three angles always give three directions',
        feedback: tex`That is what goes wrong. At $\pm 90^\circ$ one direction of turning is simply gone.`,
      },
    ],
    reveal: tex`At $90^\circ$ the first and the last *axes* line up (so the outer and middle rings share a plane, which is why they light up), and the aeroplane can no longer turn in one direction at all.`,
    tryIt:
      'Set Pitch, the middle angle, to 90°: Yaw and Roll now turn the aeroplane about one axis (yaw +30° gives the pose of roll −30°).',
    proof: { section: 'euler-angles' },
  },
  {
    id: 'cardan-half-turns',
    scene: 'cardan-orders',
    question: tex`Pitch $180^\circ$ about $x$, then yaw $180^\circ$ about $y$. Which single turn leaves the aeroplane the same way?`,
    choices: [
      {
        text: tex`None: it is back where it started`,
        feedback: tex`Two half-turns about *different* axes do not cancel; only two about the same axis would.`,
      },
      {
        text: tex`A roll of $180^\circ$ about $z$`,
        correct: true,
        feedback: tex`$R_y(180^\circ)R_x(180^\circ) = \operatorname{diag}(-1, -1, 1) = R_z(180^\circ)$: upside down, facing the way it started.`,
      },
      {
        text: tex`A turn of $360^\circ$ about the diagonal`,
        feedback: tex`A full turn about any axis changes nothing, and this pose is not the start.`,
      },
    ],
    reveal: tex`Two different angle triples, one orientation: angles are names, and one pose has several.`,
    tryIt:
      'Press the preset “Slide: (180°, 180°, 0) against (0, 0, 180°)”: the two aeroplanes end in one pose.',
    proof: { section: 'cardan-angles' },
  },
  {
    id: 'keyframe-path',
    scene: 'keyframe-interpolation',
    question: tex`The keys are $(0, 0, 0)$ and $(180^\circ, 180^\circ, 0)$. Which way between them turns the aeroplane less in all?`,
    choices: [
      {
        text: 'Sliding the three Euler angles evenly',
        feedback: tex`The Euler path wanders: it turns $255^\circ$ in all, about an axis that keeps moving.`,
      },
      {
        text: 'One steady turn about a single axis (what quaternions give)',
        correct: true,
        feedback: tex`The end pose is a roll of $180^\circ$, so one steady turn about $z$ gets there in $180^\circ$, the least any path can.`,
      },
      {
        text: 'Both the same: they join the same two keys',
        feedback: tex`Same ends, different paths. Halfway the Euler path is $120^\circ$ from the start, slerp only $90^\circ$.`,
      },
    ],
    reveal: tex`Slerp turns $180^\circ$ about one fixed axis; the Euler path turns $255^\circ$ and wanders.`,
    tryIt:
      'Play both paths, then read the sentence under the plot: how far each turns in all to reach the same pose.',
    proof: { section: 'keyframes' },
  },
  {
    id: 'great-circle-roll',
    scene: 'great-circle',
    question: tex`A rotation has three degrees of freedom. How many of them does "turn a direction $\vec u$ onto a direction $\vec v$" fix?`,
    choices: [
      {
        text: 'All three',
        feedback: tex`A turn about $\vec v$ itself keeps $\vec v$ where it is, so it is left open: the roll.`,
      },
      {
        text: 'Two',
        correct: true,
        feedback: tex`A direction on the sphere is two numbers; the twist about $\vec v$ is the third, and nothing asks for it.`,
      },
      {
        text: 'One',
        feedback: tex`Where $\vec v$ points takes two numbers (two angles on the sphere), not one.`,
      },
    ],
    reveal: tex`The great circle fixes where $\vec u$ goes, not how the object rolls about it on the way.`,
    tryIt: 'Drag v, then move the roll slider: v stays put while the object twists.',
    proof: { section: 'great-circle-rotation' },
  },
];

/** Checkpoints of part 2, "Quaternion operations". */
export const operationsCheckpoints: readonly Checkpoint[] = [
  {
    id: 'complex-product-place',
    scene: 'complex-plane',
    question: tex`$p_1$ has length $1.5$ at $30^\circ$, $p_2$ length $1.2$ at $60^\circ$. Where is $p_1p_2$?`,
    choices: [
      {
        text: tex`Length $1.8$ at $90^\circ$`,
        correct: true,
        feedback: tex`Lengths multiply and angles add: $r_3 = r_1r_2$, $\theta_3 = \theta_1 + \theta_2$.`,
      },
      {
        text: tex`Length $2.7$ at $90^\circ$`,
        feedback: tex`The angles add, but the lengths multiply, not add: $r_3 = 1.5 \cdot 1.2$.`,
      },
      {
        text: tex`Length $1.8$ at $1800^\circ$`,
        feedback: tex`The lengths multiply, but the angles add, not multiply.`,
      },
      {
        text: tex`Length $1.8$ at $45^\circ$`,
        feedback: tex`The angles add; $45^\circ$ is their average.`,
      },
    ],
    reveal: tex`Multiplying by $p_2$ scales by $r_2$ and turns by $\theta_2$: that is why complex numbers rotate the plane.`,
    tryIt:
      'Drag p₁ to about length 1.5 at 30° and p₂ to about 1.2 at 60°, and read the product’s length and angle.',
    proof: { derivation: 'polar-multiplication', step: 'r1r2' },
  },
  {
    id: 'ij-and-ji',
    scene: 'three-vs-four',
    question: tex`Multiplying $a + bi + cj$ by $a - bi - cj$ leaves $-bc(ij + ji)$ over. Hamilton names a new unit $k = ij$. What must $ji$ be for the leftover to vanish?`,
    choices: [
      {
        text: tex`$ji = -k$`,
        correct: true,
        feedback: tex`Then $ij + ji = k - k = 0$ and the leftover vanishes: reversing two different units flips the sign, $ji = -ij$.`,
      },
      {
        text: tex`$ji = k$`,
        mistake: 'ij-sign',
        feedback: tex`That is the sign slip: it makes $ij = ji$, and leaves $-bc(ij + ji) = -2bck$ over. Reversing the order flips the sign, so $ji = -k$ (and $ij = k$, not $-k$).`,
      },
      {
        text: tex`$ji = -1$`,
        feedback: tex`$-1$ is what $i^2$ and $j^2$ are. Then $ij + ji = k - 1$, which is not $0$.`,
      },
    ],
    reveal: tex`$ji = -ij$ is exactly what makes the cross terms cancel, leaving $r^2$ alone.`,
    tryIt: 'Switch between the three ways of multiplying and watch which terms are left over.',
    proof: { derivation: 'fourth-coordinate', step: 'ji' },
  },
  {
    id: 'calculator-order',
    scene: 'quaternion-calculator',
    question: tex`$q_1 = i = (0, 1, 0, 0)$ and $q_2 = j = (0, 0, 1, 0)$. Is $q_1q_2 = q_2q_1$?`,
    choices: [
      {
        text: tex`Yes: multiplying numbers never depends on the order`,
        mistake: 'commutes',
        feedback: tex`It does for real and complex numbers, not for quaternions: $ij = k$ but $ji = -k$.`,
      },
      {
        text: tex`No: $q_1q_2 = k$ and $q_2q_1 = -k$`,
        correct: true,
        feedback: tex`Only the cross product depends on the order: $q_1q_2 - q_2q_1 = (0, 2\,\vec v_1 \times \vec v_2)$.`,
      },
      {
        text: tex`No: they have different lengths`,
        feedback: tex`$N(pq) = N(p)N(q) = N(qp)$: both orders have the same length. They point opposite ways.`,
      },
    ],
    reveal: tex`The two products differ by twice the cross product of the vector parts; they agree only when those are parallel.`,
    tryIt: 'Press the preset i for q₁ and j for q₂, and compare the two products q₁q₂ and q₂q₁.',
    proof: { derivation: 'quaternion-properties', step: 'commutator' },
  },
];
