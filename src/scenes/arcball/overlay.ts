// The arcball scene's 2D layer over the picture (SVG): each ball's circle and title, and during a drag
// the start point u, the current point v, the rubber band between them, θ, the constraint circle, and
// where the cursor is when it has left the ball. Decorative for screen readers (the readouts say it).
import { SVG_NS, svgMaker } from '../../widgets/controls';
import { formatDegrees } from '../../widgets/numbers';
import type { Vec3 } from '../../math/vec3';
import { arcPoints, ballToScreen, constraintCirclePoints, splitPath, type Pane } from './layout';
import type { ControllerId } from './logic';
import { CONTROLLER_NAMES } from './readouts';

/** What one ball shows during a drag (points in ball coordinates). */
export interface BallMarks {
  readonly u: Vec3;
  readonly v: Vec3;
  readonly theta: number;
  readonly axis: Vec3 | undefined;
  /** The cursor in picture pixels, when it is off the ball (then v sits on the rim). */
  readonly cursorOff: { x: number; y: number } | undefined;
}

/** One ball's SVG parts. */
interface BallParts {
  group: SVGGElement;
  title: SVGTextElement;
  circle: SVGCircleElement;
  constraintFront: SVGPathElement;
  constraintBack: SVGPathElement;
  band: SVGPathElement;
  bandBack: SVGPathElement;
  leash: SVGLineElement;
  u: SVGCircleElement;
  v: SVGCircleElement;
  uLabel: SVGTextElement;
  vLabel: SVGTextElement;
  theta: SVGTextElement;
}

/** The overlay: `draw` puts every ball's marks in place; nothing here changes state. */
export interface Overlay {
  readonly element: SVGSVGElement;
  draw(
    width: number,
    height: number,
    panes: readonly Pane[],
    marks: Partial<Record<ControllerId, BallMarks>>,
  ): void;
}

function setAttrs(e: Element, attrs: Record<string, string | number>): void {
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
}

/** Builds the overlay inside `parent` (the picture). */
export function createOverlay(parent: HTMLElement): Overlay {
  const doc = parent.ownerDocument;
  const el = svgMaker(doc);
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'arcball-overlay');
  svg.setAttribute('aria-hidden', 'true');
  parent.append(svg);
  const parts = {} as Record<ControllerId, BallParts>;
  for (const c of ['follow', 'shoemake'] as const) {
    const group = el('g', `arcball-ball arcball-ball-${c}`, svg);
    parts[c] = {
      group,
      title: el('text', 'arcball-title', group),
      circle: el('circle', 'arcball-circle', group),
      constraintBack: el('path', 'arcball-constraint arcball-back', group),
      constraintFront: el('path', 'arcball-constraint', group),
      bandBack: el('path', 'arcball-band arcball-back', group),
      band: el('path', 'arcball-band', group),
      leash: el('line', 'arcball-leash', group),
      u: el('circle', 'arcball-point arcball-u', group),
      v: el('circle', 'arcball-point arcball-v', group),
      uLabel: el('text', 'arcball-point-label', group),
      vLabel: el('text', 'arcball-point-label', group),
      theta: el('text', 'arcball-theta', group),
    };
  }
  const show = (e: Element, on: boolean) => e.toggleAttribute('hidden', !on);

  return {
    element: svg,
    draw(width, height, panes, marks) {
      setAttrs(svg, { viewBox: `0 0 ${width} ${height}`, width, height });
      for (const c of ['follow', 'shoemake'] as const) {
        const p = parts[c];
        const pane = panes.find((x) => x.controller === c);
        show(p.group, pane !== undefined);
        if (!pane) continue;
        const names = CONTROLLER_NAMES[c];
        const long = `${names.name} · ${names.formula} · turns ${names.turns}`;
        // About 7 px per character at 13 px: the formula goes first when the pane is narrow.
        p.title.textContent =
          long.length * 7.2 < pane.w - 8 ? long : `${names.name} · ${names.turns}`;
        setAttrs(p.title, { x: pane.cx, y: Math.max(16, pane.cy - pane.r - 10) });
        setAttrs(p.circle, { cx: pane.cx, cy: pane.cy, r: pane.r });
        const m = marks[c];
        for (const e of [
          p.band,
          p.bandBack,
          p.leash,
          p.u,
          p.v,
          p.uLabel,
          p.vLabel,
          p.theta,
          p.constraintFront,
          p.constraintBack,
        ]) {
          show(e, m !== undefined);
        }
        if (!m) continue;
        const band = splitPath(pane, arcPoints(m.u, m.v));
        p.band.setAttribute('d', band.front);
        p.bandBack.setAttribute('d', band.back);
        if (m.axis) {
          const circle = splitPath(pane, constraintCirclePoints(m.axis));
          p.constraintFront.setAttribute('d', circle.front);
          p.constraintBack.setAttribute('d', circle.back);
        }
        show(p.constraintFront, m.axis !== undefined);
        show(p.constraintBack, m.axis !== undefined);
        const u = ballToScreen(pane, m.u);
        const v = ballToScreen(pane, m.v);
        setAttrs(p.u, { cx: u.x, cy: u.y, r: 6 });
        setAttrs(p.v, { cx: v.x, cy: v.y, r: 6 });
        p.v.classList.toggle('arcball-behind', m.v.z < -1e-9);
        p.uLabel.textContent = 'u';
        p.vLabel.textContent = 'v';
        setAttrs(p.uLabel, { x: u.x - 14, y: u.y - 9 });
        setAttrs(p.vLabel, { x: v.x + 9, y: v.y - 9 });
        // θ sits beside the rubber band's midpoint, on the side away from the ball's centre.
        const mid = ballToScreen(pane, arcPoints(m.u, m.v, 2)[1]!);
        const len = Math.hypot(v.x - u.x, v.y - u.y);
        let nx = len > 1 ? -(v.y - u.y) / len : 0;
        let ny = len > 1 ? (v.x - u.x) / len : -1;
        if (nx * (mid.x - pane.cx) + ny * (mid.y - pane.cy) < 0) [nx, ny] = [-nx, -ny];
        p.theta.textContent = `θ = ${formatDegrees(m.theta)}`;
        // Anchored at its near end, so the text never lies across the band.
        setAttrs(p.theta, {
          x: mid.x + 12 * nx,
          y: mid.y + 16 * ny + 5,
          'text-anchor': Math.abs(nx) < 0.3 ? 'middle' : nx > 0 ? 'start' : 'end',
        });
        show(p.leash, m.cursorOff !== undefined);
        if (m.cursorOff)
          setAttrs(p.leash, { x1: m.cursorOff.x, y1: m.cursorOff.y, x2: v.x, y2: v.y });
      }
    },
  };
}
