// The quaternion-matrix scene's DOM: the three 4×4 matrices as tables whose entries show their
// formula on hover or focus, the two recoveries side by side, and the error plot (SVG).
import { SVG_NS } from '../../widgets/controls';
import { formatNumber } from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';
import type { Mat4 } from '../../math/mat4';
import type { Quat } from '../../math/quaternion';
import {
  ENTRY_FORMULAS,
  K_MAX,
  LOG_CEIL,
  LOG_FLOOR,
  REFUSE_K,
  errorPath,
  evaluateEntry,
  type Box,
  type ErrorSample,
  type MatrixName,
} from './logic';

const TITLES: Record<MatrixName, string> = { L: 'L(q)', R: 'R(q⁻¹)', LR: 'L(q) R(q⁻¹)' };

/** The matrix tables: `show` writes every entry; hovering or focusing one writes its formula. */
export function buildMatrices(
  view: SceneView,
  parent: HTMLElement,
  current: () => Quat,
): {
  show(ms: Readonly<Record<MatrixName, Mat4>>): void;
} {
  const doc = view.frame.ownerDocument;
  const wrap = doc.createElement('div');
  wrap.className = 'qm-matrices';
  const formula = doc.createElement('p');
  formula.className = 'qm-formula';
  formula.setAttribute('aria-live', 'polite');
  formula.textContent = 'Hover over or focus (Tab) an entry to see its formula.';
  const cells = new Map<MatrixName, HTMLTableCellElement[]>();
  /** The entry whose formula is shown; the line is rewritten whenever q changes. */
  let explained: { name: MatrixName; i: number } | undefined;
  const writeFormula = () => {
    if (!explained) return;
    const { name, i } = explained;
    const value = evaluateEntry(name, i, current());
    formula.textContent = `${TITLES[name]}, row ${Math.floor(i / 4) + 1}, column ${(i % 4) + 1}: ${ENTRY_FORMULAS[name][i]!} = ${formatNumber(value, 6)}`;
  };
  for (const name of ['L', 'R', 'LR'] as const) {
    const table = doc.createElement('table');
    table.className = 'qm-matrix';
    table.dataset.matrix = name;
    const cap = doc.createElement('caption');
    cap.textContent = name === 'LR' ? `${TITLES.LR} =` : TITLES[name];
    table.append(cap);
    const list: HTMLTableCellElement[] = [];
    for (let r = 0; r < 4; r++) {
      const tr = doc.createElement('tr');
      for (let c = 0; c < 4; c++) {
        const td = doc.createElement('td');
        td.tabIndex = 0;
        td.dataset.index = String(4 * r + c);
        td.setAttribute(
          'aria-label',
          `${TITLES[name]} row ${r + 1} column ${c + 1}: ${ENTRY_FORMULAS[name][4 * r + c]}`,
        );
        tr.append(td);
        list.push(td);
      }
      table.append(tr);
    }
    cells.set(name, list);
    wrap.append(table);
    const explain = (e: Event) => {
      const td = (e.target as HTMLElement).closest<HTMLTableCellElement>('td');
      if (!td || !table.contains(td)) return;
      explained = { name, i: Number(td.dataset.index) };
      writeFormula();
    };
    view.listen(table, 'pointerover', explain);
    view.listen(table, 'focusin', explain);
  }
  parent.append(wrap, formula);
  return {
    show(ms) {
      for (const [name, list] of cells) {
        const m = ms[name];
        list.forEach((td, i) => {
          const text = formatNumber(m[i]!, 3);
          if (td.textContent !== text) td.textContent = text;
          td.dataset.value = String(m[i]);
        });
      }
      writeFormula();
    },
  };
}

/** One recovery box: a title and its lines. */
export function recoveryBox(
  parent: HTMLElement,
  title: string,
  method: string,
): { lines: HTMLElement } {
  const doc = parent.ownerDocument;
  const section = doc.createElement('section');
  section.dataset.method = method;
  const h = doc.createElement('h4');
  h.textContent = title;
  const lines = doc.createElement('div');
  section.append(h, lines);
  parent.append(section);
  return { lines };
}

