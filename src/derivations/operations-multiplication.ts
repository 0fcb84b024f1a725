// "Quaternion Operations" (the product by components), "Vector Multiplication" (ERRATA #1) and
// "More Multiplication" (the product in scalar–vector form). Values are quaternions [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import {
  chain,
  edge,
  inputs,
  num,
  qmul,
  qsum,
  qt,
  qterm,
  UNIT_COEFFICIENTS,
  WXYZ,
} from './helpers';
import type { Derivation, Inputs } from './types';

const UNITS = [Q.IDENTITY, Q.I, Q.J, Q.K] as const;
const parts = (q: Q.Quat): readonly number[] => [q.w, q.x, q.y, q.z];

/** (a1 + b1i + c1j + d1k)(a2 + b2i + c2j + d2k) multiplied out term by term: Σ coef·coef·(unit·unit). */
function termByTerm(p: Q.Quat, q: Q.Quat): Q.Quat {
  const terms: Q.Quat[] = [];
  parts(p).forEach((s, m) =>
    parts(q).forEach((t, n) => terms.push(qterm(s * t, qmul(UNITS[m]!, UNITS[n]!)))),
  );
  return qsum(...terms);
}

// ---- "Quaternion Operations": multiplication ----

const Q_NAMES = ['a1', 'b1', 'c1', 'd1', 'a2', 'b2', 'c2', 'd2'] as const;
const q1 = (v: Inputs): Q.Quat => Q.quat(num(v, 'a1'), num(v, 'b1'), num(v, 'c1'), num(v, 'd1'));
const q2 = (v: Inputs): Q.Quat => Q.quat(num(v, 'a2'), num(v, 'b2'), num(v, 'c2'), num(v, 'd2'));

/** q1q2 by components ("Quaternion Operations": multiplication). */
export const quaternionMultiplication: Derivation = {
  id: 'quaternion-multiplication',
  title: 'Multiplying quaternions, component by component',
  slide: 'Quaternion Operations',
  components: UNIT_COEFFICIENTS,
  inputs: inputs(
    -2,
    2,
    ...(['a', 'b', 'c', 'd'] as const).flatMap((x) =>
      [1, 2].map((n) => [`${x}${n}`, `${x}_${n}`] as const),
    ),
  ),
  steps: chain(
    (v) => qt(Q.multiply(q1(v), q2(v))),
    [
      {
        id: 'claim',
        name: '(a₁ + b₁i + c₁j + d₁k)(a₂ + b₂i + c₂j + d₂k)',
        tex: 'q_1 q_2 = \\hl{(a_1 + b_1i + c_1j + d_1k)(a_2 + b_2i + c_2j + d_2k)}',
        why: 'write each quaternion with its units, then multiply term by term',
        value: (v) => qt(termByTerm(q1(v), q2(v))),
      },
      {
        id: 'components',
        name: '(a₁a₂ − b₁b₂ − c₁c₂ − d₁d₂)1 + (a₁b₂ + …)i + …',
        tex:
          '\\begin{aligned} &= \\hl{(a_1a_2 - b_1b_2 - c_1c_2 - d_1d_2)1} \\\\ &\\quad \\hl{+ (a_1b_2 + b_1a_2 + c_1d_2 - d_1c_2)i} \\\\ ' +
          '&\\quad \\hl{+ (a_1c_2 - b_1d_2 + c_1a_2 + d_1b_2)j} \\\\ &\\quad \\hl{+ (a_1d_2 + b_1c_2 - c_1b_2 + d_1a_2)k} \\end{aligned}',
        why: 'collect by unit, with $i^2 = j^2 = k^2 = -1$, $ij = k = -ji$, $jk = i = -kj$, $ki = j = -ik$',
        value: ({ a1, b1, c1, d1, a2, b2, c2, d2 }) => [
          a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
          a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
          a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
          a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2,
        ],
      },
    ],
    'q₁q₂',
  ),
  edgeNames: ['q₁ = q₂ = 0', 'both real', 'a₁ = a₂ = 0', 'q₁ = q₂', 'i times j'],
  edges: [
    edge(Q_NAMES, {}),
    edge(Q_NAMES, { a1: 1.5, a2: -0.5 }), // both real
    edge(Q_NAMES, { b1: 1, c1: -1, d1: 0.5, b2: 0.5, c2: 2, d2: -1 }), // both pure
    edge(Q_NAMES, { a1: 1, b1: 2, c1: -1, d1: 0.5, a2: 1, b2: 2, c2: -1, d2: 0.5 }), // q2 = q1
    edge(Q_NAMES, { b1: 1, c2: 1 }), // i·j
  ],
};

