// Copy out: every line pastes back through parsePaste to the same rotation, axes converted or kept.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import { codeNumber, copyAllText, copyOut } from '../../../src/scenes/conventions/copy-out';
import { parsePaste } from '../../../src/scenes/conventions/paste';
import { SEED, expectCloseUpToSign } from '../../support/close';

const unitQuat = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => Q.normalize(Q.quat(w, x, y, z)));

describe('copyOut', () => {
  it('writes every tool, in its syntax', () => {
    const lines = copyOut(Q.quat(0.5, 0.5, 0.5, 0.5), { convertAxes: false });
    expect(lines.map((l) => l.toolId)).toEqual([
      'threejs',
      'unity',
      'ros',
      'eigen',
      'scipy',
      'matlab',
      'gltf',
      'blender',
      'lecture',
    ]);
    expect(lines[1]!.text).toBe('new Quaternion(0.5f, 0.5f, 0.5f, 0.5f)');
    expect(lines[2]!.text).toBe('x: 0.5\ny: 0.5\nz: 0.5\nw: 0.5');
  });

  it("keeps the lecture axes (order only) or converts to each tool's", () => {
    const q = Q.quat(Math.SQRT1_2, 0, Math.SQRT1_2, 0); // 90° about the lecture's y (up)
    const kept = copyOut(q, { convertAxes: false });
    const converted = copyOut(q, { convertAxes: true });
    expect(kept.find((l) => l.toolId === 'unity')!.text).toBe(
      'new Quaternion(0f, 0.707106781186548f, 0f, 0.707106781186548f)',
    );
    // Unity (left-handed) turns about its up the other way: (w, x, y, z) → (w, −x, −y, z).
    expect(converted.find((l) => l.toolId === 'unity')!.text).toBe(
      'new Quaternion(0f, -0.707106781186548f, 0f, 0.707106781186548f)',
    );
    // ROS's up is its z.
    expect(converted.find((l) => l.toolId === 'ros')!.text).toBe(
      'x: 0\ny: 0\nz: 0.707106781186548\nw: 0.707106781186548',
    );
  });

  it('never writes -0, NaN or Infinity', () => {
    expect(codeNumber(-0)).toBe('0');
    expect(codeNumber(-1e-17)).toBe('0');
    expect(codeNumber(Number.NaN)).toBe('0');
    const text = copyAllText(Q.quat(-0, -0, -0, -1), { convertAxes: true });
    expect(text).not.toMatch(/-0(?![.\d])|NaN|Infinity/);
  });

  for (const convertAxes of [false, true]) {
    it(`every line parses back to the same rotation within 1e-12 (convertAxes ${convertAxes})`, () => {
      fc.assert(
        fc.property(unitQuat, (q) => {
          for (const line of copyOut(q, { convertAxes })) {
            const r = parsePaste(line.text);
            if (!r.ok || r.kind !== 'recognised')
              throw new Error(`${line.text}: ${JSON.stringify(r)}`);
            expect(r.format.toolId).toBe(line.toolId);
            // Converted: read in the tool's frame, it comes back to q. Kept: the numbers are q's, in the tool's order.
            expectCloseUpToSign(convertAxes ? r.q : r.asWritten, q, 1e-12);
            expect(r.notUnit).toBe(false);
          }
        }),
        { seed: SEED, numRuns: 200 },
      );
    });
  }

  it('copyAllText labels every line in one block', () => {
    const text = copyAllText(Q.IDENTITY, { convertAxes: true });
    for (const l of copyOut(Q.IDENTITY, { convertAxes: true }))
      expect(text).toContain(`${l.label}:\n${l.text}`);
    expect(text.split('\n')[0]).toMatch(/each in its tool's own axes/);
  });
});
