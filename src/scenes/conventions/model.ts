// The conventions scene's picture: the aeroplane turned by the pasted rotation (grey outline: at
// rest), the rotation's axis, and two small sets of axes to compare, the lecture's (three.js's:
// x right, y up, z toward you, right-handed) and the chosen tool's, drawn in the same world.
import * as THREE from 'three';
import { vectorFromFrame, type AxisFrame } from '../../math/conventions';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { buildAeroplane, buildAeroplaneOutline } from '../shared/aeroplane';
import { litScene } from '../shared/lights';
import type { OrbitPose } from '../shared/orbit-camera';
import { buildArrow, createLabels, type Arrow, type Labels } from '../shared/shapes';
import { setOrientation } from '../shared/three-adapter';

/** The camera: a little to the right and above, so that z (toward you) shows as a slant. */
export const CONVENTIONS_POSE: OrbitPose = {
  yaw: (28 * Math.PI) / 180,
  elevation: (18 * Math.PI) / 180,
  distance: 9,
  target: V.vec3(0, -0.2, 0),
  fov: (34 * Math.PI) / 180,
};

/** Where the two small sets of axes stand, left and right of the aeroplane, and their length. */
const LECTURE_AXES_AT = V.vec3(-2.4, -1.3, 0);
const TOOL_AXES_AT = V.vec3(2.3, -1.3, 0);
const AXIS_LENGTH = 0.9;
const AXIS_COLOURS = [0xc62828, 0x2e7d32, 0x1f4fd1] as const;
const AXIS_CLASSES = ['lbl-x', 'lbl-y', 'lbl-z'] as const;
const NAMES = ['x', 'y', 'z'] as const;
const BASIS = [V.X_AXIS, V.Y_AXIS, V.Z_AXIS] as const;

/** What the picture shows: the rotation, its axis, and the tool whose axes stand beside the lecture's. */
export interface ConventionsPicture {
  readonly q: Quat;
  readonly axis: Vec3;
  readonly angleDegrees: number;
  readonly toolName: string;
  /** The tool's axes, or null when the rotation was read in the lecture's own (no second set). */
  readonly toolFrame: AxisFrame | null;
  readonly toolHanded: 'right' | 'left';
}

/** The scene graph and the labels over it; `place` draws a picture, `dispose` frees the labels. */
export interface ConventionsModel {
  readonly scene: THREE.Scene;
  place(p: ConventionsPicture, pose: OrbitPose, width: number, height: number): void;
  dispose(): void;
}

/** Three arrows from one point: a set of axes. */
function buildAxes(scene: THREE.Scene): Arrow[] {
  return AXIS_COLOURS.map((colour) => {
    const a = buildArrow(colour, 0.03);
    scene.add(a.group);
    return a;
  });
}

/** Builds the picture into a lit scene, with its labels in the viewport. */
export function buildConventionsModel(viewport: HTMLElement): ConventionsModel {
  const scene = litScene({ x: -3, y: 6, z: 5 }, 1.5);
  const plane = buildAeroplane();
  const rest = buildAeroplaneOutline(0x9aa3b2);
  const axisArrow = buildArrow(0xc2185b, 0.02);
  scene.add(plane, rest, axisArrow.group);
  const lectureAxes = buildAxes(scene);
  const toolAxes = buildAxes(scene);
  const labels: Labels = createLabels(viewport, 'conventions-labels');

  return {
    scene,
    place(p, pose, width, height) {
      const put = (key: string, text: string, at: Vec3, cls: string): void => {
        labels.label(key, text, cls);
        labels.place(key, at, pose, width, height);
      };
      setOrientation(plane, p.q);
      const turned = p.angleDegrees > 0.05;
      axisArrow.set(V.scale(p.axis, -1.9), V.scale(p.axis, 1.9));
      axisArrow.group.visible = turned;
      labels.label('axis', `axis, ${p.angleDegrees.toFixed(1)}°`, 'lbl-turn').hidden = !turned;
      if (turned) labels.place('axis', V.scale(p.axis, 2.2), pose, width, height, 0, -14);
      for (let i = 0; i < 3; i++) {
        const lectureDir = V.scale(BASIS[i]!, AXIS_LENGTH);
        lectureAxes[i]!.set(LECTURE_AXES_AT, V.add(LECTURE_AXES_AT, lectureDir));
        const tip = (at: Vec3, d: Vec3) => V.add(at, V.scale(d, 1.25));
        put(`l${i}`, NAMES[i]!, tip(LECTURE_AXES_AT, lectureDir), AXIS_CLASSES[i]!);
        toolAxes[i]!.group.visible = p.toolFrame !== null;
        if (p.toolFrame === null) {
          labels.label(`t${i}`, NAMES[i]!, AXIS_CLASSES[i]!).hidden = true;
          continue;
        }
        const toolDir = V.scale(vectorFromFrame(BASIS[i]!, p.toolFrame), AXIS_LENGTH);
        toolAxes[i]!.set(TOOL_AXES_AT, V.add(TOOL_AXES_AT, toolDir));
        put(`t${i}`, NAMES[i]!, tip(TOOL_AXES_AT, toolDir), AXIS_CLASSES[i]!);
      }
      const below = V.vec3(0, -0.75, 0);
      put('lname', 'lecture: right-handed', V.add(LECTURE_AXES_AT, below), 'lbl-frame');
      const name = `${p.toolName}: ${p.toolHanded}-handed`;
      if (p.toolFrame === null) labels.label('tname', name, 'lbl-frame').hidden = true;
      else put('tname', name, V.add(TOOL_AXES_AT, below), 'lbl-frame');
    },
    dispose() {
      labels.element.remove();
    },
  };
}
