// Angles: radians in code, degrees only where the reader sees or types them (STYLE 5). The one
// place that converts between them; src/widgets/numbers.ts re-exports both for the UI.

/** Degrees → radians: degToRad(90) is exactly π/2, so a slider at 90 reaches gimbal lock exactly ("Euler Angles"). Plain. */
export const degToRad = (degrees: number): number => (degrees * Math.PI) / 180;

/** Radians → degrees: radToDeg(π) is exactly 180 ("Euler Angles"). Plain, not checked. */
export const radToDeg = (radians: number): number => (radians * 180) / Math.PI;

/** Wraps radians into (−π, π], as the angle sliders show them ("Cardan Interpolation"). Plain. */
export const wrapAngle = (a: number): number =>
  a - 2 * Math.PI * Math.ceil((a - Math.PI) / (2 * Math.PI));
