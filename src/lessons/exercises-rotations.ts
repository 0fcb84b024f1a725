// Exercises for part 3, "Rotations with quaternions": the angle a quaternion turns by, the
// quaternion of a turn, the sandwich, the matrix and back, slerp's short way and the arcball.
import { act, fromAxisRotationAngle, rotateVector } from '../math/action';
import { degToRad, radToDeg } from '../math/angles';
import * as Q from '../math/quaternion';
import type { Quat } from '../math/quaternion';
import { toRotationMatrix } from '../math/rotation-matrix';
import * as V from '../math/vec3';
import { drawDistinct, integer, pick, rounded, shown, shownTuple, wxyz } from './draw';
import type { ExerciseKind, ExerciseMistake } from './types';

/** A unit axis from a few whole-number directions, so its components stay readable. */
function axis(random: () => number): V.Vec3 {
  const d = pick(random, [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 1, 0],
    [0, 1, 1],
    [1, 0, 1],
    [1, 1, 1],
    [1, -1, 0],
    [2, 1, 2],
    [1, 2, 2],
  ] as const);
  const sign = pick(random, [1, -1]);
  return V.normalize(V.vec3(sign * d[0], d[1], d[2]));
}

/** q rounded to 3 decimals, as the page shows it; answers are worked from what is shown. */
const shownQuat = (q: Quat): Quat => Q.quat(rounded(q.w), rounded(q.x), rounded(q.y), rounded(q.z));

/** The angle, in degrees, between two directions. */
const angleBetween = (u: V.Vec3, v: V.Vec3): number =>
  radToDeg(Math.atan2(V.length(V.cross(u, v)), V.dot(u, v)));

/** The rotation angle of q = (cos θ, v sin θ) in degrees: 2θ, from the shown (nearly unit) numbers. */
const rotationDegrees = (q: Quat): number =>
  2 * radToDeg(Math.atan2(Math.hypot(q.x, q.y, q.z), q.w));

/** "The Claim" and "Interpretation": q = (cos θ, v sin θ) turns by 2θ. */
export const rotationAngle: ExerciseKind = {
  id: 'rotation-angle',
  title: 'How far a quaternion turns',
  section: 'rotation-claim',
  hint: { derivation: 'interpretation', step: 'angle' },
  generate: (random) =>
    drawDistinct(random, () => {
      const q = shownQuat(
        fromAxisRotationAngle(axis(random), degToRad(10 * integer(random, 2, 34))),
      );
      const turn = rotationDegrees(q);
      return {
        given: `q = ${shownTuple(wxyz(q))}, a unit quaternion written (w, x, y, z).`,
        ask: 'the angle q p q⁻¹ turns by, in degrees (0° to 360°), about the axis along q’s vector part (x, y, z)',
        size: 1,
        answers: [[turn]],
        tolerance: 0.5,
        angle: true,
        mistakes: [
          {
            answer: [turn / 2],
            mistake: 'theta-for-2theta',
            feedback: `That is θ = arccos w, the angle written in q. The sandwich turns by twice it: 2θ ≈ ${shown(rounded(turn, 1))}°.`,
          },
          {
            answer: [2 * radToDeg(Math.atan2(Math.hypot(q.w, q.x, q.y), q.z))],
            mistake: 'w-last',
            feedback:
              'You read the last number as w. Here q is written (w, x, y, z): w comes first.',
          },
        ],
        worked: `θ = arccos(${shown(q.w)}) ≈ ${shown(rounded(turn / 2, 1))}°, so q turns by 2θ ≈ ${shown(rounded(turn, 1))}°.`,
      };
    }),
};

/** "Lemma 1": the rotation by φ about n is q = (cos φ/2, n sin φ/2), and −q gives it too. */
export const quaternionOfTurn: ExerciseKind = {
  id: 'quaternion-of-turn',
  title: 'The quaternion of a turn',
  section: 'lemmas-and-theorem',
  hint: { derivation: 'lemma-1', step: 'axis' },
  generate: (random) =>
    drawDistinct(random, () => {
      const name = pick(random, ['x', 'y', 'z'] as const);
      const n = { x: V.X_AXIS, y: V.Y_AXIS, z: V.Z_AXIS }[name];
      const phi = pick(random, [30, 45, 60, 90, 120, 135, 150, 180, 240, 270]);
      const q = fromAxisRotationAngle(n, degToRad(phi));
      const whole = Q.quat(
        Math.cos(degToRad(phi)),
        ...([n.x, n.y, n.z].map((c) => c * Math.sin(degToRad(phi))) as [number, number, number]),
      );
      return {
        given: `A turn of ${shown(phi)}° about the ${name} axis.`,
        ask: 'a unit quaternion for it, as (w, x, y, z), to 3 decimals',
        size: 4,
        answers: [wxyz(q), wxyz(Q.scale(q, -1))],
        tolerance: 0.005,
        mistakes: [
          {
            answer: wxyz(whole),
            mistake: 'half-angle',
            feedback: `That is (cos φ, n sin φ): it turns by 2φ = ${shown(2 * phi)}°. The quaternion holds half the angle: (cos φ/2, n sin φ/2).`,
          },
          {
            answer: [q.x, q.y, q.z, q.w],
            mistake: 'w-last',
            feedback:
              'You wrote w last, as (x, y, z, w). This page writes (w, x, y, z): cos φ/2 comes first.',
          },
        ],
        worked: `φ/2 = ${shown(phi / 2)}°: q = (cos ${shown(phi / 2)}°, ${name}·sin ${shown(phi / 2)}°) = ${shownTuple(wxyz(q))}; −q is the same rotation.`,
      };
    }),
};

