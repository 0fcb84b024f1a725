// The speed plot's data and drawing: the central difference against known speeds, the y axis, the path text.
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../../src/math/action';
import * as V from '../../../src/math/vec3';
import * as plot from '../../../src/scenes/shared/speed-plot';
import { expectClose } from '../../support/close';

describe('angularSpeed', () => {
  it('a turn by 3t² radians about one axis has speed 6t (ends too)', () => {
    const path = (t: number) => fromAxisRotationAngle(V.Y_AXIS, 3 * t * t);
    expectClose(plot.angularSpeed(path, 0.5), 3, 1e-6);
    expectClose(plot.angularSpeed(path, 0), 0, 1e-3);
    expectClose(plot.angularSpeed(path, 1), 6, 1e-3);
    const s = plot.speedSeries(path, 100);
    expect(plot.isConstant(s)).toBe(false);
    expectClose(s.total, 3, 1e-3);
    expectClose(plot.fromStartSeries(path, 100).total, 3, 1e-12);
  });

  it('is sign-blind: a path that flips q to −q halfway has no spike', () => {
    const path = (t: number) => {
      const q = fromAxisRotationAngle(V.X_AXIS, t);
      return t < 0.5 ? q : { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
    };
    expectClose(plot.angularSpeed(path, 0.5), 1, 1e-9);
  });
});

describe('plot drawing', () => {
  it('niceCeiling rounds up to 1, 2 or 5 × 10ⁿ', () => {
    expect(plot.niceCeiling(63.6)).toBe(100);
    expect(plot.niceCeiling(45)).toBe(50);
    expect(plot.niceCeiling(0)).toBe(1);
    expect(plot.niceCeiling(200)).toBe(200);
    expect(plot.niceCeiling(201)).toBe(500);
  });

  it('seriesPath maps t to x and speed to y (0 at the bottom), clamped into the box', () => {
    const s = { t: [0, 0.5, 1], speed: [0, 5, 20], min: 0, max: 20, total: 0 };
    const d = plot.seriesPath(s, { left: 10, top: 0, width: 100, height: 50 }, 10);
    expect(d).toBe('M10.0 50.0 L60.0 25.0 L110.0 0.0');
    expect(plot.seriesPath(s, { left: 0, top: 0, width: 1, height: 1 }, 0)).not.toMatch(/NaN/);
  });

  it('seriesRangeText says constant within 0.5 %, else the range, in the plot units', () => {
    const s = (min: number, max: number) => ({ t: [], speed: [], min, max, total: 0 });
    expect(plot.seriesRangeText(s(0.996, 1), 10)).toBe('constant at 10.0');
    expect(plot.seriesRangeText(s(0.5, 1), 10)).toBe('from 5.0 to 10.0');
  });
});
