// "Interpretation": w' = q w q⁻¹ is perpendicular to v, at angle 2θ from w; so q u q⁻¹ keeps the v
// part of u and turns the w part by 2θ about v. Values are numbers and vectors [x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { vecEdge, vecIn, vecInputs, vt, withUnitVec } from './action-common';
import { axis, q, theta, THETA_INPUT } from './action-sandwich';
import { chain, qmul, type ChainLine } from './helpers';
import type { Derivation, Inputs } from './types';

const u = (v: Inputs): V.Vec3 => vecIn(v, 'u');
const act = (v: Inputs, a: V.Vec3): V.Vec3 =>
  Q.vectorPart(qmul(q(v), Q.fromVector(a), Q.inverse(q(v))));
/** u − (u·v)v, the part of u perpendicular to v ("Finding a Basis"). */
const wRaw = (v: Inputs): V.Vec3 => V.subtract(u(v), V.scale(axis(v), V.dot(u(v), axis(v))));
/** The unit w; where u lies on the axis, any unit vector perpendicular to v (then |wRaw| = 0). */
const w = (v: Inputs): V.Vec3 =>
  V.length(wRaw(v)) > 1e-9 ? V.normalize(wRaw(v)) : V.anyPerpendicular(axis(v));
const n = (v: Inputs): V.Vec3 => V.cross(axis(v), w(v));
const c2 = (v: Inputs): number => Math.cos(2 * theta(v));
const s2 = (v: Inputs): number => Math.sin(2 * theta(v));
/** w' as "Action on w" found it: cos 2θ w + sin 2θ n. */
const wPrimeFormula = (v: Inputs): V.Vec3 => V.add(V.scale(w(v), c2(v)), V.scale(n(v), s2(v)));
/** w' = q w q⁻¹, computed with the Hamilton product. */
const wPrime = (v: Inputs): V.Vec3 => act(v, w(v));

/**
 * The first two lines of w'·x, for x = v or w: w' written out as "Action on w" found it, then the
 * dot product distributed. Each line is evaluated as it reads.
 */
function wPrimeDot(id: string, x: (v: Inputs) => V.Vec3, xTex: string, xName: string): ChainLine[] {
  return [
    {
      id,
      tex: `\\vec{w}' \\cdot ${xTex} = (\\cos 2\\theta \\vec{w} + \\sin 2\\theta \\vec{n}) \\cdot ${xTex}`,
      why: '$\\vec w\' = q\\vec w q^{-1}$, from "Action on $\\vec w$"',
      name: `(cos 2θ w + sin 2θ n)·${xName}`,
      value: (v) => V.dot(wPrimeFormula(v), x(v)),
    },
    {
      id: `${id}-distribute`,
      tex: `= \\hl{\\cos 2\\theta (\\vec{w} \\cdot ${xTex}) + \\sin 2\\theta (\\vec{n} \\cdot ${xTex})}`,
      why: 'the dot product distributes',
      name: `cos 2θ (w·${xName}) + sin 2θ (n·${xName})`,
      value: (v) => c2(v) * V.dot(w(v), x(v)) + s2(v) * V.dot(n(v), x(v)),
    },
  ];
}