// ---- "Vector Multiplication" (ERRATA #1) ----

const V_NAMES = ['x1', 'y1', 'z1', 'x2', 'y2', 'z2'] as const;
const v1 = (v: Inputs): V.Vec3 => V.vec3(num(v, 'x1'), num(v, 'y1'), num(v, 'z1'));
const v2 = (v: Inputs): V.Vec3 => V.vec3(num(v, 'x2'), num(v, 'y2'), num(v, 'z2'));
const ERRATUM_1_NOTE =
  'The slide has the j-term $(0 - x_1z_2 - 0 - z_1x_2)$, the k-term $(0 - x_1y_2 - y_1x_2 - 0)$ and the ' +
  'scalar $-x_1x_2 - y_2y_2 - z_1z_2$; correct are $z_1x_2 - x_1z_2$, $x_1y_2 - y_1x_2$ and ' +
  '$-x_1x_2 - y_1y_2 - z_1z_2$. The slide\u2019s final line $(-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)$ is right.';

/** v1 v2 = (−v1·v2, v1×v2) ("Vector Multiplication", middle lines corrected per ERRATA #1). */
export const vectorMultiplication: Derivation = {
  id: 'vector-multiplication',
  title: 'Multiplying two vectors: $(-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)$',
  slide: 'Vector Multiplication',
  components: WXYZ,
  inputs: inputs(
    -2,
    2,
    ['x1', 'x_1'],
    ['y1', 'y_1'],
    ['z1', 'z_1'],
    ['x2', 'x_2'],
    ['y2', 'y_2'],
    ['z2', 'z_2'],
  ),
  steps: chain(
    (v) => qt(Q.multiply(Q.fromVector(v1(v)), Q.fromVector(v2(v)))),
    [
      {
        id: 'claim',
        name: '(0 + x₁i + y₁j + z₁k)(0 + x₂i + y₂j + z₂k)',
        tex: '\\vec v_1 \\vec v_2 = \\hl{(0 + x_1i + y_1j + z_1k)(0 + x_2i + y_2j + z_2k)}',
        why: 'a vector is the quaternion $(0, \\vec v)$: multiply term by term',
        value: (v) => qt(termByTerm(Q.fromVector(v1(v)), Q.fromVector(v2(v)))),
      },
      {
        id: 'components',
        name: '(0 − x₁x₂ − y₁y₂ − z₁z₂) + (0 + 0 + y₁z₂ − z₁y₂)i + …',
        tex:
          '\\begin{aligned} &= \\hl{(0 - x_1x_2 - y_1y_2 - z_1z_2)} \\\\ &\\quad \\hl{+ (0 + 0 + y_1z_2 - z_1y_2)i} \\\\ ' +
          '&\\quad \\hl{+ (0 - x_1z_2 + 0 + z_1x_2)j} \\\\ &\\quad \\hl{+ (0 + x_1y_2 - y_1x_2 + 0)k} \\end{aligned}',
        why: 'the product by components with $a_1 = a_2 = 0$',
        value: ({ x1, y1, z1, x2, y2, z2 }) => [
          0 - x1 * x2 - y1 * y2 - z1 * z2,
          0 + 0 + y1 * z2 - z1 * y2,
          0 - x1 * z2 + 0 + z1 * x2,
          0 + x1 * y2 - y1 * x2 + 0,
        ],
        slide: {
          name: 'the slide’s (… − 0 − z₁x₂)j (0 − x₁y₂ − …)k',
          number: 1,
          slideTex:
            '\\begin{aligned} &= (0 - x_1x_2 - y_1y_2 - z_1z_2) \\\\ &\\quad (0 + 0 + y_1z_2 - z_1y_2)i \\\\ ' +
            '&\\quad (0 - x_1z_2 - 0 - z_1x_2)j \\\\ &\\quad (0 - x_1y_2 - y_1x_2 - 0)k \\end{aligned}',
          note: ERRATUM_1_NOTE,
          value: ({ x1, y1, z1, x2, y2, z2 }) => [
            0 - x1 * x2 - y1 * y2 - z1 * z2,
            0 + 0 + y1 * z2 - z1 * y2,
            0 - x1 * z2 - 0 - z1 * x2,
            0 - x1 * y2 - y1 * x2 - 0,
          ],
        },
      },
      {
        id: 'simplify',
        name: '(−x₁x₂ − y₁y₂ − z₁z₂) + (y₁z₂ − z₁y₂)i + …',
        tex:
          '\\begin{aligned} &= (\\hl{-x_1x_2 - y_1y_2 - z_1z_2}) \\\\ &\\quad + (\\hl{y_1z_2 - z_1y_2})i \\\\ ' +
          '&\\quad + (\\hl{-x_1z_2 + z_1x_2})j \\\\ &\\quad + (\\hl{x_1y_2 - y_1x_2})k \\end{aligned}',
        why: 'drop the zeros',
        value: ({ x1, y1, z1, x2, y2, z2 }) => [
          -x1 * x2 - y1 * y2 - z1 * z2,
          y1 * z2 - z1 * y2,
          -x1 * z2 + z1 * x2,
          x1 * y2 - y1 * x2,
        ],
        slide: {
          name: 'the slide’s (−x₁x₂ − y₂y₂ − z₁z₂) + …',
          number: 1,
          slideTex:
            '\\begin{aligned} &= (-x_1x_2 - y_2y_2 - z_1z_2) \\\\ &\\quad + (y_1z_2 - z_1y_2)i \\\\ ' +
            '&\\quad + (-x_1z_2 + z_1x_2)j \\\\ &\\quad + (x_1y_2 - y_1x_2)k \\end{aligned}',
          note: ERRATUM_1_NOTE,
          // The slide's j- and k-terms are right here; its scalar has y2y2 for y1y2.
          value: ({ x1, y1, z1, x2, y2, z2 }) => [
            -x1 * x2 - y2 * y2 - z1 * z2,
            y1 * z2 - z1 * y2,
            -x1 * z2 + z1 * x2,
            x1 * y2 - y1 * x2,
          ],
        },
      },
      {
        id: 'dot-cross',
        name: '(−v₁·v₂, v₁ × v₂)',
        tex: '= \\hl{(-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)}',
        why: 'the scalar is minus the dot product, the vector part the cross product',
        value: (v) => {
          const c = V.cross(v1(v), v2(v));
          return [-V.dot(v1(v), v2(v)), c.x, c.y, c.z];
        },
      },
    ],
    'v₁v₂',
  ),
  edgeNames: ['v₁ = v₂ = 0', 'v₁ ⊥ v₂', 'v₁ = v₂', 'v₁ ∥ v₂', 'v₂ = 0'],
  edges: [
    edge(V_NAMES, {}),
    edge(V_NAMES, { x1: 1, y2: 1 }), // perpendicular: v1 v2 = v1 × v2
    edge(V_NAMES, { x1: 1, y1: 2, z1: -1, x2: 1, y2: 2, z2: -1 }), // v2 = v1: v1 v2 = −|v1|²
    edge(V_NAMES, { x1: 2, x2: -1 }), // parallel: no cross product
    edge(V_NAMES, { x1: 0.5, y1: 1, z1: -2 }), // v2 = 0
  ],
};

