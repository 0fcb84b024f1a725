// The page-wide choice of how quaternion readouts are written ("Notation": the lecture writes
// q = (w, x, y, z), scalar first; three.js, Unity, ROS, glTF and scipy store (x, y, z, w)).
// One store, read by the one formatter (src/widgets/numbers.ts) and set by the one switch.
import { createStore } from './store';

/** Where the scalar w goes when a quaternion's four numbers are shown: first, or last. */
export type QuatOrder = 'wxyz' | 'xyzw';

/** Both orders, the lecture's first. */
export const QUAT_ORDERS: readonly QuatOrder[] = Object.freeze(['wxyz', 'xyzw']);

/** True for the two order names, e.g. from the URL or storage. */
export const isQuatOrder = (value: unknown): value is QuatOrder =>
  value === 'wxyz' || value === 'xyzw';

/** The page's order for quaternion readouts; the lecture's (w, x, y, z) until the reader switches. */
export const quatOrder = createStore<{ order: QuatOrder }>({ order: 'wxyz' });
