// The conventions scene's folded panels: copy the rotation into every tool, compare two tools side
// by side, the Euler angles in any of the 12 sequences, and the three checks that fix a convention.
// Each is built once; `show` writes the current rotation into it.
import {
  EULER_SEQUENCES,
  isProperEuler,
  type EulerFrame,
  type EulerSequence,
} from '../../math/euler';
import type { Quat } from '../../math/quaternion';
import type { SceneView } from '../../host/scene-types';
import { writeClipboard } from '../../widgets/clipboard';
import { button, buttonRow, disclosure, elementMaker, selectControl } from '../../widgets/controls';
import { copyAllText, copyOut } from './copy-out';
import { checkRow, eulerText, toolColumn, type AngleUnit, type ToolColumn } from './logic';
import { TOOLS, type ToolId } from './tools';

/** The panels' share of the scene's state. */
export interface PanelsView {
  readonly q: Quat;
  readonly convertAxes: boolean;
  readonly toolA: ToolId;
  readonly toolB: ToolId;
  readonly sequence: EulerSequence;
  readonly frame: EulerFrame;
  readonly unit: AngleUnit;
  /** True while the box holds no agreed rotation: what is copied is the last one read. */
  readonly stale: boolean;
}

/** What the panels ask of the scene. */
export interface PanelsActions {
  set(patch: Partial<PanelsView>): void;
}

/** The mounted panels. */
export interface Panels {
  show(v: PanelsView): void;
}

const TOOL_OPTIONS = TOOLS.map((t) => [t.id, t.name] as const);
const COLUMN_ROWS: readonly (readonly [keyof ToolColumn, string])[] = [
  ['syntax', 'writes'],
  ['numbers', 'this rotation'],
  ['order', 'order'],
  ['rule', 'product'],
  ['sense', 'sense'],
  ['axes', 'axes'],
  ['euler', 'Euler angles'],
];

