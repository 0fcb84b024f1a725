// The calculator's results panel: the sum, q1q2 and q2q1 side by side (differing parts marked),
// the product built from (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1), conjugate, N(q), inverse, q q⁻¹ and
// the product of the vector parts. Every value has a Copy button, and every quaternion is written
// with its parts named, in the page's order (formatQuatValue). Each input card gets a short row of
// the results its quaternion changes, under its fields (the phone's view while typing).
import type { Quat } from '../../math/quaternion';
import type { Vec3 } from '../../math/vec3';
import type { SceneView } from '../../host/scene-types';
import {
  copyText,
  formatQuatValue,
  formatValue,
  formatVecValue,
  relativeNoise,
  type Results,
} from './logic';
import { elementMaker } from '../../widgets/controls';
import { orderedParts, quatNames } from '../../widgets/numbers';

/** The results panel, as the scene drives it. */
export interface ResultsPanel {
  readonly element: HTMLElement;
  /**
   * For each input card, the results its quaternion changes (sum, both products, its inverse), to
   * sit right under its fields: on a phone the panel starts far below them (the CSS shows the rows
   * on narrow screens only).
   */
  readonly rows: readonly [HTMLElement, HTMLElement];
  /** Shows the results; `bad` says which input holds a bad field (the results keep its last good value). */
  show(results: Results, bad?: readonly [boolean, boolean]): void;
}

/** How every quaternion in the results prints: each part named, in the page-wide order. */
const orderNote = (): string =>
  quatNames()[0] === 'w'
    ? 'Each part of a quaternion is named. The scalar part w comes first, (w, x, y, z), as on the slides, unless the page is switched to (x, y, z, w).'
    : 'Each part of a quaternion is named. The scalar part w comes last, (x, y, z, w), as three.js, Unity and ROS store it; the slides write (w, x, y, z).';

/** The page's order as a label, "(w, x, y, z)" or "(x, y, z, w)", for what is copied. */
const orderLabel = (): string => orderedParts('w', 'x, y, z');

/** The basis element each component multiplies (q = w + xi + yj + zk), beside its name. */
const BASIS = { w: 'w', x: 'x (i)', y: 'y (j)', z: 'z (k)' } as const;

/** Copies `text`; the promise says whether it worked (clipboards can be refused). */
export type CopyFn = (text: string, what: string) => void;

const COMPONENTS = ['w', 'x', 'y', 'z'] as const;

