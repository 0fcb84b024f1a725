// Scene "quaternion-calculator" ("Quaternion Operations" to "Norm & Inverse"): two quaternions typed
// as numbers, as axis + angle, or picked from 1, i, j, k; their sum, both products, the product by
// parts, conjugates, norms, inverses and the vector product. Bad input gets a message on its field
// and the last good results stay. The state lives in the query (calc-q1, calc-q2), so a link
// reproduces it. Logic: logic.ts; URL: url-state.ts; the results: readouts.ts.
import type { Quat } from '../../math/quaternion';
import { writeClipboard } from '../../widgets/clipboard';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { inputCard } from './controls';
import { computeResults, inputOf, readQuat, type QuatInput } from './logic';
import { resultsPanel } from './readouts';
import { readUrlState, unreadableLinkNote, writeUrlState } from './url-state';
import * as Q from '../../math/quaternion';
import './quaternion-calculator.css';

export const kind = 'dom';
/** A full-width picture with the controls below it (see SceneModule.layout). */
export const layout = 'below';

/** The start: q₁ = i and q₂ = j, so the products show ij = k and ji = −k ("Quaternion Operations"). */
export const START: readonly [QuatInput, QuatInput] = [inputOf(Q.I), inputOf(Q.J)];

interface CalcState {
  /** The inputs as typed (may be bad). */
  readonly inputs: readonly [QuatInput, QuatInput];
  /** The last quaternions read from good input: the results always show these. */
  readonly good: readonly [Quat, Quat];
  /** Which inputs are bad right now. */
  readonly bad: readonly [boolean, boolean];
}

