// The three-vs-four scene's table and cycle: the i, j, k multiplication table (each cell a button
// that shows its product and why) and the axes x, y, z seen down the diagonal (1, 1, 1), where the
// cycle i → j → k → i is the cycle x → y → z → x; a 120° turn about the diagonal plays it.
import * as A from '../../math/action';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import type { SceneView } from '../../host/scene-types';
import { tableEntry, type TableEntry, type Unit } from './logic';
import { SVG_NS, elementMaker, svgMaker } from '../../widgets/controls';
import { animationSlot } from '../../widgets/playback';

const UNITS: readonly Unit[] = ['i', 'j', 'k'];
const AXES: readonly { unit: Unit; name: string; v: Vec3 }[] = [
  { unit: 'i', name: 'x', v: V.X_AXIS },
  { unit: 'j', name: 'y', v: V.Y_AXIS },
  { unit: 'k', name: 'z', v: V.Z_AXIS },
];
/** The diagonal the picture looks down, and the screen's right and up directions. */
const DIAGONAL = V.normalize(V.vec3(1, 1, 1));
const RIGHT = V.normalize(V.vec3(-1, 1, 0));
const UP = V.cross(DIAGONAL, RIGHT);
const SIZE = 220;
const R = 80;
/** Seconds of the 120° turn (reduced motion: a jump). */
const TURN_SECONDS = 1.2;

/** Screen point of a 3-D direction seen down the diagonal. */
const project = (v: Vec3) => ({
  x: SIZE / 2 + R * V.dot(v, RIGHT) * 1.2,
  y: SIZE / 2 - R * V.dot(v, UP) * 1.2,
});

