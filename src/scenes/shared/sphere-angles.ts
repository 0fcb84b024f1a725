// Two angles that place a direction on a sphere, as the orbiting camera (yaw, elevation) and the
// action scene's axis (longitude, latitude) use them: one around the vertical, which wraps, and one
// up from the horizontal, which stops short of the poles so that "around" stays defined.
import { degToRad } from '../../widgets/numbers';

/** Latitude (or elevation) stays within ±85°, short of straight up or down. */
export const MAX_LATITUDE = degToRad(85);

/** Longitude (or yaw) wrapped into (−π, π]. */
export const wrapLongitude = (a: number): number => Math.atan2(Math.sin(a), Math.cos(a));

/** Latitude (or elevation) clamped to ±MAX_LATITUDE. */
export const clampLatitude = (a: number): number =>
  Math.max(-MAX_LATITUDE, Math.min(MAX_LATITUDE, a));
