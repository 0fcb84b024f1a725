// Specifics of the matrix derivations (src/derivations/matrix-*.ts): ERRATA #5 and #6 at hand-picked
// inputs, the slides' matrices against src/math, and the trace formula near 180°.
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import {
  slideLeftMatrix,
  slideRightInverseMatrix,
  unitForm,
} from '../../src/derivations/matrix-full-action';
import { leftMatrix, rightInverseMatrix, toRotationMatrix4 } from '../../src/math/rotation-matrix';
import * as Q from '../../src/math/quaternion';
import type { Derivation, Step } from '../../src/derivations/types';
import { expectClose } from '../support/close';
import { disagreement, randomInputs } from './check-support';

const byId = (id: string): Derivation => derivations.find((d) => d.id === id)!;
const step = (d: string, s: string): Step => byId(d).steps.find((x) => x.id === s)!;

describe('the slides\u2019 matrices', () => {
  it('L(q), R(q⁻¹) and the rotation matrix are those of src/math/rotation-matrix', () => {
    for (const v of randomInputs(byId('full-action'), 50)) {
      const q = Q.quat(v.qw!, v.qx!, v.qy!, v.qz!);
      expectClose([...slideLeftMatrix(q)], [...leftMatrix(q)]);
      expectClose([...slideRightInverseMatrix(q)], [...rightInverseMatrix(q)]);
      expectClose([...unitForm(q)], [...toRotationMatrix4(q)]);
    }
  });
});

describe('Right-Multiplication (ERRATA #5)', () => {
  const v = { qw: 0.5, qx: 0.5, qy: 0.5, qz: 0.5, px: 1, py: 2, pz: 3, pw: 4 };

  it("the slide's q⁻¹ = (xi − yj − zk + w) gives a different p q⁻¹", () => {
    const [truth, slide] = step('right-multiplication', 'sums').erratum!.check(v);
    expect(disagreement(truth, slide)).not.toBeNull();
  });

  it('the slide\u2019s k-term "+ wp_w" is off by (w + z) p_w, only in the k component', () => {
    const [truth, slide] = step('right-multiplication', 'collect').erratum!.check(v) as [
      number[],
      number[],
    ];
    expect(truth.map((t, i) => slide[i]! - t)).toEqual([0, 0, (0.5 + 0.5) * 4, 0]);
  });

  it('its final matrix is right', () => {
    const [lhs, rhs] = step('right-multiplication', 'matrix').check(v);
    expect(disagreement(lhs, rhs)).toBeNull();
  });
});

describe('Rot. Matrix to Quaternion (ERRATA #6)', () => {
  const d = byId('matrix-to-quaternion');

  it('the slide\u2019s /(2w) gives exactly twice x, y and z', () => {
    const v = { qw: 0.5, qx: 0.5, qy: -0.5, qz: 0.5 };
    for (const id of ['x', 'y', 'z']) {
      const [truth, slide] = step('matrix-to-quaternion', id).erratum!.check(v) as [number, number];
      expect(slide).toBeCloseTo(2 * truth, 12);
    }
  });

  it('each note names the two entries its component comes from, as the matrix has them', () => {
    const matrixTex = d.steps[0]!.tex;
    for (const [id, entries] of [
      ['x', ['2(yz + wx)', '2(yz - wx)']],
      ['y', ['2(xz + wy)', '2(xz - wy)']],
      ['z', ['2(xy + wz)', '2(xy - wz)']],
    ] as const) {
      for (const e of entries) expect(matrixTex).toContain(e);
      const pm = entries[0].replace(' + ', ' \\pm ');
      expect(step('matrix-to-quaternion', id).erratum!.note).toContain(`the entries are $${pm}$.`);
    }
  });

  it('has edges at and near 180° rotations: the trace formula is skipped at w < 1e-6, the robust step holds', () => {
    const nearHalfTurn = d.edges.filter((e) => Math.abs(e.qw!) < 0.01);
    expect(nearHalfTurn.length).toBeGreaterThanOrEqual(3);
    const x = step('matrix-to-quaternion', 'x');
    const robust = step('matrix-to-quaternion', 'robust');
    expect(nearHalfTurn.filter((e) => !x.assumes!.holds(e)).length).toBeGreaterThanOrEqual(2);
    for (const e of nearHalfTurn) {
      const [lhs, rhs] = robust.check(e);
      expect(disagreement(lhs, rhs)).toBeNull();
    }
  });

  it('random inputs are unit quaternions with w ≥ 0 (the root is taken positive)', () => {
    for (const v of randomInputs(d)) {
      expect(v.qw!).toBeGreaterThanOrEqual(0);
      expect(Q.isUnit(Q.quat(v.qw!, v.qx!, v.qy!, v.qz!))).toBe(true);
    }
  });
});
