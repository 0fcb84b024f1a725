// The complex-plane scene's pure part: the picture's coordinates, where a dragged or keyed point
// may go (clamped, snapped to the grid), the arcs of θ1, θ2 and θ1 + θ2, and the readouts.
// Slides "Spatial Interpretation" to "Geometric Interpretation"; all arithmetic from src/math/complex.
import * as C from '../../math/complex';
import type { Complex } from '../../math/complex';
import { formatDegrees, formatNumber } from '../../widgets/numbers';

/** Points stay within this modulus, so the product (at most MAX_R²) stays in the picture. */
export const MAX_R = 1.8;
/** The grid step a modifier key snaps to. */
export const GRID = 0.5;
/** Plane units from the centre to the nearer edge of the picture. */
export const HALF_EXTENT = 3.5;
/** Arrow-key steps: normal and fine (Alt). */
export const KEY_STEP = 0.1;
export const FINE_STEP = 0.01;

/** A point in the picture, in CSS pixels from its top-left corner. */
export interface Px {
  readonly x: number;
  readonly y: number;
}

/** The map between the plane and the picture: the origin in the middle, imaginary axis up. */
export interface PlaneFrame {
  readonly width: number;
  readonly height: number;
  /** CSS pixels per plane unit. */
  readonly unit: number;
  toPx(c: Complex): Px;
  toPlane(p: Px): Complex;
}

/** The frame for a picture of width × height CSS pixels (HALF_EXTENT units to the nearer edge). */
export function planeFrame(width: number, height: number): PlaneFrame {
  const w = Math.max(1, width);
  const h = Math.max(1, height);
  const unit = Math.min(w, h) / (2 * HALF_EXTENT);
  const cx = w / 2;
  const cy = h / 2;
  return {
    width: w,
    height: h,
    unit,
    toPx: (c) => ({ x: cx + c.re * unit, y: cy - c.im * unit }),
    toPlane: (p) => C.complex((p.x - cx) / unit, (cy - p.y) / unit),
  };
}

/** True when p is held on the rim |p| = MAX_R (the reader took it as far out as it goes). */
export const onRim = (p: Complex): boolean => C.modulus(p) >= MAX_R - 1e-9;

/** The names of the points held on the rim, p₁ first. */
const heldNames = (p1: Complex, p2: Complex): string[] =>
  (
    [
      ['p₁', p1],
      ['p₂', p2],
    ] as const
  ).flatMap(([name, p]) => (onRim(p) ? [name] : []));

/** Why points stop where they do: the product, up to MAX_R² from 0, must stay in the picture. */
const limitWhy = (): string => {
  const r = formatNumber(MAX_R, 1);
  return `so that the product, up to ${r}² = ${formatNumber(MAX_R * MAX_R, 2)} from 0, stays in the picture`;
};

/** The hint under the picture, before any point is stopped: how far the points go, and why. */
export const limitHint = (): string =>
  `They go out to modulus ${formatNumber(MAX_R, 1)} (the grid runs further), ${limitWhy()}.`;

/** Says which points are held on the rim |p| = MAX_R, and why; '' while none is. */
export function limitNote(p1: Complex, p2: Complex): string {
  const held = heldNames(p1, p2);
  if (held.length === 0) return '';
  const who = held.length === 2 ? 'p₁ and p₂ stop' : `${held[0]} stops`;
  return `${who} at modulus ${formatNumber(MAX_R, 1)}, ${limitWhy()}.`;
}

/** The words on the picture, beside the rim circle, while a point is held on it; '' while none is. */
export function rimLabel(p1: Complex, p2: Complex): string {
  const held = heldNames(p1, p2);
  const r = formatNumber(MAX_R, 1);
  if (held.length === 0) return '';
  return held.length === 2
    ? `p₁ and p₂ stop at the dotted circle, |p| = ${r}`
    : `${held[0]} stops at the dotted circle, |${held[0]}| = ${r}`;
}

/** p moved back onto the disc |p| ≤ MAX_R along its own direction. */
export function clampPoint(p: Complex): Complex {
  const { r, theta } = C.toPolar(p);
  return r <= MAX_R ? p : C.fromPolar(MAX_R, theta);
}

const roundTo = (x: number, step: number) => {
  const v = Math.round(x / step) * step;
  return Object.is(v, -0) ? 0 : Number(v.toFixed(10));
};

/** p on the nearest grid point (step GRID) inside the disc |p| ≤ MAX_R. */
export function snapPoint(p: Complex): Complex {
  let re = roundTo(p.re, GRID);
  let im = roundTo(p.im, GRID);
  while (C.modulus(C.complex(re, im)) > MAX_R) {
    if (Math.abs(re) >= Math.abs(im)) re = roundTo(re - Math.sign(re) * GRID, GRID);
    else im = roundTo(im - Math.sign(im) * GRID, GRID);
  }
  return C.complex(re, im);
}

/** Where a drag puts the point: clamped, and on the grid while the modifier key is held. */
export const dragTo = (p: Complex, snap: boolean): Complex => (snap ? snapPoint(p) : clampPoint(p));

/** The next grid line from x in direction d (±1). */
function nextGridLine(x: number, d: number): number {
  const k = x / GRID;
  return roundTo((d > 0 ? Math.floor(k + 1e-9) + 1 : Math.ceil(k - 1e-9) - 1) * GRID, GRID);
}

/**
 * One arrow-key step of p: dx, dy in {−1, 0, 1}; `snap` jumps to the next grid line (the other
 * coordinate snaps too), `fine` uses FINE_STEP. The result stays within MAX_R.
 */
