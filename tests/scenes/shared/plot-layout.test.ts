// The plots' layout in CSS pixels: the box fills the width at its aspect, the legend wraps into
// centred rows that fit, and everything sits inside the height it reports.
import { describe, expect, it } from 'vitest';
import {
  estimatedTextWidth,
  plotLayout,
  PLOT_FONT_PX,
} from '../../../src/scenes/shared/plot-layout';

const SPEC = { left: 40, boxAspect: 1 / 3, minBoxHeight: 80, titled: true };

describe('plotLayout', () => {
  it('fills the width, keeps the aspect above the least height, and puts the box below the title', () => {
    const wide = plotLayout(430, SPEC, []);
    expect(wide.box.left).toBe(40);
    expect(wide.box.left + wide.box.width).toBe(420);
    expect(wide.box.height).toBe(127);
    expect(wide.box.top).toBeGreaterThan(wide.titleY + 4);
    expect(plotLayout(280, SPEC, []).box.height).toBe(80);
    expect(plotLayout(280, { ...SPEC, titled: false }, []).box.top).toBeLessThan(wide.box.top);
  });

  it('lays the legend out in one centred row when it fits, in more rows when it does not', () => {
    const widths = [110, 105];
    const one = plotLayout(400, SPEC, widths);
    expect(one.legend[0]!.y).toBe(one.legend[1]!.y);
    const left = one.legend[0]!.x;
    const right = one.legend[1]!.textX + widths[1]!;
    expect(left).toBeCloseTo(400 - right, 6);
    const two = plotLayout(240, SPEC, widths);
    expect(two.legend[1]!.y).toBeGreaterThan(two.legend[0]!.y);
    for (const l of [one, two])
      for (const [i, p] of l.legend.entries()) {
        expect(p.x).toBeGreaterThanOrEqual(4);
        expect(p.textX + widths[i]!).toBeLessThanOrEqual(l.width);
        expect(p.y).toBeGreaterThan(l.xLabelY + PLOT_FONT_PX);
        expect(p.y + 4).toBeLessThanOrEqual(l.height);
      }
  });

  it('estimates a text width from its length', () => {
    expect(estimatedTextWidth('slerp')).toBeCloseTo(5 * 0.6 * PLOT_FONT_PX, 9);
  });
});
