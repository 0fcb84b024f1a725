// A webgl picture is drawn for a 4:3 view. On a screen where the picture is narrower than that (a
// phone, where it is nearly square so it can be taller), the camera sees at least as far to the
// sides as the 4:3 picture would: its vertical field of view widens, and nothing drawn is cut off.

/** The shape every webgl scene frames its view for (width / height). */
export const PICTURE_ASPECT = 4 / 3;

/**
 * The vertical field of view (radians) that shows a picture of `aspect` (width / height) at least
 * as wide as `fov` shows a 4:3 one: `fov` itself for a picture 4:3 or wider, more for a narrower one
 * (tan(f/2) grows by 4/3 ÷ aspect, so the horizontal extent stays that of the 4:3 view).
 */
export function verticalFov(fov: number, aspect: number): number {
  if (!(aspect > 0) || aspect >= PICTURE_ASPECT) return fov;
  return 2 * Math.atan(Math.tan(fov / 2) * (PICTURE_ASPECT / aspect));
}
