// The "Show on S³" link other scenes carry (q-and-minus-q, interpolation): an <a> whose href opens
// the hypersphere scene on a slerp between their current quaternions (s3-url-state.ts, s3Href).
import type { Quat } from '../../math/quaternion';
import type { SceneView } from '../../host/scene-types';
import { s3Href } from './s3-url-state';
import './s3-link.css';

/** The link appended to `parent`; `show(q₀, q₁)` points it at those quaternions ("Spherical Interpolation"). */
export function s3Link(
  view: SceneView,
  parent: HTMLElement = view.controls,
): { readonly element: HTMLAnchorElement; show(from: Quat, to: Quat): void } {
  const doc = view.frame.ownerDocument;
  const a = doc.createElement('a');
  a.className = 'scene-s3-link';
  a.textContent = 'Show on S³';
  a.dataset.s3Link = '';
  const p = doc.createElement('p');
  p.className = 'scene-s3-link-row scene-study'; // the deck shows S³ on its own slide
  p.append(a, ' (the 3-sphere of unit quaternions, projected into space)');
  parent.append(p);
  return {
    element: a,
    show(from, to) {
      // The page's query may change under it (the calculator writes its own): read it each time.
      const href = s3Href(doc.defaultView?.location.search ?? '', from, to);
      if (a.getAttribute('href') !== href) a.setAttribute('href', href);
    },
  };
}
