// The action scene's numbers: q = (cos θ, v sin θ), the image by the sandwich, the split of p, the
// basis, the measured turn (= 2θ, the readout the reader compares with the slider), and the proof link.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as V from '../../../src/math/vec3';
import {
  LINKED_PANELS,
  PART_NAMES,
  actionPicture,
  axisFromAngles,
  moveAxis,
  partForStep,
  turnArc,
} from '../../../src/scenes/action/logic';
import { derivations } from '../../../src/derivations';
import { sections } from '../../../src/lecture/sections';
import { MAX_LATITUDE } from '../../../src/scenes/shared/sphere-angles';
import { EPS, SEED, expectClose } from '../../support/close';

const deg = (d: number) => (d * Math.PI) / 180;
const P = V.vec3(1.05, 0.25, 0.55);

describe('axis from longitude and latitude', () => {
  it('is a unit vector, +X at (0, 0), +Y towards the pole, latitude clamped to ±85°', () => {
    expectClose(axisFromAngles({ lon: 0, lat: 0 }), V.X_AXIS);
    expectClose(axisFromAngles({ lon: Math.PI / 2, lat: 0 }), V.vec3(0, 0, -1));
    expect(axisFromAngles({ lon: 0, lat: 2 }).y).toBeCloseTo(Math.sin(MAX_LATITUDE), 12);
    fc.assert(
      fc.property(
        fc.double({ min: -10, max: 10, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (lon, lat) => {
          expect(Math.abs(V.length(axisFromAngles({ lon, lat })) - 1)).toBeLessThan(EPS);
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });
  it('moveAxis wraps longitude into (−π, π] and clamps latitude', () => {
    const a = moveAxis({ lon: Math.PI - 0.1, lat: 0 }, 0.3, 0);
    expect(a.lon).toBeCloseTo(-Math.PI + 0.2, 12);
    expect(moveAxis({ lon: 0, lat: 1.4 }, 0, 1).lat).toBe(MAX_LATITUDE);
    expect(moveAxis({ lon: 0, lat: -1.4 }, 0, -1).lat).toBe(-MAX_LATITUDE);
  });
});

describe('the action picture', () => {
  it('builds q = (cos θ, v sin θ) and turns p by 2θ: the measured turn equals 2θ at the slider’s values', () => {
    const axis = axisFromAngles({ lon: deg(20), lat: deg(55) });
    for (const thetaDeg of [0, 10, 30, 45, 60, 90, 120, 135, 179.5, 180]) {
      const pic = actionPicture(axis, deg(thetaDeg), P);
      expectClose(pic.q, {
        w: Math.cos(deg(thetaDeg)),
        x: axis.x * Math.sin(deg(thetaDeg)),
        y: axis.y * Math.sin(deg(thetaDeg)),
        z: axis.z * Math.sin(deg(thetaDeg)),
      });
      expect(pic.measuredTurn).toBeCloseTo(2 * deg(thetaDeg), 10);
    }
  });
  it('for any axis and θ: along is kept, w′ ⟂ v with |w′| = |w|, w′·ŵ = cos 2θ |w|, w′·n̂ = sin 2θ |w|', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: -1.4, max: 1.4, noNaN: true }),
        fc.double({ min: 0, max: Math.PI, noNaN: true }),
        (lon, lat, theta) => {
          const pic = actionPicture(axisFromAngles({ lon, lat }), theta, P);
          const r = V.length(pic.perpendicular);
          fc.pre(r > 1e-3);
          expectClose(V.add(pic.along, pic.perpendicular), P);
          expect(Math.abs(V.dot(pic.perpendicularImage, pic.axis))).toBeLessThan(1e-12);
          expect(Math.abs(pic.lengthChange)).toBeLessThan(1e-12);
          expectClose(V.dot(pic.perpendicularImage, pic.basis.w), Math.cos(2 * theta) * r);
          expectClose(V.dot(pic.perpendicularImage, pic.basis.n), Math.sin(2 * theta) * r);
          expect(Math.abs(pic.measuredTurn - 2 * theta)).toBeLessThan(1e-9);
          expectClose(pic.basis.n, V.cross(pic.axis, pic.basis.w));
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });
  it('when p lies on the axis, nothing turns and nothing is NaN', () => {
    const pic = actionPicture(P, deg(40), P);
    expectClose(pic.image, P);
    expect(Number.isFinite(pic.measuredTurn)).toBe(true);
    expect(V.length(pic.perpendicular)).toBeLessThan(1e-12);
  });
  it('the arc runs from p to p′ about the foot of p', () => {
    const pic = actionPicture(axisFromAngles({ lon: 0.3, lat: 0.9 }), deg(50), P);
    const arc = turnArc(pic, pic.measuredTurn, V.length(pic.perpendicular), 32);
    expect(arc).toHaveLength(33);
    expectClose(arc[0]!, P);
    expectClose(arc[32]!, pic.image);
  });
});

describe('link to the proof', () => {
  it('every linked panel exists, and each of its steps maps to a named part', () => {
    const ids = new Set(derivations.map((d) => d.id));
    for (const id of LINKED_PANELS) {
      expect(ids.has(id), id).toBe(true);
      const d = derivations.find((x) => x.id === id)!;
      for (const step of d.steps) expect(PART_NAMES[partForStep(id, step.id)!]).toBeTruthy();
    }
  });
  it('every linked panel sits in a section that shows the scene again, so the lit part is on screen', () => {
    // The first section with the scene holds its full frame; each later one holds the copy that
    // stays pinned beside its panels (scene-action--<section>, src/scenes/action/copy.css).
    const withScene = sections.filter((s) => s.scene?.id === 'action').map((s) => s.id);
    expect(withScene[0]).toBe('rotation-claim');
    for (const id of LINKED_PANELS) {
      const home = sections.find((s) => s.derivations.includes(id));
      expect(home?.scene?.id, `${id} in ${home?.id}`).toBe('action');
    }
    expect(withScene).toEqual(['rotation-claim', 'lemmas-and-theorem', 'proof-in-a-basis']);
  });
  it('picks the part each step is about, and ignores other panels', () => {
    expect(partForStep('lemma-1', 'theta')).toBe('axis');
    expect(partForStep('finding-a-basis', 'perpendicular')).toBe('perpendicular');
    expect(partForStep('finding-a-basis', 'n')).toBe('basis');
    expect(partForStep('action-on-v', 'result')).toBe('along');
    expect(partForStep('action-on-w', 'double-angle')).toBe('turn');
    expect(partForStep('theorem', 'claim')).toBe('turn');
    expect(partForStep('slerp', 'x')).toBeUndefined();
  });
});
