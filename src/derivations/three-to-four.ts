// From three coordinates to four: "Extending to 3-D" (the bc·ij + bc·ji terms remain),
// "The Fourth Coordinate" (ij = k = −ji, …) and "With Quaternions" (q q* = a² + b² + c² + d²).
import * as C from '../math/complex';
import * as Q from '../math/quaternion';
import {
  chain,
  edge,
  inputs,
  num,
  qmul,
  qneg,
  qsum,
  qt,
  qterm,
  UNIT_COEFFICIENTS,
} from './helpers';
import type { Derivation, Inputs } from './types';

// ---- "Extending to 3-D" ----
// With three coordinates a + bi + cj nothing yet says what ij and ji are. To evaluate the slide's
// lines honestly we keep them unknown: a value is its coefficients of (1, i, j, ij, ji), with only
// i² = j² = −1 known. The expansion steps then check, and the leftover −bc·ij − bc·ji stays visible.

/** Coefficients of 1, i, j, ij, ji. */
type Word = readonly [number, number, number, number, number];
const word = (s: number, i: number, j: number, ij = 0, ji = 0): Word => [s, i, j, ij, ji];
const W1 = word(1, 0, 0);
const WI = word(0, 1, 0);
const WJ = word(0, 0, 1);
const wscale = (x: Word, s: number): Word => word(x[0] * s, x[1] * s, x[2] * s, x[3] * s, x[4] * s);
const wsum = (...xs: Word[]): Word =>
  xs.reduce(
    (a, b) => word(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4]),
    word(0, 0, 0),
  );

/** The product of two elements of degree ≤ 1 (no ij, ji part): i² = j² = −1, and ij, ji stay as they are. */
function wmul(x: Word, y: Word): Word {
  if (x[3] !== 0 || x[4] !== 0 || y[3] !== 0 || y[4] !== 0) {
    throw new RangeError(
      'wmul multiplies only a + bi + cj: products of ij or ji are not defined here',
    );
  }
  const [s1, i1, j1] = x;
  const [s2, i2, j2] = y;
  // (s1 + i1 i + j1 j)(s2 + i2 i + j2 j), with i·i = j·j = −1 and i·j, j·i kept apart.
  return word(s1 * s2 - i1 * i2 - j1 * j2, s1 * i2 + i1 * s2, s1 * j2 + j1 * s2, i1 * j2, j1 * i2);
}
/** (a + bi + cj)* = a − bi − cj. */
const wconj = (x: Word): Word => word(x[0], -x[1], -x[2], -x[3], -x[4]);
const ii = wmul(WI, WI);
const jj = wmul(WJ, WJ);
const ij = wmul(WI, WJ);
const ji = wmul(WJ, WI);
const three = (v: Inputs): Word => word(num(v, 'a'), num(v, 'b'), num(v, 'c'));
const ABC = ['a', 'b', 'c'] as const;

