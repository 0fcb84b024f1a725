// Exercises for part 2, "Quaternion operations": complex products, the units' rules, the Hamilton
// product, products of vectors, conjugates, norms and inverses. All numbers are small and whole,
// so every answer can be worked by hand.
import * as C from '../math/complex';
import { degToRad } from '../math/angles';
import * as Q from '../math/quaternion';
import type { Quat } from '../math/quaternion';
import * as V from '../math/vec3';
import {
  drawDistinct,
  factor,
  integer,
  pick,
  rounded,
  shown,
  shownSum,
  shownTuple,
  wxyz,
} from './draw';
import type { ExerciseKind, ExerciseMistake } from './types';

/** A whole-number quaternion with components in [−2, 2] and a vector part that is not zero. */
function smallQuat(random: () => number): Quat {
  for (;;) {
    const q = Q.quat(
      ...([0, 0, 0, 0].map(() => integer(random, -2, 2)) as [number, number, number, number]),
    );
    if (q.x !== 0 || q.y !== 0 || q.z !== 0) return q;
  }
}

/** The slip of writing w last: the right answer, read as (x, y, z, w). */
const wLast = (q: Quat): ExerciseMistake => ({
  answer: [q.x, q.y, q.z, q.w],
  mistake: 'w-last',
  feedback:
    'You wrote w last, as (x, y, z, w), the way three.js and gl-matrix store it. This page follows the lecture: (w, x, y, z), scalar first.',
});

/** "Complex Operations": (a₁ + b₁i)(a₂ + b₂i) with i² = −1. */
export const complexProduct: ExerciseKind = {
  id: 'complex-product',
  title: 'Multiply two complex numbers',
  section: 'complex-numbers',
  hint: { derivation: 'complex-multiplication', step: 'i-squared' },
  generate: (random) =>
    drawDistinct(random, () => {
      const [a1, b1, a2, b2] = [0, 0, 0, 0].map(() => integer(random, -4, 4)) as [
        number,
        number,
        number,
        number,
      ];
      const p = C.multiply(C.complex(a1, b1), C.complex(a2, b2));
      return {
        given: `p₁ = ${shownSum(a1, b1, 'i')}, p₂ = ${shownSum(a2, b2, 'i')}.`,
        ask: 'p₁p₂ as (real part, imaginary part)',
        size: 2,
        answers: [[p.re, p.im]],
        tolerance: 0.01,
        mistakes: [
          {
            answer: [a1 * a2 + b1 * b2, p.im],
            mistake: 'other',
            feedback: 'The real part has b₁b₂i² = −b₁b₂: with i² = −1 it is subtracted, not added.',
          },
        ],
        worked: `(${factor(a1)}·${factor(a2)} − ${factor(b1)}·${factor(b2)}) + (${factor(a1)}·${factor(b2)} + ${factor(b1)}·${factor(a2)})i = ${shownSum(p.re, p.im, 'i')}.`,
      };
    }),
};

/** "Polar Multiplication": lengths multiply, angles add. */
export const polarProduct: ExerciseKind = {
  id: 'polar-product',
  title: 'Multiply in polar form',
  section: 'complex-numbers-as-points',
  hint: { derivation: 'polar-multiplication', step: 'r1r2' },
  generate: (random) =>
    drawDistinct(random, () => {
      const [r1, r2] = [pick(random, [0.5, 1.5, 2, 3]), pick(random, [0.5, 2, 2.5, 3])];
      const [t1, t2] = [10 * integer(random, 1, 17), 10 * integer(random, 1, 17)];
      const p = C.multiply(C.fromPolar(r1, degToRad(t1)), C.fromPolar(r2, degToRad(t2)));
      const r3 = rounded(C.modulus(p), 9);
      return {
        given: `p₁ has length ${shown(r1)} at ${shown(t1)}°; p₂ has length ${shown(r2)} at ${shown(t2)}°.`,
        ask: 'p₁p₂ as (length r₃, angle θ₃ in degrees, from 0° to 360°)',
        size: 2,
        answers: [[r3, t1 + t2]],
        tolerance: 0.01,
        mistakes: [
          {
            answer: [r1 + r2, t1 + t2],
            mistake: 'other',
            feedback: 'The angles add, but the lengths multiply: r₃ = r₁r₂.',
          },
        ],
        worked: `r₃ = ${shown(r1)} · ${shown(r2)} = ${shown(r3)}, θ₃ = ${shown(t1)}° + ${shown(t2)}° = ${shown(t1 + t2)}°.`,
      };
    }),
};

