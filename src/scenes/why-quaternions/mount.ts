// Scene "why-quaternions" ("Uniqueness": "more efficient and numerically stable"): a small lab.
// Drift: many small rotations composed as a quaternion and as a 3×3 matrix, in float32 or float64,
// with or without repair, |q| − 1 plotted against the matrix's orthogonality error on a log axis.
// Cost: the multiplies and adds of composing and of rotating a point (counted by running the
// formulas), and a "Time it" button that times both in this browser, in chunks.
import { degToRad, formatNumber } from '../../widgets/numbers';
import * as controls from '../../widgets/controls';
import { onArrowKeys, onDrag, type DragPoint } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { runDrift, sampleAt, type DriftRun, type DriftSettings } from './drift';
import { createDriftPlot } from './plot';
import { operationCounts, type Precision } from './logic';
import { compareTimings, formatTime, timeCases, timedCases, type Timing } from './timing';
import '../../widgets/widgets.css';
import './why-quaternions.css';

/** A time cell before the reader has timed anything: what to do, not a placeholder dash. */
const NOT_YET_TIMED = 'press “Time it”';

export const kind = 'dom';

interface LabState {
  readonly settings: DriftSettings;
  /** The plot's cursor, as a fraction 0..1 of the steps. */
  readonly cursor: number;
  readonly timing: 'idle' | 'running' | 'done';
  readonly timings: readonly Timing[];
  /** How far a timing run is, 0 to 1. */
  readonly progress: number;
}

const STEP_COUNTS = [
  ['1000', '1 000'],
  ['5000', '5 000'],
  ['20000', '20 000'],
] as const;
const PRECISIONS = [
  ['float32', 'float32 (as on a GPU)'],
  ['float64', 'float64 (JS numbers)'],
] as const;
const STEP_ANGLE = degToRad(1);