/** (a + bi + cj)(a + bi + cj)* = a² + b² + c² − bc·ij − bc·ji: three coordinates fail ("Extending to 3-D"). */
export const extendingTo3d: Derivation = {
  id: 'extending-to-3d',
  title: 'Three coordinates are not enough',
  slide: 'Extending to 3-D',
  components: ['1', 'i', 'j', 'ij', 'ji'],
  inputs: inputs(-2, 2, ['a', 'a'], ['b', 'b'], ['c', 'c']),
  steps: chain(
    (v) => wmul(three(v), wconj(three(v))),
    [
      {
        id: 'complex',
        name: 'r²',
        tex: '(a + bi)(a + bi)^* = (a^2 + b^2) = \\hl{r^2}',
        why: 'the complex case works: the product with the conjugate is the squared length $r^2$',
        from: (v) => {
          const p = word(num(v, 'a'), num(v, 'b'), 0);
          return wmul(p, wconj(p));
        },
        fromName: '(a + bi)(a + bi)*',
        value: (v) => wscale(W1, C.modulus(C.complex(num(v, 'a'), num(v, 'b'))) ** 2),
      },
      {
        id: 'claim',
        name: '(a + bi + cj)(a − bi − cj)',
        tex: '(a + bi + cj)(a + bi + cj)^* = (a + bi + cj)\\hl{(a - bi - cj)}',
        why: 'does it work for three? Conjugate by flipping $i$ and $j$ (numbers: coefficients of $1, i, j, ij, ji$)',
        from: (v) => wmul(three(v), wconj(three(v))),
        fromName: '(a + bi + cj)(a + bi + cj)*',
        value: (v) => {
          const { a, b, c } = v;
          return wmul(
            wsum(wscale(W1, a), wscale(WI, b), wscale(WJ, c)),
            wsum(wscale(W1, a), wscale(WI, -b), wscale(WJ, -c)),
          );
        },
      },
      {
        id: 'expand',
        name: 'a² − abi − acj + abi − b²i² − bcij + acj − bcji − c²j²',
        tex: '= \\hl{a^2 - abi - acj + abi - b^2i^2 - bcij + acj - bcji - c^2j^2}',
        why: 'multiply out, keeping the order of $i$ and $j$ in each product',
        value: (v) => {
          const { a, b, c } = v;
          return wsum(
          wscale(W1, a * a), wscale(WI, -a * b), wscale(WJ, -a * c),
          wscale(WI, a * b), wscale(ii, -b * b), wscale(ij, -b * c),
          wscale(WJ, a * c), wscale(ji, -b * c), wscale(jj, -c * c),
        ); // prettier-ignore
        },
      },
      {
        id: 'collect',
        name: 'a² − b²i² − c²j² − bcij − bcji',
        tex: '= a^2 - b^2i^2 - c^2j^2 - bcij - bcji',
        why: 'the $\\mp abi$ and $\\mp acj$ terms cancel',
        value: (v) => {
          const { a, b, c } = v;
          return wsum(
            wscale(W1, a * a),
            wscale(ii, -b * b),
            wscale(jj, -c * c),
            wscale(ij, -b * c),
            wscale(ji, -b * c),
          );
        },
      },
      {
        id: 'squares',
        name: 'a² + b² + c² − bcij − bcji',
        tex: '= a^2 + \\hl{b^2 + c^2} - bcij - bcji',
        why: '$i^2 = j^2 = -1$',
        value: (v) => {
          const { a, b, c } = v;
          return wsum(wscale(W1, a * a + b * b + c * c), wscale(ij, -b * c), wscale(ji, -b * c));
        },
      },
      {
        id: 'leftover',
        name: 'r² − bcij − bcji',
        tex: '= \\hl{r^2} - bcij - bcji',
        why: 'not $r^2$ alone: $-bcij - bcji$ is left over, zero only if $bc = 0$ or $ji = -ij$',
        value: (v) => {
          const { a, b, c } = v;
          return wsum(wscale(W1, Math.hypot(a, b, c) ** 2), wscale(ij, -b * c), wscale(ji, -b * c));
        },
      },
    ],
    '(a + bi)(a + bi)*',
  ),
  edgeNames: ['a = b = c = 0', 'b = 0', 'c = 0', 'a = 0'],
  edges: [
    edge(ABC, {}),
    edge(ABC, { a: 1.5, c: -1 }), // b = 0: the leftover vanishes
    edge(ABC, { a: -1, b: 0.5 }), // c = 0: the complex case
    edge(ABC, { b: 1, c: 1 }), // a = 0
  ],
};

// ---- "The Fourth Coordinate" ----
// Values are quaternions [w, x, y, z], with i, j, k the units of src/math/quaternion.

const { I, J, K } = Q;
const ZERO = Q.quat(0, 0, 0, 0);
const b = (v: Inputs): number => num(v, 'b');
const c = (v: Inputs): number => num(v, 'c');
const bc = (v: Inputs): number => b(v) * c(v);
type Row = {
  id: string;
  tex: string;
  why: string;
  value: (v: Inputs) => Q.Quat;
  from?: (v: Inputs) => Q.Quat;
  /** What the checks call the line (bc times its units) and its `from`. */
  name: string;
  fromName?: string;
};
/**
 * One row of the slide "x = … = …" as steps: each step shows the row so far and checks its newest
 * "=". The units' lines are checked at the inputs: the left factor of each product carries b and the
 * right one c, so every line is bc times the units' line, and the steps multiply real numbers.
 */
function row(lines: readonly Row[]) {
  return lines.map((l) => ({
    id: l.id,
    tex: l.tex,
    why: l.why,
    name: l.name,
    ...(l.fromName ? { fromName: l.fromName } : {}),
    value: (v: Inputs) => qt(l.value(v)),
    ...(l.from ? { from: (v: Inputs) => qt(l.from!(v)) } : {}),
  }));
}
/** b·u and c·u: the factors of a row's products at the inputs. */
const bu = (v: Inputs, u: Q.Quat): Q.Quat => qterm(b(v), u);
const cu = (v: Inputs, u: Q.Quat): Q.Quat => qterm(c(v), u);

