// The tools whose rotations a reader copies, as data: each one's quaternion convention (component
// order, product rule, sense, axes) and Euler convention, with what its documentation says.
// The lecture frame is three.js's: x right, y up, z toward the viewer (src/math/conventions.ts).
import { LECTURE_CONVENTION, LECTURE_FRAME } from '../../math/conventions';
import type { AxisFrame, QuatConvention } from '../../math/conventions';
import type { EulerFrame, EulerSequence } from '../../math/euler';

/** Every tool (and convention) the scene reads and writes. */
export type ToolId =
  | 'threejs'
  | 'unity'
  | 'ros'
  | 'eigen'
  | 'scipy'
  | 'matlab'
  | 'gltf'
  | 'blender'
  | 'jpl'
  | 'lecture';

/** How a tool writes Euler angles: its default sequence, frame, unit, and how the angles are named. */
export interface EulerConvention {
  /** The sequence used when none is given (or the only one). */
  readonly sequence: EulerSequence;
  readonly frame: EulerFrame;
  readonly unit: 'degrees' | 'radians';
  /** 'named': the angles are (x, y, z) whatever the order; 'positional': angle i turns about seq[i]. */
  readonly angles: 'named' | 'positional';
  /** The call, as its documentation writes it. */
  readonly syntax: string;
}

/** One tool: its name, conventions, and a line on what to watch for. */
export interface Tool {
  readonly id: ToolId;
  readonly name: string;
  readonly quat: QuatConvention;
  /** The quaternion as the tool's code or printout writes it. */
  readonly quatSyntax: string;
  readonly euler: EulerConvention | null;
  /** Its axes in words, as its documentation describes them. */
  readonly axes: string;
  /** The documented facts behind this entry, in one line. */
  readonly note: string;
}

/** Unity: left-handed, y up, z INTO the screen, so its z is the lecture's −z. */
export const UNITY_FRAME: AxisFrame = ['+x', '+y', '-z'];
/** ROS (REP 103): x forward (into the screen), y left, z up. */
export const ROS_FRAME: AxisFrame = ['-z', '-x', '+y'];
/** Blender: z up, −y toward the viewer (front view), so its y points into the screen. */
export const BLENDER_FRAME: AxisFrame = ['+x', '-z', '+y'];

const hamilton = (order: 'wxyz' | 'xyzw', frame: AxisFrame = LECTURE_FRAME): QuatConvention => ({
  order,
  rule: 'hamilton',
  sense: 'active',
  frame,
});

