// Rotation matrices pasted: 3×3 (9 numbers) or 4×4 (16, its translation ignored), row-major acting on
// column vectors as the lecture writes them; three.js's Matrix3/Matrix4 `elements`, which are
// column-major; SciPy's from_matrix. A matrix that is not a rotation is refused, its defect named.
import { NotARotationError } from '../../math/errors';
import type { Mat3 } from '../../math/mat3';
import { orthogonalityError } from '../../math/mat3';
import * as Q from '../../math/quaternion';
import {
  ROTATION_TOLERANCE,
  assertRotation,
  fromRotationMatrix,
  fromRotationMatrixUnchecked,
  rotationDefect,
} from '../../math/rotation-matrix';
import { formatMagnitude, recognisedRotation, type Recognised } from './paste-result';
import {
  callArgs,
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

/** The note every row-major matrix carries. */
export const ROW_MAJOR =
  'Read as row-major (rows as written) acting on column vectors, v′ = M v; its transpose would be the inverse turn.';

/** The widest defect a printed matrix may have (3 decimals or fewer): beyond it, it is refused. */
export const PRINTED_TOLERANCE = 1e-3;

/**
 * The decimals a numeral shows: "0.7071" 4, "7.0711e-01" 5, "0" and "1" 0, an expression such as
 * "Math.SQRT1_2" 0 (it is exact). Never NaN.
 */
export function decimalsOf(numeral: string): number {
  const m = /^[+\-\u2212]?\d*(?:\.(\d*))?(?:[eE]([+\-\u2212]?\d{1,6}))?[fFdD]?$/.exec(
    numeral.trim(),
  );
  if (m === null) return 0;
  return Math.max(0, (m[1]?.length ?? 0) - Number((m[2] ?? '0').replace('\u2212', '-')));
}

/** The most decimals any of the slots shows: the printout's precision (its zeros print as "0"). */
export const decimalsWritten = (slots: readonly Slot[]): number =>
  slots.reduce((d, s) => Math.max(d, decimalsOf(s.text)), 0);

/**
 * The defect allowed for entries printed to `decimals` places: each is off by at most
 * h = ½·10^−decimals, which moves rotationDefect by at most about 9h (six sums, each ≲ 2√3 h), so
 * 20h = 10^(1 − decimals) always passes a rounded rotation; capped at PRINTED_TOLERANCE, and never
 * tighter than ROTATION_TOLERANCE (full digits, or numbers written as integers).
 */
export function printedTolerance(decimals: number): number {
  if (decimals === 0) return ROTATION_TOLERANCE;
  return Math.max(ROTATION_TOLERANCE, Math.min(PRINTED_TOLERANCE, Number(`1e${1 - decimals}`)));
}

/**
 * The rotation of a 3×3 row-major matrix, or a failure at `at` that names its defect. Printed to
 * `decimals` places, its defect may reach printedTolerance(decimals): it is then read as the
 * nearest rotation (its quaternion by Shepperd's method, normalised), with a note.
 */
export function matrixRotation(
  text: string,
  at: number,
  m: Mat3,
  id: ToolId | null,
  label: string,
  notes: readonly string[],
  decimals = 0,
): Recognised {
  try {
    assertRotation(m, printedTolerance(decimals));
  } catch (error) {
    if (!(error instanceof NotARotationError)) throw error;
    return fail(text, at, 'a rotation matrix (orthonormal, determinant +1)', '', error.message);
  }
  if (rotationDefect(m) <= ROTATION_TOLERANCE)
    return recognisedRotation(fromRotationMatrix(m), id, label, 'matrix', notes);
  const printed = `Printed to ${decimals} decimal${decimals === 1 ? '' : 's'}: |MᵀM − I| = ${formatMagnitude(orthogonalityError(m))}, read as the nearest rotation.`;
  const q = Q.normalize(fromRotationMatrixUnchecked(m));
  return recognisedRotation(q, id, label, 'matrix', [...notes, printed]);
}

/** |a − b| ≤ 1e-9 for each pair: the 0 0 0 1 of a 4×4's last row or column. */
const near = (a: readonly number[], b: readonly number[]): boolean =>
  a.every((x, i) => Math.abs(x - b[i]!) <= 1e-9);

/**
 * A 4×4 given row by row: the last row 0 0 0 1 (translation in the last column, ignored with a
 * note), or else the last column 0 0 0 1 (written transposed: read so, with a note).
 */
export function matrix4Rotation(
  text: string,
  at: number,
  n: readonly number[],
  id: ToolId | null,
  label: string,
  notes: readonly string[],
  asWritten = true,
  decimals = 0,
): Recognised {
  const row = (r: number) => n.slice(4 * r, 4 * r + 4);
  const col = (c: number) => [0, 1, 2, 3].map((r) => n[4 * r + c]!);
  const unit = [0, 0, 0, 1];
  let m: Mat3;
  let t: number[];
  const all = [...notes];
  if (near(row(3), unit)) {
    m = [n[0]!, n[1]!, n[2]!, n[4]!, n[5]!, n[6]!, n[8]!, n[9]!, n[10]!];
    t = col(3).slice(0, 3);
    if (asWritten) all.push(ROW_MAJOR);
  } else if (near(col(3), unit)) {
    m = [n[0]!, n[4]!, n[8]!, n[1]!, n[5]!, n[9]!, n[2]!, n[6]!, n[10]!];
    t = row(3).slice(0, 3);
    all.push(
      'Its last column is 0 0 0 1, so it is written transposed (column-major, or for row vectors): read transposed.',
    );
  } else return fail(text, at, 'a 4×4 transform whose last row (or last column) is 0 0 0 1');
  if (t.some((x) => x !== 0))
    all.push(
      `Its translation (${t.map(formatMagnitude).join(', ')}) is ignored: only the rotation is read.`,
    );
  return matrixRotation(text, at, m, id, label, all, decimals);
}

/** Rows in a bracket opened at `open` ([[…], […], […]]), flattened, each row checked to have 3. */
function nestedRows(
  text: string,
  open: number,
  size: number,
): { n: number[]; end: number; decimals: number } {
  const { args, end } = splitArgs(text, open);
  if (args.length !== size) fail(text, args[size]?.at ?? end - 1, `${size} rows`);
  const n: number[] = [];
  let decimals = 0;
  for (const row of args) {
    const r = trimSlot(row);
    if (!r.text.startsWith('[')) fail(text, r.at, 'a row “[a, b, c]”');
    const cells = splitArgs(text, r.at).args;
    const slots: Slot[] = cells.length === 1 ? splitList(cells[0]!) : cells;
    if (slots.length !== size)
      fail(text, slots[size]?.at ?? r.at + r.text.length - 1, `${size} numbers in the row`);
    for (const s of slots) n.push(readPlain(text, s, ''));
    decimals = Math.max(decimals, decimalsWritten(slots));
  }
  return { n, end, decimals };
}

/** Every matrix syntax; bare rows of numbers are read by paste-bare.ts. */
export const MATRIX_SYNTAX: readonly Recogniser<Recognised>[] = [
  {
    // three.js in the console: Matrix4 {elements: Array(16)} / Matrix3 {elements: [...]}: COLUMN-major.
    head: /\belements\s*:\s*(?:Array\(\d+\)\s*)?\[/,
    read(text, m) {
      const { args, end } = callArgs(text, m);
      const slots = args.length === 1 ? splitList(args[0]!) : args;
      const e = slots.map((s) => readPlain(text, s, ''));
      const decimals = decimalsWritten(slots);
      const cm = 'three.js elements are column-major: element 4c + r is row r, column c.';
      if (e.length === 16) {
        const rowMajor = [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => e[4 * c + r]!));
        return matrix4Rotation(
          text,
          m.index,
          rowMajor,
          'threejs',
          'three.js Matrix4 elements (column-major)',
          [cm, ...trailingNotes(text, end)],
          false,
          decimals,
        );
      }
      if (e.length === 9) {
        const rm: Mat3 = [e[0]!, e[3]!, e[6]!, e[1]!, e[4]!, e[7]!, e[2]!, e[5]!, e[8]!];
        return matrixRotation(
          text,
          m.index,
          rm,
          'threejs',
          'three.js Matrix3 elements (column-major)',
          [cm.replace('4c', '3c'), ...trailingNotes(text, end)],
          decimals,
        );
      }
      return fail(
        text,
        args[0]?.at ?? end,
        '9 (Matrix3) or 16 (Matrix4) elements',
        '',
        `got ${e.length}`,
      );
    },
  },
  {
    // SciPy: Rotation.from_matrix([[…], […], […]]), row-major.
    head: /\bfrom_matrix\s*\(\s*(?:np\.array\s*\(\s*)?\[/,
    read(text, m) {
      const open = m.index + m[0].length - 1;
      const { n, end, decimals } = nestedRows(text, open, 3);
      return matrixRotation(
        text,
        open,
        n as unknown as Mat3,
        'scipy',
        'SciPy Rotation.from_matrix (rows)',
        [ROW_MAJOR, ...trailingNotes(text, end)],
        decimals,
      );
    },
  },
];
