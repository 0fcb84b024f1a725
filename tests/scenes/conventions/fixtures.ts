// Pastes as each tool's documentation prints or writes them, each with the rotation it must parse
// to, in the lecture's convention and axes (x right, y up, z toward the viewer).
import { fromAxisRotationAngle } from '../../../src/math/action';
import * as Q from '../../../src/math/quaternion';
import type { Quat } from '../../../src/math/quaternion';
import type { ToolId } from '../../../src/scenes/conventions/tools';

/** A turn by `degrees` about a lecture axis: the expected values, built independently of the parser. */
export const turn = (axis: 'x' | 'y' | 'z', degrees: number): Quat =>
  fromAxisRotationAngle(
    { x: axis === 'x' ? 1 : 0, y: axis === 'y' ? 1 : 0, z: axis === 'z' ? 1 : 0 },
    (degrees * Math.PI) / 180,
  );

/** a then b as a product a·b (for Euler orders written out by hand). */
const then = (...qs: Quat[]): Quat => qs.reduce((a, b) => Q.multiply(a, b));

/** A paste that must be recognised as `toolId`'s syntax and give `q` (up to sign, within `eps`). */
export interface Fixture {
  readonly name: string;
  readonly text: string;
  readonly toolId: ToolId | null;
  readonly q: Quat;
  /** The tolerance: 1e-4 for the 4-digit printouts, 1e-9 for full digits. */
  readonly eps: number;
}

const P4 = 1e-4;

// Unity's Quaternion.Euler(30, 45, 0): z, then x, then y about the fixed axes, so q = qy·qx·qz in
// Unity's axes; Unity's (w, x, y, z) is the lecture's (w, −x, −y, z) (z flipped, left-handed).
const unityEuler = then(turn('y', 45), turn('x', 30));
const unityEulerLecture = Q.quat(unityEuler.w, -unityEuler.x, -unityEuler.y, unityEuler.z);

