// The interpolation scene's controls (DOM): at the picture the n and t sliders, Play and the method;
// folded (`more`) the presets, which keyframe a drag turns, the way round and the legend. Built once; `show` sets them from the
// state, and the handlers are the only way they change it. Listeners go through view.listen.
import { button, readout, selectControl, buttonRow } from '../../widgets/controls';
import { formatNumber } from '../../widgets/numbers';
import { slider } from '../../widgets/slider';
import type { SceneView } from '../../host/scene-types';
import { MAX_STEPS, PRESETS, type Arc, type Keys, type Method } from './logic';
import { METHODS } from './readouts';

const ARCS = [
  ['short', 'short: q₁ with q₀·q₁ ≥ 0'],
  ['long', 'long: −q₁, q₀·q₁ < 0'],
] as const;
const TURNING = [
  ['end', 'end orientation q₁'],
  ['start', 'start orientation q₀'],
] as const;

/** Which keyframe a drag on the picture turns. */
export type Turning = (typeof TURNING)[number][0];

/** What the controls show. */
export interface ControlsState {
  readonly n: number;
  readonly t: number;
  readonly method: Method;
  readonly arc: Arc;
  readonly turning: Turning;
  readonly playing: boolean;
}

/** What the controls ask of the scene. */
export interface ControlHandlers {
  preset(keys: Keys): void;
  turning(turning: Turning): void;
  n(n: number): void;
  t(t: number): void;
  togglePlay(): void;
  method(method: Method): void;
  arc(arc: Arc): void;
}

/**
 * Builds the first controls into view.controls and the rest into `more` (the fold, which the
 * readouts also fill: see buildReadouts); returns `show`, which sets them from the state.
 */
export function buildControls(
  view: SceneView,
  more: HTMLElement,
  on: ControlHandlers,
): { show(s: ControlsState): void } {
  const n = slider(view, view.controls, {
    label: 'Steps n',
    min: 1,
    max: MAX_STEPS,
    className: 'ip-range',
    onInput: on.n,
  });
  const t = slider(view, view.controls, {
    label: 'Time t',
    min: 0,
    max: 1000,
    className: 'ip-range',
    onInput: (v) => on.t(v / 1000),
  });
  const play = button(view, buttonRow(view), 'Play', on.togglePlay);
  const method = selectControl(view, view.controls, 'Method', METHODS, on.method);
  const presets = buttonRow(view, more);
  for (const p of PRESETS) button(view, presets, p.label, () => on.preset(p.keys));
  const turning = selectControl(view, more, 'Drag turns', TURNING, on.turning);
  const arc = selectControl(view, more, 'Way round', ARCS, on.arc);
  readout(view, more, 'ip-legend').textContent =
    'Small aeroplanes: grey the start q₀, blue the steps r q₀, r² q₀, …, green the end rⁿ q₀ = q₁. ' +
    'Blue line: the nose on slerp’s great circle; orange line and dots: the chosen method at t = 0, 1/n, …, 1. ' +
    'For any method but slerp, a see-through aeroplane flies slerp at the same t, so the two race.';
  return {
    show(s) {
      n.show(s.n, `n = ${s.n}`);
      t.show(Math.round(s.t * 1000), `t = ${formatNumber(s.t, 2)}`);
      play.textContent = s.playing ? 'Pause' : 'Play';
      play.setAttribute('aria-pressed', String(s.playing));
      method.show(s.method);
      arc.show(s.arc);
      turning.show(s.turning);
    },
  };
}
