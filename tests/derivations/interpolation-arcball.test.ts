// Specifics of src/derivations/interpolation.ts and src/derivations/arcball.ts: whole step counts,
// ERRATA #7 and #8 at hand-picked inputs, and agreement with src/math/arcball.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { vt } from '../../src/derivations/action-common';
import { ballPoint } from '../../src/derivations/arcball';
import { followCursorQuat, screenToBall, shoemakeQuat } from '../../src/math/arcball';
import * as V from '../../src/math/vec3';
import type { Derivation, Step } from '../../src/derivations/types';
import { expectClose, expectCloseUpToSign } from '../support/close';
import { disagreement, randomInputs } from './check-support';

const byId = (id: string): Derivation => derivations.find((d) => d.id === id)!;
const step = (d: string, s: string): Step => byId(d).steps.find((x) => x.id === s)!;

describe('Exponential Solution and Interpolation Hack', () => {
  it('draw n as a whole number of steps, at least 1', () => {
    for (const id of ['exponential-solution', 'interpolation-hack']) {
      for (const v of randomInputs(byId(id))) {
        expect(Number.isInteger(v.n)).toBe(true);
        expect(v.n!).toBeGreaterThanOrEqual(1);
      }
    }
  });

  it('a wrong step count fails: r for n applied n + 1 times is not q', () => {
    const copies = step('interpolation-hack', 'n-copies');
    const v = { theta: 1, vx: 0, vy: 0, vz: 1, n: 4, px: 1, py: 0, pz: 0 };
    expect(disagreement(...copies.check(v))).toBeNull();
    const [, wanted] = copies.check(v);
    const [tooFar] = copies.check({ ...v, n: 5, theta: 1.25 });
    expect(disagreement(tooFar, wanted)).not.toBeNull();
  });
});

describe('2D to 3D (ERRATA #7)', () => {
  const d = byId('arcball-2d-to-3d');

  it("the slide's u'x maps 0 to 2 and w to 0, the correct one to −1 and +1", () => {
    const [slide] = step('arcball-2d-to-3d', 'x').erratum!.check({
      width: 800,
      height: 600,
      ux: 200,
      uy: 0,
    }) as readonly [number[], number[]];
    expect(slide.slice(1)).toEqual([2, 0]);
    const [correct] = step('arcball-2d-to-3d', 'x').check({
      width: 800,
      height: 600,
      ux: 200,
      uy: 0,
    }) as readonly [number[], number[]];
    expect(correct.slice(1)).toEqual([-1, 1]);
  });

  it('has an edge outside the circle, pushed onto the rim', () => {
    const outside = d.edges.find((e) => e.ux === 0 && e.uy === 0)!;
    const [lhs, rhs] = step('arcball-2d-to-3d', 'rim').check(outside) as [number[], number[]];
    expect(lhs[0]).toBe(1);
    expectClose(rhs, [1, 0]);
    const p = screenToBall(outside.ux!, outside.uy!, outside.width!, outside.height!);
    expect(p.z).toBe(0);
  });

  it('ends on the same ball point as screenToBall of src/math', () => {
    for (const v of [...randomInputs(d, 50), ...d.edges]) {
      const p = screenToBall(v.ux!, v.uy!, v.width!, v.height!);
      // On the rim the slide's √(1 − r²) turns the last ulp of r² into z ≈ 1.5e-8; screenToBall sets z = 0.
      expectClose(vt(ballPoint(v)), vt(p), 1e-7);
    }
  });
});

describe('Computing a Quaternion (ERRATA #8) and Arcball Version', () => {
  const v = { ux: 1, uy: 0, uz: 0, vx: 0, vy: 1, vz: 0 };

  it('−qv qu = (u·v, u × v)', () => {
    const [, value] = step('arcball-computing-quaternion', 'dot-cross').check(v) as [
      number[],
      number[],
    ];
    expectClose(value, [0, 0, 0, 1]);
  });

  it("sqrt(−qv qu) is followCursorQuat; the slide's sqrt(−qv) sqrt(qu) does not square to −qv qu", () => {
    const [target, slideSquare] = step(
      'arcball-computing-quaternion',
      'square-root',
    ).erratum!.check(v);
    expect(disagreement(target, slideSquare)).not.toBeNull();
    const q = followCursorQuat(V.vec3(1, 0, 0), V.vec3(0, 1, 0));
    expectCloseUpToSign([q.w, q.x, q.y, q.z], [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
  });

  it('qv qu⁻¹ is shoemakeQuat and turns u by twice the angle to v', () => {
    const [, polar] = step('arcball-version', 'polar').check({ ...v, tx: 0, ty: 0, tz: 1 }) as [
      number[],
      number[],
    ];
    const q = shoemakeQuat(V.vec3(1, 0, 0), V.vec3(0, 1, 0));
    expectClose(polar, [q.w, q.x, q.y, q.z]);
    const [image] = step('arcball-version', 'twice').check({
      ...v,
      tx: 0,
      ty: 0,
      tz: 1,
    }) as readonly [number[], number[]];
    expectClose(image, [-1, 0, 0]); // 90° between u and v: u turns by 180°
  });
});