export function keyStep(p: Complex, dx: number, dy: number, snap: boolean, fine: boolean): Complex {
  if (snap) {
    const re = dx !== 0 ? nextGridLine(p.re, dx) : roundTo(p.re, GRID);
    const im = dy !== 0 ? nextGridLine(p.im, dy) : roundTo(p.im, GRID);
    return snapPoint(C.complex(re, im));
  }
  const step = fine ? FINE_STEP : KEY_STEP;
  const moved = C.complex(
    roundTo(p.re + dx * step, FINE_STEP),
    roundTo(p.im + dy * step, FINE_STEP),
  );
  return clampPoint(moved);
}

/** p·i: the same length, turned by 90° ("Polar Multiplication": i has r = 1, θ = 90°). */
export const timesI = (p: Complex): Complex => C.multiply(p, C.complex(0, 1));

/**
 * Points along the arc of radius r from angle `from` to `to` (radians, either direction, any size),
 * as an SVG path in the frame's pixels; empty when the arc is too small to see.
 */
export function arcPath(frame: PlaneFrame, r: number, from: number, to: number): string {
  const span = to - from;
  if (Math.abs(span) < 1e-3 || r <= 0) return '';
  const n = Math.max(2, Math.ceil((Math.abs(span) / Math.PI) * 48));
  const pts: string[] = [];
  for (let i = 0; i <= n; i++) {
    const p = frame.toPx(C.fromPolar(r, from + (span * i) / n));
    pts.push(`${p.x.toFixed(2)} ${p.y.toFixed(2)}`);
  }
  return `M ${pts.join(' L ')}`;
}

/** a + bi as text: "1.000 + 0.500i", "−0.250 − 1.000i". */
export function cartesianText(p: Complex, digits = 3): string {
  const sign = p.im < 0 && formatNumber(p.im, digits) !== formatNumber(0, digits) ? '−' : '+';
  return `${formatNumber(p.re, digits)} ${sign} ${formatNumber(Math.abs(p.im), digits)}i`;
}

/** (r, θ) as text: "r = 1.118, θ = 26.6°" (θ = atan2(b, a)). */
export function polarText(p: Complex): string {
  const { r, theta } = C.toPolar(p);
  return `r = ${formatNumber(r)}, θ = ${r === 0 ? '0.0° (undefined at 0)' : formatDegrees(theta)}`;
}

/** What the product shows: r3 = r1 r2, θ3 ≡ θ1 + θ2 (mod 360°), from the math module. */
export interface ProductCheck {
  readonly product: Complex;
  readonly r1: number;
  readonly r2: number;
  readonly r3: number;
  readonly theta1: number;
  readonly theta2: number;
  readonly theta3: number;
  /** θ1 + θ2 − θ3: 0, or ±2π when the sum left (−180°, 180°]. */
  readonly wrap: number;
}

/** The product p1 p2 and its polar check. */
export function productCheck(p1: Complex, p2: Complex): ProductCheck {
  const product = C.multiply(p1, p2);
  const a = C.toPolar(p1);
  const b = C.toPolar(p2);
  const c = C.toPolar(product);
  const wrap =
    c.r === 0 ? 0 : Math.round((a.theta + b.theta - c.theta) / (2 * Math.PI)) * 2 * Math.PI;
  return {
    product,
    r1: a.r,
    r2: b.r,
    r3: c.r,
    theta1: a.theta,
    theta2: b.theta,
    theta3: c.theta,
    wrap,
  };
}

/** The readout lines of the product check. */
export function productLines(c: ProductCheck): [string, string] {
  const lengths = `r₃ = r₁ r₂: ${formatNumber(c.r1)} × ${formatNumber(c.r2)} = ${formatNumber(c.r1 * c.r2)}, and |p₁p₂| = ${formatNumber(c.r3)}`;
  const sum = c.theta1 + c.theta2;
  const wrapped = c.wrap !== 0 ? ` ≡ ${formatDegrees(c.theta3)} (mod 360°)` : '';
  const angles = `θ₃ = θ₁ + θ₂: ${formatDegrees(c.theta1)} + ${formatDegrees(c.theta2)} = ${formatDegrees(sum)}${wrapped}`;
  return [lengths, c.r3 === 0 ? 'θ₃: the product is 0, which has no angle' : angles];
}

/** p p* = r², real and never negative ("Complex Operations"), with the conjugate. */
export function conjugateLine(p: Complex, name: string): string {
  const conj = C.conjugate(p);
  const pp = C.multiply(p, conj);
  return `${name}* = ${cartesianText(conj)}; ${name}${name}* = ${cartesianText(pp)} = r² = ${formatNumber(C.modulus(p) ** 2)}`;
}

/**
 * What the slide's θ = arctan(b/a) would give, when it differs from atan2(b, a) (ERRATA #9):
 * on the imaginary axis it divides by zero; in the left half-plane it points the opposite way.
 * Empty for a > 0, where the two agree.
 */
export function slideArctanNote(p: Complex, name: string): string {
  if (p.re > 0 || (p.re === 0 && p.im === 0)) return '';
  if (p.re === 0)
    return `${name} is on the imaginary axis: the slide's arctan(b/a) divides by zero; atan2 gives ${formatDegrees(C.argument(p))}.`;
  const slide = Math.atan(p.im / p.re);
  return `${name} is in the left half-plane: the slide's arctan(b/a) = ${formatDegrees(slide)} points the opposite way; atan2(b, a) = ${formatDegrees(C.argument(p))}.`;
}