/** "The Theorem": p′ = q p q⁻¹. */
export const sandwich: ExerciseKind = {
  id: 'sandwich',
  title: 'Turn a point with q p q⁻¹',
  section: 'proof-in-a-basis',
  hint: { derivation: 'interpretation', step: 'done' },
  generate: (random) =>
    drawDistinct(random, () => {
      const n = pick(random, [V.X_AXIS, V.Y_AXIS, V.Z_AXIS]);
      const phi = pick(random, [90, -90, 180]);
      const q = shownQuat(fromAxisRotationAngle(n, degToRad(phi)));
      const p = V.vec3(integer(random, -2, 2), integer(random, -2, 2), integer(random, -2, 2));
      const turned = (by: Quat): number[] => {
        const r = act(by, Q.fromVector(p));
        return [r.x, r.y, r.z];
      };
      const half = fromAxisRotationAngle(n, degToRad(phi / 2));
      return {
        given: `q = ${shownTuple(wxyz(q))} as (w, x, y, z), and the point p = ${shownTuple([p.x, p.y, p.z])}.`,
        ask: 'q p q⁻¹ as (x, y, z), to 2 decimals',
        size: 3,
        answers: [turned(q)],
        tolerance: 0.01,
        mistakes: [
          {
            answer: turned(half),
            mistake: 'theta-for-2theta',
            feedback: `You turned p by θ = ${shown(Math.abs(phi) / 2)}°, the angle written in q. The sandwich turns by 2θ = ${shown(Math.abs(phi))}°.`,
          },
          {
            answer: turned(Q.inverse(q)),
            mistake: 'other',
            feedback:
              'That is q⁻¹ p q: the same turn the other way round. The lecture’s action is q p q⁻¹.',
          },
        ],
        worked: `q = (cos θ, n sin θ) with θ = ${shown(phi / 2)}°, so p turns by 2θ = ${shown(phi)}° about n: ${shownTuple(turned(q))}.`,
      };
    }),
};

/** "Full Action": an off-diagonal entry of the rotation matrix, e.g. a₃₂ = 2(yz + wx). */
export const matrixEntry: ExerciseKind = {
  id: 'matrix-entry',
  title: 'An entry of the rotation matrix',
  section: 'quaternions-as-matrices',
  hint: { derivation: 'full-action', step: 'unit' },
  generate: (random) =>
    drawDistinct(random, () => {
      const q = shownQuat(
        fromAxisRotationAngle(axis(random), degToRad(10 * integer(random, 3, 15))),
      );
      const m = toRotationMatrix(q);
      const [row, column] = pick(random, [
        [1, 2],
        [1, 3],
        [2, 1],
        [2, 3],
        [3, 1],
        [3, 2],
      ] as const);
      const entry = (r: number, c: number) => m[3 * (r - 1) + (c - 1)]!;
      // The Full Action's off-diagonal entries: 2(ab ± wc), each with its own pair.
      const formulas: Record<string, [string, string, string, 1 | -1]> = {
        '12': ['x', 'y', 'z', -1],
        '13': ['x', 'z', 'y', 1],
        '21': ['x', 'y', 'z', 1],
        '23': ['y', 'z', 'x', -1],
        '31': ['x', 'z', 'y', -1],
        '32': ['y', 'z', 'x', 1],
      };
      const [a, b, c, sign] = formulas[`${row}${column}`]!;
      const value = (name: string) => shown(q[name as 'x' | 'y' | 'z']);
      const formula = `2(${a}${b} ${sign > 0 ? '+' : '−'} w${c}) = 2(${value(a)}·${value(b)} ${sign > 0 ? '+' : '−'} ${shown(q.w)}·${value(c)})`;
      const sub = '₀₁₂₃';
      const name = `a${sub[row]}${sub[column]}`;
      const transposed: ExerciseMistake = {
        answer: [entry(column, row)],
        mistake: 'other',
        feedback: `That is a${sub[column]}${sub[row]}: rows and columns swapped, the entry of the matrix of q⁻¹. The first index is the row.`,
      };
      return {
        given: `q = ${shownTuple(wxyz(q))}, a unit quaternion written (w, x, y, z).`,
        ask: `the entry ${name} (row ${row}, column ${column}) of its 3 × 3 rotation matrix, to 2 decimals`,
        size: 1,
        answers: [[entry(row, column)]],
        tolerance: 0.01,
        mistakes: [transposed],
        worked: `${name} = ${formula} = ${shown(entry(row, column))}.`,
      };
    }),
};

