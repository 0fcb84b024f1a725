// The arcball: "2D to 3D" (ERRATA #7), "Computing a Quaternion" (q = sqrt(−qv qu), ERRATA #8) and
// "Arcball Version" (q = qv qu⁻¹ turns by twice the angle). Values are tuples [w, x, y, z] and [x, y, z].
import * as I from '../math/interpolation';
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { assume, pq, rodrigues, vecEdge, vecIn, vecInputs, vt, withUnitVec } from './action-common';
import { chain, qmul, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

// ---- 2D to 3D ----
const width = (v: Inputs): number => v['width'] ?? 1;
const height = (v: Inputs): number => v['height'] ?? 1;
const px = (v: Inputs): number => v['ux'] ?? 0;
const py = (v: Inputs): number => v['uy'] ?? 0;
const fx = (x: number, w: number): number => x / (0.5 * w) - 1;
const fy = (y: number, h: number): number => 1 - y / (0.5 * h);
const slideF = (t: number, size: number): number => 2.0 - t / (0.5 * size);
/** A map f of [0, size] at t, at 0 and at size: the three values the x and y lines are checked at. */
const atEnds = (f: (t: number, size: number) => number, t: number, size: number): number[] => [
  f(t, size),
  f(0, size),
  f(size, size),
];
/** Where u'x must land at ux, 0 and w: −1 + 2ux/w, −1 and +1. */
const xTargets = (v: Inputs): number[] => [-1 + (2 * px(v)) / width(v), -1, 1];
/** Where u'y must land at uy, 0 and h: 1 − 2uy/h, +1 (the top) and −1 (the bottom). */
const yTargets = (v: Inputs): number[] => [1 - (2 * py(v)) / height(v), 1, -1];
/** (u'x, u'y) pushed onto the unit circle when outside it. */
function onDisc(v: Inputs): [number, number] {
  const x = fx(px(v), width(v));
  const y = fy(py(v), height(v));
  const r = Math.hypot(x, y);
  return r > 1 ? [x / r, y / r] : [x, y];
}
/**
 * The ball point (u'x, u'y, uz) of the inputs, as the slide's lines compute it ("2D to 3D");
 * 1 − r² is clamped at 0, which rounding can undercut on the rim.
 */
export function ballPoint(v: Inputs): V.Vec3 {
  const [x, y] = onDisc(v);
  return V.vec3(x, y, Math.sqrt(Math.max(0, 1 - (x * x + y * y))));
}

/** Screen (ux, uy) to a unit vector on the virtual trackball ("2D to 3D", ERRATA #7). */
export const arcball2dTo3d: Derivation = {
  id: 'arcball-2d-to-3d',
  title: 'From a screen point to the ball',
  slide: '2D to 3D',
  inputs: [
    { name: 'width', tex: 'w', min: 200, max: 1920 },
    { name: 'height', tex: 'h', min: 200, max: 1080 },
    { name: 'ux', tex: 'u_x', min: 0, max: 1920 },
    { name: 'uy', tex: 'u_y', min: 0, max: 1080 },
  ],
  /** The point is on the canvas: 0 ≤ ux ≤ w, 0 ≤ uy ≤ h. */
  normalizeInputs: (v) => ({ ...v, ux: Math.min(px(v), width(v)), uy: Math.min(py(v), height(v)) }),
  steps: [
    {
      id: 'x',
      sides: ['u′x at ux, 0 and w', '−1 + 2ux/w, −1 and +1'],
      tex: "u'_x = \\frac{u_x}{0.5w} - 1",
      why: 'scale and translate $[0, w]$ onto $[-1, +1]$: $0 \\mapsto -1$, $w \\mapsto +1$',
      check: (v) => [atEnds(fx, px(v), width(v)), xTargets(v)],
      erratum: {
        sides: ['the slide’s u′x at ux, 0 and w', '−1 + 2ux/w, −1 and +1'],
        number: 7,
        slideTex: "u'_x = \\hl{2.0 -} \\frac{u_x}{0.5w}",
        note: "the slide has u'x = 2.0 − ux/(0.5w), which maps [0, w] to [2, 0]; correct is u'x = ux/(0.5w) − 1.",
        check: (v) => [atEnds(slideF, px(v), width(v)), xTargets(v)],
      },
    },
    {
      id: 'y',
      sides: ['u′y at uy, 0 and h', '1 − 2uy/h, +1 and −1'],
      tex: "u'_y = 1 - \\frac{u_y}{0.5h}",
      why: 'screen $y$ grows downward: the top $0 \\mapsto +1$, the bottom $h \\mapsto -1$',
      check: (v) => [atEnds(fy, py(v), height(v)), yTargets(v)],
      erratum: {
        sides: ['the slide’s u′y at uy, 0 and h', '1 − 2uy/h, +1 and −1'],
        number: 7,
        slideTex: "u'_y = \\hl{2.0 -} \\frac{u_y}{0.5h}",
        note: "the slide has u'y = 2.0 − uy/(0.5h), which maps [0, h] to [2, 0]; correct is u'y = 1 − uy/(0.5h).",
        check: (v) => [atEnds(slideF, py(v), height(v)), yTargets(v)],
      },
    },
    {
      id: 'rim',
      sides: [
        'min(1, |(u′x, u′y)|) and (pushed × unpushed point)',
        'the pushed point’s length and 0',
      ],
      tex: "(u'_x, u'_y) \\leftarrow \\frac{(u'_x, u'_y)}{\\sqrt{u'^2_x + u'^2_y}} \\quad \\text{if } u'^2_x + u'^2_y > 1",
      why: 'push any point outside the circle onto the boundary, in the same direction',
      check: (v) => {
        const x = fx(px(v), width(v));
        const y = fy(py(v), height(v));
        const [bx, by] = onDisc(v);
        return [
          [Math.min(1, Math.hypot(x, y)), bx * y - by * x],
          [Math.hypot(bx, by), 0],
        ];
      },
    },
    {
      id: 'z',
      sides: ['|(u′x, u′y, uz)|', '1'],
      tex: "u_z = \\sqrt{1 - (u'^2_x + u'^2_y)}",
      why: "so $(u'_x, u'_y, u_z)$ is a unit vector on the virtual trackball; likewise for $\\vec v$",
      check: (v) => [V.length(ballPoint(v)), 1],
    },
  ],
  edgeNames: [
    'the centre',
    'top-left corner',
    'right edge',
    'top edge',
    'off the ball',
    'wide screen',
  ],
  edges: [
    { width: 800, height: 600, ux: 400, uy: 300 },
    { width: 800, height: 600, ux: 0, uy: 0 },
    { width: 800, height: 600, ux: 800, uy: 300 },
    { width: 800, height: 600, ux: 400, uy: 0 },
    { width: 500, height: 500, ux: 500, uy: 500 },
    { width: 1920, height: 1080, ux: 600, uy: 540 },
  ],
};

// ---- Computing a Quaternion, Arcball Version ----
const u = (v: Inputs): V.Vec3 => vecIn(v, 'u');
const w = (v: Inputs): V.Vec3 => vecIn(v, 'v');
const Qu = (v: Inputs): Q.Quat => Q.fromVector(u(v));
const Qv = (v: Inputs): Q.Quat => Q.fromVector(w(v));
/** θ, the angle between u and v (the arcball slides' θ). */
const angleUV = (v: Inputs): number => Math.atan2(V.length(V.cross(u(v), w(v))), V.dot(u(v), w(v)));
/** n = (u × v)/|u × v|. */
const n = (v: Inputs): V.Vec3 => V.normalize(V.cross(u(v), w(v)));
/** u × v is not 0: u ≠ ±v, so the axis n is defined. */
const NOT_PARALLEL = assume(
  '\\vec u \\neq \\pm \\vec v',
  (v) => V.length(V.cross(u(v), w(v))) > 1e-9,
);
const NOT_OPPOSITE = assume('\\vec u \\neq -\\vec v', (v) => V.dot(u(v), w(v)) > -1 + 1e-9);
const minusQvQu = (v: Inputs): Q.Quat => Q.scale(Q.multiply(Qv(v), Qu(v)), -1);
const act = (q: Q.Quat, a: Q.Quat): Q.Quat => qmul(q, a, Q.inverse(q));
const UV_INPUTS = [...vecInputs('u', '\\vec{u}'), ...vecInputs('v', '\\vec{v}')];
const unitUV = (v: Inputs): Record<string, number> => withUnitVec(withUnitVec(v, 'u'), 'v');
const UV_EDGES = [
  { ...vecEdge('u', 0, 0, 1), ...vecEdge('v', 0, 0, 1) },
  { ...vecEdge('u', 0, 0, 1), ...vecEdge('v', 0, 0, -1) },
  { ...vecEdge('u', 0, 0, 1), ...vecEdge('v', 1, 0, 0) },
  { ...vecEdge('u', 0.6, 0, 0.8), ...vecEdge('v', -0.6, 0, 0.8) },
];

/** −qv qu = (u·v, u × v), and q = sqrt(−qv qu) turns u onto v ("Computing a Quaternion", ERRATA #8). */
export const arcballComputingQuaternion: Derivation = {
  id: 'arcball-computing-quaternion',
  title: 'The drag quaternion q = √(−q_v q_u)',
  slide: 'Computing a Quaternion',
  components: WXYZ,
  inputs: UV_INPUTS,
  normalizeInputs: unitUV,
  steps: [
    ...chain(
      (v) => qt(minusQvQu(v)),
      [
        {
          id: 'vector-product',
          name: '−(−v·u, v × u)',
          tex: '-q_vq_u = -(-\\vec{v} \\cdot \\vec{u}, \\vec{v} \\times \\vec{u})',
          why: 'Vector Multiplication: $\\vec v_1\\vec v_2 = (-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)$',
          value: (v) => qt(Q.scale(pq(-V.dot(w(v), u(v)), V.cross(w(v), u(v))), -1)),
        },
        {
          id: 'dot-cross',
          name: '(u·v, u × v)',
          tex: '= (\\hl{\\vec{u} \\cdot \\vec{v}}, \\hl{\\vec{u} \\times \\vec{v}})',
          why: '$\\vec v \\times \\vec u = -\\vec u \\times \\vec v$',
          value: (v) => qt(pq(V.dot(u(v), w(v)), V.cross(u(v), w(v)))),
        },
        {
          id: 'polar',
          name: '(cos θ, n sin θ)',
          tex: '= (\\hl{\\cos\\theta}, \\hl{\\vec{n}\\sin\\theta})',
          why: 'for unit vectors at angle $\\theta$: $\\vec u \\cdot \\vec v = \\cos\\theta$, $\\vec u \\times \\vec v = \\vec n \\sin\\theta$',
          value: (v) => qt(pq(Math.cos(angleUV(v)), V.scale(n(v), Math.sin(angleUV(v))))),
          assumes: NOT_PARALLEL,
        },
      ],
      '−qᵥqᵤ',
    ),
    {
      id: 'square-root',
      sides: ['−qᵥqᵤ', 'q² for q = (cos θ/2, n sin θ/2)'],
      tex: 'q = \\sqrt{-q_v q_u} = \\left(\\cos\\frac{\\theta}{2}, \\vec{n}\\sin\\frac{\\theta}{2}\\right)',
      why: 'halve the angle: then $q^2 = (\\cos\\theta, \\vec n \\sin\\theta) = -q_vq_u$',
      check: (v) => {
        const q = pq(Math.cos(angleUV(v) / 2), V.scale(n(v), Math.sin(angleUV(v) / 2)));
        return [qt(minusQvQu(v)), qt(Q.multiply(q, q))];
      },
      assumes: NOT_PARALLEL,
      erratum: {
        sides: ['−qᵥqᵤ', 'q² for the slide’s q = √(−qᵥ)√qᵤ'],
        number: 8,
        slideTex: 'q = \\sqrt{-q_v q_u} = \\hl{\\sqrt{-q_v} \\sqrt{q_u}}',
        note: 'the slide splits sqrt(−qv qu) into sqrt(−qv) sqrt(qu); correct is that sqrt(ab) ≠ sqrt(a) sqrt(b) when a and b do not commute, so that q does not square to −qv qu.',
        check: (v) => {
          const q = Q.multiply(I.sqrt(Q.scale(Qv(v), -1)), I.sqrt(Qu(v)));
          return [qt(minusQvQu(v)), qt(Q.multiply(q, q))];
        },
      },
    },
    {
      id: 'unit-inverse',
      sides: ['qᵤ⁻¹', '−qᵤ'],
      tex: 'q_u^{-1} = q_u^* = (0, \\vec{u})^* = (0, -\\vec{u}) = -q_u',
      why: '$N(q_u) = \\vec u \\cdot \\vec u = 1$, as $\\vec u$ is a unit vector',
      check: (v) => [qt(Q.inverse(Qu(v))), qt(Q.scale(Qu(v), -1))],
    },
    {
      id: 'turns-u-onto-v',
      sides: ['qqᵤq⁻¹', 'qᵥ'],
      tex: 'q q_u q^{-1} = q_v',
      why: '$q$ turns $\\vec u$ about $\\vec n$ by $\\theta$, onto $\\vec v$: the object follows the cursor',
      check: (v) => [qt(act(I.sqrt(minusQvQu(v)), Qu(v))), qt(Qv(v))],
      assumes: NOT_OPPOSITE,
      erratum: {
        sides: ['the slide’s qqᵤq', 'qᵥ'],
        number: 8,
        slideTex: 'q q_u \\hl{q} = q_v',
        note: 'the slide checks "q qu q"; correct is q qu q⁻¹ = qv (its chain through sqrt(qv) sqrt(−qu) does not hold either).',
        check: (v) => {
          const q = I.sqrt(minusQvQu(v));
          return [qt(qmul(q, Qu(v), q)), qt(Qv(v))];
        },
      },
    },
  ],
  edgeNames: ['u = v', 'u = −v', 'u ⊥ v', 'u·v = 0.28'],
  edges: UV_EDGES,
};

const qShoemake = (v: Inputs): Q.Quat => Q.multiply(Qv(v), Q.inverse(Qu(v)));
const t = (v: Inputs): Q.Quat => Q.fromVector(vecIn(v, 't'));

/** q = qv qu⁻¹ turns u by 2φ, twice the angle from u to v; drags compose ("Arcball Version"). */
export const arcballVersion: Derivation = {
  id: 'arcball-version',
  title: 'Shoemake’s arcball: q = q_v q_u⁻¹ turns by 2θ',
  slide: 'Arcball Version',
  components: WXYZ,
  inputs: [...UV_INPUTS, ...vecInputs('t', '\\vec{t}')],
  normalizeInputs: (v) => withUnitVec(unitUV(v), 't'),
  steps: [
    ...chain(
      (v) => qt(qShoemake(v)),
      [
        {
          id: 'unit-inverse',
          name: '(0, v)(0, −u)',
          tex: 'q = q_vq_u^{-1} = (0, \\vec{v})(0, \\hl{-\\vec{u}})',
          why: '$q_u^{-1} = -q_u$ for a unit $\\vec u$',
          value: (v) => qt(Q.multiply(Qv(v), Q.fromVector(V.scale(u(v), -1)))),
        },
        {
          id: 'vector-product',
          name: '(v·u, −v × u)',
          tex: '= (\\hl{\\vec{v} \\cdot \\vec{u}}, \\hl{-\\vec{v} \\times \\vec{u}})',
          why: 'Vector Multiplication: $\\vec v_1\\vec v_2 = (-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)$',
          value: (v) => qt(pq(V.dot(w(v), u(v)), V.scale(V.cross(w(v), u(v)), -1))),
        },
        {
          id: 'polar',
          name: '(cos θ, n sin θ)',
          tex: '= (\\hl{\\cos\\theta}, \\hl{\\vec{n}\\sin\\theta})',
          why: '$-\\vec v \\times \\vec u = \\vec u \\times \\vec v = \\vec n\\sin\\theta$, with $\\theta$ the angle from $\\vec u$ to $\\vec v$',
          value: (v) => qt(pq(Math.cos(angleUV(v)), V.scale(n(v), Math.sin(angleUV(v))))),
          assumes: NOT_PARALLEL,
        },
      ],
      'q = qᵥqᵤ⁻¹',
    ),
    {
      id: 'twice',
      sides: ['quq⁻¹', 'u turned about n by 2θ (Rodrigues’ formula)'],
      tex: 'q\\vec{u}q^{-1} = \\vec{u} \\text{ turned about } \\vec{n} \\text{ by } \\hl{2\\theta}',
      why: 'by the Theorem, $(\\cos\\theta, \\vec n\\sin\\theta)$ turns by $2\\theta$: twice as fast as the arcball',
      check: (v) => [
        vt(Q.vectorPart(act(qShoemake(v), Qu(v)))),
        vt(rodrigues(u(v), n(v), 2 * angleUV(v))),
      ],
      assumes: NOT_PARALLEL,
    },
    {
      id: 'angle',
      sides: ['the angle from u to quq⁻¹ about n', '2θ'],
      tex: '\\angle_{\\vec{n}}(\\vec{u}, q\\vec{u}q^{-1}) = 2\\,\\angle(\\vec{u}, \\vec{v})',
      why: 'the angle between $\\vec u$ and its image, about $\\vec n$, is twice the angle between $\\vec u$ and $\\vec v$ (mod $2\\pi$)',
      compare: 'angle',
      check: (v) => {
        const image = Q.vectorPart(act(qShoemake(v), Qu(v)));
        return [Math.atan2(V.dot(V.cross(u(v), image), n(v)), V.dot(u(v), image)), 2 * angleUV(v)];
      },
      assumes: NOT_PARALLEL,
    },
    {
      id: 'path-independent',
      sides: ['(qₜqᵥ⁻¹)(qᵥqᵤ⁻¹)', 'qₜqᵤ⁻¹'],
      tex: '(q_tq_v^{-1})(q_vq_u^{-1}) = q_tq_u^{-1}',
      why: 'why it is useful: a drag from $\\vec u$ via $\\vec v$ to $\\vec t$ gives the same turn whatever the path',
      check: (v) => [
        qt(qmul(t(v), Q.inverse(Qv(v)), Qv(v), Q.inverse(Qu(v)))),
        qt(Q.multiply(t(v), Q.inverse(Qu(v)))),
      ],
    },
    {
      id: 'closed-loop',
      sides: ['(qᵤqᵥ⁻¹)(qᵥqᵤ⁻¹)', '1'],
      tex: '(q_uq_v^{-1})(q_vq_u^{-1}) = 1',
      why: 'a closed loop of the cursor brings the object back exactly',
      check: (v) => [qt(qmul(Qu(v), Q.inverse(Qv(v)), Qv(v), Q.inverse(Qu(v)))), [1, 0, 0, 0]],
    },
  ],
  edgeNames: ['u = v = t', 'u = −v', 'u ⊥ v', 'u·v = 0.28'],
  edges: UV_EDGES.map((e, k) => ({
    ...e,
    ...[
      vecEdge('t', 0, 0, 1),
      vecEdge('t', 0, 1, 0),
      vecEdge('t', 1, 0, 0),
      vecEdge('t', 0, 0, -1),
    ][k]!,
  })),
};