/** Every recognised syntax, one or more fixtures each. */
export const FIXTURES: readonly Fixture[] = [
  {
    name: 'three.js console Quaternion',
    text: 'Quaternion {isQuaternion: true, _x: 0, _y: 0.7071, _z: 0, _w: 0.7071}',
    toolId: 'threejs',
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'three.js console, keys reordered',
    text: '{_w: 0.7071, _z: 0.7071, _y: 0, _x: 0}',
    toolId: 'threejs',
    q: turn('z', 90),
    eps: P4,
  },
  {
    name: 'new THREE.Quaternion',
    text: 'new THREE.Quaternion(0, 0, 0.7071067811865476, 0.7071067811865476)',
    toolId: 'threejs',
    q: turn('z', 90),
    eps: 1e-9,
  },
  {
    name: 'new Quaternion (three.js or Unity)',
    text: 'const q = new Quaternion(0, 0.7071, 0, 0.7071);',
    toolId: 'threejs',
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'Unity new Quaternion with f',
    text: 'new Quaternion(0f, 0.7071f, 0f, 0.7071f)',
    toolId: 'unity',
    q: turn('y', -90),
    eps: P4,
  },
  {
    name: 'Unity Quaternion.Euler',
    text: 'Quaternion.Euler(30, 45, 0)',
    toolId: 'unity',
    q: unityEulerLecture,
    eps: 1e-9,
  },
  {
    name: 'Unity AngleAxis up',
    text: 'Quaternion.AngleAxis(90, Vector3.up)',
    toolId: 'unity',
    q: turn('y', -90),
    eps: 1e-9,
  },
  {
    name: 'Unity AngleAxis forward',
    text: 'Quaternion.AngleAxis(90f, Vector3.forward)',
    toolId: 'unity',
    q: turn('z', 90),
    eps: 1e-9,
  },
  {
    name: 'Unity AngleAxis new Vector3',
    text: 'Quaternion.AngleAxis(90, new Vector3(1, 0, 0))',
    toolId: 'unity',
    q: turn('x', -90),
    eps: 1e-9,
  },
  {
    name: 'ROS YAML',
    text: 'x: 0.0\ny: 0.0\nz: 0.7071\nw: 0.7071',
    toolId: 'ros',
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'ROS pose echo',
    text: 'pose:\n  position:\n    x: 1.0\n    y: 2.0\n    z: 0.5\n  orientation:\n    x: 0.7071\n    y: 0.0\n    z: 0.0\n    w: 0.7071\n---',
    toolId: 'ros',
    q: turn('z', -90), // ROS x (forward) is the lecture's −z
    eps: P4,
  },
  {
    name: 'ROS Python message',
    text: 'geometry_msgs.msg.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)',
    toolId: 'ros',
    q: Q.IDENTITY,
    eps: 1e-12,
  },
  {
    name: 'ROS setRPY',
    text: 'q.setRPY(0, 0, M_PI_2);',
    toolId: 'ros',
    q: turn('y', 90),
    eps: 1e-12,
  },
  {
    name: 'Eigen::Quaterniond',
    text: 'Eigen::Quaterniond(0.7071, 0, 0, 0.7071)',
    toolId: 'eigen',
    q: turn('z', 90),
    eps: P4,
  },
  {
    name: 'Eigen Quaterniond q(…);',
    text: 'Quaterniond q(1, 0, 0, 0);',
    toolId: 'eigen',
    q: Q.IDENTITY,
    eps: 1e-12,
  },
  {
    name: 'Eigen Quaternionf',
    text: 'Eigen::Quaternionf q(0.7071f, 0.7071f, 0.0f, 0.0f);',
    toolId: 'eigen',
    q: turn('x', 90),
    eps: P4,
  },
  {
    name: 'Eigen AngleAxisd',
    text: 'AngleAxisd(M_PI/2, Vector3d::UnitZ())',
    toolId: 'eigen',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'SciPy from_quat',
    text: 'R.from_quat([0, 0, 0.70710678, 0.70710678])',
    toolId: 'scipy',
    q: turn('z', 90),
    eps: 1e-8,
  },
  {
    name: 'SciPy from_quat scalar_first',
    text: 'R.from_quat([0.70710678, 0.70710678, 0, 0], scalar_first=True)',
    toolId: 'scipy',
    q: turn('x', 90),
    eps: 1e-8,
  },
  {
    name: 'SciPy from_euler extrinsic',
    text: "R.from_euler('xyz', [30, 45, 0], degrees=True)",
    toolId: 'scipy',
    q: then(turn('y', 45), turn('x', 30)),
    eps: 1e-12,
  },
  {
    name: 'SciPy from_euler intrinsic',
    text: "Rotation.from_euler('XYZ', [30, 45, 0], degrees=True)",
    toolId: 'scipy',
    q: then(turn('x', 30), turn('y', 45)),
    eps: 1e-12,
  },
  {
    name: 'SciPy from_euler one axis',
    text: "R.from_euler('z', 90, degrees=True)",
    toolId: 'scipy',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'SciPy from_rotvec',
    text: 'R.from_rotvec([0, 0, np.pi / 2])',
    toolId: 'scipy',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'SciPy from_matrix',
    text: 'R.from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])',
    toolId: 'scipy',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'MATLAB quaternion()',
    text: 'q = quaternion(0.7071, 0, 0, 0.7071)',
    toolId: 'matlab',
    q: turn('z', 90),
    eps: P4,
  },
  {
    name: 'MATLAB display',
    text: '0.7071 + 0i + 0.7071j + 0k',
    toolId: 'matlab',
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'MATLAB display, terms missing',
    text: '0.7071 + 0.7071k',
    toolId: 'matlab',
    q: turn('z', 90),
    eps: P4,
  },
  {
    name: 'MATLAB display, minus signs',
    text: '  -0.7071 - 0.7071i',
    toolId: 'matlab',
    q: turn('x', 90),
    eps: P4,
  },
  {
    name: 'MATLAB eul2quat default ZYX',
    text: 'eul2quat([pi/2 0 0])',
    toolId: 'matlab',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: "MATLAB eul2quat 'XYZ'",
    text: "eul2quat([pi/2 0 0], 'XYZ')",
    toolId: 'matlab',
    q: turn('x', 90),
    eps: 1e-12,
  },
  {
    name: 'glTF rotation',
    text: '"rotation": [0, 0.7071068, 0, 0.7071068]',
    toolId: 'gltf',
    q: turn('y', 90),
    eps: 1e-7,
  },
  {
    name: 'Blender Quaternion((…))',
    text: 'Quaternion((0.7071, 0, 0, 0.7071))',
    toolId: 'blender',
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'Blender Quaternion about its y',
    text: 'mathutils.Quaternion((0.7071, 0.0, 0.7071, 0.0))',
    toolId: 'blender',
    q: turn('z', -90),
    eps: P4,
  },
  {
    name: 'Blender printout',
    text: '<Quaternion (w=0.7071, x=0.7071, y=0.0000, z=0.0000)>',
    toolId: 'blender',
    q: turn('x', 90),
    eps: P4,
  },
  {
    name: 'Blender Euler((…))',
    text: "Euler((0.0, 0.0, math.radians(90)), 'XYZ')",
    toolId: 'blender',
    q: turn('y', 90),
    eps: 1e-12,
  },
  {
    name: 'Blender Euler printout',
    text: "<Euler (x=1.5708, y=0.0000, z=0.0000), order='XYZ'>",
    toolId: 'blender',
    q: turn('x', 90),
    eps: P4,
  },
  {
    name: 'Blender Quaternion(axis, angle)',
    text: 'Quaternion((0, 0, 1), math.pi / 2)',
    toolId: 'blender',
    q: turn('y', 90),
    eps: 1e-12,
  },
  {
    name: '3×3 rows on lines',
    text: '0 -1 0\n1 0 0\n0 0 1',
    toolId: null,
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: '3×3 nested brackets',
    text: '[[1, 0, 0], [0, 0, -1], [0, 1, 0]]',
    toolId: null,
    q: turn('x', 90),
    eps: 1e-12,
  },
  {
    name: '4×4 with translation',
    text: '0 0 1 5\n0 1 0 6\n-1 0 0 7\n0 0 0 1',
    toolId: null,
    q: turn('y', 90),
    eps: 1e-12,
  },
  {
    name: 'three.js Matrix4 elements (column-major)',
    text: 'Matrix4 {elements: [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]}',
    toolId: 'threejs',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'axis and angle in words',
    text: 'axis (0, 0, 1) angle 90°',
    toolId: null,
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'angle and axis in words',
    text: 'angle 1.5707963267948966 axis [0 0 1]',
    toolId: null,
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'three.js setFromAxisAngle',
    text: 'new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), Math.PI / 2)',
    toolId: 'threejs',
    q: turn('z', 90),
    eps: 1e-12,
  },
  {
    name: 'three.js console Euler',
    text: "Euler {isEuler: true, _x: 0, _y: 1.5707963267948966, _z: 0, _order: 'XYZ'}",
    toolId: 'threejs',
    q: turn('y', 90),
    eps: 1e-12,
  },
  {
    name: 'new THREE.Euler YXZ',
    text: "new THREE.Euler(Math.PI / 2, Math.PI / 2, 0, 'YXZ')",
    toolId: 'threejs',
    q: then(turn('y', 90), turn('x', 90)),
    eps: 1e-12,
  },
  {
    name: 'lecture labelled tuple',
    text: '(w, x, y, z) = (0.5, 0.5, 0.5, 0.5)',
    toolId: 'lecture',
    q: Q.quat(0.5, 0.5, 0.5, 0.5),
    eps: 1e-12,
  },
  {
    // w last is nobody's in particular: not claimed as the lecture's.
    name: 'labelled tuple, w last',
    text: '(x, y, z, w) = (0, 0.7071, 0, 0.7071)',
    toolId: null,
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'MATLAB display with its header',
    text: 'q = quaternion\n\n     0.7071 +      0i + 0.7071j +      0k',
    toolId: 'matlab',
    q: turn('y', 90),
    eps: P4,
  },
  {
    name: 'MATLAB display, ans = and the header on its own line',
    text: 'ans = \n\n  quaternion\n\n     0.7071 + 0.7071i +      0j +      0k\n',
    toolId: 'matlab',
    q: turn('x', 90),
    eps: P4,
  },
  {
    name: 'MATLAB column with semicolons and line breaks',
    text: 'R.from_quat([0.5; 0.5;\n 0.5; 0.5])',
    toolId: 'scipy',
    q: Q.quat(0.5, 0.5, 0.5, 0.5),
    eps: 1e-12,
  },
  {
    name: '3×3 printed to 4 decimals',
    text: '0.7071 0 0.7071\n0 1 0\n-0.7071 0 0.7071',
    toolId: null,
    q: turn('y', 45),
    eps: P4,
  },
  {
    name: '3×3 printed to 5 decimals (numpy)',
    text: '[[ 0.70711  0.       0.70711]\n [ 0.       1.       0.     ]\n [-0.70711  0.       0.70711]]',
    toolId: null,
    q: turn('y', 45),
    eps: 1e-5,
  },
  {
    name: '3×3 printed to 6 decimals, e-notation',
    text: '7.071068e-01 -7.071068e-01 0\n7.071068e-01 7.071068e-01 0\n0 0 1',
    toolId: null,
    q: turn('z', 45),
    eps: 1e-6,
  },
  {
    name: 'SciPy from_matrix printed to 4 decimals',
    text: 'R.from_matrix([[0.7071, -0.7071, 0], [0.7071, 0.7071, 0], [0, 0, 1]])',
    toolId: 'scipy',
    q: turn('z', 45),
    eps: P4,
  },
  {
    name: '4×4 printed to 4 decimals',
    text: '0.7071 0 0.7071 1\n0 1 0 2\n-0.7071 0 0.7071 3\n0 0 0 1',
    toolId: null,
    q: turn('y', 45),
    eps: P4,
  },
];

