// Where the arcball scene puts its balls, and the ball curves it draws (rubber band, constraint circle),
// in the picture's CSS pixels. Pure: no DOM, no three.js.
import { greatCirclePoint } from '../../math/great-circle';
import { screenToBallInCircle } from '../../math/arcball';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { shownControllers, type ControllerId, type ShowMode } from './logic';

/** One ball on the picture: its controller and its circle (centre and radius in CSS pixels). */
export interface Pane {
  readonly controller: ControllerId;
  readonly cx: number;
  readonly cy: number;
  readonly r: number;
  /** The width of the pane's box (room for its title). */
  readonly w: number;
}

/** Room kept above each ball for its title, and around it (CSS pixels). */
const TITLE_ROOM = 26;
const MARGIN = 10;

/** The largest ball radius for `count` panes of paneWidth × paneHeight each. */
const radiusIn = (paneWidth: number, paneHeight: number): number =>
  Math.min(paneWidth / 2 - MARGIN, (paneHeight - TITLE_ROOM - 2 * MARGIN) / 2);

/**
 * Lays out one ball per shown controller, as large as the picture allows: side by side, or one above
 * the other when that gives bigger balls (a narrow, tall picture).
 */
export function layoutPanes(width: number, height: number, mode: ShowMode): Pane[] {
  const shown = shownControllers(mode);
  const n = shown.length;
  const rowR = radiusIn(width / n, height);
  const columnR = radiusIn(width, height / n);
  const column = columnR > rowR;
  const r = Math.max(8, column ? columnR : rowR);
  const paneWidth = column ? width : width / n;
  const paneHeight = column ? height / n : height;
  return shown.map((controller, i) => ({
    controller,
    cx: column ? width / 2 : paneWidth * (i + 0.5),
    cy:
      (column ? paneHeight * i : 0) +
      TITLE_ROOM +
      MARGIN +
      (paneHeight - TITLE_ROOM - 2 * MARGIN) / 2,
    r,
    w: paneWidth,
  }));
}

/** The pane a press at (x, y) belongs to: the one whose centre is nearest. */
export function paneAt(panes: readonly Pane[], x: number, y: number): Pane | undefined {
  let best: Pane | undefined;
  let bestD = Infinity;
  for (const p of panes) {
    const d = Math.hypot(x - p.cx, y - p.cy);
    if (d < bestD) {
      best = p;
      bestD = d;
    }
  }
  return best;
}

/** A picture point (CSS pixels) on pane's ball: corrected "2D to 3D" mapping, outside → rim. */
export const pointOnBall = (pane: Pane, x: number, y: number): Vec3 =>
  screenToBallInCircle(x, y, pane.cx, pane.cy, pane.r);

/** The picture position of a ball point seen from the front: (cx + r x′, cy − r y′). */
export function ballToScreen(pane: Pane, p: Vec3): { x: number; y: number } {
  return { x: pane.cx + pane.r * p.x, y: pane.cy - pane.r * p.y };
}

/** A polyline as SVG path data, split into the parts on the front (z ≥ 0) and on the back. */
export interface SplitPath {
  readonly front: string;
  readonly back: string;
}

/** SVG path data of ball points, front and back parts apart (the back is drawn dashed). */
export function splitPath(pane: Pane, points: readonly Vec3[]): SplitPath {
  let front = '';
  let back = '';
  let previous: { side: 'front' | 'back'; x: number; y: number } | undefined;
  for (const p of points) {
    const { x, y } = ballToScreen(pane, p);
    const side = p.z >= -1e-9 ? 'front' : 'back';
    const seg = `${x.toFixed(1)} ${y.toFixed(1)}`;
    const continues = previous?.side === side;
    const piece = continues
      ? ` L${seg}`
      : `${previous ? ` M${previous.x.toFixed(1)} ${previous.y.toFixed(1)} L` : 'M'}${seg}`;
    if (side === 'front') front += piece;
    else back += piece;
    previous = { side, x, y };
  }
  return { front: front.trim(), back: back.trim() };
}

/** Points along the great arc from u to v (the rubber band), n + 1 of them. */
export function arcPoints(u: Vec3, v: Vec3, n = 32): Vec3[] {
  const points: Vec3[] = [];
  for (let i = 0; i <= n; i++) points.push(greatCirclePoint(u, v, i / n));
  return points;
}

/** Points around the whole great circle perpendicular to `axis` (a constraint circle), n + 1 of them. */
export function constraintCirclePoints(axis: Vec3, n = 96): Vec3[] {
  const a = V.normalize(axis);
  const b = V.anyPerpendicular(a);
  const c = V.cross(a, b);
  const points: Vec3[] = [];
  for (let i = 0; i <= n; i++) {
    const t = (2 * Math.PI * i) / n;
    points.push(
      V.vec3(
        b.x * Math.cos(t) + c.x * Math.sin(t),
        b.y * Math.cos(t) + c.y * Math.sin(t),
        b.z * Math.cos(t) + c.z * Math.sin(t),
      ),
    );
  }
  return points;
}

/** The cursor's mapping as the readout shows it: x′, y′ before pushing, and whether it was pushed. */
export function mappingOf(
  pane: Pane,
  x: number,
  y: number,
): { xPrime: number; yPrime: number; ball: Vec3; outside: boolean } {
  const xPrime = (x - pane.cx) / pane.r;
  const yPrime = (pane.cy - y) / pane.r;
  return {
    xPrime,
    yPrime,
    ball: pointOnBall(pane, x, y),
    outside: xPrime * xPrime + yPrime * yPrime > 1,
  };
}
