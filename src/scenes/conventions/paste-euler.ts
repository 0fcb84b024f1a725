// Euler angles pasted in a tool's syntax: three.js, Unity, Blender, SciPy, MATLAB and ROS. Each is
// read in the tool's own sequence, frame, unit and axes, and reported with them.
import { isEulerSequence, sequenceToQuat } from '../../math/euler';
import type { EulerFrame, EulerSequence, EulerTriple } from '../../math/euler';
import { degToRad } from '../../widgets/numbers';
import { entries } from './paste-record';
import { recognisedRotation, type Recognised } from './paste-result';
import {
  callArgs,
  expectCount,
  fail,
  quoted,
  readNumber,
  splitArgs,
  splitList,
  trailingNotes,
  trimSlot,
  type Recogniser,
  type Slot,
} from './paste-scan';
import { tool, type ToolId } from './tools';

type Unit = 'degrees' | 'radians';

/** Three angles from slots, in `unit` (a "°" on a number converts it to `unit`). */
function angles(
  text: string,
  slots: readonly Slot[],
  end: number,
  after: string,
  unit: Unit,
): EulerTriple {
  expectCount(text, slots, 3, 'three angles', end);
  return slots.map((s, i) => {
    const r = readNumber(text, s, i === 0 ? after : '');
    return r.degrees && unit === 'radians' ? degToRad(r.value) : r.value;
  }) as unknown as EulerTriple;
}

/** Angles named by axis (x, y, z) put in the positions of a sequence of three distinct axes. */
function positional(named: EulerTriple, seq: EulerSequence): EulerTriple {
  const index = { X: 0, Y: 1, Z: 2 } as const;
  return [0, 1, 2].map((i) => named[index[seq[i] as 'X']]) as unknown as EulerTriple;
}

/** A sequence from a quoted slot (upper case), checked; `named` tools take only the six orders. */
function sequenceOf(
  text: string,
  s: Slot | undefined,
  fallback: EulerSequence,
  named: boolean,
): EulerSequence {
  if (s === undefined) return fallback;
  const q = quoted(s);
  const seq = q?.toUpperCase() ?? '';
  if (q === null || !isEulerSequence(seq) || (named && seq[0] === seq[2]))
    fail(
      text,
      trimSlot(s).at,
      named ? "an order such as 'XYZ' (three different axes)" : "a sequence such as 'XYZ' or 'ZYZ'",
    );
  return seq;
}

/** The recognised result: the turn built in the tool's axes, with the angles as read. */
function euler(
  text: string,
  id: ToolId,
  label: string,
  written: EulerTriple,
  seq: EulerSequence,
  frame: EulerFrame,
  unit: Unit,
  end: number,
  notes: readonly string[] = [],
): Recognised {
  const radians = (unit === 'degrees' ? written.map(degToRad) : written) as unknown as EulerTriple;
  const qTool = sequenceToQuat(radians, seq, frame);
  const how = `Read as ${frame} ${seq}, in ${unit}.`;
  return recognisedRotation(
    qTool,
    id,
    label,
    'euler',
    [how, ...notes, ...trailingNotes(text, end)],
    {
      sequence: seq,
      frame,
      unit,
      angles: written,
    },
  );
}

/** Reads a tool whose angles are named (x, y, z) and whose order is the default or a quoted one. */
function named(
  text: string,
  id: ToolId,
  label: string,
  xyz: EulerTriple,
  order: Slot | undefined,
  end: number,
): Recognised {
  const e = tool(id).euler!;
  const seq = sequenceOf(text, order, e.sequence, true);
  return euler(text, id, `${label} ${seq}`, positional(xyz, seq), seq, e.frame, e.unit, end);
}

/** Record entries' angles (keys ks) and the quoted order under `orderKey`. */
function fromRecord(
  text: string,
  from: number,
  to: number,
  ks: readonly string[],
  orderKey: string,
) {
  const all = entries(text, from, to);
  const slots = ks.map(
    (k) => all.find((e) => e.key === k)?.value ?? fail(text, to, `“${k}” and its angle`),
  );
  return { slots, order: all.find((e) => e.key === orderKey)?.value };
}