/** Mounts the calculator into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const doc = view.frame.ownerDocument;
  const win = doc.defaultView;
  const fromUrl = readUrlState(win?.location.search ?? '', START);
  const inputs: [QuatInput, QuatInput] = [fromUrl[0] ?? START[0], fromUrl[1] ?? START[1]];
  const read = (input: QuatInput): Quat => {
    const r = readQuat(input);
    return r.ok ? r.q : Q.IDENTITY; // inputs here are START or checked by decodeInput
  };
  const state = view.keep<CalcState>({
    inputs,
    good: [read(inputs[0]), read(inputs[1])],
    bad: [false, false],
  });

  view.viewport.classList.add('calc-inputs');
  view.viewport.setAttribute('role', 'group');
  view.viewport.setAttribute('aria-label', 'The two quaternions');
  const status = doc.createElement('p');
  status.className = 'calc-status';
  status.setAttribute('aria-live', 'polite');

  // A link whose values cannot be read says so above the inputs, until the reader types.
  const linkNote = doc.createElement('p');
  linkNote.className = 'calc-link-note';
  linkNote.setAttribute('role', 'status');
  linkNote.textContent = unreadableLinkNote(win?.location.search ?? '', START);
  linkNote.hidden = linkNote.textContent === '';

  const onChange = (index: 0 | 1) => (input: QuatInput) => {
    linkNote.hidden = true;
    const r = readQuat(input);
    const card = cards[index];
    if (r.ok) card.showErrors({});
    else card.showErrors(r.errors, r.axis);
    state.set((s) => {
      const nextInputs: [QuatInput, QuatInput] = [...s.inputs];
      nextInputs[index] = input;
      const good: [Quat, Quat] = [...s.good];
      if (r.ok) good[index] = r.q;
      const bad: [boolean, boolean] = [...s.bad];
      bad[index] = !r.ok;
      return { inputs: nextInputs, good, bad };
    });
  };
  const cards = [
    inputCard(view, 1, inputs[0], onChange(0)),
    inputCard(view, 2, inputs[1], onChange(1)),
  ] as const;

  // Sharing: copy a value, or the link that reproduces the calculator.
  const copyNote = doc.createElement('p');
  copyNote.className = 'calc-copy-note';
  copyNote.setAttribute('aria-live', 'polite');
  const copy = (text: string, what: string) => {
    if (text === '') {
      copyNote.textContent = `${what}: nothing to copy.`;
      return;
    }
    void writeClipboard(doc, text).then((copied) => {
      copyNote.textContent = copied
        ? `Copied ${what}: ${text}`
        : `Could not reach the clipboard; select and copy this: ${text}`;
    });
  };
  const share = doc.createElement('div');
  share.className = 'calc-share';
  const linkButton = doc.createElement('button');
  linkButton.type = 'button';
  linkButton.className = 'calc-copy';
  linkButton.textContent = 'Copy link to these values';
  // The values are in the query; the hash names this calculator, so the link opens the page here.
  const linkHere = () =>
    win
      ? `${win.location.origin}${win.location.pathname}${win.location.search}#${view.frame.id}`
      : '';
  view.listen(linkButton, 'click', () => copy(linkHere(), 'the link'));
  share.append(linkButton, copyNote);
  const panel = resultsPanel(view, copy);
  view.viewport.append(linkNote, cards[0].element, cards[1].element, share);
  // The results each quaternion changes, right under its fields (shown on narrow screens). A field
  // the browser brings into view on focus lands mid-screen, its row in the half below; a field
  // tapped at the foot of the screen (or hidden by the keyboard coming up) is not moved, so the
  // page scrolls just enough to show its row too, when it is focused, typed in or the screen shrinks.
  cards.forEach((card, i) => {
    const row = panel.rows[i]!;
    card.element.append(row);
    const focused = () => {
      const field = doc.activeElement;
      const typed = field instanceof HTMLInputElement && field.type === 'text';
      return typed && card.element.contains(field) ? field : null;
    };
    const reveal = () => {
      const field = focused();
      if (win && field) revealBelow(win, field, row);
    };
    // After the results and any message have been written (the store batches into the next
    // frame), so the scroll measures the lines as they now are.
    const revealSoon = () => win?.requestAnimationFrame(() => win.requestAnimationFrame(reveal));
    view.listen(card.element, 'input', revealSoon);
    view.listen(card.element, 'focusin', () => {
      const field = focused();
      if (win && field && onScreen(win, field)) revealBelow(win, field, row);
    });
    if (win?.visualViewport) view.listen(win.visualViewport, 'resize', reveal);
  });
  view.controls.append(status, panel.element);

  // The URL follows the good input (the hash, the page's deep link, is kept).
  const writeUrl = (s: CalcState) => {
    if (!win) return;
    // A bad input keeps its last good value in the URL; the start values are left out of it.
    const current = readUrlState(win.location.search, START);
    const same = (a: QuatInput, b: QuatInput) => JSON.stringify(a) === JSON.stringify(b);
    const entry = (i: 0 | 1): QuatInput | null =>
      s.bad[i] ? current[i] : same(s.inputs[i], START[i]) ? null : s.inputs[i];
    const written: [QuatInput | null, QuatInput | null] = [entry(0), entry(1)];
    const search = writeUrlState(win.location.search, written);
    if (search !== win.location.search) {
      win.history.replaceState(
        win.history.state,
        '',
        `${win.location.pathname}${search}${win.location.hash}`,
      );
    }
  };

  const show = (s: CalcState) => {
    const bad = s.bad[0] || s.bad[1];
    panel.show(computeResults(s.good[0], s.good[1]), s.bad);
    // Here, not on each edit, so that it follows the page's order too.
    cards.forEach((card, i) =>
      card.showAxisResult(s.inputs[i]?.mode === 'axis-angle' && !s.bad[i] ? s.good[i]! : null),
    );
    view.frame.dataset.calcBad = String(bad);
    status.textContent = bad
      ? 'Not every field can be used (see the message beside it): the results below are for the last good values.'
      : '';
    status.hidden = !bad;
    writeUrl(s);
  };
  view.watch(state, show);

  return {
    dispose() {
      // listeners and the store subscription are removed by the host
    },
  };
}

/** The part of the layout viewport the reader sees (the visual viewport: less, with a keyboard up). */
function seen(win: Window): { top: number; bottom: number } {
  const vv = win.visualViewport;
  const top = vv ? vv.offsetTop : 0;
  return { top, bottom: top + (vv ? vv.height : win.innerHeight) };
}

/** True when all of `el` is on screen. */
function onScreen(win: Window, el: Element): boolean {
  const r = el.getBoundingClientRect();
  const view = seen(win);
  return r.top >= view.top && r.bottom <= view.bottom;
}

/** Scrolls the page just enough to show `row` below the focused `field`, never `field` off the top. */
function revealBelow(win: Window, field: Element, row: Element): void {
  if (row.getClientRects().length === 0) return; // not shown (a wide screen)
  const view = seen(win);
  const short = row.getBoundingClientRect().bottom + 8 - view.bottom;
  const room = field.getBoundingClientRect().top - 8 - view.top;
  const by = Math.min(short, room);
  if (by > 0) win.scrollBy({ top: by, behavior: 'instant' });
}
