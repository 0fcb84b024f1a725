// The sandwich q x q⁻¹ for q = (cos θ, sin θ v), as "Action on v" and "Action on w" write it:
// θ and the unit axis v of the inputs, q and q* = q⁻¹ (Interpretation uses the same q), and the
// first three lines, which are the same for x = v and x = w. Values are quaternions [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { pairProduct, pq, vecIn, vsum } from './action-common';
import { qmul, qt, type ChainLine } from './helpers';
import type { InputSpec, Inputs } from './types';

/** θ, the input theta ("Action of a Quaternion": q = (cos θ, sin θ v)). */
export const theta = (v: Inputs): number => v['theta'] ?? 0;
/** cos θ. */
export const c = (v: Inputs): number => Math.cos(theta(v));
/** sin θ. */
export const s = (v: Inputs): number => Math.sin(theta(v));
/** The axis v, the inputs vx, vy, vz (a unit vector after normalizeInputs). */
export const axis = (v: Inputs): V.Vec3 => vecIn(v, 'v');
/** sin θ v, the vector part of q. */
export const sv = (v: Inputs): V.Vec3 => V.scale(axis(v), s(v));
/** −sin θ v, the vector part of q*. */
export const msv = (v: Inputs): V.Vec3 => V.scale(axis(v), -s(v));
/** q = (cos θ, sin θ v). */
export const q = (v: Inputs): Q.Quat => pq(c(v), sv(v));
/** The slide's right factor (cos θ, −sin θ v) = q* = q⁻¹. */
export const qStar = (v: Inputs): Q.Quat => pq(c(v), msv(v));
/** The input θ, in [−π, π]. */
export const THETA_INPUT: InputSpec = {
  name: 'theta',
  tex: '\\theta',
  min: -Math.PI,
  max: Math.PI,
};

/**
 * The first three lines of q x q⁻¹ for x = v or w ("Action on v", "Action on w"): q⁻¹ written as
 * q*, the first product by "More Multiplication", then the scalars pulled out; `xTex` typesets x,
 * and `xName` is x in the checks' plain text ('v'); they call q* = (cos θ, −sin θ v) "q*".
 */
export function sandwichLines(x: (v: Inputs) => V.Vec3, xTex: string, xName: string): ChainLine[] {
  return [
    {
      id: 'sandwich',
      tex: `q${xTex}q^{-1} = (\\cos\\theta, \\sin\\theta\\vec{v})(0, ${xTex})(\\cos\\theta, -\\sin\\theta\\vec{v})`,
      why: '$q^{-1} = q^* = (\\cos\\theta, -\\sin\\theta\\vec v)$ for a unit $q$',
      name: `(cos θ, sin θ v)(0, ${xName})(cos θ, −sin θ v)`,
      value: (v) => qt(qmul(q(v), Q.fromVector(x(v)), qStar(v))),
    },
    {
      id: 'first-product',
      tex: `= \\hl{(0\\cos\\theta - (\\sin\\theta\\vec{v}) \\cdot ${xTex}, (\\sin\\theta\\vec{v}) \\times ${xTex} + \\cos\\theta${xTex} + 0(\\sin\\theta\\vec{v}))}(\\cos\\theta, -\\sin\\theta\\vec{v})`,
      why: '"More Multiplication": $(w_1w_2 - \\vec v_1 \\cdot \\vec v_2,\\ \\vec v_1 \\times \\vec v_2 + w_1\\vec v_2 + w_2\\vec v_1)$',
      name: `(0 cos θ − (sin θ v)·${xName}, (sin θ v) × ${xName} + cos θ ${xName} + 0)q*`,
      value: (v) => qt(Q.multiply(pairProduct(c(v), sv(v), 0, x(v)), qStar(v))),
    },
    {
      id: 'pull-out',
      tex: `= (\\hl{0 - \\sin\\theta(\\vec{v} \\cdot ${xTex})}, \\hl{\\sin\\theta(\\vec{v} \\times ${xTex})} + \\cos\\theta${xTex} + \\hl{\\vec{0}})(\\cos\\theta, -\\sin\\theta\\vec{v})`,
      why: 'scalars come out of dot and cross products',
      name: `(0 − sin θ(v·${xName}), sin θ(v × ${xName}) + cos θ ${xName} + 0)q*`,
      value: (v) => {
        const left = pq(
          0 - s(v) * V.dot(axis(v), x(v)),
          vsum(V.scale(V.cross(axis(v), x(v)), s(v)), V.scale(x(v), c(v)), V.ZERO3),
        );
        return qt(Q.multiply(left, qStar(v)));
      },
    },
  ];
}