/** "1.2 × 10⁻⁷" style, for errors; exact zeros say so. */
function sci(x: number): string {
  if (x === 0) return '0 (exact)';
  const e = Math.floor(Math.log10(Math.abs(x)));
  const m = x / 10 ** e;
  const sup = String(e)
    .replace('-', '⁻')
    .replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!);
  return `${formatNumber(m, 2)} × 10${sup}`;
}

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const doc = view.frame.ownerDocument;
  const state = view.keep<LabState>({
    settings: { precision: 'float32', renormalize: false, steps: 5000, stepAngle: STEP_ANGLE },
    cursor: 1,
    timing: 'idle',
    timings: [],
    progress: 0,
  });
  controls.describeViewport(
    view,
    'Drift plot: |q| − 1 of the composed quaternion and the orthogonality error of the composed matrix, against the number of steps, log scale',
    {
      drag: 'Drag across the plot to read the errors after any number of steps.',
      keys: 'Or focus it and use ←/→ (Shift: bigger steps) and Home/End.',
    },
  );

  // The plot, in the viewport.
  const plot = createDriftPlot(view, view.viewport);
  const svg = plot.element;
  view.viewport.classList.add('wq-viewport');
  view.viewport.style.touchAction = 'none';

  // Beside the plot: the readouts at the cursor, then precision and repair; the rest in the fold.
  const atLine = controls.readout(view, view.controls);
  const quatOut = controls.readout(view, view.controls);
  const matOut = controls.readout(view, view.controls);
  const drift = controls.group(
    view,
    view.controls,
    'Compose many 1° turns about the axis (1, 2, 3)',
  );
  const precision = controls.selectControl(view, drift, 'Precision', PRECISIONS, (p: Precision) =>
    state.set((s) => ({ settings: { ...s.settings, precision: p } })),
  );
  const renormRow = doc.createElement('label');
  renormRow.className = 'wq-check';
  const renorm = doc.createElement('input');
  renorm.type = 'checkbox';
  renormRow.append(renorm, ' Repair after every step (q ÷ |q|; Gram–Schmidt on M)');
  drift.append(renormRow);
  view.listen(renorm, 'change', () =>
    state.set((s) => ({ settings: { ...s.settings, renormalize: renorm.checked } })),
  );
  // The run's summary is spoken (and is the plot's name); on screen the readouts above say the same.
  const note = controls.liveNote(view, view.controls);
  note.classList.add('visually-hidden');
  const more = controls.moreControls(view);
  const steps = controls.selectControl(view, more, 'Steps', STEP_COUNTS, (v) =>
    state.set((s) => ({ settings: { ...s.settings, steps: Number(v) } })),
  );

  // Cost: counts (computed once) and live timing.
  const cost = controls.group(view, more, 'Cost of one operation');
  const table = doc.createElement('table');
  table.className = 'wq-table';
  table.innerHTML =
    '<thead><tr><th scope="col">Operation</th><th scope="col">×</th><th scope="col">+/−</th><th scope="col">Time here, per op</th></tr></thead>';
  const body = doc.createElement('tbody');
  const timeCells = new Map<string, HTMLTableCellElement>();
  const counts = operationCounts();
  const ops = new Map<string, number>(counts.map((c) => [c.id, c.muls + c.adds]));
  for (const c of counts) {
    const tr = doc.createElement('tr');
    tr.dataset.op = c.id;
    const th = doc.createElement('th');
    th.scope = 'row';
    th.textContent = c.label;
    const mul = doc.createElement('td');
    mul.textContent = String(c.muls);
    const add = doc.createElement('td');
    add.textContent = String(c.adds);
    const time = doc.createElement('td');
    time.textContent = c.id === 'rotate-quat-sandwich' ? 'not timed' : NOT_YET_TIMED;
    timeCells.set(c.id, time);
    tr.append(th, mul, add, time);
    body.append(tr);
  }
  table.append(body);
  const scroller = doc.createElement('div');
  scroller.className = 'wq-table-scroll';
  scroller.append(table);
  cost.append(scroller);
  let disposed = false;
  const timeButton = controls.button(view, cost, 'Time it', () => {
    if (state.get().timing === 'running') return;
    state.set({ timing: 'running', timings: [], progress: 0 });
    void timeCases(timedCases(), {
      now: () => performance.now(),
      pause: () => new Promise((r) => setTimeout(r, 0)),
      progress: (f) => state.set({ progress: Math.round(f * 20) / 20 }),
      cancelled: () => disposed,
    }).then((timings) => {
      if (!disposed) state.set({ timing: 'done', timings });
    });
  });
  const timeNote = controls.liveNote(view, cost);

  // Input on the plot: drag or arrows move the cursor.
  const moveCursor = (d: number) =>
    state.set((s) => ({ cursor: Math.min(1, Math.max(0, s.cursor + d)) }));
  const cursorAt = (p: DragPoint) => state.set({ cursor: plot.fractionAt(p.x / p.width) });
  onDrag(view, { start: cursorAt, move: (_dx, _dy, p) => cursorAt(p) });
  onArrowKeys(view, ({ dx, shiftKey }) => moveCursor(dx * (shiftKey ? 0.1 : 0.01)));
  view.listen<KeyboardEvent>(view.viewport, 'keydown', (e) => {
    if (e.key === 'Home' || e.key === 'End') {
      e.preventDefault();
      state.set({ cursor: e.key === 'Home' ? 0 : 1 });
    }
  });

  let run: DriftRun | undefined;
  let shown: DriftSettings | undefined;
  const runs = new Map<string, DriftRun>(); // toggling back is instant
  const show = (s: LabState) => {
    if (!run || shown !== s.settings) {
      shown = s.settings;
      const key = JSON.stringify(s.settings);
      run = runs.get(key) ?? runDrift(s.settings);
      runs.set(key, run);
      const qs = run.samples.map((x) => ({ step: x.step, value: x.quatError }));
      const ms = run.samples.map((x) => ({ step: x.step, value: x.matrixError }));
      plot.draw(qs, ms, s.settings.steps);
      const last = run.samples[run.samples.length - 1]!;
      const ratio =
        Math.abs(last.quatError) > 0 ? last.matrixError / Math.abs(last.quatError) : Infinity;
      note.textContent =
        `After ${formatNumber(s.settings.steps, 0)} steps in ${s.settings.precision}` +
        `${s.settings.renormalize ? ', repaired each step' : ', never repaired'}: ` +
        `|q| − 1 = ${sci(last.quatError)}, the matrix's orthogonality error ${sci(last.matrixError)}` +
        (Number.isFinite(ratio) && ratio > 1.5 ? `, ${formatNumber(ratio, 1)} times larger.` : '.');
      svg.setAttribute('aria-label', `Drift plot: ${note.textContent}`);
    }
    const step = Math.round(s.cursor * s.settings.steps);
    const at = sampleAt(run, step);
    plot.cursor(s.settings.steps > 0 ? at.step / s.settings.steps : 0);
    atLine.textContent = `After ${formatNumber(at.step, 0)} steps (${formatNumber(at.step, 0)}° of turn in all):`;
    quatOut.textContent = `quaternion: |q| − 1 = ${sci(at.quatError)}`;
    matOut.textContent = `matrix: max |MᵀM − I| = ${sci(at.matrixError)}, det M − 1 = ${sci(at.determinant - 1)}`;
    view.frame.dataset.quatError = String(at.quatError);
    view.frame.dataset.matrixError = String(at.matrixError);
    precision.show(s.settings.precision);
    steps.show(String(s.settings.steps) as (typeof STEP_COUNTS)[number][0]);
    renorm.checked = s.settings.renormalize;

    timeButton.disabled = s.timing === 'running';
    timeButton.textContent =
      s.timing === 'running' ? 'Timing…' : s.timing === 'done' ? 'Time it again' : 'Time it';
    cost.setAttribute('aria-busy', String(s.timing === 'running'));
    for (const [id, cell] of timeCells) {
      if (id === 'rotate-quat-sandwich') continue;
      const t = s.timings.find((r) => r.id === id);
      const untimed = !t && s.timing !== 'running';
      cell.textContent = t ? formatTime(t.nsPerOp) : untimed ? NOT_YET_TIMED : '…';
      cell.classList.toggle('wq-hint', untimed); // the hint may wrap; times do not
    }
    view.frame.dataset.timing = s.timing;
    const by = (id: string) => s.timings.find((r) => r.id === id);
    const compare = (what: string, quat?: Timing, mat?: Timing) =>
      quat && mat
        ? compareTimings(
            what,
            { nsPerOp: quat.nsPerOp, arithmetic: ops.get(quat.id)! },
            { nsPerOp: mat.nsPerOp, arithmetic: ops.get(mat.id)! },
          )
        : '';
    timeNote.textContent =
      s.timing === 'running'
        ? `Timing… ${formatNumber(s.progress * 100, 0)}% (all four in turn, in short chunks, so the page stays responsive).`
        : s.timing === 'done'
          ? `Measured in this browser. ${compare('Composing', by('compose-quat'), by('compose-matrix'))}` +
            `${compare('Rotating a point', by('rotate-quat-fast'), by('rotate-matrix'))}` +
            'Each time includes the call and the loop; run it again and the numbers move a little.'
          : 'Times are measured here, in this browser, when you press the button. On the plot, errors below 10⁻¹⁷ (and exact zeros) sit on the bottom line.';
  };
  view.watch(state, show);

  return {
    update() {},
    dispose() {
      disposed = true;
    },
  };
}
