// Pieces of the keyframe scene's panel: the timeline's scrub row (a range of t with its value
// beside it) and a keyframe's three angle controls. Listeners go through view.listen.
import type { EulerAngles } from '../../math/euler';
import { slider, type Slider } from '../../widgets/slider';
import { group } from '../../widgets/controls';
import { radToDeg } from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';

/** The scrub row of "Keyframe Interpolation": t in thousandths, with the <output> showing it. */
export const timeScrub = (
  view: SceneView,
  parent: HTMLElement,
  onInput: (t: number) => void,
): Slider =>
  slider(view, parent, {
    label: 'Time',
    min: 0,
    max: 1000,
    className: 'scene-timeline',
    onInput: (v) => onInput(v / 1000),
  });

/** A keyframe's pitch, yaw and roll controls ("Keyframe Interpolation"). */
export type KeyframeControls = Record<keyof EulerAngles, Slider>;

/** Builds a keyframe's three angle controls in a group in `parent`; `onAngle` gets the axis and degrees. */
export function keyframeControls(
  view: SceneView,
  parent: HTMLElement,
  which: 'start' | 'end',
  legend: string,
  onAngle: (axis: keyof EulerAngles, degrees: number) => void,
): KeyframeControls {
  const fs = group(view, parent, legend);
  fs.classList.add('scene-study'); // the presets set the keyframes on a projector
  const angle = (axis: keyof EulerAngles, label: string): Slider =>
    slider(view, fs, {
      beside: 'degrees',
      label: `${label} ${which}`,
      min: -360,
      max: 360,
      onInput: (d) => onAngle(axis, d),
    });
  return { x: angle('x', 'Pitch'), y: angle('y', 'Yaw'), z: angle('z', 'Roll') };
}

/** Shows a keyframe's angles (radians) in its controls, in degrees to one decimal. */
export function showKeyframe(controls: KeyframeControls, angles: EulerAngles): void {
  for (const axis of ['x', 'y', 'z'] as const)
    controls[axis].show(Math.round(radToDeg(angles[axis]) * 10) / 10);
}