const UNITS = [
  { name: 'i', q: Q.I },
  { name: 'j', q: Q.J },
  { name: 'k', q: Q.K },
] as const;

/** "Adding a Fourth Coordinate": ij = k = −ji, jk = i = −kj, ki = j = −ik. */
export const unitProduct: ExerciseKind = {
  id: 'unit-product',
  title: 'Multiply the units',
  section: 'from-three-to-four',
  hint: { derivation: 'fourth-coordinate', step: 'ij' },
  generate: (random) =>
    drawDistinct(random, () => {
      const a = pick(random, UNITS);
      const b = pick(
        random,
        UNITS.filter((u) => u !== a),
      );
      const [s, t] = [pick(random, [-3, -2, -1, 1, 2, 3]), pick(random, [-2, -1, 1, 2, 3])];
      const q = Q.multiply(Q.scale(a.q, s), Q.scale(b.q, t));
      return {
        given: `(${shownSum(0, s, a.name)}) · (${shownSum(0, t, b.name)})`,
        ask: 'the product as (w, x, y, z)',
        size: 4,
        answers: [wxyz(q)],
        tolerance: 0.01,
        mistakes: [
          {
            answer: wxyz(Q.scale(q, -1)),
            mistake: 'ij-sign',
            feedback: `The sign is flipped, as if ij = −k. Going round i → j → k → i gives +: ij = k, jk = i, ki = j; backwards gives −: ${b.name}${a.name} = −${a.name}${b.name}.`,
          },
          wLast(q),
        ],
        worked: `${factor(s)} · ${factor(t)} = ${shown(s * t)}, and ${a.name}${b.name} = ${shownTuple(wxyz(Q.multiply(a.q, b.q)))}, so the product is ${shownTuple(wxyz(q))}.`,
      };
    }),
};

/** "Quaternion Operations": the Hamilton product, component by component. */
export const quaternionProduct: ExerciseKind = {
  id: 'quaternion-product',
  title: 'Multiply two quaternions',
  section: 'quaternion-operations',
  hint: { derivation: 'quaternion-multiplication', step: 'components' },
  generate: (random) =>
    drawDistinct(random, () => {
      const [q1, q2] = [smallQuat(random), smallQuat(random)];
      const q = Q.multiply(q1, q2);
      return {
        given: `q₁ = ${shownTuple(wxyz(q1))}, q₂ = ${shownTuple(wxyz(q2))}, each as (w, x, y, z).`,
        ask: 'q₁q₂ as (w, x, y, z)',
        size: 4,
        answers: [wxyz(q)],
        tolerance: 0.01,
        mistakes: [
          {
            answer: wxyz(Q.multiply(q2, q1)),
            mistake: 'commutes',
            feedback:
              'That is q₂q₁. The two orders differ in the sign of v₁ × v₂ (ij = k but ji = −k), so order matters.',
          },
          wLast(q),
        ],
        worked: `w = w₁w₂ − v₁·v₂ = ${shown(q.w)}; v = w₁v₂ + w₂v₁ + v₁ × v₂ = ${shownTuple([q.x, q.y, q.z])}.`,
      };
    }),
};

/** "Vector Multiplication": (0, u)(0, v) = (−u · v, u × v). */
export const vectorProduct: ExerciseKind = {
  id: 'vector-product',
  title: 'Multiply two vectors as quaternions',
  section: 'products-of-vectors',
  hint: { derivation: 'vector-multiplication', step: 'dot-cross' },
  generate: (random) =>
    drawDistinct(random, () => {
      const [u, v] = [smallQuat(random), smallQuat(random)].map(Q.vectorPart) as [V.Vec3, V.Vec3];
      const c = V.cross(u, v);
      return {
        given: `u = ${shownTuple([u.x, u.y, u.z])}, v = ${shownTuple([v.x, v.y, v.z])}, as quaternions (0, u) and (0, v).`,
        ask: 'uv as (w, x, y, z)',
        size: 4,
        answers: [[-V.dot(u, v), c.x, c.y, c.z]],
        tolerance: 0.01,
        mistakes: [
          {
            answer: [V.dot(u, v), c.x, c.y, c.z],
            mistake: 'other',
            feedback: 'The scalar part is minus the dot product: i² = j² = k² = −1.',
          },
          {
            answer: [-V.dot(u, v), -c.x, -c.y, -c.z],
            mistake: 'commutes',
            feedback: 'That is vu: the cross product turns its sign when the order turns round.',
          },
        ],
        worked: `u · v = ${shown(V.dot(u, v))} and u × v = ${shownTuple([c.x, c.y, c.z])}, so uv = (${shown(-V.dot(u, v))}, ${shown(c.x)}, ${shown(c.y)}, ${shown(c.z)}).`,
      };
    }),
};

