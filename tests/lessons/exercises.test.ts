// Every exercise kind at 1,000 seeds: the expected answer agrees with an independent computation
// (three.js as the oracle, from the numbers the reader is shown), every predicted slip is really
// wrong, and each slip's feedback fires on exactly that slip.
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { answerDistance, gradeAnswer } from '../../src/lessons/grade';
import { exerciseAt, exerciseKinds } from '../../src/lessons/index';
import type { ExerciseInstance } from '../../src/lessons/types';

const SEEDS = 1000;
const DEG = 180 / Math.PI;

/** The numbers in a text as the page shows them ("−2", "0.707"), in order. */
const numbersIn = (text: string): number[] =>
  [...text.replace(/\u2212/g, '-').matchAll(/-?\d+(\.\d+)?/g)].map((m) => Number(m[0]));

/** A complex number as the page writes it ("1 − 4i", "−i", "3", "2i"): [real, imaginary]. */
function complexOf(text: string): [number, number] {
  const t = text.replace(/\u2212/g, '-').replace(/\s/g, '');
  const m = /^(?:([+-]?\d+)(?!\d*i))?(?:([+-])?(\d*)i)?$/.exec(t);
  if (!m || t === '') throw new Error(`not a complex number: "${text}"`);
  const im =
    m[2] === undefined && m[3] === undefined && !t.endsWith('i')
      ? 0
      : Number(`${m[2] ?? ''}${m[3] || '1'}`);
  return [Number(m[1] ?? 0), im];
}

/** three.js stores (x, y, z, w); the lecture writes (w, x, y, z). */
const three = ([w, x, y, z]: number[]): Quaternion => new Quaternion(x, y, z, w);
const wxyz = (q: Quaternion): number[] => [q.w, q.x, q.y, q.z];
const vector = ([x, y, z]: number[]): Vector3 => new Vector3(x, y, z);
const axisNamed = (name: string): Vector3 =>
  ({ x: new Vector3(1, 0, 0), y: new Vector3(0, 1, 0), z: new Vector3(0, 0, 1) })[name]!;

/** The signed angle (degrees) that takes a onto b about the unit axis n, for a and b across n. */
function angleAbout(a: Vector3, b: Vector3, n: Vector3): number {
  return Math.atan2(new Vector3().crossVectors(a, b).dot(n), a.dot(b)) * DEG;
}

/** What each kind's answer must be, computed from what the reader is shown. */
const ORACLES: Record<string, (e: ExerciseInstance) => number[]> = {
  'gimbal-lock-angle': (e) => {
    const [alpha, , gamma] = numbersIn(e.given).map((d) => d / DEG);
    const r = new Matrix4()
      .makeRotationZ(gamma!)
      .multiply(new Matrix4().makeRotationY(Math.PI / 2))
      .multiply(new Matrix4().makeRotationX(alpha!));
    const rx = new Matrix4().makeRotationY(-Math.PI / 2).multiply(r).elements; // = R_x(δ)
    return [Math.atan2(rx[6]!, rx[5]!) * DEG];
  },
  'turn-order': (e) => {
    const [px, py, pz, a, b] = numbersIn(e.given);
    const [first, second] = [...e.given.matchAll(/about (\w)/g)].map((m) => m[1]!);
    const p = new Vector3(px, py, pz)
      .applyAxisAngle(axisNamed(first!), a! / DEG)
      .applyAxisAngle(axisNamed(second!), b! / DEG);
    return [p.x, p.y, p.z];
  },
  'shortest-turn': (e) => {
    const [from, to] = numbersIn(e.given);
    const d = (((to! - from!) % 360) + 360) % 360;
    return [Math.min(d, 360 - d)];
  },
  'great-circle-angle': (e) => {
    const n = numbersIn(e.given);
    return [vector(n.slice(0, 3)).angleTo(vector(n.slice(3, 6))) * DEG];
  },
  'complex-product': (e) => {
    const [[a1, b1], [a2, b2]] = e.given
      .replace(/^p₁ = |\.$/g, '')
      .split(', p₂ = ')
      .map(complexOf);
    // As 2×2 matrices [[a, −b], [b, a]]: the first column of the product.
    return [a1! * a2! + -b1! * b2!, b1! * a2! + a1! * b2!];
  },
  'polar-product': (e) => {
    const [r1, t1, r2, t2] = numbersIn(e.given);
    const p = new Vector3(r1! * Math.cos(t1! / DEG), r1! * Math.sin(t1! / DEG), 0);
    p.applyAxisAngle(new Vector3(0, 0, 1), t2! / DEG).multiplyScalar(r2!);
    return [p.length(), (((Math.atan2(p.y, p.x) * DEG) % 360) + 360) % 360];
  },
  'unit-product': (e) => {
    const [a, b] = [...e.given.matchAll(/\(([^)]*)\)/g)].map((m) => {
      const [re, im] = complexOf(m[1]!.replace(/[jk]/, 'i'));
      const name = /[ijk]/.exec(m[1]!)![0];
      expect(re).toBe(0);
      return three([0, ...'ijk'.split('').map((u) => (u === name ? im : 0))]);
    });
    return wxyz(new Quaternion().multiplyQuaternions(a!, b!));
  },
  'quaternion-product': (e) => {
    const n = numbersIn(e.given);
    return wxyz(new Quaternion().multiplyQuaternions(three(n.slice(0, 4)), three(n.slice(4, 8))));
  },
  'vector-product': (e) => {
    const n = numbersIn(e.given);
    return wxyz(
      new Quaternion().multiplyQuaternions(
        three([0, ...n.slice(0, 3)]),
        three([0, ...n.slice(3, 6)]),
      ),
    );
  },
  'conjugate-of-product': (e) => {
    const n = numbersIn(e.given);
    return wxyz(
      new Quaternion().multiplyQuaternions(three(n.slice(0, 4)), three(n.slice(4, 8))).conjugate(),
    );
  },
  norm: (e) => [three(numbersIn(e.given)).lengthSq()],
  inverse: (e) => {
    const q = three(numbersIn(e.given));
    const n = q.lengthSq();
    const c = q.clone().conjugate(); // three.js's invert() assumes a unit quaternion
    return wxyz(new Quaternion(c.x / n, c.y / n, c.z / n, c.w / n));
  },
  'rotation-angle': (e) => {
    const q = three(numbersIn(e.given)).normalize();
    const axis = new Vector3(q.x, q.y, q.z).normalize();
    const across =
      new Vector3(1, 0, 0).cross(axis).lengthSq() > 0.1
        ? new Vector3(1, 0, 0)
        : new Vector3(0, 1, 0);
    across.sub(axis.clone().multiplyScalar(across.dot(axis))).normalize();
    return [(angleAbout(across, across.clone().applyQuaternion(q), axis) + 360) % 360];
  },
  'quaternion-of-turn': (e) => {
    const [phi] = numbersIn(e.given);
    const name = /about the (\w) axis/.exec(e.given)![1]!;
    return wxyz(new Quaternion().setFromAxisAngle(axisNamed(name), phi! / DEG));
  },
  sandwich: (e) => {
    const n = numbersIn(e.given);
    const p = vector(n.slice(4, 7)).applyQuaternion(three(n.slice(0, 4)).normalize());
    return [p.x, p.y, p.z];
  },
  'matrix-entry': (e) => {
    const m = new Matrix4().makeRotationFromQuaternion(three(numbersIn(e.given)).normalize());
    const [row, column] = /row (\d), column (\d)/.exec(e.ask)!.slice(1).map(Number);
    return [m.elements[(column! - 1) * 4 + (row! - 1)]!]; // three.js is column-major
  },
  'w-from-trace': (e) => {
    const r = numbersIn(e.given);
    const m = new Matrix4().set(
      r[0]!,
      r[1]!,
      r[2]!,
      0,
      r[3]!,
      r[4]!,
      r[5]!,
      0,
      r[6]!,
      r[7]!,
      r[8]!,
      0,
      0,
      0,
      0,
      1,
    );
    return [Math.abs(new Quaternion().setFromRotationMatrix(m).w)];
  },
  'slerp-short-way': (e) => {
    const n = numbersIn(e.given);
    return [three(n.slice(0, 4)).angleTo(three(n.slice(4, 8)).normalize()) * DEG];
  },
  'arcball-turn': (e) => {
    const n = numbersIn(e.given);
    return [2 * vector(n.slice(0, 3)).angleTo(vector(n.slice(3, 6))) * DEG];
  },
};

