// Scene "hypersphere" ("Spherical Interpolation"): the unit quaternions flattened into space by the
// stereographic projection from the pole −1 (or +1): q and −q, the grid of great circles (lines
// through the pole, circles elsewhere), the great circle of turns about one axis, slerp the short
// and the long way, and an arcball drag's path, all from the shared path (shared/path-state.ts).
// A link ?s3=q₀;q₁ opens it on a slerp between another scene's quaternions (url-state.ts).
import { PerspectiveCamera } from 'three';
import type { Pole } from '../../math/hypersphere';
import * as Q from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import type { MountedScene, SceneView } from '../../host/scene-types';
import {
  caption,
  describeViewport,
  moreControls,
  readout,
  selectControl,
} from '../../widgets/controls';
import { degToRad, formatNumber, radToDeg } from '../../widgets/numbers';
import { onDrag } from '../../widgets/picture-input';
import type { OrbitPose } from '../shared/orbit-camera';
import { PATH_HINT, pathControls } from '../shared/path-controls';
import { PATH_START, endSign, pathEnd, turnedDegrees } from '../shared/path-state';
import { createLabels } from '../shared/shapes';
import { applyPose } from '../shared/three-adapter';
import { AWAY, MAP_RADIUS, distance4, framingDistance, gridRuns, s3Figure } from './logic';
import { buildS3Model } from './model';
import { buildReadouts, type HypersphereState } from './readouts';
import { readUrlState } from '../shared/s3-url-state';
import '../shared/labels.css';
import './hypersphere.css';

export const kind = 'webgl';
/** The picture with its controls beside it (as frame.ts): the picture is the biggest thing here. */
export const layout = 'beside';

/** The fixed camera (a drag on the picture is the shared arcball drag, not the view). */
const POSE: Omit<OrbitPose, 'distance'> = {
  yaw: degToRad(32),
  elevation: degToRad(20),
  target: V.ZERO3,
  fov: degToRad(30),
};

/** The state at the start: the shared path's start, seen from −1, no drag yet. */
export const START: HypersphereState = {
  ...PATH_START,
  pole: -1,
  dragFrom: undefined,
  dragAway: false,
};

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const win = view.frame.ownerDocument.defaultView;
  const link = readUrlState(win?.location.search ?? '');
  const store = view.keep<HypersphereState>(
    link.kind === 'ok'
      ? {
          ...START,
          mode: 'slerp',
          from: link.from,
          to: link.to,
          // The way whose end is q₁ as the link wrote it (pathAt's short way ends at the nearer ±q₁).
          way: Q.dot(link.from, link.to) >= 0 ? 'short' : 'long',
          t: 0.5,
        }
      : START,
  );
  const model = buildS3Model();
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 200);
  const labels = createLabels(view.viewport, 's3-labels');

  describeViewport(
    view,
    'Unit quaternions projected stereographically into space: q, −q, the grid of great circles and the path',
    PATH_HINT,
  );
  const linkNote = readout(view, view.controls, 'scene-note s3-link-note');
  linkNote.setAttribute('role', 'status');
  linkNote.textContent = link.kind === 'bad' ? link.message : link.kind === 'ok' ? link.note : '';
  linkNote.hidden = linkNote.textContent === '';
  view.controls.prepend(linkNote); // first, where the reader looks for what the link did

  // At the picture: the turn (or the slerp), q and −q, the note; the pole, which path, the colours'
  // legend and the map's formula wait in the fold. The angle so far sits on the picture.
  const onPicture = caption(view, '', 'left');
  const more = moreControls(view);
  const pole = selectControl<'-1' | '1'>(
    view,
    more,
    'Project from',
    [
      ['-1', 'the pole −1 (1 at the centre)'],
      ['1', 'the pole +1 (−1 at the centre)'],
    ],
    (p) => store.set({ pole: Number(p) as Pole }),
  );
  const path = pathControls(view, store, view.controls, more);
  // Where each drag began, for "the path has come back to its start" (after the shared drag's start).
  onDrag(view, {
    start() {
      store.set({ dragFrom: pathEnd(store.get()), dragAway: false });
    },
    move() {
      const s = store.get();
      if (!s.dragAway && s.dragFrom && distance4(pathEnd(s), s.dragFrom) > AWAY)
        store.set({ dragAway: true });
    },
  });
  const legend = readout(view, more, 'scene-readout s3-legend');
  legend.textContent =
    'Grey: great circles of S³ — the lines pass through the pole, the circles miss it. ' +
    'Purple: every turn about the axis. Orange: slerp from q₀ to q₁, the way taken strong. ' +
    'Crimson: the path so far. Blue: q; red: −q.';
  const readouts = buildReadouts(view, view.controls, more);
  view.controls.append(more.parentElement!); // the fold goes last

  view.watch(store, (s) => {
    pole.show(String(s.pole) as '-1' | '1');
    path.show(s);
    readouts.show(s, s3Figure(s, s.pole));
    const sign = endSign(s);
    onPicture.textContent = `turned ${formatNumber(turnedDegrees(s), 1)}° · q ${sign ? `= ${sign}` : '≠ ±1'}`;
  });

  let gridPole: Pole | undefined;
  return {
    scene: model.scene,
    camera,
    update() {
      const s = store.get();
      const pose = { ...POSE, distance: framingDistance(MAP_RADIUS, POSE.fov, camera.aspect) };
      applyPose(camera, pose);
      const put = (key: string, text: string, at: Vec3 | undefined, cls: string, dy = -14) => {
        const el = labels.label(key, text, cls);
        if (!at) return void (el.hidden = true);
        labels.place(key, at, pose, view.viewport.clientWidth, view.viewport.clientHeight, 0, dy);
      };
      if (gridPole !== s.pole) {
        const grid = gridRuns(s.pole);
        model.setGrid(
          grid.filter((c) => c.line).flatMap((c) => c.runs),
          grid.filter((c) => !c.line).flatMap((c) => c.runs),
        );
        gridPole = s.pole;
      }
      const f = s3Figure(s, s.pole);
      model.setFigure(f);
      put('centre', s.pole === -1 ? '1' : '−1', V.ZERO3, 'lbl-centre', 14);
      for (const [key, at] of [
        ['i', V.X_AXIS],
        ['j', V.Y_AXIS],
        ['k', V.Z_AXIS],
      ] as const)
        put(key, key, V.scale(at, 1.12), 'lbl-unit', 0);
      put('q', 'q', f.qAt.onMap ? f.qAt.p : undefined, 'lbl-q');
      put('minus-q', '−q', f.minusQAt.onMap ? f.minusQAt.p : undefined, 'lbl-minus-q');
      const end = (m: (typeof f)['qAt'] | undefined) => (m?.onMap ? m.p : undefined);
      put('q0', 'q₀', end(f.ends?.q0), 'lbl-end', 14);
      const named = f.ends?.endIsTo ?? true;
      put('q1', named ? 'q₁' : '−q₁', end(f.ends?.end), 'lbl-end', 14);
      // The other way's end, unless that way has no length (q₁ = −q₀: its end is q₀ itself).
      const [q0At, otherAt] = [end(f.ends?.q0), end(f.ends?.otherEnd)];
      const apart = !q0At || !otherAt || V.length(V.subtract(q0At, otherAt)) > 1e-9;
      put('other', named ? '−q₁' : 'q₁', apart ? otherAt : undefined, 'lbl-end', 14);
    },
    dispose() {
      labels.element.remove(); // the graph, listeners and the store subscription: freed by the host
    },
  };
}
