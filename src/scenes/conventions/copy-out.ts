// Copy out: one rotation in every tool's syntax, either turned into each tool's own axes or with the
// lecture's axes kept (only the order of the numbers changes). Every line pastes back (paste.ts).
import { LECTURE_FRAME, writeQuat } from '../../math/conventions';
import type { QuatConvention } from '../../math/conventions';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { tool, type ToolId } from './tools';

/** One line of the copy-out: whose syntax, its name, and the text to copy. */
export interface CopyLine {
  readonly toolId: ToolId;
  readonly label: string;
  readonly text: string;
}

/** Options of copyOut: whether q is first expressed in each tool's usual axes. */
export interface CopyOptions {
  readonly convertAxes: boolean;
}

/**
 * A number for code: 15 significant digits, shortest form (String), so a round trip is within 1e-15
 * of the value; rounding noise below 1e-15 becomes 0; never "-0", "NaN" or "Infinity" (q is finite).
 */
export function codeNumber(x: number): string {
  if (!Number.isFinite(x) || Math.abs(x) < 1e-15) return '0';
  return String(Number(x.toPrecision(15)));
}

type Four = readonly [number, number, number, number];

/** The tools written out, with how each writes its four numbers (given in the tool's own order). */
const WRITERS: readonly { id: ToolId; label: string; write: (n: Four) => string }[] = [
  { id: 'threejs', label: 'three.js', write: (n) => `new THREE.Quaternion(${list(n)})` },
  {
    id: 'unity',
    label: 'Unity (C#)',
    write: (n) => `new Quaternion(${n.map((x) => `${codeNumber(x)}f`).join(', ')})`,
  },
  {
    id: 'ros',
    label: 'ROS (YAML)',
    write: ([x, y, z, w]) =>
      `x: ${codeNumber(x)}\ny: ${codeNumber(y)}\nz: ${codeNumber(z)}\nw: ${codeNumber(w)}`,
  },
  { id: 'eigen', label: 'Eigen (C++)', write: (n) => `Eigen::Quaterniond(${list(n)})` },
  { id: 'scipy', label: 'SciPy', write: (n) => `Rotation.from_quat([${list(n)}])` },
  { id: 'matlab', label: 'MATLAB', write: (n) => `quaternion(${list(n)})` },
  { id: 'gltf', label: 'glTF', write: (n) => `"rotation": [${list(n)}]` },
  { id: 'blender', label: 'Blender (Python)', write: (n) => `Quaternion((${list(n)}))` },
  { id: 'lecture', label: 'The lecture', write: (n) => `(w, x, y, z) = (${list(n)})` },
];

const list = (n: Four): string => n.map(codeNumber).join(', ');

/**
 * The rotation q (lecture convention and axes; normalised here) in every tool's syntax. With
 * convertAxes, each tool gets q in its own axes (writeQuat with its whole convention); without,
 * the numbers keep the lecture's axes and only their order changes. Unity's "f" literals are
 * float32 in C#: they keep about 7 digits there.
 */
export function copyOut(q: Quat, options: CopyOptions): CopyLine[] {
  const u = Q.normalize(q);
  return WRITERS.map(({ id, label, write }) => {
    const c: QuatConvention = tool(id).quat;
    const n = writeQuat(u, options.convertAxes ? c : { ...c, frame: LECTURE_FRAME });
    return { toolId: id, label, text: write(n) };
  });
}

/** Every line of copyOut in one block for the one-click copy: each under its label, a blank line between. */
export function copyAllText(q: Quat, options: CopyOptions): string {
  const axes = options.convertAxes
    ? "each in its tool's own axes"
    : "all in the lecture's axes (x right, y up, z toward you)";
  const blocks = copyOut(q, options).map((l) => `${l.label}:\n${l.text}`);
  return [`The same rotation, ${axes}:`, ...blocks].join('\n\n');
}
