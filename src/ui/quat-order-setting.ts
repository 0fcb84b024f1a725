// Where the page-wide quaternion order is kept: in the address (?q-order=xyzw, so a shared link or
// an embedded scene shows the sender's order) and in this browser's localStorage (so it outlasts a
// reload). The address wins over storage; both fall back to the lecture's (w, x, y, z).
import { isQuatOrder, quatOrder, type QuatOrder } from '../state/quaternion-order';
import { querySegments, segmentKey } from '../state/query';
import { localStore } from './local-storage';

/** The query key and the storage key of the order. */
export const QUAT_ORDER_PARAM = 'q-order';
export const QUAT_ORDER_STORAGE_KEY = 'quaternions:q-order';

/** The order a page with this query string and storage starts in. */
export function initialQuatOrder(search: string, stored: string | null): QuatOrder {
  const fromQuery = new URLSearchParams(search).get(QUAT_ORDER_PARAM);
  if (isQuatOrder(fromQuery)) return fromQuery;
  return isQuatOrder(stored) ? stored : 'wxyz';
}

/** The query string with the order set, every other segment kept as it was. */
export function searchWithOrder(search: string, order: QuatOrder): string {
  const kept = querySegments(search).filter((s) => segmentKey(s) !== QUAT_ORDER_PARAM);
  return `?${[...kept, `${QUAT_ORDER_PARAM}=${order}`].join('&')}`;
}

/** Reads the order from the address and storage into the store, and writes every change back. */
export function keepQuatOrder(win: Window): void {
  const storage = localStore();
  let stored: string | null;
  try {
    stored = storage?.getItem(QUAT_ORDER_STORAGE_KEY) ?? null;
  } catch {
    stored = null; // storage refused: the address alone decides
  }
  quatOrder.set({ order: initialQuatOrder(win.location.search, stored) });
  quatOrder.flush();
  quatOrder.subscribe(({ order }) => {
    try {
      storage?.setItem(QUAT_ORDER_STORAGE_KEY, order);
    } catch {
      // Storage refused (full, or off): the address still carries the order.
    }
    const { pathname, search, hash } = win.location;
    win.history.replaceState(
      win.history.state,
      '',
      `${pathname}${searchWithOrder(search, order)}${hash}`,
    );
  });
}