/** The registry, in the order the scene lists the tools. */
export const TOOLS: readonly Tool[] = Object.freeze([
  {
    id: 'threejs',
    axes: 'x right, y up, z toward the viewer',
    name: 'three.js',
    quat: hamilton('xyzw'),
    quatSyntax: 'new THREE.Quaternion(x, y, z, w)',
    euler: {
      sequence: 'XYZ',
      frame: 'intrinsic',
      unit: 'radians',
      angles: 'named',
      syntax: "new THREE.Euler(x, y, z, 'XYZ')",
    },
    note: 'Quaternion(x, y, z, w) and toArray() [x, y, z, w]; right-handed, y up; Euler(x, y, z, order) is intrinsic, radians, default XYZ.',
  },
  {
    id: 'unity',
    axes: 'x right, y up, z into the screen',
    name: 'Unity',
    quat: hamilton('xyzw', UNITY_FRAME),
    quatSyntax: 'new Quaternion(x, y, z, w)',
    euler: {
      sequence: 'ZXY',
      frame: 'extrinsic',
      unit: 'degrees',
      angles: 'named',
      syntax: 'Quaternion.Euler(x, y, z)',
    },
    note: 'Quaternion(x, y, z, w); Debug.Log prints (0.00000, 0.70711, 0.00000, 0.70711) (older versions 1 decimal); LEFT-handed, y up, z into the screen; eulerAngles in degrees, applied z, then x, then y about the fixed axes.',
  },
  {
    id: 'ros',
    axes: 'x forward, y left, z up, REP 103',
    name: 'ROS',
    quat: hamilton('xyzw', ROS_FRAME),
    quatSyntax: 'x: …\ny: …\nz: …\nw: …',
    euler: {
      sequence: 'XYZ',
      frame: 'extrinsic',
      unit: 'radians',
      angles: 'positional',
      syntax: 'q.setRPY(roll, pitch, yaw)',
    },
    note: 'geometry_msgs/Quaternion has fields x, y, z, w; REP 103 axes: x forward, y left, z up; tf2 setRPY(roll, pitch, yaw) turns about the fixed x, then y, then z, in radians.',
  },
  {
    id: 'eigen',
    axes: "as the program chose; read here in the lecture's",
    name: 'Eigen',
    quat: hamilton('wxyz'),
    quatSyntax: 'Eigen::Quaterniond(w, x, y, z)',
    euler: {
      sequence: 'ZYX',
      frame: 'intrinsic',
      unit: 'radians',
      angles: 'positional',
      syntax: 'm.eulerAngles(2, 1, 0)',
    },
    note: 'The constructor is Quaternion(w, x, y, z), but coeffs() stores [x, y, z, w]; m.eulerAngles(a0, a1, a2) is intrinsic and positional, in radians.',
  },
  {
    id: 'scipy',
    axes: "as the program chose; read here in the lecture's",
    name: 'SciPy',
    quat: hamilton('xyzw'),
    quatSyntax: 'Rotation.from_quat([x, y, z, w])',
    euler: {
      // from_euler('xyz', …): the case of the letters chooses the frame (lower case, extrinsic).
      sequence: 'XYZ',
      frame: 'extrinsic',
      unit: 'radians',
      angles: 'positional',
      syntax: "Rotation.from_euler('xyz', [a, b, c])",
    },
    note: "as_quat() is [x, y, z, w] and as_quat(scalar_first=True) is [w, x, y, z]; from_euler('xyz', …) lower case is extrinsic, 'XYZ' upper case intrinsic, any of the 12 sequences, degrees=True optional.",
  },
  {
    id: 'matlab',
    axes: "as the program chose; read here in the lecture's",
    name: 'MATLAB',
    quat: hamilton('wxyz'),
    quatSyntax: 'quaternion(w, x, y, z)',
    euler: {
      sequence: 'ZYX',
      frame: 'intrinsic',
      unit: 'radians',
      angles: 'positional',
      syntax: "eul2quat([a b c], 'ZYX')",
    },
    note: "quaternion(w, x, y, z), displayed as 0.7071 + 0.7071i + 0j + 0k; eul2quat([a b c], 'ZYX') is intrinsic, radians, default ZYX.",
  },
  {
    id: 'gltf',
    axes: 'x right, y up, z toward the viewer',
    name: 'glTF',
    quat: hamilton('xyzw'),
    quatSyntax: '"rotation": [x, y, z, w]',
    euler: null,
    note: 'A node\'s "rotation" is [x, y, z, w]; right-handed, y up, as three.js; no Euler angles.',
  },
  {
    id: 'blender',
    axes: 'x right, y away from the viewer, z up',
    name: 'Blender',
    quat: hamilton('wxyz', BLENDER_FRAME),
    quatSyntax: 'Quaternion((w, x, y, z))',
    euler: {
      sequence: 'XYZ',
      frame: 'extrinsic',
      unit: 'radians',
      angles: 'named',
      syntax: "Euler((x, y, z), 'XYZ')",
    },
    note: "mathutils.Quaternion((w, x, y, z)) prints <Quaternion (w=…, x=…, y=…, z=…)>; z up, −y toward the viewer; Euler((x, y, z), 'XYZ') turns about the fixed x first, radians.",
  },
  {
    id: 'jpl',
    axes: "the lecture's",
    name: 'JPL',
    quat: { order: 'xyzw', rule: 'jpl', sense: 'passive', frame: LECTURE_FRAME },
    quatSyntax: '[x, y, z, w]',
    euler: null,
    note: "Trawny & Roumeliotis's technical report: [x, y, z, w], ij = −k (the JPL product), passive (it turns the frame, not the point); a convention, not a tool, so nothing pastes as it.",
  },
  {
    id: 'lecture',
    axes: 'x right, y up, z toward the viewer',
    name: 'the lecture',
    quat: LECTURE_CONVENTION,
    quatSyntax: '(w, x, y, z)',
    euler: {
      // "Euler Angles": rotate around the global x, then y, then z (the fixed axes).
      sequence: 'XYZ',
      frame: 'extrinsic',
      unit: 'degrees',
      angles: 'positional',
      syntax: 'R = R_z(γ) R_y(β) R_x(α)',
    },
    note: "The lecture writes q = (w, x, y, z) = w + xi + yj + zk, Hamilton product, active (q p q⁻¹ turns the point), in three.js's axes.",
  },
] satisfies Tool[]);

/** The tool with this id (every id is in TOOLS). */
export function tool(id: ToolId): Tool {
  return TOOLS.find((t) => t.id === id)!;
}