/** Builds the results panel; `copy` puts a value on the clipboard and says so. */
export function resultsPanel(view: SceneView, copy: CopyFn): ResultsPanel {
  const doc = view.frame.ownerDocument;
  const el = elementMaker(doc);
  const root = el('div', 'calc-results');
  const note = el('p', 'calc-hint calc-order');
  root.append(note);
  /** A section; `title` is called on each show, as a title can follow the page's order. */
  const titles: (() => void)[] = [];
  const section = (title: string | (() => string), key: string) => {
    const s = el('section', 'calc-section');
    s.dataset.result = key;
    const h = el('h3', 'calc-section-title', typeof title === 'string' ? title : '');
    if (typeof title !== 'string') titles.push(() => (h.textContent = title()));
    s.append(h);
    root.append(s);
    return s;
  };

  /** A "label = value [Copy]" line (a quaternion's copy names its order); returns the setter of its value. */
  const line = (parent: HTMLElement, label: string, key: string, copyable = true, quat = false) => {
    const row = el('div', 'calc-line');
    row.dataset.value = key;
    const name = el('span', 'calc-line-label', label);
    const value = el('output', 'calc-value');
    row.append(name, ' = ', value);
    let plain = '';
    if (copyable) {
      const b = el('button', 'calc-copy', 'Copy');
      b.type = 'button';
      b.setAttribute('aria-label', `Copy ${label}`);
      view.listen(b, 'click', () => copy(plain, quat ? `${label} as ${orderLabel()}` : label));
      row.append(b);
    }
    parent.append(row);
    return (text: string, copied = text) => {
      value.textContent = text;
      plain = copied;
    };
  };
  // Rounding noise shows as 0: below 1e-13 of the value's own largest component, or, for what is
  // computed from both inputs, below their scale of noise (Results.noise), so a cross product of
  // parallel vectors reads (0, 0, 0). What belongs to one quaternion (q*, N(q), q⁻¹, q q⁻¹, v)
  // keeps that quaternion's scale: q⁻¹ of q = (999999, 999999, 3, 4) is about 5e−7, no noise.
  let noise = 0;
  const floorOf = (...components: number[]) => Math.max(noise, relativeNoise(...components));
  const fq = (q: Quat) => formatQuatValue(q, floorOf(q.w, q.x, q.y, q.z));
  const fvec = (v: Vec3) => formatVecValue(v, floorOf(v.x, v.y, v.z));
  const quatLine = (parent: HTMLElement, label: string, key: string) => {
    const set = line(parent, label, key, true, true);
    return (q: Quat) => set(fq(q), copyText(q));
  };

  const sum = quatLine(section('Sum', 'sum'), 'q₁ + q₂', 'sum');

  // The two products side by side, component by component.
  const products = section('Products, both ways round', 'products');
  const pair = el('div', 'calc-pair');
  products.append(pair);
  const productBox = (label: string, key: string) => {
    const box = el('div', 'calc-product');
    box.dataset.value = key;
    box.append(el('p', 'calc-product-title', label));
    const list = el('dl', 'calc-components');
    const b = el('button', 'calc-copy', 'Copy');
    b.type = 'button';
    b.setAttribute('aria-label', `Copy ${label}`);
    let plain = '';
    view.listen(b, 'click', () => copy(plain, `${label} as ${orderLabel()}`));
    box.append(list, b);
    pair.append(box);
    return (q: Quat, differs: readonly boolean[]) => {
      plain = copyText(q);
      box.setAttribute('aria-label', `${label} = ${fq(q)}`);
      const floor = floorOf(q.w, q.x, q.y, q.z);
      // Each component named, in the page's order, like every other quaternion readout.
      list.replaceChildren(
        ...quatNames().flatMap((c) => {
          const dd = el('dd', '', formatValue(q[c], floor));
          dd.dataset.component = c;
          dd.classList.toggle('calc-differs', differs[COMPONENTS.indexOf(c)] === true);
          return [el('dt', '', BASIS[c]), dd];
        }),
      );
    };
  };
  const q1q2 = productBox('q₁q₂', 'q1q2');
  const q2q1 = productBox('q₂q₁', 'q2q1');
  const verdict = el('p', 'calc-verdict');
  products.append(verdict);

  // The product by parts.
  const partsSection = section(
    () => `q₁q₂ by parts: ${orderedParts('w₁w₂ − v₁·v₂', 'v₁×v₂ + w₁v₂ + w₂v₁')}`,
    'parts',
  );
  const partsList = el('div', 'calc-parts');
  const scalarCol = el('div', 'calc-parts-col');
  const vectorCol = el('div', 'calc-parts-col');
  scalarCol.append(el('p', 'calc-parts-title', 'Scalar part'));
  vectorCol.append(el('p', 'calc-parts-title', 'Vector part'));
  partsList.append(scalarCol, vectorCol);
  partsSection.append(partsList);
  const part = (col: HTMLElement, label: string, key: string) => line(col, label, key, false);
  const setW1W2 = part(scalarCol, 'w₁w₂', 'w1w2');
  const setDot = part(scalarCol, 'v₁·v₂', 'dot');
  const setScalar = part(scalarCol, 'w₁w₂ − v₁·v₂', 'scalar');
  const setCross = part(vectorCol, 'v₁×v₂', 'cross');
  const setW1V2 = part(vectorCol, 'w₁v₂', 'w1v2');
  const setW2V1 = part(vectorCol, 'w₂v₁', 'w2v1');
  const setVector = part(vectorCol, 'v₁×v₂ + w₁v₂ + w₂v₁', 'vector');
  const partsCheck = el('p', 'calc-check');
  partsSection.append(partsCheck);

  // Conjugate, N(q), inverse and q q⁻¹, for each quaternion.
  const singles = ([1, 2] as const).map((n) => {
    const s = section(`q${n === 1 ? '₁' : '₂'}: conjugate, norm, inverse`, `single-q${n}`);
    const sub = n === 1 ? '₁' : '₂';
    const conj = line(s, `q${sub}*`, `conjugate-q${n}`, true, true);
    const norm = line(s, `N(q${sub}) = q${sub}q${sub}*`, `norm-q${n}`);
    const inv = line(s, `q${sub}⁻¹ = q${sub}*/N(q${sub})`, `inverse-q${n}`, true, true);
    const check = line(s, `q${sub}q${sub}⁻¹`, `check-q${n}`, false);
    const reason = el('p', 'calc-reason');
    reason.setAttribute('role', 'status');
    s.append(reason);
    return { conj, norm, inv, check, reason, section: s };
  });

  // The vector parts as pure quaternions.
  const vecSection = section(
    () => `Vector multiplication: v₁v₂ = ${orderedParts('−v₁·v₂', 'v₁×v₂')}`,
    'vectors',
  );
  const vecNote = el('p', 'calc-hint');
  vecSection.append(vecNote);
  const setVec = quatLine(vecSection, 'v₁v₂', 'vector-product');

  const rows = [cardRow(el, 1), cardRow(el, 2)] as const;

  return {
    element: root,
    rows: [rows[0].element, rows[1].element],
    show(r, bad = [false, false]) {
      noise = r.noise;
      const fv = (x: number) => formatValue(x, noise);
      note.textContent = orderNote();
      for (const t of titles) t();
      sum(r.sum);
      q1q2(r.q1q2, r.differs);
      q2q1(r.q2q1, r.differs);
      const differ = r.differs.some(Boolean);
      verdict.classList.toggle('calc-verdict-differ', differ);
      verdict.textContent = differ
        ? `They differ (marked): q₁q₂ − q₂q₁ = 2 ${orderedParts('0', 'v₁×v₂')} = ${fq(r.commutator)}. Only the cross product cares about order.`
        : 'Here q₁q₂ = q₂q₁: the vector parts are parallel (or one is zero), so v₁×v₂ = 0.';
      const p = r.parts;
      setW1W2(fv(p.w1w2));
      setDot(fv(p.dot));
      setScalar(fv(p.scalar));
      setCross(fvec(p.cross));
      setW1V2(fvec(p.w1v2));
      setW2V1(fvec(p.w2v1));
      setVector(fvec(p.vector));
      partsCheck.textContent = `So q₁q₂ = ${fq({ w: p.scalar, ...p.vector })}, the same as the 16-term product ${fq(r.q1q2)}.`;
      r.single.forEach((s, i) => {
        const view = singles[i]!;
        view.conj(formatQuatValue(s.conjugate), copyText(s.conjugate));
        view.norm(formatValue(s.norm), String(s.norm));
        view.section.classList.toggle('calc-no-inverse', !s.inverse.ok);
        if (s.inverse.ok) {
          view.inv(formatQuatValue(s.inverse.inverse), copyText(s.inverse.inverse));
          view.check(`${formatQuatValue(s.inverse.check)} = 1`);
          view.reason.textContent = '';
        } else {
          view.inv('none', '');
          view.check('none');
          view.reason.textContent = s.inverse.reason;
        }
      });
      // v is part of its q: noise on the scale of q (v₂ of a 720° turn is (2.4e−16, 0, 0), noise).
      const noiseOf = ({ w, x, y, z }: Quat) => relativeNoise(w, x, y, z);
      const fv1 = formatVecValue(r.vectors.v1, noiseOf(r.single[0].q));
      const fv2 = formatVecValue(r.vectors.v2, noiseOf(r.single[1].q));
      vecNote.textContent = r.vectors.bothPure
        ? `Both are pure quaternions (w = 0): v₁ = ${fv1}, v₂ = ${fv2}.`
        : `Using the vector parts v₁ = ${fv1}, v₂ = ${fv2} as pure quaternions ${orderedParts('0', 'v')}; set w = 0 to make q₁q₂ this product.`;
      setVec(r.vectors.product);
      for (const row of rows) row.show(r, fq, bad);
    },
  };
}

