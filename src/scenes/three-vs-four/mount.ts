// Scene "three-vs-four" ("Extending to 3-D", "The Fourth Coordinate", "With Quaternions"): a number
// times its conjugate, expanded term by term. With only i and j the terms −bc·ij − bc·ji are left
// over; once ij = k = −ji they cancel; with four coordinates every cross term cancels. Below, under
// "More controls": the i, j, k table (each product with its reason) and the cycle i → j → k → i as
// the axes x → y → z.
import type { MountedScene, SceneView } from '../../host/scene-types';
import { tableAndCycle } from './model';
import { expand, termNote, verdict, type Expansion, type Mode, type Term } from './logic';
import './three-vs-four.css';
import { elementMaker, moreControls } from '../../widgets/controls';

export const kind = 'dom';
/** A full-width picture with the controls below it (see SceneModule.layout). */
export const layout = 'below';

const MODES: readonly { mode: Mode; label: string }[] = [
  { mode: 'three', label: 'a + bi + cj, only i² = j² = −1' },
  { mode: 'three-k', label: 'a + bi + cj, and ij = k = −ji' },
  { mode: 'four', label: 'a + bi + cj + dk (quaternions)' },
];

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const doc = view.frame.ownerDocument;
  const el = elementMaker(doc);
  const state = view.keep<{ mode: Mode }>({ mode: 'three' });
  view.viewport.classList.add('tvf-expansion');

  // The choice of number system.
  const modes = el('fieldset', 'tvf-modes');
  modes.append(el('legend', '', 'Multiply a number by its conjugate, with'));
  const radios = MODES.map(({ mode, label }) => {
    const l = el('label', 'tvf-mode');
    const radio = el('input');
    radio.type = 'radio';
    radio.name = `${view.id}-mode`;
    radio.value = mode;
    l.append(radio, ` ${label}`);
    modes.append(l);
    view.listen(radio, 'change', () => {
      if (radio.checked) state.set({ mode });
    });
    return radio;
  });

  // The expansion: the n × n grid of terms, the collected sum and the verdict.
  const product = el('p', 'tvf-product');
  const grid = el('table', 'tvf-grid');
  const result = el('p', 'tvf-result');
  const said = el('p', 'tvf-verdict');
  said.setAttribute('aria-live', 'polite');
  const legend = el('p', 'tvf-legend');
  legend.innerHTML =
    '<span class="tvf-key tvf-key-cancels">struck out</span> cancels with its opposite · ' +
    '<span class="tvf-key tvf-key-cross">ij, ji terms</span> the cross terms · ' +
    '<span class="tvf-key tvf-key-leftover">highlighted</span> left over';
  const scroller = el('div', 'tvf-grid-scroll');
  scroller.append(grid);
  view.viewport.append(modes, product, scroller, result, said, legend);

  const termCell = (t: Term, terms: readonly Term[]) => {
    const td = el('td', `tvf-term tvf-${t.status}${t.cross ? ' tvf-cross' : ''}`);
    td.dataset.term = `${t.row}${t.col}`;
    td.append(el('span', 'tvf-written', t.written));
    if (t.simplified !== t.written) td.append(el('span', 'tvf-simplified', `= ${t.simplified}`));
    const status = termNote(t, terms);
    td.title = status;
    td.append(el('span', 'tvf-sr', ` (${status})`));
    return td;
  };

  const show = (e: Expansion) => {
    for (const [i, r] of radios.entries()) r.checked = MODES[i]!.mode === e.mode;
    view.frame.dataset.mode = e.mode;
    product.textContent = `${e.left}${e.right} =`;
    const rows: HTMLTableRowElement[] = [];
    const head = el('tr');
    head.append(el('th', 'tvf-corner', '×'));
    for (const f of e.rightFactors) head.append(Object.assign(el('th', '', f), { scope: 'col' }));
    rows.push(head);
    e.factors.forEach((f, row) => {
      const tr = el('tr');
      tr.append(Object.assign(el('th', '', f), { scope: 'row' }));
      for (const t of e.terms.filter((t) => t.row === row)) tr.append(termCell(t, e.terms));
      rows.push(tr);
    });
    grid.replaceChildren(
      el('caption', 'tvf-sr', 'Each term: row factor times column factor'),
      ...rows,
    );
    result.replaceChildren('= ');
    const parts = e.result.split(/ (?=[+−] )/);
    parts.forEach((part, i) => {
      const leftover = e.leftovers.some(
        (l) => part.replace(/^[+−] /, '') === l.replace(/^[+−]/, ''),
      );
      result.append(
        el(
          'span',
          leftover ? 'tvf-result-leftover' : 'tvf-result-term',
          `${i > 0 ? ' ' : ''}${part}`,
        ),
      );
    });
    said.textContent = verdict(e);
  };
  view.watch(state, (s) => show(expand(s.mode)));

  // The table and the cycle, folded under the expansion so that the expansion stays the picture.
  view.controls.classList.add('tvf-controls');
  tableAndCycle(view, moreControls(view));

  return {
    dispose() {
      // listeners, the animation and the subscription are removed by the host
    },
  };
}