/** "Matrix to Quaternion": w = √(1 + a₁₁ + a₂₂ + a₃₃) / 2. */
export const wFromTrace: ExerciseKind = {
  id: 'w-from-trace',
  title: 'w from the matrix’s diagonal',
  section: 'back-from-a-matrix',
  hint: { derivation: 'matrix-to-quaternion', step: 'w' },
  generate: (random) =>
    drawDistinct(random, () => {
      const q = fromAxisRotationAngle(axis(random), degToRad(10 * integer(random, 2, 12)));
      const m = toRotationMatrix(q).map((x) => rounded(x));
      const trace = m[0]! + m[4]! + m[8]!;
      const rows = [0, 3, 6].map((i) => shownTuple(m.slice(i, i + 3))).join(', ');
      return {
        given: `A rotation matrix R with rows ${rows}.`,
        ask: 'the w ≥ 0 of a unit quaternion for R, to 3 decimals',
        size: 1,
        answers: [[Math.sqrt(1 + trace) / 2]],
        tolerance: 0.005,
        mistakes: [
          {
            answer: [(1 + trace) / 4],
            mistake: 'other',
            feedback: '(1 + trace)/4 is w². Take its square root.',
          },
        ],
        worked: `trace = ${shown(trace)}, 4w² = 1 + trace = ${shown(1 + trace)}, so w = √${shown(1 + trace)} / 2 = ${shown(Math.sqrt(1 + trace) / 2)}.`,
      };
    }),
};

/** "Spherical Interpolation": slerp picks ±q₁ with q₀ · q₁ ≥ 0, the short way. */
export const slerpShortWay: ExerciseKind = {
  id: 'slerp-short-way',
  title: 'Slerp’s short way',
  section: 'spherical-interpolation',
  hint: { section: 'spherical-interpolation' },
  generate: (random) =>
    drawDistinct(random, () => {
      const q1 = shownQuat(
        Q.scale(fromAxisRotationAngle(axis(random), degToRad(10 * integer(random, 2, 16))), -1),
      );
      const v = Math.hypot(q1.x, q1.y, q1.z);
      const short = 2 * radToDeg(Math.atan2(v, Math.abs(q1.w)));
      return {
        given: `q₀ = (1, 0, 0, 0) and q₁ = ${shownTuple(wxyz(q1))}, as (w, x, y, z).`,
        ask: 'how many degrees the object turns when slerp goes from q₀ to q₁ the short way',
        size: 1,
        answers: [[short]],
        tolerance: 0.5,
        mistakes: [
          {
            answer: [2 * radToDeg(Math.atan2(v, q1.w))],
            mistake: 'long-way',
            feedback: `That is the long way round: q₀ · q₁ = ${shown(q1.w)} < 0. Slerp to −q₁ instead, the same pose, and it turns ${shown(short)}°.`,
          },
        ],
        worked: `q₀ · q₁ = ${shown(q1.w)} < 0, so use −q₁; the turn is 2 arccos(${shown(-q1.w)}) = ${shown(short)}°.`,
      };
    }),
};

/** "Arcball Version": q = q_v q_u⁻¹ turns the object by twice the angle from u to v. */
export const arcballTurn: ExerciseKind = {
  id: 'arcball-turn',
  title: 'How far the arcball turns',
  section: 'arcball-double-angle',
  hint: { derivation: 'arcball-version', step: 'twice' },
  generate: (random) =>
    drawDistinct(random, () => {
      const u0 = V.normalize(
        V.vec3(integer(random, -3, 3), integer(random, -3, 3), integer(random, 2, 4)),
      );
      const turnAxis = V.normalize(V.cross(u0, V.normalize(V.vec3(integer(random, -2, 2), 1, 0))));
      const v0 = rotateVector(
        fromAxisRotationAngle(turnAxis, degToRad(5 * integer(random, 2, 16))),
        u0,
      );
      const [u, v] = [u0, v0].map((w) => V.vec3(rounded(w.x), rounded(w.y), rounded(w.z))) as [
        V.Vec3,
        V.Vec3,
      ];
      const theta = angleBetween(u, v);
      return {
        given: `The cursor moves from u = ${shownTuple([u.x, u.y, u.z])} to v = ${shownTuple([v.x, v.y, v.z])} on the ball.`,
        ask: 'how many degrees Shoemake’s q = q_v q_u⁻¹ turns the object',
        size: 1,
        answers: [[2 * theta]],
        tolerance: 1,
        angle: true,
        mistakes: [
          {
            answer: [theta],
            mistake: 'theta-for-2theta',
            feedback: `That is θ, the angle the cursor moves on the ball (${shown(theta)}°). q = (cos θ, n sin θ) turns by 2θ.`,
          },
        ],
        worked: `u · v = ${shown(V.dot(u, v))}, so θ = ${shown(theta)}° and the object turns 2θ = ${shown(2 * theta)}°.`,
      };
    }),
};

/** The exercises of part 3, in the lecture's order. */
export const rotationsExercises: readonly ExerciseKind[] = [
  rotationAngle,
  quaternionOfTurn,
  sandwich,
  matrixEntry,
  wFromTrace,
  slerpShortWay,
  arcballTurn,
];