/**
 * The results q_n changes, in a few lines to sit under its card's fields: q₁ + q₂, q₁q₂, q₂q₁,
 * N(q_n) and q_n⁻¹ (formatted as the panel formats them, `fq`).
 */
function cardRow(el: ReturnType<typeof elementMaker>, n: 1 | 2) {
  const sub = n === 1 ? '₁' : '₂';
  const element = el('div', 'calc-card-result');
  element.dataset.quat = `q${n}`;
  const caption = el('p', 'calc-card-result-title');
  const lines = new Map<string, HTMLElement>();
  element.append(caption);
  for (const key of ['sum', 'q1q2', 'q2q1', 'inverse']) {
    const p = el('p', 'calc-card-line');
    p.dataset.live = key;
    lines.set(key, p);
    element.append(p);
  }
  const set = (key: string, text: string) => {
    const p = lines.get(key);
    if (p) p.textContent = text;
  };
  return {
    element,
    show(r: Results, fq: (q: Quat) => string, bad: readonly [boolean, boolean]) {
      const other = n === 1 ? '₂' : '₁';
      caption.textContent = bad[n - 1]
        ? 'For the last good values (a field above needs a number):'
        : bad[2 - n]
          ? `For q${other}’s last good value (a field of q${other} needs a number):`
          : 'As you type (every result is below):';
      element.classList.toggle('calc-stale', bad[0] || bad[1]);
      set('sum', `q₁ + q₂ = ${fq(r.sum)}`);
      set('q1q2', `q₁q₂ = ${fq(r.q1q2)}`);
      set('q2q1', `q₂q₁ = ${fq(r.q2q1)}`);
      const s = r.single[n - 1]!;
      set(
        'inverse',
        `N(q${sub}) = ${formatValue(s.norm)}, q${sub}⁻¹ = ${s.inverse.ok ? formatQuatValue(s.inverse.inverse) : 'none'}`,
      );
    },
  };
}