const BOX: Box = { left: 44, top: 10, width: 300, height: 130 };

/** The error plot: log10 error of both methods against k (w = 10^−k); the refused zone is shaded. */
export function buildPlot(parent: HTMLElement): {
  show(samples: readonly ErrorSample[], k: number): void;
} {
  const doc = parent.ownerDocument;
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'qm-plot');
  svg.setAttribute('viewBox', '0 0 360 190');
  svg.setAttribute('role', 'img');
  svg.setAttribute(
    'aria-label',
    'Error of each recovery against closeness to 180°: the trace formula’s error grows as w shrinks, ' +
      'the robust method’s stays at rounding level; below w = 10⁻⁶ the trace formula refuses.',
  );
  const add = (name: string, attrs: Record<string, string | number>, text?: string) => {
    const e = doc.createElementNS(SVG_NS, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
    if (text !== undefined) e.textContent = text;
    svg.append(e);
    return e;
  };
  const xOf = (k: number) => BOX.left + (k / K_MAX) * BOX.width;
  const yOf = (lg: number) => BOX.top + ((LOG_CEIL - lg) / (LOG_CEIL - LOG_FLOOR)) * BOX.height;
  add('rect', {
    class: 'refused',
    x: xOf(REFUSE_K),
    y: BOX.top,
    width: xOf(K_MAX) - xOf(REFUSE_K),
    height: BOX.height,
  });
  // Three short lines, centred in the shaded zone, so they fit it at the plot's text size.
  const zoneMiddle = (xOf(REFUSE_K) + xOf(K_MAX)) / 2;
  ['trace formula', 'refuses:', 'w < 10⁻⁶'].forEach((line, i) =>
    add('text', { x: zoneMiddle, y: BOX.top + 16 + 15 * i, 'text-anchor': 'middle' }, line),
  );
  const sup = (n: number) =>
    String(n)
      .replace('-', '⁻')
      .replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!);
  for (const lg of [-16, -12, -8, -4]) {
    add('line', {
      class: 'grid',
      x1: BOX.left,
      x2: BOX.left + BOX.width,
      y1: yOf(lg),
      y2: yOf(lg),
    });
    add('text', { x: BOX.left - 4, y: yOf(lg) + 4, 'text-anchor': 'end' }, `10${sup(lg)}`);
  }
  for (let k = 0; k <= K_MAX; k += 3) {
    // The last label ends at the plot's right edge rather than running past it.
    const anchor =
      k + 3 > K_MAX ? { x: 355, 'text-anchor': 'end' } : { x: xOf(k), 'text-anchor': 'middle' };
    add('text', { ...anchor, y: BOX.top + BOX.height + 14 }, k === 0 ? 'w = 1' : `10${sup(-k)}`);
  }
  add(
    'text',
    { x: BOX.left + BOX.width / 2, y: 184, 'text-anchor': 'middle' },
    'w → 0 (rotation → 180°)',
  );
  add('line', {
    class: 'axis-line',
    x1: BOX.left,
    x2: BOX.left,
    y1: BOX.top,
    y2: BOX.top + BOX.height,
  });
  add('line', {
    class: 'axis-line',
    x1: BOX.left,
    x2: BOX.left + BOX.width,
    y1: BOX.top + BOX.height,
    y2: BOX.top + BOX.height,
  });
  parent.append(svg);
  const trace = add('path', { class: 'trace' });
  const robust = add('path', { class: 'robust' });
  const marker = add('line', { class: 'marker', y1: BOX.top, y2: BOX.top + BOX.height });
  add('text', { x: BOX.left + 6, y: yOf(-3), class: 'trace-label' }, '— trace formula');
  add('text', { x: BOX.left + 6, y: yOf(-4.6), class: 'robust-label' }, '— robust');
  return {
    show(samples, k) {
      trace.setAttribute('d', errorPath(samples, 'trace', BOX));
      robust.setAttribute('d', errorPath(samples, 'robust', BOX));
      marker.setAttribute('x1', String(xOf(k)));
      marker.setAttribute('x2', String(xOf(k)));
    },
  };
}
