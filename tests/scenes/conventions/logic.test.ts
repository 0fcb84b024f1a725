// The conventions scene's numbers: each tool's column for one rotation, the three checks that tell
// conventions apart, the formulas that carry a tool's numbers into the lecture's axes, and Euler
// angles in any sequence with the lock said.
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../../src/math/action';
import { readQuat } from '../../../src/math/conventions';
import { sequenceToQuat } from '../../../src/math/euler';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import {
  checkRow,
  eulerText,
  frameFormulas,
  toolColumn,
  toolNumbers,
} from '../../../src/scenes/conventions/logic';
import { failureExcerpt } from '../../../src/scenes/conventions/paste-panel';
import { TOOLS, tool } from '../../../src/scenes/conventions/tools';

const D = Math.PI / 180;
/** 45° about the lecture's y (up): the examples' rotation. */
const Y45 = fromAxisRotationAngle(V.Y_AXIS, 45 * D);

describe('the side-by-side columns', () => {
  it('write one rotation in each tool’s order, axes and Euler convention', () => {
    const three = toolColumn(Y45, 'threejs', true);
    const unity = toolColumn(Y45, 'unity', true);
    expect(three.numbers).toBe('(x 0.0000, y 0.3827, z 0.0000, w 0.9239)');
    // Unity's mirror (z into the screen) flips the vector part's x and y: the turn about up reads −45°.
    expect(unity.numbers).toBe('(x 0.0000, y −0.3827, z 0.0000, w 0.9239)');
    expect(unity.axes).toMatch(/left-handed/);
    expect(unity.euler).toBe(
      'Quaternion.Euler(x, y, z): x 0.00°, y −45.00°, z 0.00° (applied as extrinsic ZXY, degrees)',
    );
    expect(three.euler).toMatch(
      /^new THREE\.Euler\(x, y, z, 'XYZ'\): x 0\.0000, y 0\.7854, z 0\.0000/,
    );
    // ROS and Blender put z up: the same turn is about their z.
    expect(toolColumn(Y45, 'ros', true).numbers).toBe('(x 0.0000, y 0.0000, z 0.3827, w 0.9239)');
    expect(toolColumn(Y45, 'blender', true).numbers).toBe(
      '(w 0.9239, x 0.0000, y 0.0000, z 0.3827)',
    );
    // Without the axes turned, only the order changes.
    expect(toolColumn(Y45, 'unity', false).numbers).toBe(three.numbers);
    expect(toolColumn(Y45, 'jpl', true).rule).toBe('JPL: ij = −k');
  });

  it('read back, every tool’s numbers are the rotation they were written from', () => {
    for (const t of TOOLS) {
      const shown = toolNumbers(Y45, t, true, 12);
      const n = [...shown.matchAll(/−?\d+\.\d+/g)].map((m) => Number(m[0].replace('−', '-')));
      expect(n, t.id).toHaveLength(4);
      const back = Q.normalize(readQuat(n as [number, number, number, number], t.quat));
      expect(Q.sameRotation(back, Y45, 1e-9), t.id).toBe(true);
    }
  });
});

describe('the three checks', () => {
  it('tell Hamilton from JPL, a right-handed frame from a left-handed one, active from passive', () => {
    expect(checkRow('lecture')).toMatchObject({
      ij: 'ij = k',
      xAfter: 'x̂ → ŷ',
      turn: 'counter-clockwise',
      sense: 'active',
    });
    // Unity: the same numbers still send x̂ to ŷ, but clockwise as seen from its own +z.
    expect(checkRow('unity')).toMatchObject({ ij: 'ij = k', xAfter: 'x̂ → ŷ', turn: 'clockwise' });
    // JPL: ij = −k, and passive, so its formula re-expresses x̂ in the turned axes as −ŷ.
    expect(checkRow('jpl')).toMatchObject({
      ij: 'ij = −k',
      xAfter: 'x̂ → −ŷ',
      turn: 'clockwise',
      sense: 'passive',
    });
    for (const id of ['threejs', 'ros', 'eigen', 'scipy', 'matlab', 'gltf', 'blender'] as const)
      expect(checkRow(id), id).toMatchObject({
        ij: 'ij = k',
        xAfter: 'x̂ → ŷ',
        turn: 'counter-clockwise',
      });
  });
});

