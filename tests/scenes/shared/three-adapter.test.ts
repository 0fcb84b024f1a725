// The one adapter: (w, x, y, z) from src/math lands in three.js's (x, y, z, w) slots unchanged.
import { Object3D, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle, rotateVector } from '../../../src/math/action';
import { quat } from '../../../src/math/quaternion';
import { vec3 } from '../../../src/math/vec3';
import * as adapter from '../../../src/scenes/shared/three-adapter';
import { expectClose } from '../../support/close';

describe('three-adapter', () => {
  it('copies the scalar part into w, not into x', () => {
    const t = adapter.toThreeQuaternion(quat(0.1, 0.2, 0.3, 0.4));
    expect([t.w, t.x, t.y, t.z]).toEqual([0.1, 0.2, 0.3, 0.4]);
  });

  it('writes into the given object and returns it', () => {
    const out = new Quaternion();
    expect(adapter.toThreeQuaternion(quat(1, 0, 0, 0), out)).toBe(out);
    const v = new Vector3();
    expect(adapter.toThreeVector(vec3(1, 2, 3), v)).toBe(v);
    expect(v.toArray()).toEqual([1, 2, 3]);
  });

  it('an object set from a src/math quaternion turns points as src/math says (three.js as oracle)', () => {
    const q = fromAxisRotationAngle(vec3(1, 2, 3), 1.1);
    const o = new Object3D();
    adapter.setOrientation(o, q);
    adapter.setPosition(o, vec3(0, 0, 0));
    o.updateMatrixWorld();
    const p = new Vector3(0.3, -0.7, 2).applyMatrix4(o.matrixWorld);
    expectClose([p.x, p.y, p.z], Object.values(rotateVector(q, vec3(0.3, -0.7, 2))), 1e-12);
  });
});
