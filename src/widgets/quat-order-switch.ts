// The page-wide switch between (w, x, y, z) and (x, y, z, w) ("Notation": the lecture puts the
// scalar first; most code stores it last). Every copy of the switch (the contents' and the
// conventions scene's) is bound to the one store, src/state/quaternion-order.ts.
import { QUAT_ORDERS, quatOrder, type QuatOrder } from '../state/quaternion-order';
import { elementMaker, nextId } from './controls';

/** How each order is named on the switch, and who writes it so. */
export const QUAT_ORDER_LABELS: Readonly<Record<QuatOrder, { tuple: string; who: string }>> = {
  wxyz: { tuple: '(w, x, y, z)', who: 'the lecture, Eigen’s constructor, MATLAB, Blender' },
  xyzw: { tuple: '(x, y, z, w)', who: 'three.js, Unity, ROS, glTF, scipy' },
};

/** A mounted switch: its element, and the function that unbinds it from the store. */
export interface QuatOrderSwitch {
  readonly element: HTMLFieldSetElement;
  dispose(): void;
}

/** Builds a two-way radio switch for the page's quaternion order, appended to `parent`. */
export function quatOrderSwitch(parent: HTMLElement): QuatOrderSwitch {
  const el = elementMaker(parent.ownerDocument);
  const fieldset = el('fieldset', 'quat-order-switch');
  fieldset.append(el('legend', '', 'Show quaternions as'));
  const name = nextId('quat-order');
  const radios = QUAT_ORDERS.map((order) => {
    const label = el('label', 'quat-order-choice');
    const radio = el('input');
    radio.type = 'radio';
    radio.name = name;
    radio.value = order;
    radio.addEventListener('change', () => {
      if (radio.checked) quatOrder.set({ order });
    });
    label.append(radio, el('span', 'quat-order-tuple', QUAT_ORDER_LABELS[order].tuple));
    label.append(el('span', 'quat-order-who', QUAT_ORDER_LABELS[order].who));
    fieldset.append(label);
    return radio;
  });
  const show = (order: QuatOrder): void => {
    for (const r of radios) r.checked = r.value === order;
  };
  show(quatOrder.get().order);
  const off = quatOrder.subscribe((s) => show(s.order));
  parent.append(fieldset);
  return {
    element: fieldset,
    dispose() {
      off();
      fieldset.remove();
    },
  };
}
