// An axis and an angle, pasted in a tool's syntax (three.js setFromAxisAngle, Unity AngleAxis, Eigen
// AngleAxisd, SciPy from_rotvec, Blender Quaternion(axis, angle)) or in words ("axis (0, 0, 1) angle 90°").
import { fromAxisRotationAngle } from '../../math/action';
import * as Q from '../../math/quaternion';
import type { Vec3 } from '../../math/vec3';
import { formatShort } from '../../widgets/numbers';
import { recognisedRotation, type Recognised } from './paste-result';
import {
  callArgs,
  expectCount,
  fail,
  readAngle,
  readNumber,
  readPlain,
  splitArgs,
  splitList,
  trailingNotes,
  trimSlot,
  type Recogniser,
  type Slot,
} from './paste-scan';
import type { ToolId } from './tools';

/** Unity's named directions, in Unity's own (left-handed) axes. */
const UNITY_DIRECTIONS: Readonly<Record<string, Vec3>> = {
  up: { x: 0, y: 1, z: 0 },
  down: { x: 0, y: -1, z: 0 },
  right: { x: 1, y: 0, z: 0 },
  left: { x: -1, y: 0, z: 0 },
  forward: { x: 0, y: 0, z: 1 },
  back: { x: 0, y: 0, z: -1 },
};

/** Three numbers in a bracket opened at `open`, as a vector; the offset after it. */
function bracketVector(text: string, open: number): { v: Vec3; end: number } {
  const { args, end } = splitArgs(text, open);
  const slots = args.length === 1 ? splitList(args[0]!) : args;
  expectCount(text, slots, 3, 'an axis (x, y, z)', end);
  const [x, y, z] = slots.map((s) => readPlain(text, s, ''));
  return { v: { x: x!, y: y!, z: z! }, end };
}

