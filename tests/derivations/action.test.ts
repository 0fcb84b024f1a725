// Specifics of the action derivations (src/derivations/action-*.ts): the slide's assumptions are
// really exercised at their edges, and the derivations agree with src/math.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { findBasis } from '../../src/math/action';
import * as V from '../../src/math/vec3';
import type { Derivation, Step } from '../../src/derivations/types';
import { expectClose } from '../support/close';
import { randomInputs } from './check-support';

const byId = (id: string): Derivation => derivations.find((d) => d.id === id)!;
const step = (d: string, s: string): Step => byId(d).steps.find((x) => x.id === s)!;

describe('Lemma 1 (ERRATA #3)', () => {
  it('has edges q = 1 and q = −1, where the steps that divide by sin θ are skipped', () => {
    const edges = byId('lemma-1').edges;
    const identity = edges.find((e) => e.qw === 1 && e.qx === 0 && e.qy === 0 && e.qz === 0)!;
    const minus = edges.find((e) => e.qw === -1)!;
    for (const e of [identity, minus]) {
      expect(step('lemma-1', 'substitute').assumes!.holds(e)).toBe(false);
      expect(step('lemma-1', 'cancel').assumes!.holds(e)).toBe(false);
    }
  });

  it('at q = ±1 the corrected axis is still a unit vector with v sin θ = (x, y, z)', () => {
    const axis = step('lemma-1', 'axis');
    expect(axis.assumes).toBeUndefined();
    for (const q of [
      { qw: 1, qx: 0, qy: 0, qz: 0 },
      { qw: -1, qx: 0, qy: 0, qz: 0 },
    ]) {
      const [lhs, rhs] = axis.check(q);
      expectClose(lhs as number[], rhs as number[]);
    }
  });

  it("at q = ±1 the slide's own division by sin θ gives no unit vector (NaN or 0)", () => {
    const substitute = step('lemma-1', 'substitute');
    const [, identity] = substitute.check({ qw: 1, qx: 0, qy: 0, qz: 0 }) as [number[], number[]];
    expect(identity.some(Number.isNaN)).toBe(true);
  });
});

describe('Lemma 2', () => {
  it('skips s = 0 and includes s = −1 (q and −q act alike, ERRATA #4)', () => {
    const edges = byId('lemma-2').edges;
    const s0 = edges.find((e) => e.s === 0)!;
    expect(byId('lemma-2').steps.every((s) => !s.assumes!.holds(s0))).toBe(true);
    expect(edges.some((e) => e.s === -1)).toBe(true);
  });
});

describe('Finding a Basis', () => {
  it('matches findBasis of src/math where u is off the axis', () => {
    const d = byId('finding-a-basis');
    for (const v of randomInputs(d, 50)) {
      const u = V.vec3(v.ux!, v.uy!, v.uz!);
      const axis = V.vec3(v.vx!, v.vy!, v.vz!);
      const basis = findBasis(u, axis);
      const [, rhs] = step('finding-a-basis', 'orthonormal').check(v) as [number[], number[]];
      expectClose(rhs.slice(6), [basis.n.x, basis.n.y, basis.n.z], 1e-9);
    }
  });

  it('has edges u = v and u = −v, where w = 0 and the unit-w steps are skipped', () => {
    const d = byId('finding-a-basis');
    const parallel = d.edges.filter(
      (e) => Math.abs(e.ux! * e.vx! + e.uy! * e.vy! + e.uz! * e.vz!) === 1,
    );
    expect(parallel.length).toBe(2);
    for (const e of parallel)
      expect(step('finding-a-basis', 'unit-w').assumes!.holds(e)).toBe(false);
  });
});

describe('Interpretation', () => {
  it('the angle from w to w′ is 2θ even when 2θ passes π (angles compared modulo 2π)', () => {
    const angle = step('interpretation', 'angle');
    expect(angle.compare).toBe('angle');
    const [a, b] = angle.check({ theta: 2, vx: 0, vy: 0, vz: 1, ux: 1, uy: 0, uz: 0 }) as [
      number,
      number,
    ];
    expect(Math.abs(Math.cos(a) - Math.cos(b)) + Math.abs(Math.sin(a) - Math.sin(b))).toBeLessThan(
      1e-12,
    );
  });
});

describe('Theorem', () => {
  it('checks the conclusion against an independent formula, so a wrong rotation angle fails', () => {
    const claim = step('theorem', 'claim');
    const v = { k: 2, theta: 0.4, vx: 0, vy: 0, vz: 1, pw: 1, ux: 1, uy: 0, uz: 0 };
    const [lhs, rhs] = claim.check(v) as [number[], number[]];
    expectClose(lhs, rhs);
    expectClose(lhs, [Math.cos(0.8), Math.sin(0.8), 0]); // turned by 2θ, not θ
  });
});
