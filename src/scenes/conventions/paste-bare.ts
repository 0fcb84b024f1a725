// Bare numbers, with nothing to say whose they are: four are a quaternion in one of two orders (both
// read, the likely source named from the text's shape; recognised when both are one rotation), nine
// or sixteen a matrix (printed digits allowed their rounding).
import { LECTURE_CONVENTION, handedness } from '../../math/conventions';
import type { ComponentOrder, QuatConvention } from '../../math/conventions';
import type { Mat3 } from '../../math/mat3';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { formatShort } from '../../widgets/numbers';
import { readCodeNumber } from './code-number';
import { ROW_MAJOR, decimalsWritten, matrix4Rotation, matrixRotation } from './paste-matrix';
import {
  describeRotation,
  frameNote,
  readNumbers,
  recognisedNumbers,
  shapeOf,
  type Ambiguous,
  type Reading,
  type Recognised,
  type ToolReading,
} from './paste-result';
import { decimalComma, decimalCommaReason, fail, readPlain, type Slot } from './paste-scan';
import { tool, type ToolId } from './tools';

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
export interface Source {
  readonly hint: string;
  /** The order the source writes, as a clause: "Unity's Debug.Log prints (x, y, z, w)"; '' for none. */
  readonly says: string;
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
      says: "SciPy's as_quat() is (x, y, z, w)",
      sources: ['scipy'],
      likely: 1,
    };
  if (/^\(.*\)$/s.test(t) && t.includes(',')) {
    const how = decimals.every((d) => d === 5)
      ? ' with 5 decimals'
      : decimals.every((d) => d === 1)
        ? ' with 1 decimal (older versions)'
        : '';
    return {
      hint: `Unity's Debug.Log prints (x, y, z, w)${how}.`,
      says: "Unity's Debug.Log prints (x, y, z, w)",
      sources: ['unity'],
      likely: 1,
    };
  }
  if (/^\[.*\]$/s.test(t))
    return {
      hint: 'three.js\'s toArray() and glTF\'s "rotation" are [x, y, z, w].',
      says: 'three.js\'s toArray() and glTF\'s "rotation" are [x, y, z, w]',
      sources: ['threejs', 'gltf'],
      likely: 1,
    };
  const lines = t.split(/\n/).filter((l) => l.trim() !== '');
  if (lines.length === 4 && lines.every((l) => numberSlots(l).length === 1))
    return {
      hint: "One number a line, as Eigen's cout << q.coeffs() prints: coeffs() is (x, y, z, w), although the constructor takes w first.",
      says: "Eigen's coeffs() is (x, y, z, w)",
      sources: ['eigen'],
      likely: 1,
    };
  if (lines.length === 1 && !/[,;]/.test(t))
    return {
      hint: "A row of numbers, as MATLAB prints compact(q) or eul2quat's result: MATLAB puts w first.",
      says: 'MATLAB puts w first',
      sources: ['matlab'],
      likely: 0,
    };
  return {
    hint: 'Nothing in the text says the order: check how your tool prints the identity.',
    says: '',
    sources: [],
    likely: null,
  };
}

/** One reading of the four numbers in convention `c` (the lecture's, in `order`, by default). */
function reading(
  text: string,
  at: number,
  n: readonly [number, number, number, number],
  order: ComponentOrder,
  c: QuatConvention = { ...LECTURE_CONVENTION, order },
  label = order === 'wxyz' ? '(w, x, y, z)' : '(x, y, z, w)',
): { reading: Reading; asWritten: Quat } {
  const { rotation, size, asWritten } = readNumbers(text, at, n, c);
  return { reading: { ...rotation, ...size, order, label, shape: shapeOf(rotation.q) }, asWritten };
}

/**
 * The likely source's own reading when its axes are not the lecture's (Unity's), and the sentence
 * that says the readings shown are in the lecture's axes and what the numbers are in the tool's;
 * null for a source in the lecture's axes, or none.
 */
function toolReadingOf(
  text: string,
  at: number,
  n: readonly [number, number, number, number],
  sources: readonly ToolId[],
  shown: string,
): { toolReading: ToolReading; sentence: string } | null {
  const id = sources[0];
  if (id === undefined || frameNote(id) === null) return null;
  const t = tool(id);
  const order = t.quat.order === 'wxyz' ? '(w, x, y, z)' : '(x, y, z, w)';
  const r = reading(text, at, n, t.quat.order, t.quat, `${order} in ${t.name}'s axes`);
  const hand = handedness(t.quat.frame) === 'left' ? 'left-handed' : 'right-handed';
  const own = describeRotation(r.asWritten).description;
  const sentence = `${shown} in the lecture's axes (x right, y up, z toward you). But ${t.name}'s axes are ${hand} (${t.axes}): in them these numbers, read ${order}, are ${own}; carried into the lecture's axes that is ${r.reading.description}, as it is when pasted as ${t.quatSyntax}.`;
  return { toolReading: { toolId: id, reading: r.reading, asWritten: r.asWritten }, sentence };
}

