// The drift experiment: what the reader reads off the plot must hold: float32 drifts far more than
// float64, repair keeps both near rounding level, the log axis places zeros on its floor.
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../../src/math/action';
import * as Q from '../../../src/math/quaternion';
import { toRotationMatrix } from '../../../src/math/rotation-matrix';
import {
  DRIFT_AXIS,
  LOG_FLOOR,
  logError,
  logSeriesPath,
  quatDrift,
  runDrift,
  sampleAt,
  type DriftSettings,
} from '../../../src/scenes/why-quaternions/drift';
import { expectClose } from '../../support/close';

const base: DriftSettings = {
  precision: 'float32',
  renormalize: false,
  steps: 5000,
  stepAngle: Math.PI / 180,
};
const last = (s: DriftSettings) => {
  const r = runDrift(s);
  return r.samples[r.samples.length - 1]!;
};

describe('runDrift', () => {
  it('composes the small rotation: after 360 steps of 1° the turn is the identity again', () => {
    const r = runDrift({ ...base, precision: 'float64', steps: 360 });
    expect(Q.sameRotation(Q.normalize(r.q), Q.IDENTITY, 1e-10)).toBe(true);
    expectClose([...r.m], [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-10);
  });
  it('after 90 steps it matches one 90° turn, as quaternion and as matrix', () => {
    const r = runDrift({ ...base, precision: 'float64', steps: 90 });
    const q = fromAxisRotationAngle(DRIFT_AXIS, Math.PI / 2);
    expectClose(r.q, q, 1e-12);
    expectClose([...r.m], [...toRotationMatrix(q)], 1e-12);
  });
  it('records the first and the last step, and about `samples` samples', () => {
    const r = runDrift(base, 100);
    expect(r.samples[0]).toMatchObject({ step: 0, quatError: 0, matrixError: 0, determinant: 1 });
    expect(r.samples[r.samples.length - 1]!.step).toBe(5000);
    expect(r.samples.length).toBeGreaterThanOrEqual(100);
    expect(r.samples.length).toBeLessThanOrEqual(102);
  });
  it('float32 without repair drifts visibly; float64 stays near 1e-13; both drift in q and in M', () => {
    const f32 = last(base);
    const f64 = last({ ...base, precision: 'float64' });
    expect(Math.abs(f32.quatError)).toBeGreaterThan(1e-6);
    expect(f32.matrixError).toBeGreaterThan(1e-6);
    expect(Math.abs(f64.quatError)).toBeLessThan(1e-11);
    expect(f64.matrixError).toBeLessThan(1e-11);
    expect(Math.abs(f32.quatError)).toBeGreaterThan(1000 * Math.abs(f64.quatError));
  });
  it('repairing every step keeps the errors at rounding level of the precision', () => {
    const f32 = last({ ...base, renormalize: true });
    expect(Math.abs(f32.quatError)).toBeLessThan(1e-6);
    expect(f32.matrixError).toBeLessThan(1e-6);
    const f64 = last({ ...base, precision: 'float64', renormalize: true });
    expect(Math.abs(f64.quatError)).toBeLessThan(1e-15);
    expect(f64.matrixError).toBeLessThan(1e-15);
  });
  it('never gives NaN, and zero steps is the identity', () => {
    const r = runDrift({ ...base, steps: 0 });
    expect(r.samples).toHaveLength(1);
    expect(r.q).toEqual(Q.IDENTITY);
    for (const s of runDrift(base).samples)
      for (const v of Object.values(s)) expect(Number.isFinite(v)).toBe(true);
    expect(() => runDrift({ ...base, steps: -1 })).toThrow(RangeError);
    expect(() => runDrift({ ...base, steps: 1.5 })).toThrow(RangeError);
  });
  it('sampleAt finds the nearest sample', () => {
    const r = runDrift(base, 10);
    expect(sampleAt(r, 0).step).toBe(0);
    expect(sampleAt(r, 5000).step).toBe(5000);
    expect(sampleAt(r, 2490).step).toBe(2500);
  });
  it('quatDrift is |q| − 1', () => {
    expect(quatDrift(Q.quat(0, 0, 3, 4))).toBe(4);
    expect(quatDrift(Q.IDENTITY)).toBe(0);
  });
});

describe('the log axis', () => {
  it('puts 0 and tiny errors on the floor, and takes |e|', () => {
    expect(logError(0)).toBe(Math.log10(LOG_FLOOR));
    expect(logError(1e-30)).toBe(Math.log10(LOG_FLOOR));
    expect(logError(-1e-3)).toBeCloseTo(-3, 12);
  });
  it('draws 1 at the top and the floor at the bottom of the box', () => {
    const box = { left: 10, top: 20, width: 100, height: 50 };
    const d = logSeriesPath(
      [
        { step: 0, value: 0 },
        { step: 50, value: 1 },
        { step: 100, value: 1e-8 },
      ],
      box,
      100,
      -17,
      0,
    );
    expect(d).toBe(`M10.0 70.0 L60.0 20.0 L110.0 ${(20 + 50 * (8 / 17)).toFixed(1)}`);
  });
});