/** Builds the four folded panels into `parent`. */
export function buildPanels(view: SceneView, parent: HTMLElement, act: PanelsActions): Panels {
  const doc = view.frame.ownerDocument;
  const el = elementMaker(doc);

  // 1. Copy out: the one click stays in sight; the lines it copies, and their axes, fold away.
  const copyButtons = buttonRow(view, parent);
  const copyNote = el('p', 'scene-note conventions-copy-note');
  copyNote.setAttribute('aria-live', 'polite');
  copyNote.hidden = true;
  parent.append(copyNote);
  const copyBody = disclosure(view, parent, 'What it copies: the line for each tool');
  const axesRow = el('label', 'conventions-check');
  const axesBox = el('input');
  axesBox.type = 'checkbox';
  axesRow.append(
    axesBox,
    doc.createTextNode(
      ' Turn it into each tool’s own axes (Unity, ROS and Blender differ from three.js)',
    ),
  );
  view.listen(axesBox, 'change', () => act.set({ convertAxes: axesBox.checked }));
  let current: PanelsView | undefined;
  const copy = async (text: string, what: string) => {
    const copied = await writeClipboard(doc, text);
    copyNote.hidden = false;
    copyNote.textContent = copied
      ? `Copied ${what}.`
      : 'The clipboard refused: open “What it copies” below, select the lines and copy them.';
  };
  button(view, copyButtons, 'Copy it for every tool', () => {
    if (!current) return;
    const what = current.stale
      ? 'the last rotation read (not the box’s text, which holds none yet)'
      : 'the rotation in every tool’s syntax';
    void copy(copyAllText(current.q, current), what);
  });
  const copyList = el('dl', 'conventions-copy-list');
  copyBody.append(axesRow, copyList);

  // 2. Two tools side by side.
  const compareBody = disclosure(view, parent, 'Compare two tools side by side');
  const pickers = el('div', 'conventions-pickers');
  compareBody.append(pickers);
  const pickA = selectControl(view, pickers, 'Left', TOOL_OPTIONS, (id) => act.set({ toolA: id }));
  const pickB = selectControl(view, pickers, 'Right', TOOL_OPTIONS, (id) => act.set({ toolB: id }));
  const table = el('table', 'conventions-compare');
  const head = el('tr');
  const [thBlank, thA, thB] = [el('th'), el('th'), el('th')];
  thA.scope = thB.scope = 'col';
  head.append(thBlank, thA, thB);
  table.append(el('thead'), el('tbody'));
  table.tHead!.append(head);
  const cells = COLUMN_ROWS.map(([, name]) => {
    const tr = el('tr');
    const th = el('th', '', name);
    th.scope = 'row';
    const [a, b] = [el('td'), el('td')];
    tr.append(th, a, b);
    table.tBodies[0]!.append(tr);
    return [a, b] as const;
  });
  compareBody.append(table);

  // 3. Euler angles in any sequence.
  const eulerBody = disclosure(view, parent, 'Euler angles in any of the 12 orders');
  const eulerPickers = el('div', 'conventions-pickers');
  eulerBody.append(eulerPickers);
  const seqOptions = EULER_SEQUENCES.map(
    (s) => [s, `${s}${isProperEuler(s) ? ' (proper Euler)' : ' (Tait–Bryan)'}`] as const,
  );
  const pickSeq = selectControl(view, eulerPickers, 'Order', seqOptions, (s) =>
    act.set({ sequence: s }),
  );
  const pickFrame = selectControl(
    view,
    eulerPickers,
    'Axes',
    [
      ['intrinsic', 'intrinsic: about the turned axes'],
      ['extrinsic', 'extrinsic: about the fixed axes'],
    ],
    (f) => act.set({ frame: f }),
  );
  const pickUnit = selectControl(
    view,
    eulerPickers,
    'Unit',
    [
      ['degrees', 'degrees'],
      ['radians', 'radians'],
    ],
    (u) => act.set({ unit: u }),
  );
  const eulerLine = el('p', 'scene-readout conventions-euler');
  const eulerNote = el('p', 'scene-note');
  eulerBody.append(eulerLine, eulerNote);

  // 4. The checks that fix a convention.
  const checksBody = disclosure(view, parent, 'Three checks that tell conventions apart');
  checksBody.append(
    el(
      'p',
      '',
      'Run these in your tool. Does i·j give k? Build its quaternion for 90° about its own z and apply it to x̂: where does x̂ go? Does q move the point, or turn the axes?',
    ),
  );
  const checks = el('table', 'conventions-checks');
  const checksHead = el('tr');
  for (const h of ['', 'i·j', '90° about its z, applied to its x̂', 'q moves']) {
    const th = el('th', '', h);
    th.scope = 'col';
    checksHead.append(th);
  }
  checks.append(el('thead'), el('tbody'));
  checks.tHead!.append(checksHead);
  for (const t of TOOLS) {
    const r = checkRow(t.id);
    const tr = el('tr');
    const th = el('th', '', r.name);
    th.scope = 'row';
    const moves = r.sense === 'active' ? 'the point (active)' : 'the axes (passive)';
    const turned = `${r.xAfter}, ${r.turn} seen from its +z`;
    tr.append(th, el('td', '', r.ij), el('td', '', turned), el('td', '', moves));
    checks.tBodies[0]!.append(tr);
  }
  checksBody.append(checks);

  return {
    show(v) {
      current = v;
      axesBox.checked = v.convertAxes;
      copyList.replaceChildren(
        ...copyOut(v.q, v).flatMap((line) => {
          const dt = el('dt', '', line.label);
          const dd = el('dd');
          dd.append(el('code', '', line.text));
          return [dt, dd];
        }),
      );
      pickA.show(v.toolA);
      pickB.show(v.toolB);
      const [a, b] = [
        toolColumn(v.q, v.toolA, v.convertAxes),
        toolColumn(v.q, v.toolB, v.convertAxes),
      ];
      thA.textContent = a.name;
      thB.textContent = b.name;
      COLUMN_ROWS.forEach(([key], i) => {
        cells[i]![0].textContent = a[key];
        cells[i]![1].textContent = b[key];
      });
      pickSeq.show(v.sequence);
      pickFrame.show(v.frame);
      pickUnit.show(v.unit);
      const e = eulerText(v.q, v.sequence, v.frame, v.unit);
      eulerLine.textContent = `${v.frame} ${v.sequence}, in the lecture’s axes: ${e.text}`;
      eulerNote.textContent = e.lockNote ?? '';
      eulerNote.hidden = e.lockNote === null;
    },
  };
}
