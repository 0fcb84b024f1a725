// Quaternions pasted in a tool's own syntax, whose order the syntax itself says: three.js, Unity,
// ROS, Eigen, SciPy, MATLAB, glTF, Blender and the lecture's labelled tuple.
import { entries, numbersOf, section } from './paste-record';
import type { Recognised } from './paste-result';
import { recognisedNumbers } from './paste-result';
import {
  callArgs,
  expectCount,
  fail,
  readPlain,
  splitArgs,
  splitList,
  trailingNotes,
  trimSlot,
  type Recogniser,
  type Slot,
} from './paste-scan';
import type { ToolId } from './tools';

type Four = [number, number, number, number];

/** Four numbers from four slots (`what` names them in messages), failing on a wrong count. */
function four(
  text: string,
  slots: readonly Slot[],
  what: string,
  end: number,
  after: string,
): Four {
  expectCount(text, slots, 4, what, end);
  return slots.map((s, i) => readPlain(text, s, i === 0 ? after : '')) as Four;
}

/** The list inside a slot that is itself "[…]" or "(…)", as number slots. */
function innerList(text: string, s: Slot, what: string): { slots: Slot[]; end: number } {
  const t = trimSlot(s);
  if (!/^[[(]/.test(t.text)) fail(text, t.at, `a list “[…]” of ${what}`);
  const { args, end } = splitArgs(text, t.at);
  const inner = args.length === 1 ? splitList(args[0]!) : args;
  return { slots: inner, end };
}

/** A recognised quaternion, with notes for ignored trailing text. */
function result(
  text: string,
  at: number,
  n: Four,
  id: ToolId,
  label: string,
  end: number,
  alsoFrom: readonly ToolId[] = [],
): Recognised {
  return recognisedNumbers(text, at, n, id, label, trailingNotes(text, end), alsoFrom);
}

/** Braces around a console object: from "{" before the head to its "}". */
function braces(text: string, at: number): { from: number; to: number } {
  const open = text.lastIndexOf('{', at);
  const close = text.indexOf('}', at);
  return { from: open < 0 ? 0 : open + 1, to: close < 0 ? text.length : close };
}

/** Every quaternion syntax, most specific first. */
export const QUATERNION_SYNTAX: readonly Recogniser<Recognised>[] = [
  {
    // three.js in the console: Quaternion {isQuaternion: true, _x: 0, _y: 0.7071, _z: 0, _w: 0.7071}
    head: /\b_[xyzw]\s*:/,
    read(text, m) {
      const { from, to } = braces(text, m.index);
      const n = numbersOf(text, entries(text, from, to), ['_x', '_y', '_z', '_w'], to);
      return result(
        text,
        from,
        n as Four,
        'threejs',
        'three.js Quaternion in the console {_x, _y, _z, _w}',
        to + 1,
      );
    },
  },
  {
    // Blender prints <Quaternion (w=1.0000, x=0.0000, y=0.0000, z=0.0000)>
    head: /<Quaternion\s*\(/,
    read(text, m) {
      const { end } = callArgs(text, m);
      const n = numbersOf(
        text,
        entries(text, m.index + m[0].length, end - 1),
        ['w', 'x', 'y', 'z'],
        end - 1,
        '=',
      );
      return result(
        text,
        m.index,
        n as Four,
        'blender',
        'Blender Quaternion printout (w, x, y, z)',
        end,
      );
    },
  },
  {
    // ROS in Python: geometry_msgs.msg.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)
    head: /\bQuaternion\s*\(\s*[wxyz]\s*=/,
    read(text, m) {
      const open = text.indexOf('(', m.index);
      const { end } = splitArgs(text, open);
      const n = numbersOf(
        text,
        entries(text, open + 1, end - 1),
        ['x', 'y', 'z', 'w'],
        end - 1,
        '=',
      );
      return result(
        text,
        m.index,
        n as Four,
        'ros',
        'ROS geometry_msgs Quaternion(x=, y=, z=, w=)',
        end,
      );
    },
  },
  {
    head: /\bnew\s+THREE\.Quaternion\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const n: Four = args.length === 0 ? [0, 0, 0, 1] : four(text, args, 'x, y, z, w', end, m[0]);
      return result(text, m.index, n, 'threejs', 'three.js Quaternion (x, y, z, w)', end);
    },
  },
  {
    // C# (Unity) or JavaScript (three.js imported by name): the same order; an f suffix says C#.
    head: /\bnew\s+Quaternion\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const n = four(text, args, 'x, y, z, w', end, m[0]);
      if (args.some((a) => /\d[fF]$/.test(a.text)))
        return result(text, m.index, n, 'unity', 'Unity Quaternion (x, y, z, w), C# floats', end);
      return result(text, m.index, n, 'threejs', 'three.js or Unity Quaternion (x, y, z, w)', end, [
        'unity',
      ]);
    },
  },
  {
    // Eigen: Eigen::Quaterniond(w, x, y, z), Quaterniond q(w, x, y, z); Quaternionf, Quaternion<double>.
    head: /(?:\bEigen::Quaternion(?:[df]|\s*<[^>]*>)?|\bQuaternion(?:[df]|\s*<[^>]*>))(?:\s+[A-Za-z_]\w*)?\s*[({]/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const n = four(text, args, 'w, x, y, z', end, m[0]);
      const label =
        'Eigen Quaternion (w, x, y, z): the constructor takes w first, coeffs() stores it last';
      return result(text, m.index, n, 'eigen', label, end);
    },
  },
  {
    // SciPy: Rotation.from_quat([x, y, z, w]), or [w, x, y, z] with scalar_first=True.
    head: /\bfrom_quat\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      if (args.length === 0) fail(text, end - 1, 'a list [x, y, z, w]', m[0]);
      const list = innerList(text, args[0]!, 'four numbers');
      const flag = args.slice(1).find((a) => /^scalar_first\s*=/.test(a.text));
      const first = flag !== undefined && /=\s*True$/.test(flag.text);
      const n = four(text, list.slots, first ? 'w, x, y, z' : 'x, y, z, w', list.end, '[');
      const xyzw: Four = first ? [n[1], n[2], n[3], n[0]] : n;
      const label = first
        ? 'SciPy Rotation.from_quat([w, x, y, z], scalar_first=True)'
        : 'SciPy Rotation.from_quat([x, y, z, w])';
      return result(text, m.index, xyzw, 'scipy', label, end);
    },
  },
  {
    // MATLAB: quaternion(w, x, y, z) or quaternion([w x y z]).
    head: /\bquaternion\s*\(/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const slots =
        args.length === 1 && /^\[/.test(args[0]!.text)
          ? innerList(text, args[0]!, 'w x y z').slots
          : args;
      const n = four(text, slots, 'w, x, y, z', end, m[0]);
      return result(text, m.index, n, 'matlab', 'MATLAB quaternion(w, x, y, z)', end);
    },
  },
  {
    // Blender: Quaternion((w, x, y, z)), mathutils.Quaternion([w, x, y, z]).
    head: /\bQuaternion\s*\(\s*[([]/,
    read(text, m) {
      const open = text.indexOf('(', m.index);
      const { args, end } = splitArgs(text, open);
      if (args.length > 1)
        fail(
          text,
          args[1]!.at,
          'one tuple (w, x, y, z); an axis and angle go in Quaternion((x, y, z), angle)',
        );
      const list = innerList(text, args[0]!, 'w, x, y, z');
      const n = four(text, list.slots, 'w, x, y, z', list.end, '(');
      return result(text, m.index, n, 'blender', 'Blender Quaternion((w, x, y, z))', end);
    },
  },
  {
    // glTF: "rotation": [x, y, z, w].
    head: /"rotation"\s*:\s*\[/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const n = four(text, args, 'x, y, z, w', end, '"rotation":');
      return result(text, m.index, n, 'gltf', 'glTF "rotation": [x, y, z, w]', end);
    },
  },
  {
    // The lecture's labelled tuple (what copy-out writes): (w, x, y, z) = (…); or (x, y, z, w) = (…).
    head: /\(\s*([wxyz])\s*,\s*([wxyz])\s*,\s*([wxyz])\s*,\s*([wxyz])\s*\)\s*[=:]\s*[([]/,
    read(text, m) {
      const names = m.slice(1, 5).join('');
      if (names !== 'wxyz' && names !== 'xyzw')
        fail(text, m.index, '(w, x, y, z) = or (x, y, z, w) =');
      const { args, end } = callArgs(text, m);
      const n = four(text, args, names.split('').join(', '), end, '=');
      const xyzw: Four = names === 'wxyz' ? [n[1], n[2], n[3], n[0]] : n;
      // The lecture writes w first; the w-last tuple is nobody's in particular: no tool is claimed.
      return recognisedNumbers(
        text,
        m.index,
        [xyzw[3], xyzw[0], xyzw[1], xyzw[2]],
        names === 'wxyz' ? 'lecture' : null,
        names === 'wxyz' ? 'Labelled (w, x, y, z)' : 'Labelled (x, y, z, w), the order written out',
        trailingNotes(text, end),
      );
    },
  },
  {
    // MATLAB's display: 0.7071 + 0i + 0.7071j + 0k (terms in any order, some missing).
    head: /(?:^|[\s+\-\u2212])(?:\d*\.?\d+(?:e[+-]?\d+)?)\s*[ijk]\b/i,
    read: readMatlabDisplay,
  },
  {
    // ROS YAML (rostopic echo / ros2 topic echo): x: 0.0 … w: 1.0 on lines, maybe under "orientation:".
    head: /^\s*[xyzw]\s*:/m,
    read(text) {
      const all = entries(text, 0, text.length);
      const n = numbersOf(text, section(all, 'orientation'), ['x', 'y', 'z', 'w'], text.length);
      return recognisedNumbers(text, 0, n as Four, 'ros', 'ROS Quaternion (YAML x, y, z, w)');
    },
  },
];

/**
 * MATLAB's header above the display, as copied with it: "q = quaternion", "ans = " then
 * "quaternion" on its own line, "1×1 quaternion array".
 */
const MATLAB_HEADER =
  /^\s*(?:[A-Za-z_]\w*\s*=\s*)?(?:1\s*[×x]\s*1\s+)?quaternion(?:\s+array)?[ \t]*(?=\r?\n)/;

/**
 * Reads MATLAB's "a + bi + cj + dk" display, with or without its header ("q = quaternion", blanked
 * so offsets stay): terms split at their signs, each "i", "j", "k" or none.
 */
function readMatlabDisplay(pasted: string): Recognised {
  const header = MATLAB_HEADER.exec(pasted);
  const text =
    header === null ? pasted : ' '.repeat(header[0].length) + pasted.slice(header[0].length);
  const parts: Record<string, number> = {};
  const cuts = [0];
  for (let i = 1; i < text.length; i++)
    if ('+-\u2212'.includes(text[i]!) && !/[eE]/.test(text[i - 1]!)) cuts.push(i);
  cuts.push(text.length);
  for (let c = 0; c + 1 < cuts.length; c++) {
    const piece = trimSlot({ text: text.slice(cuts[c], cuts[c + 1]), at: cuts[c]! });
    if (piece.text === '' && c === 0) continue;
    const m = /^([+\-\u2212]?)\s*(.*?)\s*([ijk]?)$/s.exec(piece.text)!;
    const unit = m[3] === '' ? '1' : m[3]!;
    const numberAt = piece.at + piece.text.indexOf(m[2]!, m[1]!.length);
    if (m[2] === '') fail(text, numberAt, 'a number in the term', m[1]);
    if (parts[unit] !== undefined)
      fail(text, piece.at, `one ${unit === '1' ? 'real' : unit} term, not two`);
    const value = readPlain(text, { text: m[2]!, at: numberAt }, m[1]!);
    parts[unit] = m[1] === '-' || m[1] === '\u2212' ? -value || 0 : value;
  }
  const [w = 0, x = 0, y = 0, z = 0] = ['1', 'i', 'j', 'k'].map((k) => parts[k]);
  const at = text.length - text.trimStart().length;
  return recognisedNumbers(
    pasted,
    at,
    [w, x, y, z],
    'matlab',
    'MATLAB quaternion display w + xi + yj + zk',
  );
}
