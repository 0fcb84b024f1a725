// "Theorem" (its reductions, by Lemmas 1, 2 and 5) and "Finding a Basis" (w ⊥ v, n = v × w).
import { toAxisAngle } from '../math/action';
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { assume, pq, rodrigues, vecEdge, vecIn, vecInputs, vt, withUnitVec } from './action-common';
import { qmul, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const k = (v: Inputs): number => v['k'] ?? 0;
const theta = (v: Inputs): number => v['theta'] ?? 0;
const axis = (v: Inputs): V.Vec3 => vecIn(v, 'v');
const u = (v: Inputs): V.Vec3 => vecIn(v, 'u');
/** The theorem's q = (k cos θ, k v sin θ). */
const qk = (v: Inputs): Q.Quat =>
  pq(k(v) * Math.cos(theta(v)), V.scale(axis(v), k(v) * Math.sin(theta(v))));
/** The unit (cos θ, v sin θ). */
const qUnit = (v: Inputs): Q.Quat => pq(Math.cos(theta(v)), V.scale(axis(v), Math.sin(theta(v))));
const P = (v: Inputs): Q.Quat => Q.add(Q.fromScalar(v['pw'] ?? 0), Q.fromVector(u(v)));
const act = (q: Q.Quat, p: Q.Quat): Q.Quat => qmul(q, p, Q.inverse(q));
const uHat = (v: Inputs): V.Vec3 => V.normalize(u(v));

const K_NONZERO = assume('k \\neq 0', (v) => k(v) !== 0);
const U_NONZERO = assume('\\vec u \\neq \\vec 0', (v) => V.length(u(v)) > 0);

/** The theorem's reductions: any q = (k cos θ, k v sin θ) acts on p = (w, u) as a rotation of u by 2θ about v ("Theorem"). */
export const theorem: Derivation = {
  id: 'theorem',
  title: 'Theorem: q p q⁻¹ rotates p about v by 2θ',
  slide: 'Theorem',
  components: WXYZ,
  inputs: [
    { name: 'k', tex: 'k', min: -3, max: 3 },
    { name: 'theta', tex: '\\theta', min: -Math.PI, max: Math.PI },
    ...vecInputs('v', '\\vec{v}'),
    { name: 'pw', tex: 'w', min: -2, max: 2 },
    ...vecInputs('u', '\\vec{u}', -2, 2),
  ],
  normalizeInputs: (v) => withUnitVec(v, 'v'),
  steps: [
    {
      id: 'lemma-1',
      sides: ['q and 1', '|q|(cos θ′, v′ sin θ′) and v′·v′'],
      tex: "q = |q| \\left(\\cos\\theta', \\vec{v}' \\sin\\theta'\\right), \\quad \\vec{v}' \\cdot \\vec{v}' = 1",
      why: "by Lemma 1 applied to the unit $q/|q|$: its axis $\\vec v'$ is a unit vector",
      components: ['w', 'x', 'y', 'z', 'v⃗′·v⃗′'],
      check: (v) => {
        const q = qk(v);
        const f = toAxisAngle(q);
        const back = Q.scale(
          pq(Math.cos(f.halfAngle), V.scale(f.axis, Math.sin(f.halfAngle))),
          Q.length(q),
        );
        return [
          [...qt(q), 1],
          [...qt(back), V.dot(f.axis, f.axis)],
        ];
      },
      assumes: K_NONZERO,
    },
    {
      id: 'lemma-2',
      sides: ['qpq⁻¹ for q = k(cos θ, v sin θ)', '(cos θ, v sin θ) p (cos θ, v sin θ)⁻¹'],
      tex: 'qpq^{-1} = \\hl{(\\cos \\theta, \\vec{v} \\sin \\theta)}\\, p\\, \\hl{(\\cos \\theta, \\vec{v} \\sin \\theta)}^{-1}',
      why: 'by Lemma 2 with $s = 1/k$: assume $q = (\\cos\\theta, \\vec v\\sin\\theta)$ is a unit quaternion',
      check: (v) => [qt(act(qk(v), P(v))), qt(act(qUnit(v), P(v)))],
      assumes: K_NONZERO,
    },
    {
      id: 'homogeneous',
      sides: ['quq⁻¹', '|u| qûq⁻¹'],
      tex: 'q\\vec{u}q^{-1} = |\\vec{u}|\\; q \\hl{\\hat{u}} q^{-1}, \\quad \\hat{u} = \\frac{\\vec{u}}{|\\vec{u}|}',
      why: 'the action is linear, so (as for homogeneous $p$) assume $\\vec u$ is a unit vector',
      check: (v) => [
        qt(act(qUnit(v), Q.fromVector(u(v)))),
        qt(Q.scale(act(qUnit(v), Q.fromVector(uHat(v))), V.length(u(v)))),
      ],
      assumes: U_NONZERO,
    },
    {
      id: 'lemma-5',
      sides: ['qpq⁻¹', 'w + quq⁻¹'],
      tex: 'qpq^{-1} = \\hl{w + q\\vec{u}q^{-1}}',
      why: 'by Lemma 5: $w$ is unchanged, so ignore it and consider $\\vec u$',
      check: (v) => [
        qt(act(qUnit(v), P(v))),
        qt(Q.add(Q.fromScalar(v['pw'] ?? 0), act(qUnit(v), Q.fromVector(u(v))))),
      ],
    },
    {
      id: 'claim',
      sides: ['qûq⁻¹', 'û turned about v by 2θ (Rodrigues’ formula)'],
      tex: 'q\\hat{u}q^{-1} = \\hl{\\hat{u} \\text{ turned about } \\vec{v} \\text{ by } 2\\theta}',
      why: 'to prove (next slides); checked here against Rodrigues\u2019 rotation formula',
      check: (v) => [
        vt(Q.vectorPart(act(qUnit(v), Q.fromVector(uHat(v))))),
        vt(rodrigues(uHat(v), axis(v), 2 * theta(v))),
      ],
      assumes: U_NONZERO,
    },
  ],
  edgeNames: ['θ = 0', 'k = 2, θ = π/2', 'k = 0', 'k < 0, u = 0', 'u along v'],
  edges: [
    { k: 1, theta: 0, ...vecEdge('v', 0, 0, 1), pw: 1, ...vecEdge('u', 1, 0, 0) },
    { k: 2, theta: Math.PI / 2, ...vecEdge('v', 0, 0, 1), pw: 0, ...vecEdge('u', 1, 0, 0) },
    { k: 0, theta: 0.5, ...vecEdge('v', 1, 0, 0), pw: 1, ...vecEdge('u', 0, 1, 0) },
    { k: -0.5, theta: 1, ...vecEdge('v', 0, 1, 0), pw: -1, ...vecEdge('u', 0, 0, 0) },
    { k: 1, theta: 0.7, ...vecEdge('v', 0, 1, 0), pw: 0, ...vecEdge('u', 0, 2, 0) },
  ],
};

const w = (v: Inputs): V.Vec3 => V.subtract(u(v), V.scale(axis(v), V.dot(u(v), axis(v))));
const wHat = (v: Inputs): V.Vec3 => V.normalize(w(v));
const n = (v: Inputs): V.Vec3 => V.cross(axis(v), wHat(v));
const W_NONZERO = assume('\\vec u \\neq \\pm\\vec v', (v) => V.length(w(v)) > 1e-9);

/** w = u − (u·v)v is perpendicular to v and coplanar with u; (v, w, v × w) is orthonormal ("Finding a Basis"). */
export const findingABasis: Derivation = {
  id: 'finding-a-basis',
  title: 'Finding a basis (v, w, n)',
  slide: 'Finding a Basis',
  inputs: [...vecInputs('v', '\\vec{v}'), ...vecInputs('u', '\\vec{u}')],
  normalizeInputs: (v) => withUnitVec(withUnitVec(v, 'v'), 'u'),
  steps: [
    {
      id: 'perpendicular',
      sides: ['w·v', 'u·v − (u·v)(v·v)'],
      tex: '\\vec{w} \\cdot \\vec{v} = \\vec{u} \\cdot \\vec{v} - (\\vec{u} \\cdot \\vec{v})(\\vec{v} \\cdot \\vec{v})',
      why: 'with $\\vec w = \\vec u - (\\vec u \\cdot \\vec v)\\vec v$, the dot product distributes',
      check: (v) => [
        V.dot(w(v), axis(v)),
        V.dot(u(v), axis(v)) - V.dot(u(v), axis(v)) * V.dot(axis(v), axis(v)),
      ],
    },
    {
      id: 'unit-v',
      sides: ['u·v − (u·v)(v·v)', '0'],
      tex: '= \\vec{u} \\cdot \\vec{v} - (\\vec{u} \\cdot \\vec{v})\\hl{(1)} = \\hl{0}',
      why: '$\\vec v$ is a unit vector, so $\\vec w \\perp \\vec v$',
      check: (v) => [V.dot(u(v), axis(v)) - V.dot(u(v), axis(v)) * V.dot(axis(v), axis(v)), 0],
    },
    {
      id: 'coplanar',
      sides: ['u', '(u·v)v + w'],
      tex: '\\vec{u} = (\\vec{u} \\cdot \\vec{v})\\vec{v} + \\vec{w}',
      why: 'rearrange: $\\vec w$ is in the plane of $\\vec u$ and $\\vec v$',
      check: (v) => [vt(u(v)), vt(V.add(V.scale(axis(v), V.dot(u(v), axis(v))), w(v)))],
    },
    {
      id: 'unit-w',
      sides: ['ŵ·ŵ', '1'],
      tex: '\\hat{w} = \\frac{\\vec{w}}{|\\vec{w}|}, \\quad \\hat{w} \\cdot \\hat{w} = 1',
      why: 'for simplicity, assume $\\vec w$ is a unit vector (it is $\\vec 0$ when $\\vec u = \\pm \\vec v$)',
      check: (v) => [V.dot(wHat(v), wHat(v)), 1],
      assumes: W_NONZERO,
    },
    {
      id: 'n',
      sides: ['n·v, n·ŵ, n·n', '0, 0, 1'],
      tex: '\\vec{n} = \\vec{v} \\times \\hat{w}: \\quad \\vec{n} \\cdot \\vec{v} = \\vec{n} \\cdot \\hat{w} = 0, \\ \\vec{n} \\cdot \\vec{n} = 1',
      why: 'a cross product is perpendicular to both factors; $|\\vec n| = |\\vec v||\\hat w| \\sin 90^\\circ = 1$',
      check: (v) => [
        [V.dot(n(v), axis(v)), V.dot(n(v), wHat(v)), V.dot(n(v), n(v))],
        [0, 0, 1],
      ],
      assumes: W_NONZERO,
    },
    {
      id: 'orthonormal',
      sides: ['v·v, ŵ·ŵ, n·n, v·ŵ, v·n, ŵ·n and v × ŵ', '1, 1, 1, 0, 0, 0 and n'],
      tex: '(\\vec{v}, \\hat{w}, \\vec{n}) \\text{ is ortho-normal, and } \\vec{v} \\times \\hat{w} = \\vec{n}',
      why: 'unit lengths and zero dot products, right-handed',
      check: (v) => {
        const [a, b, c] = [axis(v), wHat(v), n(v)];
        const dots = [V.dot(a, a), V.dot(b, b), V.dot(c, c), V.dot(a, b), V.dot(a, c), V.dot(b, c)];
        return [
          [...dots, ...vt(V.cross(a, b))],
          [1, 1, 1, 0, 0, 0, ...vt(c)],
        ];
      },
      assumes: W_NONZERO,
    },
  ],
  edgeNames: ['u = v', 'u = −v', 'u ⊥ v', 'u at 45° to v'],
  edges: [
    { ...vecEdge('v', 0, 0, 1), ...vecEdge('u', 0, 0, 1) },
    { ...vecEdge('v', 0, 0, 1), ...vecEdge('u', 0, 0, -1) },
    { ...vecEdge('v', 0, 0, 1), ...vecEdge('u', 1, 0, 0) },
    { ...vecEdge('v', Math.SQRT1_2, Math.SQRT1_2, 0), ...vecEdge('u', 0, 1, 0) },
  ],
};