/** Four numbers, read both ways; the same rotation both ways is recognised, with nothing to pick. */
function ambiguous(
  text: string,
  slots: readonly Slot[],
  n: readonly [number, number, number, number],
): Ambiguous | Recognised {
  const at = slots[0]!.at;
  const readings = [
    reading(text, at, n, 'wxyz').reading,
    reading(text, at, n, 'xyzw').reading,
  ] as const;
  const source = sourceOf(text, slots);
  if (Q.sameRotation(readings[0].q, readings[1].q)) {
    const frame = toolReadingOf(text, at, n, source.sources, 'It is shown');
    const notes = [
      ...(source.sources.length > 0 ? [source.hint] : []),
      'Read w first (w, x, y, z) or w last (x, y, z, w), these numbers are the same rotation: there is nothing to decide.',
      ...(frame === null ? [] : [frame.sentence]),
    ];
    return recognisedNumbers(text, at, n, null, SAME_BOTH_WAYS, notes);
  }
  const frame = toolReadingOf(text, at, n, source.sources, 'The first two readings are');
  const { likely, verdict, cosine } = judge(readings, source);
  return {
    ok: true,
    kind: 'ambiguous',
    readings,
    likely,
    hint: frame === null ? source.hint : `${source.hint} ${frame.sentence}`,
    sources: source.sources,
    fingerprint: {
      identity:
        "Print your tool's identity: (1, 0, 0, 0) means w first, (0, 0, 0, 1) means w last. Or paste the numbers as (w, x, y, z) = (…) or (x, y, z, w) = (…).",
      cosine,
      verdict,
    },
    ...(frame === null ? {} : { toolReading: frame.toolReading }),
  };
}

/** The label of four bare numbers that are one rotation whichever way they are read. */
export const SAME_BOTH_WAYS = 'Four bare numbers: the same rotation read w first or w last';

const RANK = { identity: 2, 'single-axis': 1 } as const;
const rank = (r: Reading): number => (r.shape === null ? 0 : RANK[r.shape]);
const NAMES = ['w first', 'w last'] as const;

/**
 * The likelier reading, the verdict and the cosine line, which never disagree. The simpler shape
 * (the identity, then a turn about one axis) and the source's order each point to a reading; when
 * both point, or only one does, that is the likelier; when they point apart, likely is null and the
 * verdict says both. The cosine line explains both readings, the likelier first.
 */
function judge(
  readings: readonly [Reading, Reading],
  source: Source,
): { likely: 0 | 1 | null; verdict: string | null; cosine: string } {
  const simple =
    rank(readings[0]) === rank(readings[1]) ? null : rank(readings[0]) > rank(readings[1]) ? 0 : 1;
  const likely =
    simple === null
      ? source.likely
      : source.likely === null || source.likely === simple
        ? simple
        : null;
  let verdict: string | null = null;
  if (simple !== null) {
    const other = simple === 0 ? 1 : 0;
    const s = readings[simple];
    const o = readings[other];
    verdict =
      likely === null
        ? `${source.says}, but read that way this is ${o.description}; read ${NAMES[simple]} it is ${s.description}. The text's shape and the numbers disagree: check how your tool prints the identity.`
        : `Read ${NAMES[simple]} it is ${s.description}; read ${NAMES[other]} it is ${o.description}. The simpler reading is the likelier one.`;
  }
  const cos = (i: 0 | 1): string => {
    const r = readings[i];
    const w = r.q.w;
    const number = `the ${i === 0 ? 'first' : 'last'} number${r.notUnit ? ' over |q|' : ''} (${formatShort(w)})`;
    const sign =
      w < 0
        ? `−cos(θ/2) of ${r.description} (−q is the same rotation)`
        : `cos(θ/2) of ${r.description}`;
    return `read ${NAMES[i]}, ${number} is ${sign}`;
  };
  const order: readonly (0 | 1)[] = likely === 1 ? [1, 0] : [0, 1];
  const cosine = `${order.map(cos).join('; ')}.`.replace(/^r/, 'R');
  return { likely, verdict, cosine };
}

/**
 * Bare numbers: 4 (a quaternion, ambiguous unless both orders are one rotation), 9 (a 3×3 matrix,
 * rows as written) or 16 (a 4×4). A numpy "array(…)" wrapper and its dtype are allowed. An empty
 * slot ("0.7071,, 0") fails where it is; any other count fails, saying what it could be (and naming
 * a decimal comma when there is one).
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
  // "0.7071,, 0": an empty slot between two commas, where a number was lost.
  const gap = /,\s*(?=,)/.exec(inner);
  if (gap !== null) fail(text, gap.index + gap[0].length, 'a number between the commas');
  const n = slots.map((s) => readPlain(text, s, ''));
  if (n.length === 4)
    return ambiguous(text, slots, n as unknown as [number, number, number, number]);
  const decimals = decimalsWritten(slots);
  if (n.length === 9)
    return matrixRotation(
      text,
      slots[0]!.at,
      n as unknown as Mat3,
      null,
      'A 3×3 rotation matrix',
      [ROW_MAJOR],
      decimals,
    );
  if (n.length === 16)
    return matrix4Rotation(text, slots[0]!.at, n, null, 'A 4×4 transform', [], true, decimals);
  const comma = decimalComma(inner);
  const at =
    comma !== null
      ? comma.at
      : n.length === 0
        ? text.length - text.trimStart().length
        : slots[Math.min(n.length, 4) - 1]!.at;
  const what =
    n.length === 3
      ? "three numbers could be Euler angles in any of 12 sequences, or a rotation vector: paste them in their tool's syntax, e.g. new THREE.Euler(a, b, c, 'XYZ') or R.from_rotvec([…])"
      : `${n.length} number${n.length === 1 ? '' : 's'}: 4 make a quaternion, 9 a 3×3 matrix, 16 a 4×4 one`;
  const why = comma === null ? what : `${what}; ${decimalCommaReason(comma.numeral)}`;
  return fail(text, at, 'a quaternion, Euler angles, an axis and angle, or a matrix', '', why);
}