/** ij = k = −ji, jk = i = −kj, ki = j = −ik ("The Fourth Coordinate"). */
export const fourthCoordinate: Derivation = {
  id: 'fourth-coordinate',
  title: 'A fourth coordinate: $ij = k$',
  slide: 'The Fourth Coordinate',
  components: UNIT_COEFFICIENTS,
  inputs: inputs(-2, 2, ['b', 'b'], ['c', 'c']),
  steps: chain(
    (v) => qt(qmul(bu(v, I), cu(v, J))),
    [
      ...row([
        {
          id: 'ij',
          name: 'bc·k',
          tex: 'ij = \\hl{k}',
          why: 'we need $bcij$ and $bcji$ to cancel: name the product $ij$ a new unit $k$ (the checks multiply $bi$ by $cj$: each line times $bc$)',
          value: (v) => qterm(bc(v), K),
        },
        {
          id: 'ji',
          name: 'bc·(−ji)',
          tex: 'ij = k = \\hl{-ji}',
          why: 'and make $ji = -ij$, so that they cancel',
          value: (v) => qneg(qmul(cu(v, J), bu(v, I))),
        },
        {
          id: 'jk',
          name: 'bc·j(−ji)',
          fromName: '(bj)(ck)',
          tex: 'jk = \\hl{j(-ji)}',
          why: 'substitute $k = -ji$',
          from: (v) => qmul(bu(v, J), cu(v, K)),
          value: (v) => qmul(bu(v, J), qneg(qmul(cu(v, J), I))),
        },
        {
          id: 'jk-square',
          name: 'bc·(−j²i)',
          tex: 'jk = j(-ji) = \\hl{-j^2i}',
          why: 'associativity: $j(ji) = (jj)i$',
          value: (v) => qneg(qmul(qmul(bu(v, J), cu(v, J)), I)),
        },
        {
          id: 'jk-minus-one',
          name: 'bc·(−(−1)i)',
          tex: 'jk = j(-ji) = -j^2i = \\hl{-(-1)i}',
          why: '$j^2 = -1$',
          value: (v) => qneg(qterm(-bc(v), I)),
        },
        {
          id: 'jk-i',
          name: 'bc·i',
          tex: 'jk = j(-ji) = -j^2i = -(-1)i = \\hl{i}',
          why: '$-(-1) = 1$',
          value: (v) => qterm(bc(v), I),
        },
        {
          id: 'kj',
          name: 'bc·(−kj)',
          tex: 'jk = j(-ji) = -j^2i = -(-1)i = i = \\hl{-kj}',
          why: 'likewise $kj = (ij)j = ij^2 = -i$',
          value: (v) => qneg(qmul(cu(v, K), bu(v, J))),
        },
        {
          id: 'ki',
          name: 'bc·(−ji)i',
          fromName: '(bk)(ci)',
          tex: 'ki = \\hl{(-ji)i}',
          why: 'substitute $k = -ji$',
          from: (v) => qmul(bu(v, K), cu(v, I)),
          value: (v) => qmul(qneg(qmul(bu(v, J), I)), cu(v, I)),
        },
        {
          id: 'ki-square',
          name: 'bc·(−ji²)',
          tex: 'ki = (-ji)i = \\hl{-ji^2}',
          why: 'associativity: $(ji)i = j(ii)$',
          value: (v) => qneg(qmul(bu(v, J), qmul(I, cu(v, I)))),
        },
        {
          id: 'ki-minus-one',
          name: 'bc·(−j(−1))',
          tex: 'ki = (-ji)i = -ji^2 = \\hl{-j(-1)}',
          why: '$i^2 = -1$',
          value: (v) => qneg(qterm(-bc(v), J)),
        },
        {
          id: 'ki-j',
          name: 'bc·j',
          tex: 'ki = (-ji)i = -ji^2 = -j(-1) = \\hl{j}',
          why: '$-(-1) = 1$',
          value: (v) => qterm(bc(v), J),
        },
        {
          id: 'ik',
          name: 'bc·(−ik)',
          tex: 'ki = (-ji)i = -ji^2 = -j(-1) = j = \\hl{-ik}',
          why: 'likewise $ik = i(ij) = i^2j = -j$',
          value: (v) => qneg(qmul(cu(v, I), bu(v, K))),
        },
      ]),
      {
        id: 'cancel',
        name: '−bc k + bc k',
        fromName: '−bc ij − bc ji',
        tex: '-bc\\,ij - bc\\,ji = -bc\\,k + bc\\,k = \\hl{0}',
        why: 'so the leftover of "Extending to 3-D" now cancels',
        from: (v: Inputs) => qt(qsum(qterm(-bc(v), qmul(I, J)), qterm(-bc(v), qmul(J, I)))),
        value: () => qt(ZERO),
      },
    ],
    '(bi)(cj)',
  ),
  edgeNames: ['b = c = 1', 'b = c = 0', 'c = 0', 'b = 0'],
  edges: [
    edge(['b', 'c'], { b: 1, c: 1 }), // the units' own lines: ij = k, …
    edge(['b', 'c'], {}),
    edge(['b', 'c'], { b: 1.5 }),
    edge(['b', 'c'], { c: -2 }),
  ],
};

// ---- "With Quaternions" ----

