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
    id: 'belt-360',
    scene: 'belt-trick',
    question: tex`A ribbon joins a fixed frame to an object. Turn the object by $360^\circ$ about the ribbon's length: it is back where it started, but the ribbon is twisted once. Holding the object still, can you move the ribbon so it lies flat again?`,
    choices: [
      {
        text: 'Yes: the object is back where it began, so the twist can be undone',
        mistake: 'sign-of-q',
        feedback: tex`The object is back, but the path is not: turning by $360^\circ$ takes $q$ from $1$ to $-1$. The ribbon's cross-sections run from $1$ to $-1$, and sliding them about keeps that, while a flat ribbon is $1$ all along.`,
      },
      {
        text: 'No, and a second 360° turn only makes it worse',
        feedback: tex`Twice round is the surprise: $720^\circ$ takes $q$ from $1$ through $-1$ back to $1$, and that ribbon does come flat.`,
      },
      {
        text: tex`No; but after $720^\circ$ it can`,
        correct: true,
        feedback: tex`$360^\circ$ ends at $q = -1$, $720^\circ$ at $q = +1$. Only a path that ends at $+1$ can be slid to no path at all.`,
      },
    ],
    reveal: tex`After $360^\circ$ the ribbon cannot be flattened with the object held; after $720^\circ$ it can, because $q(720^\circ) = +1$.`,
    tryIt: 'Press 360° and try Untangle; then press 720° and play the untangling.',
    proof: { section: 'the-belt-trick' },
  },
  {
    id: 'ball-antipodes',
    scene: 'rotation-ball',
    question: tex`Each rotation is drawn as the point $\theta\vec n$ of a ball of radius $\pi$: a turn by $\theta$ about $\vec n$. Which two points are the same rotation?`,
    choices: [
      {
        text: tex`$\theta\vec n$ and $-\theta\vec n$, for any $\theta$`,
        feedback: tex`$-\theta\vec n$ turns by $\theta$ the other way round: the inverse rotation, a different one unless $\theta = \pi$.`,
      },
      {
        text: tex`$\pi\vec n$ and $-\pi\vec n$, on the surface`,
        correct: true,
        feedback: tex`A half turn clockwise and a half turn anticlockwise end in the same place. So opposite points of the surface are one rotation, and a path that reaches the surface comes back in on the other side.`,
      },
      {
        text: tex`The centre and the surface`,
        mistake: 'half-angle',
        feedback: tex`The surface is a turn by $\pi$, half a turn; no turn ($0$, the centre) is only reached again at $2\pi$, which here is the same as $0$ on the way back in.`,
      },
    ],
    reveal: tex`$\pi\vec n$ and $-\pi\vec n$ are the same rotation: a $360^\circ$ turn runs to the surface and jumps to the opposite point.`,
    tryIt: 'Press 360° and find the marked jump; then press 720° and shrink the loop.',
    proof: { section: 'ball-of-rotations' },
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
    id: 'unity-to-threejs',
    scene: 'conventions',
    question: tex`Unity's $z$ points into the screen (a left-handed frame); three.js's points toward you. A Unity object's rotation prints as $(x, y, z, w) = (0, 0, 0.383, 0.924)$: $45^\circ$ about its $z$. The same turn, written for three.js, is…`,
    choices: [
      {
        text: tex`$(0, 0, -0.383, 0.924)$`,
        feedback: tex`The axis does flip, to $-z$ in three.js's terms, but a mirror also reverses which way is positive: the same turn is $-45^\circ$ about $-z$, which is $+45^\circ$ about $+z$. The vector part moves as $(-x, -y, z)$, so $z$ keeps its sign.`,
      },
      {
        text: tex`$(0, 0, 0.383, 0.924)$`,
        correct: true,
        feedback: tex`A mirror keeps $w$ and sends the vector part to $\det P \cdot P\vec v = (-x, -y, z)$. With $x = y = 0$ nothing changes: the axis flips and so does the sense of turning, and the two cancel.`,
      },
      {
        text: tex`$(0.924, 0, 0, 0.383)$`,
        mistake: 'w-last',
        feedback: tex`That moves $w$ to the front, as the lecture writes it. three.js stores $(x, y, z, w)$ just as Unity does: only the mirror differs.`,
      },
    ],
    reveal: tex`Unity to three.js: $(x, y, z) \mapsto (x, y, -z)$ for a point, $(x, y, z, w) \mapsto (-x, -y, z, w)$ for a quaternion.`,
    tryIt:
      'Paste new Quaternion(0f, 0f, 0.383f, 0.924f): the scene reads it as Unity’s, draws Unity’s axes beside the lecture’s, and copies it out for three.js.',
    proof: { section: 'conventions-in-code' },
  },
  {
    id: 'projection-line',
    scene: 'hypersphere',
    question: tex`The 4-D sphere of unit quaternions is drawn in space like a map of the globe, seen from the point $-1$: $1$ sits at the centre, and $-1$ is infinitely far away in every direction. A steady turn about one axis takes $q$ from $1$ to $-1$ (at $360^\circ$) and back to $1$ (at $720^\circ$). What does that path look like on the map?`,
    choices: [
      {
        text: 'A circle around the centre',
        feedback: tex`Most great circles do land as circles, but this one passes through $-1$, the pole the map is drawn from, and a circle through the pole goes off to infinity: a straight line.`,
      },
      {
        text: tex`A straight line through the centre, along $\vec n$`,
        correct: true,
        feedback: tex`Every point is $\vec n\sin\frac{\alpha}{2}/(1 + \cos\frac{\alpha}{2}) = \vec n\tan\frac{\alpha}{4}$: the line along $\vec n$, from the centre ($\alpha = 0$) out to infinity at $\alpha = 360^\circ$ ($q = -1$), and back in from the other side.`,
      },
      {
        text: tex`A single point: it is one rotation axis`,
        mistake: 'sign-of-q',
        feedback: tex`The axis stays, but $q$ moves: its $w$ runs from $1$ down to $-1$ and back, so its point on the map moves too.`,
      },
    ],
    reveal: tex`The turn about $\vec n$ is the straight line along $\vec n$: $\vec p = \vec n\tan\frac{\alpha}{4}$. Great circles through the pole are lines; all the others are circles.`,
    tryIt:
      'Choose the turn path and play it: q runs out along a line, off the map at 360°, and back.',
    proof: { section: 'the-3-sphere' },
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