/** A vector written as a constructor, a named direction, or a bracket; fails naming `forms`. */
function vectorIn(text: string, s: Slot, forms: string): Vec3 {
  const t = trimSlot(s);
  const unity = /^Vector3\.(up|down|right|left|forward|back)$/.exec(t.text);
  if (unity) return UNITY_DIRECTIONS[unity[1]!]!;
  const unit = /^(?:Eigen::)?Vector3[df]::Unit([XYZ])\(\s*\)$/.exec(t.text);
  if (unit)
    return { x: unit[1] === 'X' ? 1 : 0, y: unit[1] === 'Y' ? 1 : 0, z: unit[1] === 'Z' ? 1 : 0 };
  const made = /^(?:new\s+(?:THREE\.)?Vector3|(?:Eigen::)?Vector3[df])\s*\(/.exec(t.text);
  if (made) return bracketVector(text, t.at + made[0].length - 1).v;
  if (/^[[(]/.test(t.text)) return bracketVector(text, t.at).v;
  return fail(text, t.at, forms);
}

/** The turn in tool `id`'s axes (null: the lecture's), failing at `at` for a zero axis. */
function turn(
  text: string,
  at: number,
  axis: Vec3,
  angle: number,
  id: ToolId | null,
  label: string,
  notes: string[],
): Recognised {
  if (axis.x === 0 && axis.y === 0 && axis.z === 0)
    fail(text, at, 'a non-zero axis', '', 'the axis (0, 0, 0) has no direction');
  return recognisedRotation(fromAxisRotationAngle(axis, angle), id, label, 'axis-angle', notes);
}

/** Two arguments (axis and angle in either position), read as a tool's call. */
function call(
  text: string,
  m: RegExpExecArray,
  open: number,
  id: ToolId,
  label: string,
  axisFirst: boolean,
  unit: 'degrees' | 'radians',
  forms: string,
): Recognised {
  const { args, end } = splitArgs(text, open);
  if (args.length !== 2)
    fail(text, args[2]?.at ?? end - 1, `an axis and an angle (${label})`, m[0]);
  const [axisSlot, angleSlot] = axisFirst ? [args[0]!, args[1]!] : [args[1]!, args[0]!];
  const angle = readAngle(text, angleSlot, axisFirst ? ',' : m[0], unit);
  const axis = vectorIn(text, axisSlot, forms);
  return turn(text, axisSlot.at, axis, angle, id, label, trailingNotes(text, end));
}

/** Every axis–angle syntax, most specific first. */
export const AXIS_ANGLE_SYNTAX: readonly Recogniser<Recognised>[] = [
  {
    head: /\.setFromAxisAngle\s*\(/,
    read: (text, m) =>
      call(
        text,
        m,
        m.index + m[0].length - 1,
        'threejs',
        'three.js setFromAxisAngle(axis, angle), radians',
        true,
        'radians',
        'new THREE.Vector3(x, y, z)',
      ),
  },
  {
    head: /\bQuaternion\.AngleAxis\s*\(/,
    read: (text, m) =>
      call(
        text,
        m,
        m.index + m[0].length - 1,
        'unity',
        'Unity Quaternion.AngleAxis(angle, axis), degrees',
        false,
        'degrees',
        'Vector3.up (or right, forward, …) or new Vector3(x, y, z)',
      ),
  },
  {
    head: /\b(?:Eigen::)?AngleAxis(?:[df]|\s*<[^>]*>)(?:\s+[A-Za-z_]\w*)?\s*\(/,
    read: (text, m) =>
      call(
        text,
        m,
        m.index + m[0].length - 1,
        'eigen',
        'Eigen AngleAxis(angle, axis), radians',
        false,
        'radians',
        'Vector3d::UnitZ() or Vector3d(x, y, z)',
      ),
  },
  {
    // Blender: Quaternion((x, y, z), angle), the angle in radians.
    head: /\bQuaternion\s*\(\s*[([][^()[\]]*[)\]]\s*,/,
    read(text, m) {
      return call(
        text,
        m,
        text.indexOf('(', m.index),
        'blender',
        'Blender Quaternion((x, y, z), angle), radians',
        true,
        'radians',
        '(x, y, z)',
      );
    },
  },
  {
    // SciPy: Rotation.from_rotvec([x, y, z]) (angle × axis, radians; degrees=True optional).
    head: /\bfrom_rotvec\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const list = trimSlot(args[0] ?? fail(text, end - 1, 'a vector [x, y, z]', m[0]));
      if (!list.text.startsWith('[')) fail(text, list.at, 'a vector [x, y, z]', m[0]);
      const { v } = bracketVector(text, list.at);
      const degrees = args.slice(1).some((a) => /^degrees\s*=\s*True$/.test(a.text));
      const length = Math.hypot(v.x, v.y, v.z);
      const angle = degrees ? (length * Math.PI) / 180 : length;
      const notes = trailingNotes(text, end);
      if (length === 0)
        return recognisedRotation(
          Q.IDENTITY,
          'scipy',
          'SciPy Rotation.from_rotvec',
          'axis-angle',
          notes,
        );
      return turn(
        text,
        list.at,
        v,
        angle,
        'scipy',
        `SciPy Rotation.from_rotvec, ${degrees ? 'degrees' : 'radians'}`,
        notes,
      );
    },
  },
  {
    // In words: "axis (0, 0, 1) angle 90°", "angle 1.5708 axis [0 0 1]" (no "°": radians).
    head: /\baxis\b[\s\S]*\bangle\b|\bangle\b[\s\S]*\baxis\b/i,
    read: readWords,
  },
];

/** "axis (0, 0, 1) angle 90°" or "angle 1.5708, axis [0 0 1]", with ":" or "=" allowed. */
function readWords(text: string): Recognised {
  const axisWord = /\baxis\b\s*[:=]?\s*/i.exec(text)!;
  const angleWord = /\bangle\b\s*[:=]?\s*/i.exec(text)!;
  const axisAt = axisWord.index + axisWord[0].length;
  if (!/[[(]/.test(text[axisAt] ?? ''))
    fail(text, axisAt, 'an axis in brackets, (x, y, z)', axisWord[0]);
  const { v, end: axisEnd } = bracketVector(text, axisAt);
  const angleAt = angleWord.index + angleWord[0].length;
  const stop = angleWord.index < axisWord.index ? axisWord.index : text.length;
  const raw = /^[^\s,;]+(?:\s*[*/]\s*[^\s,;]+)*(?:\s*(?:°|deg\b|degrees\b|rad\b|radians\b))?/i.exec(
    text.slice(angleAt, stop).trimEnd(),
  );
  const piece = raw?.[0] ?? '';
  const unitWord = /\s*(deg|degrees|rad|radians)$/i.exec(piece);
  const numberText = unitWord ? piece.slice(0, unitWord.index) : piece;
  const r = readNumber(text, { text: numberText, at: angleAt }, angleWord[0]);
  const degrees = r.degrees || (unitWord !== null && /^deg/i.test(unitWord[1]!));
  const notes: string[] = [];
  if (!degrees && unitWord === null && Math.abs(r.value) > 2 * Math.PI)
    notes.push(
      `The angle ${formatShort(r.value)} has no “°”, so it is read in radians; write ${formatShort(r.value)}° for degrees.`,
    );
  const angle = degrees ? (r.value * Math.PI) / 180 : r.value;
  notes.push(...trailingNotes(text, Math.max(axisEnd, angleAt + piece.length)));
  return turn(
    text,
    axisAt,
    v,
    angle,
    null,
    `Axis and angle, ${degrees ? 'degrees' : 'radians'}`,
    notes,
  );
}
