// Predict-then-see checkpoints for the scenes of part 3, "Rotations with quaternions".
import type { Checkpoint } from './types';

const tex = String.raw;

/** Checkpoints of part 3, in the lecture's order. */
export const rotationsCheckpoints: readonly Checkpoint[] = [
  {
    id: 'sandwich-angle',
    scene: 'action',
    question: tex`$q = (\cos\theta, \vec v\sin\theta)$ with $\theta = 30^\circ$. How far does $qpq^{-1}$ turn the point $p$ about $\vec v$?`,
    choices: [
      {
        text: tex`$15^\circ$`,
        mistake: 'half-angle',
        feedback: tex`Halving is how you *build* $q$ from a turn: $q$ already holds half the angle. The sandwich doubles it back.`,
      },
      {
        text: tex`$30^\circ$`,
        mistake: 'theta-for-2theta',
        feedback: tex`$\theta$ is the angle written in $q$, but $p$ is multiplied by $q$ on both sides, and each side turns it by $\theta$: $2\theta$ in all.`,
      },
      {
        text: tex`$60^\circ$`,
        correct: true,
        feedback: tex`The part of $p$ across $\vec v$ turns by $2\theta$; the part along $\vec v$ stays. So a turn by $\varphi$ needs $\theta = \varphi/2$.`,
      },
    ],
    reveal: tex`$qpq^{-1}$ turns $p$ by $2\theta = 60^\circ$: the $\vec w$ part becomes $\vec w\cos 2\theta + \vec n\sin 2\theta$.`,
    tryIt: 'Set θ to 30° and read the angle p has turned.',
    proof: { derivation: 'interpretation', step: 'angle' },
  },
  {
    id: 'minus-q-turn',
    scene: 'q-and-minus-q',
    question: tex`Does $-q$ turn the object differently from $q$?`,
    choices: [
      {
        text: tex`Yes: it turns the opposite way`,
        mistake: 'sign-of-q',
        feedback: tex`The inverse $q^{-1}$ turns the opposite way. $-q$ keeps the axis and adds $180^\circ$ to $\theta$, so it turns $360^\circ$ further: the same place.`,
      },
      {
        text: tex`No: $(-q)p(-q)^{-1} = qpq^{-1}$`,
        correct: true,
        feedback: tex`The two minus signs cancel: $-q = (\cos(\theta + \pi), \vec v\sin(\theta + \pi))$ turns by $2\theta + 2\pi$, one full turn more, which ends in the same place.`,
      },
      {
        text: tex`Yes: it is not a unit quaternion`,
        feedback: tex`$N(-q) = N(q) = 1$: $-q$ is a unit quaternion too, on the opposite side of the sphere.`,
      },
    ],
    reveal: tex`$q$ and $-q$ give one rotation: every rotation has exactly two unit quaternions.`,
    tryIt: 'Press “Use −q instead of q” and watch the aeroplane: it does not move.',
    proof: { derivation: 'minus-q', step: 'extra-turn' },
  },
  {
    id: 'drift-shear',
    scene: 'why-quaternions',
    question: tex`Thousands of small rotations are composed in floating point, as a quaternion and as a matrix. Which one ends up *shearing* the object?`,
    choices: [
      {
        text: 'The quaternion',
        feedback: tex`A drifted quaternion is only a little off unit length; $qpq^{-1}$ still rotates, and dividing by $\sqrt{N(q)}$ fixes the length.`,
      },
      {
        text: 'The matrix',
        correct: true,
        feedback: tex`A drifted matrix stops being orthogonal, so it stretches and shears; repairing it takes Gram–Schmidt, not one square root.`,
      },
      {
        text: 'Neither: rounding errors cancel out',
        feedback: tex`They add up: both drift, only the repair differs.`,
      },
    ],
    reveal: tex`Both drift, but $q/\sqrt{N(q)}$ is a rotation again, while the matrix needs a Gram–Schmidt pass.`,
    tryIt:
      'Pick float32 and 20 000 steps: the matrix’s orthogonality error |MᵀM − I| is stretch and shear, while q p q⁻¹ divides |q| out entirely, so |q| − 1 never bends the object. Then tick Repair after every step.',
    proof: { derivation: 'lemma-2', step: 'cancel' },
  },
  {
    id: 'storage-order',
    scene: 'quaternion-matrix',
    question: tex`three.js prints a quaternion as $[0, 0, 0.707, 0.707]$, stored $(x, y, z, w)$. As the lecture writes it, $(w, x, y, z)$, which rotation is it?`,
    choices: [
      {
        text: tex`$90^\circ$ about $z$`,
        correct: true,
        feedback: tex`$w = 0.707 = \cos 45^\circ$ and the vector part is $(0, 0, 0.707)$: a turn of $2 \cdot 45^\circ$ about $z$.`,
      },
      {
        text: tex`$180^\circ$ about $(0, 1, 1)/\sqrt 2$`,
        mistake: 'w-last',
        feedback: tex`That reads the stored numbers as if $w$ came first. three.js and gl-matrix store $w$ last; the lecture writes it first.`,
      },
      {
        text: tex`$45^\circ$ about $z$`,
        mistake: 'half-angle',
        feedback: tex`$w = \cos\theta$ gives $\theta = 45^\circ$, and the turn is $2\theta = 90^\circ$.`,
      },
    ],
    reveal: tex`Always ask where $w$ is: the lecture and this page write it first; many libraries store it last.`,
    tryIt:
      'The scene’s 4 × 4 matrices act on points written (x, y, z, w), w last, as the matrix slides write them: L(q) has w all along its diagonal.',
    proof: { derivation: 'full-action', step: 'unit' },
  },
  {
    id: 'slerp-sign',
    scene: 'interpolation',
    question: tex`Slerp walks from $q_0$ towards $q_1$, and here $q_0 \cdot q_1 < 0$. To go the short way round, which end should it aim at?`,
    choices: [
      {
        text: tex`$q_1$, as given`,
        mistake: 'long-way',
        feedback: tex`With $q_0 \cdot q_1 < 0$ they are more than $90^\circ$ apart on the 4-D sphere: the object turns more than $180^\circ$, the long way.`,
      },
      {
        text: tex`$-q_1$`,
        correct: true,
        feedback: tex`$-q_1$ is the same pose and $q_0 \cdot (-q_1) > 0$: that arc is the short one.`,
      },
      {
        text: 'Either: both arcs are the same length',
        feedback: tex`The two arcs add up to a half circle of the 4-D sphere; they are equal only when $q_0 \cdot q_1 = 0$.`,
      },
    ],
    reveal: tex`Slerp picks whichever of $\pm q_1$ has $q_0 \cdot q_1 \ge 0$; the other sign turns the long way round.`,
    tryIt:
      'Switch Way round between the two signs of q₁: the one with q₀ · q₁ < 0 goes the long way.',
    proof: { section: 'spherical-interpolation' },
  },
  {
    id: 'arcball-double',
    scene: 'arcball',
    question: tex`The cursor moves from $\vec u$ to $\vec v$ on the ball, $30^\circ$ apart. Shoemake's arcball turns the object by the quaternion $q = q_vq_u^{-1}$, with $q_u = (0, \vec u)$ and $q_v = (0, \vec v)$. How far does the object turn?`,
    choices: [
      {
        text: tex`$15^\circ$`,
        mistake: 'half-angle',
        feedback: tex`$q$ is not built from half the drag: $q_vq_u^{-1} = (\cos\theta, \vec n\sin\theta)$ with the full $\theta = 30^\circ$.`,
      },
      {
        text: tex`$30^\circ$, following the cursor`,
        mistake: 'theta-for-2theta',
        feedback: tex`That is the follow-the-cursor quaternion, with $\theta/2$. Shoemake's holds the full $\theta$, so the sandwich turns by $2\theta$.`,
      },
      {
        text: tex`$60^\circ$`,
        correct: true,
        feedback: tex`$q = (\cos\theta, \vec n\sin\theta)$ turns by $2\theta$: twice as fast as the cursor, and any path from $\vec u$ to $\vec v$ gives the same turn.`,
      },
    ],
    reveal: tex`The object turns $60^\circ$ for a $30^\circ$ drag, and a closed loop of the cursor brings it back exactly.`,
    tryIt: 'Focus the ball and press → once: a 7.5° step on the ball turns Shoemake’s object 15°.',
    proof: { derivation: 'arcball-version', step: 'twice' },
  },
];