describe.each(exerciseKinds.map((k) => [k.id, k] as const))('exercise %s', (id, kind) => {
  const draws = Array.from({ length: SEEDS }, (_, seed) => exerciseAt(kind, seed));

  it('has an oracle in this test', () => {
    expect(ORACLES[id], `no oracle for "${id}"`).toBeTypeOf('function');
  });

  it(`its expected answer agrees with an independent computation, at ${SEEDS} seeds`, () => {
    for (const e of draws) {
      const expected = ORACLES[id]!(e);
      const best = Math.min(...e.answers.map((a) => answerDistance(a, expected, e.angle)));
      // The shown numbers are rounded: the oracle works from them, within a tenth of the tolerance.
      expect(
        best,
        `${e.given} → ${JSON.stringify(e.answers)}, oracle ${expected}`,
      ).toBeLessThanOrEqual(e.tolerance / 10);
    }
  });

  it('is the same exercise for the same seed, and says nothing undefined or NaN', () => {
    expect(exerciseAt(kind, 42)).toEqual(exerciseAt(kind, 42));
    for (const e of draws.slice(0, 100)) {
      for (const text of [e.given, e.ask, e.worked, ...e.mistakes.map((m) => m.feedback)])
        expect(text).not.toMatch(/undefined|NaN|Infinity|\[object/);
      for (const a of e.answers) expect(a).toHaveLength(e.size);
    }
  });

  it('grades its own answers right, and every predicted slip as exactly that slip', () => {
    for (const e of draws) {
      for (const a of e.answers) expect(gradeAnswer(e, a).kind).toBe('right');
      expect(e.mistakes.length).toBeGreaterThan(0);
      for (const m of e.mistakes) {
        expect(m.answer).toHaveLength(e.size);
        expect(gradeAnswer(e, m.answer), `${e.given}: slip ${m.answer}`).toEqual({
          kind: 'mistake',
          mistake: m,
        });
      }
    }
  });
});

describe('worked answers', () => {
  it('the matrix entry’s formula, with the shown numbers filled in, gives the entry', () => {
    for (let seed = 0; seed < SEEDS; seed++) {
      const e = exerciseAt(
        exerciseKinds.find((k) => k.id === 'matrix-entry')!,
        seed,
      );
      const [, , a, b, w, c, result] = numbersIn(e.worked);
      const sign = e.worked.includes(' + w') ? 1 : -1;
      expect(Math.abs(2 * (a! * b! + sign * w! * c!) - result!), e.worked).toBeLessThan(0.01);
      expect(Math.abs(result! - e.answers[0]![0]!)).toBeLessThan(0.001);
    }
  });
});

describe('the exercise kinds', () => {
  it('number at least 12, with unique ids', () => {
    expect(exerciseKinds.length).toBeGreaterThanOrEqual(12);
    expect(new Set(exerciseKinds.map((k) => k.id)).size).toBe(exerciseKinds.length);
  });
});