/** Four bare numbers: both readings, and the source the shape suggests (null: none). */
export interface BareFixture {
  readonly name: string;
  readonly text: string;
  /** The reading w first, then w last. */
  readonly wFirst: Quat;
  readonly wLast: Quat;
  readonly likely: 0 | 1 | null;
  readonly source: ToolId | null;
}

const s = Math.SQRT1_2;

/** The ambiguous bare forms. */
export const BARE_FIXTURES: readonly BareFixture[] = [
  {
    name: 'Unity Debug.Log',
    text: '(0.00000, 0.70711, 0.00000, 0.70711)',
    wFirst: Q.quat(0, s, 0, s),
    wLast: turn('y', 90),
    likely: 1,
    source: 'unity',
  },
  {
    name: 'three.js toArray',
    text: '[0, 0, 0, 1]',
    wFirst: Q.K,
    wLast: Q.IDENTITY,
    likely: 1,
    source: 'threejs',
  },
  {
    name: 'numpy as_quat',
    text: 'array([0.        , 0.        , 0.70710678, 0.70710678])',
    wFirst: Q.quat(0, 0, s, s),
    wLast: turn('z', 90),
    likely: 1,
    source: 'scipy',
  },
  {
    name: 'numpy print',
    text: '[0.         0.         0.70710678 0.70710678]',
    wFirst: Q.quat(0, 0, s, s),
    wLast: turn('z', 90),
    likely: 1,
    source: 'scipy',
  },
  {
    name: 'Eigen coeffs()',
    text: '       0\n       0\n0.707107\n0.707107',
    wFirst: Q.quat(0, 0, s, s),
    wLast: turn('z', 90),
    likely: 1,
    source: 'eigen',
  },
  {
    name: 'plain commas',
    text: '0.7071, 0, 0, 0.7071',
    wFirst: turn('z', 90),
    wLast: turn('x', 90),
    likely: null,
    source: null,
  },
  {
    name: 'MATLAB row',
    text: '0.7071         0         0    0.7071',
    wFirst: turn('z', 90),
    wLast: turn('x', 90),
    likely: 0,
    source: 'matlab',
  },
  {
    // Unity's parentheses say w last, the numbers say the identity w first: unknown, not either.
    name: 'parentheses, the identity w first',
    text: '(1, 0, 0, 0)',
    wFirst: Q.IDENTITY,
    wLast: Q.I,
    likely: null,
    source: 'unity',
  },
  {
    // Nothing in the text: the simpler reading (the identity, w first) is the likelier.
    name: 'plain commas, the identity w first',
    text: '1, 0, 0, 0',
    wFirst: Q.IDENTITY,
    wLast: Q.I,
    likely: 0,
    source: null,
  },
];

