// Bare numbers, with nothing to say whose they are: four are a quaternion in one of two orders (both
// read, the likely source named from the text's shape), nine or sixteen a matrix.
import { LECTURE_CONVENTION } from '../../math/conventions';
import type { ComponentOrder } from '../../math/conventions';
import type { Mat3 } from '../../math/mat3';
import { formatShort } from '../../widgets/numbers';
import { readCodeNumber } from './code-number';
import { ROW_MAJOR, matrix4Rotation, matrixRotation } from './paste-matrix';
import {
  readNumbers,
  shapeOf,
  type Ambiguous,
  type Reading,
  type Recognised,
} from './paste-result';
import { fail, readPlain, type Slot } from './paste-scan';
import type { ToolId } from './tools';

/** The number slots of a text: split at spaces, commas, semicolons and brackets ("Math.PI / 2" kept). */
export function numberSlots(text: string): Slot[] {
  const out: Slot[] = [];
  for (const m of text.matchAll(/[^\s,;()[\]{}]+/g)) {
    const prev = out[out.length - 1];
    const between = prev === undefined ? '' : text.slice(prev.at + prev.text.length, m.index);
    if (prev && /^\s*$/.test(between) && (/[*/]$/.test(prev.text) || /^[*/]/.test(m[0])))
      out[out.length - 1] = { text: text.slice(prev.at, m.index + m[0].length), at: prev.at };
    else out.push({ text: m[0], at: m.index });
  }
  return out;
}

/** Where four bare numbers likely came from, judged by their shape, and the reading it suggests. */
interface Source {
  readonly hint: string;
  readonly sources: readonly ToolId[];
  readonly likely: 0 | 1 | null;
}