/** Every Euler syntax, most specific first. */
export const EULER_SYNTAX: readonly Recogniser<Recognised>[] = [
  {
    // Unity: Quaternion.Euler(30, 45, 0) or Quaternion.Euler(new Vector3(30, 45, 0)), degrees.
    head: /\bQuaternion\.Euler\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const v = args.length === 1 ? /^new\s+Vector3\s*\(/.exec(args[0]!.text) : null;
      const slots = v ? splitArgs(text, args[0]!.at + v[0].length - 1).args : args;
      return named(
        text,
        'unity',
        'Unity Quaternion.Euler(x, y, z), degrees, extrinsic',
        angles(text, slots, end, m[0], 'degrees'),
        undefined,
        end,
      );
    },
  },
  {
    // three.js in the console: Euler {isEuler: true, _x: 0, _y: 0, _z: 0, _order: 'XYZ'}
    head: /\b_order\s*:/,
    read(text, m) {
      const open = text.lastIndexOf('{', m.index);
      const close = text.indexOf('}', m.index);
      const to = close < 0 ? text.length : close;
      const r = fromRecord(text, open + 1, to, ['_x', '_y', '_z'], '_order');
      const xyz = angles(text, r.slots, to, '', 'radians');
      return named(
        text,
        'threejs',
        'three.js Euler in the console, intrinsic',
        xyz,
        r.order,
        to + 1,
      );
    },
  },
  {
    // three.js: new THREE.Euler(x, y, z, 'YXZ'), radians, intrinsic; missing angles are 0.
    head: /\bnew\s+(?:THREE\.)?Euler\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const last = args[args.length - 1];
      const order = last !== undefined && quoted(last) !== null ? last : undefined;
      const slots = order ? args.slice(0, -1) : args;
      const filled = [...slots, ...[0, 0, 0].map(() => ({ text: '0', at: end - 1 }))].slice(
        0,
        Math.max(3, slots.length),
      );
      return named(
        text,
        'threejs',
        'three.js Euler(x, y, z), intrinsic',
        angles(text, filled, end, m[0], 'radians'),
        order,
        end,
      );
    },
  },
  {
    // Blender prints <Euler (x=0.0000, y=0.0000, z=0.0000), order='XYZ'>
    head: /<Euler\s*\(/,
    read(text, m) {
      const close = text.indexOf('>', m.index);
      const to = close < 0 ? text.length : close;
      const r = fromRecord(text, m.index + m[0].length, to, ['x', 'y', 'z'], 'order');
      const xyz = angles(text, r.slots, to, '', 'radians');
      return named(text, 'blender', 'Blender Euler printout, extrinsic', xyz, r.order, to + 1);
    },
  },
  {
    // Blender: Euler((x, y, z), 'XYZ'), radians, about the fixed axes.
    head: /\b(?:mathutils\.)?Euler\s*\(\s*[([]/,
    read(text, m) {
      const open = text.indexOf('(', m.index);
      const { args, end } = splitArgs(text, open);
      const inner = trimSlot(args[0]!);
      const list = splitArgs(text, inner.at);
      return named(
        text,
        'blender',
        'Blender Euler((x, y, z)), extrinsic',
        angles(text, list.args, list.end, '(', 'radians'),
        args[1],
        end,
      );
    },
  },
  {
    // SciPy: Rotation.from_euler('xyz', [30, 45, 0], degrees=True); lower case extrinsic, upper intrinsic.
    head: /\bfrom_euler\s*\(/,
    read: readScipy,
  },
  {
    // MATLAB: eul2quat([a b c]) (default 'ZYX') or eul2quat([a b c], 'XYZ'); eul2rotm alike. Intrinsic, radians.
    head: /\beul2(?:quat|rotm)\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      if (args.length === 0) fail(text, end - 1, 'angles [a b c]', m[0]);
      const list = trimSlot(args[0]!);
      if (!list.text.startsWith('[')) fail(text, list.at, 'angles in brackets [a b c]', m[0]);
      const inner = splitArgs(text, list.at);
      const slots = inner.args.length === 1 ? splitList(inner.args[0]!) : inner.args;
      const seq = sequenceOf(text, args[1], 'ZYX', false);
      const a = angles(text, slots, inner.end, '[', 'radians');
      return euler(
        text,
        'matlab',
        `MATLAB ${m[0].replace(/\s*\($/, '')}, intrinsic ${seq}`,
        a,
        seq,
        'intrinsic',
        'radians',
        end,
      );
    },
  },
  {
    // ROS tf2: q.setRPY(roll, pitch, yaw), radians, about the fixed x, y, z.
    head: /\bsetRPY\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const a = angles(text, args, end, m[0], 'radians');
      return euler(
        text,
        'ros',
        'ROS tf2 setRPY(roll, pitch, yaw), extrinsic XYZ',
        a,
        'XYZ',
        'extrinsic',
        'radians',
        end,
      );
    },
  },
];

/** SciPy's from_euler: one to three axes, angles as a number or a list, degrees=True optional. */
function readScipy(text: string, m: RegExpExecArray): Recognised {
  const { args, end } = callArgs(text, m);
  const seqText = args[0] === undefined ? null : quoted(args[0]);
  if (seqText === null || !/^([xyz]{1,3}|[XYZ]{1,3})$/.test(seqText))
    fail(
      text,
      args[0] === undefined ? end - 1 : args[0].at,
      "a sequence such as 'xyz' (extrinsic) or 'XYZ' (intrinsic)",
      m[0],
    );
  const frame: EulerFrame = seqText === seqText.toLowerCase() ? 'extrinsic' : 'intrinsic';
  const degreesFlag = args
    .slice(2)
    .concat(args.slice(1, 2))
    .find((a) => /^degrees\s*=/.test(a.text));
  const unit: Unit =
    degreesFlag !== undefined && /=\s*True$/.test(degreesFlag.text) ? 'degrees' : 'radians';
  const anglesSlot = args[1] ?? fail(text, end - 1, 'the angles', `'${seqText}',`);
  const t = trimSlot(anglesSlot);
  const slots = /^\[/.test(t.text) ? splitArgs(text, t.at).args : [t];
  // Fewer than three axes: completed by turns of 0 about axes that keep it a valid sequence.
  const upper = seqText.toUpperCase();
  const pad = (
    upper + 'XYZ'.replace(upper[upper.length - 1]!, '').replace(upper[upper.length - 2] ?? '', '')
  ).slice(0, 3);
  const padded = [...slots, { text: '0', at: end }, { text: '0', at: end }].slice(0, 3);
  if (slots.length !== upper.length) expectCount(text, slots, upper.length, `'${seqText}'`, end);
  if (!isEulerSequence(pad))
    fail(text, args[0]!.at, 'a sequence with no axis twice in a row', m[0]);
  const seq: EulerSequence = pad;
  const notes =
    upper.length < 3
      ? [`'${seqText}' has ${upper.length} axis(es): completed as ${seq} with turns of 0.`]
      : [];
  const a = angles(text, padded, end, '[', unit);
  return euler(
    text,
    'scipy',
    `SciPy Rotation.from_euler('${seqText}'), ${frame}`,
    a,
    seq,
    frame,
    unit,
    end,
    notes,
  );
}