describe('the formulas into the lecture’s axes', () => {
  it('name the mirror and the axis swaps of each tool, the vector part as a pseudovector', () => {
    expect(frameFormulas('unity')).toEqual({
      position: '(x, y, z) → (x, y, −z)',
      quaternion: '(x, y, z, w) → (−x, −y, z, w)',
    });
    expect(frameFormulas('ros')).toEqual({
      position: '(x, y, z) → (−y, z, −x)',
      quaternion: '(x, y, z, w) → (−y, z, −x, w)',
    });
    expect(frameFormulas('blender')).toEqual({
      position: '(x, y, z) → (x, z, −y)',
      quaternion: '(w, x, y, z) → (w, x, z, −y)',
    });
    expect(frameFormulas('threejs').quaternion).toBe('(x, y, z, w) → (x, y, z, w)');
  });

  it('agree with the conversion the scene uses (readQuat) on a rotation about a tilted axis', () => {
    const q = Q.normalize(Q.quat(0.8, 0.1, -0.3, 0.5));
    for (const id of ['unity', 'ros', 'blender'] as const) {
      const t = tool(id);
      const n = t.quat.order === 'wxyz' ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w];
      const lecture = readQuat(n as [number, number, number, number], t.quat);
      // Apply the formula's text to the names: "(−y, z, −x, w)" picks and signs the tool's numbers.
      const value = { w: q.w, x: q.x, y: q.y, z: q.z };
      const right = frameFormulas(id).quaternion.split(' → ')[1]!.slice(1, -1).split(', ');
      const picked = right.map(
        (p) => (p.startsWith('−') ? -1 : 1) * value[p.replace('−', '') as 'w'],
      );
      const asLecture = t.quat.order === 'wxyz' ? picked : [picked[3]!, ...picked.slice(0, 3)];
      expect(asLecture, id).toEqual([lecture.w, lecture.x, lecture.y, lecture.z].map((c) => c + 0));
    }
  });
});

describe('Euler angles in any of the 12 sequences', () => {
  it('read a rotation back in each unit, and say the lock where the middle angle makes one', () => {
    const q = sequenceToQuat([30 * D, 45 * D, -10 * D], 'ZXZ', 'intrinsic');
    expect(eulerText(q, 'ZXZ', 'intrinsic', 'degrees')).toEqual({
      text: 'Z 30.00°, X 45.00°, Z −10.00°',
      gimbalLock: false,
      lockNote: null,
    });
    expect(eulerText(q, 'ZXZ', 'intrinsic', 'radians').text).toBe('Z 0.5236, X 0.7854, Z −0.1745');
    const locked = eulerText(
      sequenceToQuat([20 * D, 0, 0], 'ZXZ', 'intrinsic'),
      'ZXZ',
      'intrinsic',
      'degrees',
    );
    expect(locked.gimbalLock).toBe(true);
    expect(locked.lockNote).toMatch(/middle angle is 0° or 180°/);
    const tb = eulerText(
      sequenceToQuat([10 * D, 90 * D, 0], 'XYZ', 'extrinsic'),
      'XYZ',
      'extrinsic',
      'degrees',
    );
    expect(tb.lockNote).toMatch(/middle angle is ±90°/);
  });
});

describe('the failure excerpt', () => {
  it('marks the character where reading stopped, on its own line, shortened around it', () => {
    expect(failureExcerpt('Quaternion {_x: 0, _y: abc}', 23)).toEqual({
      line: 'Quaternion {_x: 0, _y: abc}',
      marker: `${' '.repeat(23)}^`,
    });
    const long = `${'a'.repeat(50)}!${'b'.repeat(50)}`;
    const e = failureExcerpt(long, 50);
    expect(e.line[e.marker.length - 1]).toBe('!');
    expect(failureExcerpt('x: 1\ny: 2\nz: oops', 13)).toEqual({ line: 'z: oops', marker: '   ^' });
  });
});
