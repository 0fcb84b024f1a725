// Exercises for part 1, "Shortcomings of other rotation methods": gimbal lock, the order of two
// turns, the long way round in angles, and the great circle's angle.
import { fromAxisRotationAngle, rotateVector } from '../math/action';
import { degToRad, radToDeg } from '../math/angles';
import * as V from '../math/vec3';
import { drawDistinct, integer, pick, shown, shownTuple } from './draw';
import type { ExerciseKind } from './types';

const AXES = [
  { name: 'x', axis: V.X_AXIS },
  { name: 'y', axis: V.Y_AXIS },
  { name: 'z', axis: V.Z_AXIS },
] as const;

/** A whole-number vector with components in [−2, 2], not zero. */
function smallVector(random: () => number): V.Vec3 {
  for (;;) {
    const v = V.vec3(integer(random, -2, 2), integer(random, -2, 2), integer(random, -2, 2));
    if (V.length(v) > 0) return v;
  }
}

/** Components as whole numbers where a quarter turn leaves them so (no −0, no 0.9999999). */
const clean = (v: V.Vec3): number[] => [v.x, v.y, v.z].map((c) => Math.round(c * 1e9) / 1e9 + 0);

/** "Euler Angles": at β = 90°, R_z(γ)R_y(90°)R_x(α) = R_y(90°)R_x(α − γ). */
export const gimbalLockAngle: ExerciseKind = {
  id: 'gimbal-lock-angle',
  title: 'What is left at gimbal lock',
  section: 'euler-angles',
  hint: { section: 'euler-angles' },
  generate: (random) =>
    drawDistinct(random, () => {
      const alpha = 10 * integer(random, -9, 9);
      const gamma = 10 * integer(random, -9, 9);
      const delta = alpha - gamma;
      return {
        given: `Euler angles (α, β, γ) = (${shown(alpha)}°, 90°, ${shown(gamma)}°), with R = R_z(γ) R_y(β) R_x(α).`,
        ask: 'δ in degrees, where R = R_y(90°) R_x(δ)',
        size: 1,
        answers: [[delta]],
        tolerance: 0.5,
        angle: true,
        mistakes: [
          {
            answer: [alpha + gamma],
            mistake: 'other',
            feedback:
              'α + γ is what is left at β = −90°. At +90° the first and last turns are about the same axis in opposite senses, so only their difference counts.',
          },
        ],
        worked: `At β = 90° only α − γ matters: δ = ${shown(alpha)}° − ${gamma < 0 ? `(${shown(gamma)}°)` : `${shown(gamma)}°`} = ${shown(delta)}°.`,
      };
    }),
};

/** "Cardan Angles": two quarter turns about different axes, in both orders, land apart. */
export const turnOrder: ExerciseKind = {
  id: 'turn-order',
  title: 'Two turns, in order',
  section: 'cardan-angles',
  hint: { section: 'cardan-angles' },
  generate: (random) =>
    drawDistinct(random, () => {
      const first = pick(random, AXES);
      const second = pick(
        random,
        AXES.filter((a) => a !== first),
      );
      const a = pick(random, [90, -90]);
      const b = pick(random, [90, -90]);
      const p = smallVector(random);
      const qa = fromAxisRotationAngle(first.axis, degToRad(a));
      const qb = fromAxisRotationAngle(second.axis, degToRad(b));
      const right = clean(rotateVector(qb, rotateVector(qa, p)));
      const swapped = clean(rotateVector(qa, rotateVector(qb, p)));
      return {
        given: `p = ${shownTuple([p.x, p.y, p.z])}. Turn it by ${shown(a)}° about ${first.name}, then by ${shown(b)}° about ${second.name} (turns are right-handed).`,
        ask: 'where p ends, as (x, y, z)',
        size: 3,
        answers: [right],
        tolerance: 0.01,
        mistakes: [
          {
            answer: swapped,
            mistake: 'commutes',
            feedback: `That is where the two turns take p in the other order (${second.name} first). Rotations do not commute, so Cardan angles must fix the order.`,
          },
        ],
        worked: `About ${first.name}: p → ${shownTuple(clean(rotateVector(qa, p)))}; then about ${second.name}: → ${shownTuple(right)}.`,
      };
    }),
};

/** "Cardan Interpolation": sliding a yaw from near 180° to near −180° goes the long way round. */
export const shortestTurn: ExerciseKind = {
  id: 'shortest-turn',
  title: 'The short way between two angles',
  section: 'cardan-interpolation',
  hint: { section: 'cardan-interpolation' },
  generate: (random) =>
    drawDistinct(random, () => {
      const from = integer(random, 150, 179);
      const to = -integer(random, 150, 179);
      const slid = from - to;
      return {
        given: `A keyframe has yaw ${shown(from)}°; the next has yaw ${shown(to)}°.`,
        ask: 'the smallest turn between the two poses, in degrees (0° to 180°)',
        size: 1,
        answers: [[360 - slid]],
        tolerance: 0.5,
        mistakes: [
          {
            answer: [slid],
            mistake: 'long-way',
            feedback: `That is how far sliding the angle turns: through 0°, the long way round. The names are ${shown(slid)}° apart, the poses only ${shown(360 - slid)}°.`,
          },
        ],
        worked: `${shown(from)}° − (${shown(to)}°) = ${shown(slid)}°, so the short way is 360° − ${shown(slid)}° = ${shown(360 - slid)}°.`,
      };
    }),
};

/** "Great Circle Rotation": φ = atan2(|u × v|, u · v). */
export const greatCircleAngle: ExerciseKind = {
  id: 'great-circle-angle',
  title: 'The great circle’s angle',
  section: 'great-circle-rotation',
  hint: { section: 'great-circle-rotation' },
  generate: (random) =>
    drawDistinct(random, () => {
      let u = smallVector(random);
      let v = smallVector(random);
      while (V.length(V.cross(u, v)) === 0) [u, v] = [smallVector(random), smallVector(random)];
      const phi = Math.atan2(V.length(V.cross(u, v)), V.dot(u, v));
      return {
        given: `u = ${shownTuple([u.x, u.y, u.z])}, v = ${shownTuple([v.x, v.y, v.z])} (directions; normalize them if you like).`,
        ask: 'the angle φ through which u turns onto v, in degrees',
        size: 1,
        answers: [[radToDeg(phi)]],
        tolerance: 0.5,
        angle: true,
        mistakes: [
          {
            answer: [phi],
            mistake: 'other',
            feedback: `That is φ in radians (${shown(phi)}); the answer asks for degrees.`,
          },
        ],
        worked: `u · v = ${shown(V.dot(u, v))}, |u × v| = ${shown(V.length(V.cross(u, v)))}, so φ = atan2(${shown(V.length(V.cross(u, v)))}, ${shown(V.dot(u, v))}) = ${shown(radToDeg(phi))}°.`,
      };
    }),
};

/** The exercises of part 1, in the lecture's order. */
export const shortcomingsExercises: readonly ExerciseKind[] = [
  gimbalLockAngle,
  turnOrder,
  shortestTurn,
  greatCircleAngle,
];