/** Pastes that must fail: where (offset) and a piece of the message. */
export const BAD_PASTES: readonly { text: string; at: number; message: RegExp }[] = [
  {
    text: 'Quaternion {isQuaternion: true, _x: 0, _y: abc, _z: 0, _w: 1}',
    at: 43,
    message: /^Expected a number after “_y:” at character 44; found “abc”/,
  },
  { text: 'new THREE.Quaternion(0, 0, 0)', at: 28, message: /4 numbers for x, y, z, w \(got 3\)/ },
  {
    text: 'new THREE.Quaternion(0, 0, 0, 1',
    at: 31,
    message: /Expected “\)” to close “\(” at character 32; found the end of the text/,
  },
  { text: 'new THREE.Quaternion(0, 0, 0, 0)', at: 0, message: /non-zero quaternion/ },
  { text: 'x: 0\ny: 0\nz: 0', at: 14, message: /“w:”/ },
  { text: '2 0 0\n0 1 0\n0 0 1', at: 0, message: /not orthonormal/ },
  { text: '1 0 0\n0 1 0\n0 0 -1', at: 0, message: /a reflection/ },
  { text: 'hello there', at: 0, message: /^Expected a rotation/ },
  { text: '', at: 0, message: /^Expected a rotation/ },
  { text: '1 2 3', at: 4, message: /Euler angles/ },
  { text: 'axis (0, 0, 0) angle 90°', at: 5, message: /non-zero axis/ },
  { text: 'new THREE.Quaternion(0x10, 0, 0, 1)', at: 21, message: /hexadecimal/ },
  { text: 'new THREE.Quaternion(1e400, 0, 0, 1)', at: 21, message: /too large/ },
  { text: "new THREE.Euler(0, 0, 0, 'XYX')", at: 25, message: /three different axes/ },
  { text: 'Quaternion.Euler(30, 45)', at: 23, message: /3 numbers for three angles/ },
  { text: '1 0 0 1\n0 1 0 1\n0 0 1 1\n1 1 1 1', at: 0, message: /0 0 0 1/ },
  // Printed digits: 2 decimals are too few (|MᵀM − I| = 8.2e-3 > 1e-3); 6 decimals written claim
  // 1e-5, which 0.707100 misses; a printed reflection stays refused.
  { text: '0.71 0 0.71\n0 1 0\n-0.71 0 0.71', at: 0, message: /not orthonormal.*tolerance 0\.001/ },
  {
    text: '0.707100 0 0.707100\n0 1 0\n-0.707100 0 0.707100',
    at: 0,
    message: /not orthonormal \(max \|MᵀM − I\| = 1\.92e-5\); tolerance 0\.00001/,
  },
  { text: '0.7071 0 0.7071\n0 1 0\n0.7071 0 -0.7071', at: 0, message: /a reflection/ },
  // Decimal commas: the count is wrong, and the message says why.
  {
    text: '0,7071, 0, 0,7071, 0',
    at: 0,
    message:
      /6 numbers: 4 make a quaternion.*; “0,7071” looks like a decimal comma; write decimals with a point, as in 0\.7071/,
  },
  {
    text: 'new THREE.Quaternion(0,7071, 0, 0,7071, 0)',
    at: 21,
    message: /4 numbers for x, y, z, w, not 6 .*write decimals with a point, as in 0\.7071/,
  },
  // An empty slot is pointed at, not counted.
  {
    text: '0.7071,, 0, 0.7071',
    at: 7,
    message: /^Expected a number between the commas at character 8; found “,”/,
  },
  {
    text: 'new THREE.Quaternion(0, 0.7071,, 0, 0.7071)',
    at: 31,
    message: /^Expected a number between the commas at character 32/,
  },
  { text: 'new THREE.Quaternion(0, 0, 0, 1,)', at: 32, message: /^Expected a number after “,”/ },
];
