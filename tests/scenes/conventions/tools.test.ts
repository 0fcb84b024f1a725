// The tool registry: each entry's conventions as its documentation states them.
import { describe, expect, it } from 'vitest';
import { LECTURE_FRAME, handedness } from '../../../src/math/conventions';
import { TOOLS, tool } from '../../../src/scenes/conventions/tools';

describe('TOOLS', () => {
  it('has one entry per id, each with a one-line note and its axes in words', () => {
    expect(new Set(TOOLS.map((t) => t.id)).size).toBe(TOOLS.length);
    for (const t of TOOLS) {
      expect(t.note).not.toMatch(/\n/);
      expect(t.axes).not.toBe('');
    }
  });

  it('gives Unity the only left-handed frame, and three.js, glTF and the lecture the lecture frame', () => {
    expect(TOOLS.filter((t) => handedness(t.quat.frame) === 'left').map((t) => t.id)).toEqual([
      'unity',
    ]);
    for (const id of ['threejs', 'gltf', 'lecture', 'jpl'] as const)
      expect(tool(id).quat.frame).toEqual(LECTURE_FRAME);
  });

  it('states the documented orders, rules and Euler conventions', () => {
    expect(tool('threejs').quat.order).toBe('xyzw');
    expect(tool('eigen').quat.order).toBe('wxyz');
    expect(tool('jpl').quat).toMatchObject({ order: 'xyzw', rule: 'jpl', sense: 'passive' });
    expect(tool('unity').euler).toMatchObject({
      sequence: 'ZXY',
      frame: 'extrinsic',
      unit: 'degrees',
      angles: 'named',
    });
    expect(tool('blender').euler).toMatchObject({ sequence: 'XYZ', frame: 'extrinsic' });
    expect(tool('matlab').euler).toMatchObject({
      sequence: 'ZYX',
      frame: 'intrinsic',
      unit: 'radians',
    });
    expect(tool('gltf').euler).toBeNull();
  });
});