/** w'·v = 0 and w'·w = cos 2θ: q turns w by 2θ about v and keeps v ("Interpretation"). */
export const interpretation: Derivation = {
  id: 'interpretation',
  title: 'Interpretation: the w part turns by 2θ, the v part stays',
  slide: 'Interpretation',
  inputs: [THETA_INPUT, ...vecInputs('v', '\\vec{v}'), ...vecInputs('u', '\\vec{u}')],
  normalizeInputs: (v) => withUnitVec(v, 'v'),
  steps: [
    ...chain(
      (v) => V.dot(wPrime(v), axis(v)),
      [
        ...wPrimeDot('perpendicular', axis, '\\vec{v}', 'v'),
        {
          id: 'perpendicular-basis',
          name: 'cos 2θ (0) + sin 2θ (0)',
          tex: '= \\cos 2\\theta \\hl{(0)} + \\sin 2\\theta \\hl{(0)}',
          why: '$(\\vec v, \\vec w, \\vec n)$ is ortho-normal',
          value: (v) => c2(v) * 0 + s2(v) * 0,
        },
        {
          id: 'perpendicular-zero',
          name: '0',
          tex: '= \\hl{0}',
          why: "so $\\vec w'$ is perpendicular to $\\vec v$",
          value: () => 0,
        },
      ],
      'w′·v, w′ = qwq⁻¹',
    ),
    ...chain(
      (v) => V.dot(wPrime(v), w(v)),
      [
        ...wPrimeDot('cosine', w, '\\vec{w}', 'w'),
        {
          id: 'cosine-basis',
          name: 'cos 2θ (1) + sin 2θ (0)',
          tex: '= \\cos 2\\theta \\hl{(1)} + \\sin 2\\theta \\hl{(0)}',
          why: '$\\vec w \\cdot \\vec w = 1$, $\\vec n \\cdot \\vec w = 0$',
          value: (v) => c2(v) * 1 + s2(v) * 0,
        },
        {
          id: 'cosine-result',
          name: 'cos 2θ',
          tex: '= \\hl{\\cos 2\\theta}',
          why: 'both are unit vectors, so this is the cosine of the angle between them',
          value: (v) => c2(v),
        },
      ],
      'w′·w, w′ = qwq⁻¹',
    ),
    {
      id: 'angle',
      sides: ['the angle from w to w′ about v', '2θ'],
      tex: "\\angle_{\\vec{v}}(\\vec{w}, \\vec{w}') = \\operatorname{atan2}\\big((\\vec{w} \\times \\vec{w}') \\cdot \\vec{v},\\ \\vec{w} \\cdot \\vec{w}'\\big) = 2\\theta",
      why: "the angle from $\\vec w$ to $\\vec w'$, measured about $\\vec v$, is $2\\theta$ (modulo $2\\pi$): $(\\vec w \\times \\vec w') \\cdot \\vec v = \\sin 2\\theta$",
      compare: 'angle',
      check: (v) => [
        Math.atan2(V.dot(V.cross(w(v), wPrime(v)), axis(v)), V.dot(w(v), wPrime(v))),
        2 * theta(v),
      ],
    },
    {
      id: 'done',
      sides: ['quq⁻¹', '(u·v)v + |u − (u·v)v| w′'],
      tex: "q\\vec{u}q^{-1} = (\\vec{u} \\cdot \\vec{v})\\vec{v} + |\\vec{u} - (\\vec{u} \\cdot \\vec{v})\\vec{v}|\\,\\vec{w}'",
      why: 'the $\\vec v$ part of $\\vec u$ is not changed and its $\\vec w$ part turns by $2\\theta$ about $\\vec v$: done',
      check: (v) => [
        vt(act(v, u(v))),
        vt(V.add(V.scale(axis(v), V.dot(u(v), axis(v))), V.scale(wPrime(v), V.length(wRaw(v))))),
      ],
    },
  ],
  edgeNames: ['θ = 0', 'θ = π/2', 'u along v', 'u = −v', 'u = 0, θ = π'],
  edges: [
    { theta: 0, ...vecEdge('v', 0, 0, 1), ...vecEdge('u', 1, 0, 1) },
    { theta: Math.PI / 2, ...vecEdge('v', 0, 0, 1), ...vecEdge('u', 1, 1, 0) },
    { theta: 1, ...vecEdge('v', 0, 0, 1), ...vecEdge('u', 0, 0, 2) },
    { theta: -2, ...vecEdge('v', 1, 0, 0), ...vecEdge('u', -1, 0, 0) },
    { theta: Math.PI, ...vecEdge('v', 0, 1, 0), ...vecEdge('u', 0, 0, 0) },
  ],
};