/** The shape's likely source: Unity's parentheses, numpy's array, Eigen's column, MATLAB's row. */
export function sourceOf(text: string, slots: readonly Slot[]): Source {
  const t = text.trim();
  const decimals = slots.map((s) => /\.(\d*)/.exec(s.text)?.[1]?.length ?? 0);
  if (
    /^(np\.|numpy\.)?array\s*\(/.test(t) ||
    (/^\[[^,]*\]$/.test(t.replace(/\s+/g, ' ')) && slots.some((s) => /\d\.$/.test(s.text)))
  )
    return {
      hint: "A numpy array: SciPy's as_quat() is (x, y, z, w), unless scalar_first=True.",
      sources: ['scipy'],
      likely: 1,
    };
  if (/^\(.*\)$/s.test(t) && t.includes(',')) {
    const how = decimals.every((d) => d === 5)
      ? ' with 5 decimals'
      : decimals.every((d) => d === 1)
        ? ' with 1 decimal (older versions)'
        : '';
    return { hint: `Unity's Debug.Log prints (x, y, z, w)${how}.`, sources: ['unity'], likely: 1 };
  }
  if (/^\[.*\]$/s.test(t))
    return {
      hint: 'three.js\'s toArray() and glTF\'s "rotation" are [x, y, z, w].',
      sources: ['threejs', 'gltf'],
      likely: 1,
    };
  const lines = t.split(/\n/).filter((l) => l.trim() !== '');
  if (lines.length === 4 && lines.every((l) => numberSlots(l).length === 1))
    return {
      hint: "One number a line, as Eigen's cout << q.coeffs() prints: coeffs() is (x, y, z, w), although the constructor takes w first.",
      sources: ['eigen'],
      likely: 1,
    };
  if (lines.length === 1 && !/[,;]/.test(t))
    return {
      hint: "A row of numbers, as MATLAB prints compact(q) or eul2quat's result: MATLAB puts w first.",
      sources: ['matlab'],
      likely: 0,
    };
  return {
    hint: 'Nothing in the text says the order: check how your tool prints the identity.',
    sources: [],
    likely: null,
  };
}

/** One reading of the four numbers, in the lecture's axes. */
function reading(
  text: string,
  at: number,
  n: readonly [number, number, number, number],
  order: ComponentOrder,
): Reading {
  const { rotation, size } = readNumbers(text, at, n, { ...LECTURE_CONVENTION, order });
  return {
    ...rotation,
    ...size,
    order,
    label: order === 'wxyz' ? '(w, x, y, z)' : '(x, y, z, w)',
    shape: shapeOf(rotation.q),
  };
}

const RANK = { identity: 2, 'single-axis': 1 } as const;
const rank = (r: Reading): number => (r.shape === null ? 0 : RANK[r.shape]);

/** Four numbers, read both ways. */
function ambiguous(
  text: string,
  slots: readonly Slot[],
  n: readonly [number, number, number, number],
): Ambiguous {
  const readings = [
    reading(text, slots[0]!.at, n, 'wxyz'),
    reading(text, slots[0]!.at, n, 'xyzw'),
  ] as const;
  const [first, last] = readings;
  const cos = (r: Reading, which: string, value: number) =>
    r.shape === 'single-axis'
      ? `read ${which}, the ${which === 'w first' ? 'first' : 'last'} number (${formatShort(value)}) is cos(θ/2) of ${r.description}`
      : null;
  const parts = [cos(first, 'w first', n[0]), cos(last, 'w last', n[3])].filter((s) => s !== null);
  const cosine =
    parts.length > 0
      ? `${parts.join('; ')}.`.replace(/^r/, 'R')
      : `Neither reading is a turn about one axis: w first gives ${first.description}, w last ${last.description}.`;
  const verdict =
    rank(first) === rank(last)
      ? null
      : (() => {
          const [simple, other] = rank(first) > rank(last) ? [first, last] : [last, first];
          const name = (r: Reading) => (r === first ? 'w first' : 'w last');
          return `Read ${name(simple)} it is ${simple.description}; read ${name(other)} it is ${other.description}. The simpler reading is the likelier one.`;
        })();
  const source = sourceOf(text, slots);
  return {
    ok: true,
    kind: 'ambiguous',
    readings,
    likely: source.likely,
    hint: source.hint,
    sources: source.sources,
    fingerprint: {
      identity:
        "Print your tool's identity: (1, 0, 0, 0) means w first, (0, 0, 0, 1) means w last. Or paste the numbers as (w, x, y, z) = (…) or (x, y, z, w) = (…).",
      cosine,
      verdict,
    },
  };
}

/**
 * Bare numbers: 4 (a quaternion, ambiguous), 9 (a 3×3 matrix, rows as written) or 16 (a 4×4). A
 * numpy "array(…)" wrapper and its dtype are allowed. Any other count fails, saying what it could be.
 */
export function parseBare(text: string): Recognised | Ambiguous {
  const inner = text
    .replace(/^\s*(?:np\.|numpy\.)?array\s*\(/, (s) => ' '.repeat(s.length))
    .replace(/,\s*dtype\s*=\s*[\w.]+\s*\)\s*$|\)\s*$/, (s) =>
      /^\s*array/.test(text) ? ' '.repeat(s.length) : s,
    );
  const slots = numberSlots(inner);
  const first = slots[0];
  if (first !== undefined && !readCodeNumber(first.text).ok)
    fail(
      text,
      first.at,
      "a rotation (a quaternion, Euler angles, an axis and angle, or a matrix, in any tool's syntax)",
    );
  const n = slots.map((s) => readPlain(text, s, ''));
  if (n.length === 4)
    return ambiguous(text, slots, n as unknown as [number, number, number, number]);
  if (n.length === 9)
    return matrixRotation(text, slots[0]!.at, n as unknown as Mat3, null, 'A 3×3 rotation matrix', [
      ROW_MAJOR,
    ]);
  if (n.length === 16) return matrix4Rotation(text, slots[0]!.at, n, null, 'A 4×4 transform', []);
  const at =
    n.length === 0 ? text.length - text.trimStart().length : slots[Math.min(n.length, 4) - 1]!.at;
  const what =
    n.length === 3
      ? "three numbers could be Euler angles in any of 12 sequences, or a rotation vector: paste them in their tool's syntax, e.g. new THREE.Euler(a, b, c, 'XYZ') or R.from_rotvec([…])"
      : `${n.length} number${n.length === 1 ? '' : 's'}: 4 make a quaternion, 9 a 3×3 matrix, 16 a 4×4 one`;
  return fail(text, at, 'a quaternion, Euler angles, an axis and angle, or a matrix', '', what);
}