/** The table and the cycle, built into `parent`. */
export function tableAndCycle(view: SceneView, parent: HTMLElement): void {
  const doc = view.frame.ownerDocument;
  const el = elementMaker(doc);
  const svgEl = svgMaker(doc);

  // The table: rows are the left factor, columns the right one.
  const tableBox = el('div', 'tvf-table-box');
  const table = el('table', 'tvf-table');
  table.append(el('caption', '', 'Row × column: click a product to see why'));
  const head = el('tr');
  head.append(el('th', 'tvf-corner', '×'));
  for (const v of UNITS) head.append(Object.assign(el('th', '', v), { scope: 'col' }));
  table.append(head);
  const cells = new Map<string, HTMLButtonElement>();
  for (const u of UNITS) {
    const tr = el('tr');
    tr.append(Object.assign(el('th', '', u), { scope: 'row' }));
    for (const v of UNITS) {
      const td = el('td');
      const entry = tableEntry(u, v);
      const b = el('button', 'tvf-cell', entry.product);
      b.type = 'button';
      b.dataset.cell = `${u}${v}`;
      b.setAttribute('aria-label', `${u} times ${v} = ${entry.product}`);
      b.setAttribute('aria-pressed', 'false');
      view.listen(b, 'click', () => select(entry));
      cells.set(`${u}${v}`, b);
      td.append(b);
      tr.append(td);
    }
    table.append(tr);
  }
  const why = el('p', 'tvf-why');
  why.setAttribute('aria-live', 'polite');
  tableBox.append(table, why);

  // The cycle: the axes seen down (1, 1, 1), arrows x → y → z → x fixed, the axes turnable.
  const cycleBox = el('div', 'tvf-cycle-box');
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'tvf-cycle');
  svg.setAttribute('viewBox', `0 0 ${SIZE} ${SIZE}`);
  svg.setAttribute('role', 'img');
  svg.setAttribute(
    'aria-label',
    'The axes x, y, z seen down the diagonal, with arrows x to y to z to x: the cycle i to j to k to i',
  );
  const defs = svgEl('defs', '', svg);
  const marker = svgEl('marker', '', defs);
  marker.id = `tvf-head-${Math.random().toString(36).slice(2, 8)}`;
  for (const [k, v] of Object.entries({
    viewBox: '0 0 10 10',
    refX: '8',
    refY: '5',
    markerWidth: '7',
    markerHeight: '7',
    orient: 'auto-start-reverse',
  })) {
    marker.setAttribute(k, v);
  }
  svgEl('path', 'tvf-head', marker).setAttribute('d', 'M 0 0 L 10 5 L 0 10 z');
  // The arrows x → y → z → x join the axis tips and turn with them.
  const arrows = new Map<string, SVGPathElement>();
  const arrowLabels = new Map<string, SVGTextElement>();
  AXES.forEach((a, n) => {
    const b = AXES[(n + 1) % 3]!;
    const path = svgEl('path', 'tvf-arrow', svg);
    path.setAttribute('marker-end', `url(#${marker.id})`);
    arrows.set(`${a.unit}${b.unit}`, path);
    const t = svgEl('text', 'tvf-arrow-label', svg);
    t.textContent = `${a.unit}${b.unit}=${AXES[(n + 2) % 3]!.unit}`;
    arrowLabels.set(`${a.unit}${b.unit}`, t);
  });
  const drawArrows = (q: ReturnType<typeof A.fromAxisRotationAngle>) => {
    AXES.forEach((a, n) => {
      const b = AXES[(n + 1) % 3]!;
      const from = project(V.scale(A.rotateVector(q, a.v), 1.15));
      const to = project(V.scale(A.rotateVector(q, b.v), 1.15));
      // A bow outward from the centre between two axis tips.
      const mid = { x: (from.x + to.x) / 2, y: (from.y + to.y) / 2 };
      const out = { x: mid.x - SIZE / 2, y: mid.y - SIZE / 2 };
      const len = Math.hypot(out.x, out.y) || 1;
      const ctrl = { x: mid.x + (out.x / len) * 45, y: mid.y + (out.y / len) * 45 };
      const key = `${a.unit}${b.unit}`;
      arrows
        .get(key)!
        .setAttribute(
          'd',
          `M ${from.x.toFixed(1)} ${from.y.toFixed(1)} Q ${ctrl.x.toFixed(1)} ${ctrl.y.toFixed(1)} ${to.x.toFixed(1)} ${to.y.toFixed(1)}`,
        );
      const label = arrowLabels.get(key)!;
      label.setAttribute('x', (ctrl.x - 14).toFixed(1));
      label.setAttribute('y', (ctrl.y + 4).toFixed(1));
    });
  };
  const axisLines = AXES.map((a) => {
    const line = svgEl('line', `tvf-axis tvf-axis-${a.name}`, svg);
    const label = svgEl('text', `tvf-axis-label tvf-axis-${a.name}`, svg);
    label.textContent = `${a.name} (${a.unit})`;
    return { line, label, v: a.v };
  });
  const drawAxes = (turn: number) => {
    const q = A.fromAxisRotationAngle(DIAGONAL, turn);
    drawArrows(q);
    for (const a of axisLines) {
      const o = project(V.ZERO3);
      const tip = project(A.rotateVector(q, a.v));
      a.line.setAttribute('x1', o.x.toFixed(1));
      a.line.setAttribute('y1', o.y.toFixed(1));
      a.line.setAttribute('x2', tip.x.toFixed(1));
      a.line.setAttribute('y2', tip.y.toFixed(1));
      // The label sits beside the axis, on its clockwise side, clear of the line.
      const lab = project(V.scale(A.rotateVector(q, a.v), 0.6));
      const dx = tip.x - o.x;
      const dy = tip.y - o.y;
      const len = Math.hypot(dx, dy) || 1;
      a.label.setAttribute('x', (lab.x - (dy / len) * 16 - 14).toFixed(1));
      a.label.setAttribute('y', (lab.y + (dx / len) * 16 + 4).toFixed(1));
    }
  };
  drawAxes(0);
  const caption = el(
    'p',
    'tvf-cycle-caption',
    'Looking down the diagonal (1, 1, 1): a 120° turn about it takes x to y, y to z and z to x, the same cycle as ij = k, jk = i, ki = j.',
  );
  const turnNote = el('p', 'tvf-turn-note');
  turnNote.setAttribute('aria-live', 'polite');
  const turnButton = el('button', 'scene-button', 'Turn 120° about the diagonal');
  turnButton.type = 'button';
  const turning = animationSlot(view);
  let turns = 0;
  view.listen(turnButton, 'click', () => {
    const duration = view.reducedMotion ? 0 : TURN_SECONDS;
    const from = turns;
    turns = (turns + 1) % 3;
    let t = 0;
    turnNote.textContent = '';
    turning.play((dt) => {
      t += dt;
      const f = duration === 0 ? 1 : Math.min(1, t / duration);
      drawAxes(((2 * Math.PI) / 3) * (from + f * f * (3 - 2 * f)));
      if (f >= 1) {
        const moved = A.rotateVector(
          A.fromAxisRotationAngle(DIAGONAL, (2 * Math.PI) / 3),
          V.X_AXIS,
        );
        const round = (c: number) => String(Math.round(c) + 0);
        turnNote.textContent =
          `Each axis moved one step along the cycle: the turn takes x = (1, 0, 0) to ` +
          `(${[moved.x, moved.y, moved.z].map(round).join(', ')}) = y, y to z and z to x.`;
      }
      return f < 1;
    });
  });
  view.onDispose(turning.stop);
  cycleBox.append(svg, caption, turnButton, turnNote);
  parent.append(tableBox, cycleBox);

  function select(entry: TableEntry): void {
    for (const [key, b] of cells)
      b.setAttribute('aria-pressed', String(key === `${entry.u}${entry.v}`));
    const value = `(${[entry.value.w, entry.value.x, entry.value.y, entry.value.z].map((c) => (c < 0 ? `−${-c}` : String(c))).join(', ')})`;
    why.textContent = `${entry.u}·${entry.v} = ${entry.product}. ${entry.why} (Quaternion product: ${value}.)`;
    for (const [key, path] of arrows) {
      const forward = key === `${entry.u}${entry.v}`;
      const backward = key === `${entry.v}${entry.u}`;
      path.classList.toggle('tvf-arrow-on', forward || backward);
      path.setAttribute('marker-start', backward ? `url(#${marker.id})` : '');
      path.setAttribute('marker-end', backward ? '' : `url(#${marker.id})`);
    }
  }
  select(tableEntry('i', 'j'));
}
