// The complex-plane scene's SVG: grid, axes, unit circle, the arrows to p1 and p2, the sum's
// parallelogram, the product with its angle arcs and the circle r3 = r1 r2, and the conjugate.
// Built once; draw() only moves things. Colours come from complex-plane.css (both themes).
import * as C from '../../math/complex';
import type { Complex } from '../../math/complex';
import { SVG_NS, svgMaker } from '../../widgets/controls';
import { GRID, MAX_R, arcPath, onRim, rimLabel, type PlaneFrame } from './logic';

/** What the picture shows. */
export interface PlaneShown {
  readonly p1: Complex;
  readonly p2: Complex;
  readonly sum: boolean;
  readonly product: boolean;
  readonly conjugate: boolean;
}

/** The picture: its svg, the two focusable points, and draw(). */
export interface PlanePicture {
  readonly svg: SVGSVGElement;
  readonly handles: Readonly<Record<'p1' | 'p2', SVGGElement>>;
  draw(frame: PlaneFrame, shown: PlaneShown): void;
}

/** Builds the SVG picture in `doc`. */
export function buildPlane(doc: Document): PlanePicture {
  const make = svgMaker(doc);
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'cp-svg');
  svg.setAttribute('role', 'group');
  svg.setAttribute('aria-label', 'The complex plane with the unit circle, p₁ and p₂');
  const art = make('g', 'cp-art', svg);
  art.setAttribute('aria-hidden', 'true');
  const grid = make('path', 'cp-grid', art);
  const axes = make('path', 'cp-axes', art);
  const ticks = make('g', 'cp-ticks', art);
  const unit = make('circle', 'cp-unit', art);
  const sumGroup = make('g', 'cp-sum-group', art);
  const parallelogram = make('polygon', 'cp-parallelogram', sumGroup);
  const sumEdges = make('path', 'cp-sum-edges', sumGroup);
  // A point drawn as an arrow from 0, a dot and a label (the sum, the product, the conjugate).
  const pointer = (
    name: string,
    text: string,
    group: Element,
    dotClass = `cp-dot cp-${name}-dot`,
  ) => {
    const arrow = make('line', `cp-arrow cp-${name}-arrow`, group);
    const tip = make('circle', dotClass, group);
    const mark = make('text', `cp-label cp-${name}-label`, group);
    mark.textContent = text;
    return (c: Complex, frame: PlaneFrame) => {
      line(arrow, C.complex(0, 0), c, frame);
      dot(tip, c, frame);
      label(mark, c, frame);
    };
  };
  const sumPointer = pointer('sum', 'p₁ + p₂', sumGroup);
  const productGroup = make('g', 'cp-product-group', art);
  const r3Circle = make('circle', 'cp-r3', productGroup);
  const arcs = [1, 2, 3].map((i) => make('path', `cp-arc cp-arc${i}`, productGroup));
  const arcLabels = (['θ₁', 'θ₂', 'θ₃'] as const).map((t, i) => {
    const e = make('text', `cp-arc-label cp-arc-label${i + 1}`, productGroup);
    e.textContent = t;
    return e;
  });
  const productPointer = pointer('product', 'p₁p₂', productGroup);
  const conjGroup = make('g', 'cp-conj-group', art);
  const conjLine = make('line', 'cp-conj-line', conjGroup);
  const conjPointer = pointer('conj', 'p₁*', conjGroup, 'cp-conj-dot');
  // The rim |p| = MAX_R, drawn while a point is held on it, with words beside that point.
  const rim = make('circle', 'cp-rim', art);
  const rimText = make('text', 'cp-rim-label', art);
  const arrow1 = make('line', 'cp-arrow cp-arrow-p1', art);
  const arrow2 = make('line', 'cp-arrow cp-arrow-p2', art);

  const handle = (name: 'p1' | 'p2', text: string) => {
    const g = make('g', `cp-handle cp-handle-${name}`, svg);
    g.setAttribute('tabindex', '0');
    g.setAttribute('role', 'button');
    g.setAttribute('aria-roledescription', 'draggable point');
    g.dataset.point = name;
    make('circle', 'cp-ring', g).setAttribute('r', '15');
    make('circle', 'cp-knob', g).setAttribute('r', '7');
    const label = make('text', 'cp-label cp-handle-label', g);
    label.textContent = text;
    label.setAttribute('x', '11');
    label.setAttribute('y', '-11');
    return g;
  };
  const handles = { p1: handle('p1', 'p₁'), p2: handle('p2', 'p₂') };

  let gridKey = '';
  const setXY = (el: SVGElement, x: number, y: number, prefix = '') => {
    el.setAttribute(`${prefix}x`, x.toFixed(2));
    el.setAttribute(`${prefix}y`, y.toFixed(2));
  };
  const line = (el: SVGLineElement, from: Complex, to: Complex, frame: PlaneFrame) => {
    const a = frame.toPx(from);
    const b = frame.toPx(to);
    el.setAttribute('x1', a.x.toFixed(2));
    el.setAttribute('y1', a.y.toFixed(2));
    el.setAttribute('x2', b.x.toFixed(2));
    el.setAttribute('y2', b.y.toFixed(2));
  };
  const dot = (el: SVGCircleElement, c: Complex, frame: PlaneFrame, r = 5) => {
    setXY(el, frame.toPx(c).x, frame.toPx(c).y, 'c');
    el.setAttribute('r', String(r));
  };
  /** A label beside c, pushed away from the origin so it does not sit on the arrow. */
  const label = (el: SVGTextElement, c: Complex, frame: PlaneFrame) => {
    const p = frame.toPx(c);
    const theta = C.modulus(c) === 0 ? Math.PI / 4 : C.argument(c);
    const x = p.x + 14 * Math.cos(theta) - (Math.cos(theta) < -0.3 ? 34 : 0);
    const y = p.y - 14 * Math.sin(theta) + (Math.sin(theta) < -0.3 ? 12 : 0);
    setXY(el, x, y);
  };

  function drawGrid(frame: PlaneFrame): void {
    const key = `${frame.width}x${frame.height}`;
    if (key === gridKey) return;
    gridKey = key;
    svg.setAttribute('viewBox', `0 0 ${frame.width} ${frame.height}`);
    const corner = frame.toPlane({ x: 0, y: 0 });
    const maxRe = Math.ceil(Math.abs(corner.re) / GRID) * GRID;
    const maxIm = Math.ceil(Math.abs(corner.im) / GRID) * GRID;
    const d: string[] = [];
    for (let v = -maxRe; v <= maxRe + 1e-9; v += GRID) {
      const x = frame.toPx(C.complex(v, 0)).x.toFixed(1);
      d.push(`M ${x} 0 V ${frame.height}`);
    }
    for (let v = -maxIm; v <= maxIm + 1e-9; v += GRID) {
      const y = frame.toPx(C.complex(0, v)).y.toFixed(1);
      d.push(`M 0 ${y} H ${frame.width}`);
    }
    grid.setAttribute('d', d.join(' '));
    const o = frame.toPx(C.complex(0, 0));
    axes.setAttribute('d', `M 0 ${o.y} H ${frame.width} M ${o.x} 0 V ${frame.height}`);
    ticks.replaceChildren();
    const tick = (text: string, c: Complex, dx: number, dy: number, cls = 'cp-tick') => {
      const t = make('text', cls, ticks);
      const p = frame.toPx(c);
      setXY(t, p.x + dx, p.y + dy);
      t.textContent = text;
    };
    for (const v of [-3, -2, -1, 1, 2, 3]) {
      if (Math.abs(v) <= maxRe) tick(v < 0 ? `−${-v}` : String(v), C.complex(v, 0), -4, 14);
      // Left of the axis: the first quadrant, where p1, p2 and the angle arcs start, stays clear.
      if (Math.abs(v) <= maxIm)
        tick(v < 0 ? `−${-v}i` : `${v}i`, C.complex(0, v), -5, 4, 'cp-tick cp-tick-im');
    }
    tick('Re', C.complex(corner.re === 0 ? 0 : -corner.re, 0), -22, -6);
    tick('Im', C.complex(0, corner.im), 6, 14);
    dot(unit, C.complex(0, 0), frame, frame.unit);
  }

  return {
    svg,
    handles,
    draw(frame, s) {
      drawGrid(frame);
      const zero = C.complex(0, 0);
      line(arrow1, zero, s.p1, frame);
      line(arrow2, zero, s.p2, frame);
      for (const name of ['p1', 'p2'] as const) {
        const p = frame.toPx(s[name]);
        handles[name].setAttribute('transform', `translate(${p.x.toFixed(2)} ${p.y.toFixed(2)})`);
      }
      // Where a point stops, said where the reader drags it: the rim, and words just outside it.
      const rimWords = rimLabel(s.p1, s.p2);
      rim.style.display = rimText.style.display = rimWords === '' ? 'none' : '';
      if (rimWords !== '') {
        dot(rim, zero, frame, MAX_R * frame.unit);
        const theta = C.argument(onRim(s.p1) ? s.p1 : s.p2);
        const at = frame.toPx(C.fromPolar(MAX_R + 30 / frame.unit, theta));
        const c = Math.cos(theta);
        rimText.textContent = rimWords;
        // Just outside the rim, beyond the point: to its right, its left or centred, as the
        // direction says (measured once the words are in). Where that runs off the picture (a
        // phone's is narrow, and crowded near the rim), in its bottom left corner instead.
        const width = rimText.getComputedTextLength();
        const left = c > 0.3 ? at.x : c < -0.3 ? at.x - width : at.x - width / 2;
        if (left >= 4 && left + width <= frame.width - 4) setXY(rimText, left, at.y + 4);
        else setXY(rimText, 6, frame.height - 8);
      }
      // The sum: the parallelogram 0, p1, p1 + p2, p2; its far sides are p2 and p1 moved along.
      sumGroup.style.display = s.sum ? '' : 'none';
      const sum = C.add(s.p1, s.p2);
      if (s.sum) {
        const pts = [zero, s.p1, sum, s.p2].map((c) => frame.toPx(c));
        parallelogram.setAttribute(
          'points',
          pts.map((p) => `${p.x.toFixed(2)},${p.y.toFixed(2)}`).join(' '),
        );
        const [, a, b, c] = pts as [
          unknown,
          { x: number; y: number },
          { x: number; y: number },
          { x: number; y: number },
        ];
        sumEdges.setAttribute(
          'd',
          `M ${a.x} ${a.y} L ${b.x} ${b.y} M ${c.x} ${c.y} L ${b.x} ${b.y}`,
        );
        sumPointer(sum, frame);
      }
      // The product: θ1, then θ2 stacked on it, end where p1p2 points; r3 = r1 r2 as a circle.
      productGroup.style.display = s.product ? '' : 'none';
      if (s.product) {
        const product = C.multiply(s.p1, s.p2);
        const t1 = C.argument(s.p1);
        const t2 = C.argument(s.p2);
        // Radii in CSS pixels (so the arcs and their labels keep apart at any picture size); each
        // label sits between its own arc and the next one out.
        const [r1, r2, r3] = [24, 46, 68].map((px) => px / frame.unit) as [number, number, number];
        const gap = 11 / frame.unit;
        const t3 = C.argument(product);
        // Each arc: its radius, where it starts and ends, and the angle its label sits at.
        const spans = [
          [r1, 0, t1, t1 / 2],
          [r2, t1, t1 + t2, t1 + t2 / 2],
          [r3, 0, t3, t3 / 2],
        ] as const;
        spans.forEach(([radius, from, to, mid], i) => {
          arcs[i]!.setAttribute('d', arcPath(frame, radius, from, to));
          const p = frame.toPx(C.fromPolar(radius + gap, mid));
          setXY(arcLabels[i]!, p.x - 5, p.y + 4);
        });
        dot(r3Circle, zero, frame, C.modulus(product) * frame.unit);
        productPointer(product, frame);
      }
      // The conjugate: p1 mirrored in the real axis.
      conjGroup.style.display = s.conjugate ? '' : 'none';
      if (s.conjugate) {
        const conj = C.conjugate(s.p1);
        line(conjLine, s.p1, conj, frame);
        conjPointer(conj, frame);
      }
    },
  };
}