// ---- "More Multiplication" ----

const M_NAMES = ['w1', 'x1', 'y1', 'z1', 'w2', 'x2', 'y2', 'z2'] as const;
const w1 = (v: Inputs): number => num(v, 'w1');
const w2 = (v: Inputs): number => num(v, 'w2');
/** The pair (s, a) as the quaternion (s, a.x, a.y, a.z): the slides' "(w, v)" notation. */
const pair = (s: number, a: V.Vec3): Q.Quat => Q.quat(s, a.x, a.y, a.z);

/** q1q2 = (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1) ("More Multiplication"). */
export const moreMultiplication: Derivation = {
  id: 'more-multiplication',
  title: 'The product in scalar–vector form',
  slide: 'More Multiplication',
  components: WXYZ,
  inputs: inputs(
    -2,
    2,
    ['w1', 'w_1'], ['x1', 'x_1'], ['y1', 'y_1'], ['z1', 'z_1'],
    ['w2', 'w_2'], ['x2', 'x_2'], ['y2', 'y_2'], ['z2', 'z_2'],
  ), // prettier-ignore
  steps: chain(
    (v) => {
      const { w1, x1, y1, z1, w2, x2, y2, z2 } = v;
      return qt(Q.multiply(Q.quat(w1, x1, y1, z1), Q.quat(w2, x2, y2, z2)));
    },
    [
      {
        id: 'claim',
        name: '(w₁, v₁)(w₂, v₂)',
        tex: 'q_1 q_2 = \\hl{(w_1, \\vec v_1)(w_2, \\vec v_2)}',
        why: 'write each quaternion as (scalar, vector)',
        value: (v) => qt(Q.multiply(pair(w1(v), v1(v)), pair(w2(v), v2(v)))),
      },
      {
        id: 'split',
        name: '((w₁, 0) + (0, v₁))((w₂, 0) + (0, v₂))',
        tex: '= \\left(\\hl{(w_1, \\vec 0) + (0, \\vec v_1)}\\right)\\left(\\hl{(w_2, \\vec 0) + (0, \\vec v_2)}\\right)',
        why: 'a quaternion is its scalar plus its vector',
        value: (v) =>
          qt(
            Q.multiply(
              Q.add(Q.fromScalar(w1(v)), Q.fromVector(v1(v))),
              Q.add(Q.fromScalar(w2(v)), Q.fromVector(v2(v))),
            ),
          ),
      },
      {
        id: 'distribute',
        name: '(w₁, 0)(w₂, 0) + (w₁, 0)(0, v₂) + … + (0, v₁)(0, v₂)',
        tex: '= \\hl{(w_1, \\vec 0)(w_2, \\vec 0) + (w_1, \\vec 0)(0, \\vec v_2) + (0, \\vec v_1)(w_2, \\vec 0) + (0, \\vec v_1)(0, \\vec v_2)}',
        why: 'distributivity (Properties)',
        value: (v) => {
          const s1 = Q.fromScalar(w1(v));
          const s2 = Q.fromScalar(w2(v));
          const u1 = Q.fromVector(v1(v));
          const u2 = Q.fromVector(v2(v));
          return qt(
            qsum(Q.multiply(s1, s2), Q.multiply(s1, u2), Q.multiply(u1, s2), Q.multiply(u1, u2)),
          );
        },
      },
      {
        id: 'each-product',
        name: '(w₁w₂, 0) + (0, w₁v₂) + (0, w₂v₁) + (−v₁·v₂, v₁ × v₂)',
        tex:
          '= \\hl{(w_1 w_2, \\vec 0)} + \\left(\\hl{(0, w_1 \\vec v_2)} + \\hl{(0, w_2 \\vec v_1)} + ' +
          '\\hl{(-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)}\\right)',
        why: 'a scalar scales (Properties); two vectors multiply as in Vector Multiplication',
        value: (v) =>
          qt(
            qsum(
              pair(w1(v) * w2(v), V.ZERO3),
              pair(0, V.scale(v2(v), w1(v))),
              pair(0, V.scale(v1(v), w2(v))),
              pair(-V.dot(v1(v), v2(v)), V.cross(v1(v), v2(v))),
            ),
          ),
      },
      {
        id: 'collect',
        name: '(w₁w₂ − v₁·v₂, v₁ × v₂ + w₁v₂ + w₂v₁)',
        tex: '= \\hl{(w_1 w_2 - \\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2 + w_1 \\vec v_2 + w_2 \\vec v_1)}',
        why: 'add the scalar parts and the vector parts',
        value: (v) =>
          qt(
            pair(
              w1(v) * w2(v) - V.dot(v1(v), v2(v)),
              V.add(V.add(V.cross(v1(v), v2(v)), V.scale(v2(v), w1(v))), V.scale(v1(v), w2(v))),
            ),
          ),
      },
    ],
    'q₁q₂',
  ),
  edgeNames: ['q₁ = q₂ = 0', 'w₁ = 0', 'v₂ = 0', 'v₂ ∥ v₁'],
  edges: [
    edge(M_NAMES, {}),
    edge(M_NAMES, { x1: 1, y1: -2, z1: 0.5, w2: 1.5, x2: 1, y2: 1, z2: -1 }), // w1 = 0: q1 is a vector
    edge(M_NAMES, { w1: 1, x1: 1, y1: -1, z1: 2, w2: -0.5 }), // v2 = 0: q2 is a scalar
    edge(M_NAMES, { w1: 0.5, x1: 1, y1: 2, z1: 3, w2: 2, x2: -2, y2: -4, z2: -6 }), // parallel vectors
  ],
};