const ABCD = ['a', 'b', 'c', 'd'] as const;
const q4 = (v: Inputs): Q.Quat => Q.quat(num(v, 'a'), num(v, 'b'), num(v, 'c'), num(v, 'd'));
const ik = qmul(I, K);
const ki = qmul(K, I);
const jk = qmul(J, K);
const kj = qmul(K, J);
const iij = qmul(I, J);
const jji = qmul(J, I);

/** (a + bi + cj + dk)(a + bi + cj + dk)* = a² + b² + c² + d² ("With Quaternions"). */
export const withQuaternions: Derivation = {
  id: 'with-quaternions',
  title: 'With four coordinates it works: $qq^* = a^2 + b^2 + c^2 + d^2$',
  slide: 'With Quaternions',
  components: UNIT_COEFFICIENTS,
  inputs: inputs(-2, 2, ['a', 'a'], ['b', 'b'], ['c', 'c'], ['d', 'd']),
  steps: chain(
    (v) => qt(Q.multiply(q4(v), Q.conjugate(q4(v)))),
    [
      {
        id: 'claim',
        name: '(a + bi + cj + dk)(a − bi − cj − dk)',
        tex: '(a + bi + cj + dk)(a + bi + cj + dk)^* = (a + bi + cj + dk)\\hl{(a - bi - cj - dk)}',
        why: 'the conjugate flips the signs of $i$, $j$ and $k$',
        value: (v) =>
          qt(Q.multiply(q4(v), Q.quat(num(v, 'a'), -num(v, 'b'), -num(v, 'c'), -num(v, 'd')))),
      },
      {
        id: 'expand',
        name: 'the 16 terms a² − abi − … − d²k²',
        tex:
          '\\begin{aligned} &= \\hl{a^2 - abi - acj - adk} \\\\ &\\quad \\hl{+ abi - b^2i^2 - bcij - bdik} \\\\ ' +
          '&\\quad \\hl{+ acj - bcji - c^2j^2 - cdjk} \\\\ &\\quad \\hl{+ adk - bdki - cdkj - d^2k^2} \\end{aligned}',
        why: 'multiply out: each of the four terms times each of the four',
        value: (v) => {
          const { a, b, c, d } = v;
          return qt(qsum(
          qterm(a * a, Q.IDENTITY), qterm(-a * b, I), qterm(-a * c, J), qterm(-a * d, K),
          qterm(a * b, I), qterm(-b * b, qmul(I, I)), qterm(-b * c, iij), qterm(-b * d, ik),
          qterm(a * c, J), qterm(-b * c, jji), qterm(-c * c, qmul(J, J)), qterm(-c * d, jk),
          qterm(a * d, K), qterm(-b * d, ki), qterm(-c * d, kj), qterm(-d * d, qmul(K, K)),
        )); // prettier-ignore
        },
      },
      {
        id: 'group',
        name: 'a² + b² + c² + d² and the pairs −abi + abi, …',
        tex:
          '\\begin{aligned} &= \\hl{a^2 + b^2 + c^2 + d^2} \\\\ &\\quad - abi + abi - cdjk - cdkj \\\\ ' +
          '&\\quad - acj - bdik + acj - bdki \\\\ &\\quad - adk - bcij - bcji + adk \\end{aligned}',
        why: '$i^2 = j^2 = k^2 = -1$; group the rest by the unit they give ($i$, $j$, $k$)',
        value: (v) => {
          const { a, b, c, d } = v;
          return qt(qsum(
          qterm(a * a + b * b + c * c + d * d, Q.IDENTITY),
          qterm(-a * b, I), qterm(a * b, I), qterm(-c * d, jk), qterm(-c * d, kj),
          qterm(-a * c, J), qterm(-b * d, ik), qterm(a * c, J), qterm(-b * d, ki),
          qterm(-a * d, K), qterm(-b * c, iij), qterm(-b * c, jji), qterm(a * d, K),
        )); // prettier-ignore
        },
      },
      {
        id: 'cancel',
        name: 'a² + b² + c² + d²',
        tex: '= \\hl{a^2 + b^2 + c^2 + d^2}',
        why: 'every pair cancels, as $jk = -kj$, $ik = -ki$, $ij = -ji$',
        value: (v) => {
          const { a, b, c, d } = v;
          return qt(Q.fromScalar(a * a + b * b + c * c + d * d));
        },
      },
    ],
    'qq*',
  ),
  edgeNames: ['q = 0', 'q real', 'a = 0', 'a = b = c = d = 1'],
  edges: [
    edge(ABCD, {}),
    edge(ABCD, { a: 1.5 }), // real: just a²
    edge(ABCD, { b: 1, c: -0.5, d: 2 }), // a = 0: a pure quaternion
    edge(ABCD, { a: 1, b: 1, c: 1, d: 1 }),
  ],
};