/** "Properties": (pq)* = q*p*. */
export const conjugateOfProduct: ExerciseKind = {
  id: 'conjugate-of-product',
  title: 'The conjugate of a product',
  section: 'notation-and-properties',
  hint: { derivation: 'quaternion-properties', step: 'conjugate-product' },
  generate: (random) =>
    drawDistinct(random, () => {
      const [p, q] = [smallQuat(random), smallQuat(random)];
      const answer = Q.conjugate(Q.multiply(p, q));
      return {
        given: `p = ${shownTuple(wxyz(p))}, q = ${shownTuple(wxyz(q))}, each as (w, x, y, z).`,
        ask: '(pq)* as (w, x, y, z)',
        size: 4,
        answers: [wxyz(answer)],
        tolerance: 0.01,
        mistakes: [
          {
            answer: wxyz(Q.multiply(Q.conjugate(p), Q.conjugate(q))),
            mistake: 'commutes',
            feedback: 'That is p*q*. The conjugate of a product reverses the order: (pq)* = q*p*.',
          },
        ],
        worked: `pq = ${shownTuple(wxyz(Q.multiply(p, q)))}; flip the signs of x, y, z: ${shownTuple(wxyz(answer))}.`,
      };
    }),
};

/** "Norm and Inverse": N(q) = qq* = w² + x² + y² + z². */
export const norm: ExerciseKind = {
  id: 'norm',
  title: 'The norm',
  section: 'norm-inverse',
  hint: { derivation: 'norm-and-inverse', step: 'components' },
  generate: (random) =>
    drawDistinct(random, () => {
      const q = Q.quat(
        integer(random, -3, 3),
        integer(random, -3, 3),
        integer(random, -3, 3),
        integer(random, -3, 3),
      );
      const n = Q.squaredNorm(q);
      return {
        given: `q = ${shownTuple(wxyz(q))}, as (w, x, y, z).`,
        ask: 'N(q)',
        size: 1,
        answers: [[n]],
        tolerance: 0.01,
        mistakes: [
          {
            answer: [Math.sqrt(n)],
            mistake: 'other',
            feedback:
              'That is the length |q| = √N(q). The lecture’s norm N(q) = qq* has no square root.',
          },
        ],
        worked: `N(q) = w² + x² + y² + z² = ${wxyz(q)
          .map((c) => shown(c * c))
          .join(' + ')} = ${shown(n)}.`,
      };
    }),
};

/** "Norm and Inverse": q⁻¹ = q* ÷ N(q). */
export const inverse: ExerciseKind = {
  id: 'inverse',
  title: 'The inverse',
  section: 'norm-inverse',
  hint: { derivation: 'norm-and-inverse', step: 'inverse' },
  generate: (random) =>
    drawDistinct(random, () => {
      const q = smallQuat(random);
      const n = Q.squaredNorm(q);
      const star = Q.conjugate(q);
      return {
        given: `q = ${shownTuple(wxyz(q))}, as (w, x, y, z).`,
        ask: 'q⁻¹ as (w, x, y, z), to 3 decimals',
        size: 4,
        answers: [wxyz(Q.inverse(q))],
        tolerance: 0.005,
        mistakes: [
          {
            answer: wxyz(star),
            mistake: 'other',
            feedback: `That is q*. It is the inverse only for a unit quaternion; here N(q) = ${shown(n)}, so divide by it.`,
          },
          {
            answer: wxyz(Q.scale(star, 1 / Math.sqrt(n))),
            mistake: 'other',
            feedback: `You divided by the length |q| = √${shown(n)}. Divide by N(q) = |q|² = ${shown(n)}: qq* = N(q).`,
          },
        ],
        worked: `q* = ${shownTuple(wxyz(star))} and N(q) = ${shown(n)}, so q⁻¹ = q*/N(q) = ${shownTuple(wxyz(Q.inverse(q)))}.`,
      };
    }),
};

/** The exercises of part 2, in the lecture's order. */
export const operationsExercises: readonly ExerciseKind[] = [
  complexProduct,
  polarProduct,
  unitProduct,
  quaternionProduct,
  vectorProduct,
  conjugateOfProduct,
  norm,
  inverse,
];
