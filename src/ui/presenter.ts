// Presenter mode: one section at a time, full screen, large type. P or the Present button turns it
// on; PageDown/PageUp and the arrows step the section's derivations, then reveal its checkpoint (a
// poll: the room answers the question first), then move between sections; Home/End jump to the
// first/last section; B or . blanks the screen; Esc leaves. While a scene has focus its arrows,
// Space, Home and End are the scene's alone, and the bar says how to leave it (Tab); PageDown and
// PageUp, a clicker's keys, stay with the deck. The URL
// (?present#<place>) follows, so a reload keeps the place; the speaker notes window (Notes window,
// ?present=notes: presenter-notes.ts) follows too, and moves the deck.
import { REVEAL_EVENT } from './lessons/checkpoint';
import { isPresenterMessage, openPresenterChannel } from './presenter-channel';
import { presenterMove, presenterPositionText } from './presenter-state';
import type { Stepper } from './stepper';

/** The running presenter: main.ts asks it whether it owns the keys. */
export interface Presenter {
  active(): boolean;
  enter(sectionId?: string): void;
  leave(): void;
  dispose(): void;
}

const FORWARD = new Set(['PageDown', 'ArrowRight', 'ArrowDown', ' ']);
const BACKWARD = new Set(['PageUp', 'ArrowLeft', 'ArrowUp']);
/** The keys a focused scene keeps for itself. */
const SCENE_KEYS = new Set(['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', ' ', 'Home', 'End']);

/** Sets up presenter mode over the page's sections and their steppers. */
export function createPresenter(doc: Document, steppers: ReadonlyMap<string, Stepper>): Presenter {
  const sections = Array.from(doc.querySelectorAll<HTMLElement>('[data-section]'));
  const abort = new AbortController();
  const listen = { signal: abort.signal };
  let current = -1;
  let bar: HTMLElement | null = null;
  // The speaker notes window (?present=notes) follows over this channel, and can move the deck.
  const channel = openPresenterChannel();
  const tellNotes = (): void => {
    const section = sections[current];
    if (section)
      channel?.postMessage({ kind: 'place', section: section.id, place: placeOf(section) });
  };

  const panelsOf = (section: HTMLElement): Stepper[] =>
    Array.from(section.querySelectorAll<HTMLElement>('[data-derivation]'))
      .map((p) => steppers.get(p.dataset.derivation ?? ''))
      .filter((s): s is Stepper => s !== undefined);

  /** The page's query without `present`, as "a=1&b=2" (or ''). */
  function queryWithoutPresent(): string {
    const params = new URLSearchParams(doc.location.search);
    params.delete('present');
    return params.toString();
  }

  function writeUrl(place: string): void {
    const rest = queryWithoutPresent();
    history.replaceState(
      null,
      '',
      `${doc.location.pathname}?present${rest ? `&${rest}` : ''}#${place}`,
    );
  }

  function placeOf(section: HTMLElement): string {
    for (const s of panelsOf(section).reverse()) {
      if (s.state().current > 0) return `${s.id}-${s.stepIds[s.state().current]}`;
    }
    return section.id;
  }

  /** The bar's label: "Section 6/23", with "· step 3/9" while a derivation is being stepped. */
  function updatePosition(): void {
    const label = bar?.querySelector('.presenter-position');
    const section = sections[current];
    if (!label || !section) return;
    const text = presenterPositionText(
      current,
      sections.length,
      panelsOf(section).map((p) => p.state()),
    );
    label.textContent = text;
  }

  /** Keeps the section's bottom padding equal to the bar's height, so the bar covers nothing. */
  function reserveBarSpace(): void {
    const height = bar?.getBoundingClientRect().height ?? 0;
    doc.documentElement.style.setProperty('--presenter-bar-height', `${Math.ceil(height)}px`);
  }

  function showSection(i: number): void {
    current = Math.min(Math.max(0, i), sections.length - 1);
    sections.forEach((s, j) => s.classList.toggle('presenting', j === current));
    const section = sections[current];
    if (!section) return;
    section.scrollTop = 0;
    doc.defaultView?.scrollTo({ top: 0, behavior: 'instant' });
    updatePosition();
    reserveBarSpace();
    writeUrl(placeOf(section));
    tellNotes();
  }

  function move(dir: 1 | -1): void {
    const section = sections[current];
    if (!section) return;
    const panels = panelsOf(section);
    const m = presenterMove(
      panels.map((p) => p.state().count),
      panels.map((p) => p.state().current),
      dir,
    );
    const poll = section.querySelector<HTMLElement>('[data-predict]:not([data-outcome])');
    if (m.kind !== 'step' && dir === 1 && poll) {
      // The poll's reveal: the room has answered; this press shows the answer.
      poll.dispatchEvent(new CustomEvent(REVEAL_EVENT));
      poll.scrollIntoView({ block: 'nearest' });
      return;
    }
    if (m.kind === 'step') {
      const panel = panels[m.panel];
      panel.show(m.index);
      panel.element.querySelector('li.step.current')?.scrollIntoView({ block: 'nearest' });
      updatePosition();
      writeUrl(placeOf(section));
      tellNotes();
    } else if (current + m.delta >= 0 && current + m.delta < sections.length) {
      showSection(current + m.delta);
    }
  }

  function makeBar(): HTMLElement {
    const el = doc.createElement('div');
    el.className = 'presenter-bar';
    el.setAttribute('role', 'toolbar');
    el.setAttribute('aria-label', 'Presenter');
    el.innerHTML =
      '<button type="button" data-present="prev">Previous</button>' +
      '<span class="presenter-position" role="status"></span>' +
      '<span class="presenter-scene-hint" hidden>The scene has the arrow keys: Tab leaves it, PageDown moves on</span>' +
      '<button type="button" data-present="next">Next</button>' +
      '<button type="button" data-present="notes">Notes window</button>' +
      '<button type="button" data-present="leave">Leave (Esc)</button>';
    el.addEventListener('click', (e) => {
      const action = (e.target as HTMLElement).closest<HTMLElement>('[data-present]')?.dataset
        .present;
      if (action === 'next') move(1);
      else if (action === 'prev') move(-1);
      else if (action === 'leave') presenter.leave();
      else if (action === 'notes') {
        const url = new URL(doc.location.href);
        url.searchParams.set('present', 'notes');
        url.hash = '';
        doc.defaultView?.open(url.href, 'quaternions-notes', 'popup,width=900,height=700');
      }
    });
    return el;
  }

  const presenter: Presenter = {
    active: () => current >= 0,
    enter(sectionId) {
      if (sections.length === 0) return;
      const byId = sectionId ? sections.findIndex((s) => s.id === sectionId) : -1;
      const visible = sections.findIndex((s) => s.getBoundingClientRect().bottom > 80);
      doc.body.classList.add('presenter');
      if (!bar) {
        bar = makeBar();
        doc.body.append(bar);
      }
      showSection(byId >= 0 ? byId : Math.max(0, visible));
      if (!doc.fullscreenElement && doc.documentElement.requestFullscreen) {
        doc.documentElement.requestFullscreen().catch(() => undefined);
      }
    },
    leave() {
      if (current < 0) return;
      const section = sections[current];
      current = -1;
      doc.body.classList.remove('presenter', 'presenter-blank');
      sections.forEach((s) => s.classList.remove('presenting'));
      bar?.remove();
      bar = null;
      doc.documentElement.style.removeProperty('--presenter-bar-height');
      const rest = queryWithoutPresent();
      history.replaceState(
        null,
        '',
        `${doc.location.pathname}${rest ? `?${rest}` : ''}${doc.location.hash}`,
      );
      // Back on the page at once: an instant jump (the page scrolls smoothly otherwise, which left the
      // screen blank while it travelled), and again once the window has left full screen and resized.
      const land = (): void => section?.scrollIntoView({ block: 'start', behavior: 'instant' });
      land();
      // Scenes above it come back into view and mount, which moves the section: land again once
      // that layout has settled.
      const win = doc.defaultView;
      win?.requestAnimationFrame(() => win.requestAnimationFrame(land));
      win?.setTimeout(land, 300);
      if (doc.fullscreenElement) {
        doc
          .exitFullscreen()
          .then(() => doc.defaultView?.requestAnimationFrame(land))
          .catch(() => undefined);
      }
    },
    dispose: () => {
      abort.abort();
      channel?.close();
    },
  };

  channel?.addEventListener(
    'message',
    (e) => {
      if (!isPresenterMessage(e.data) || !presenter.active()) return;
      if (e.data.kind === 'hello') tellNotes();
      else if (e.data.kind === 'command') {
        const c = e.data.command;
        if (c === 'next') move(1);
        else if (c === 'previous') move(-1);
        else showSection(c === 'first' ? 0 : sections.length - 1);
      }
    },
    listen,
  );

  doc.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const target = e.target as HTMLElement;
      if (target.closest?.('input, textarea, select')) return;
      if (!presenter.active()) {
        if (e.key === 'p' || e.key === 'P') presenter.enter();
        return;
      }
      // A focused scene owns its keys (arrows, Space to play, Home/End to jump): a live keyboard
      // demo must not turn the slide. PageDown/PageUp (a clicker's), B and Esc stay with the deck.
      if (SCENE_KEYS.has(e.key) && target.closest?.('figure.scene-frame')) return;
      if (e.key === 'Escape') presenter.leave();
      else if (e.key === 'b' || e.key === 'B' || e.key === '.')
        doc.body.classList.toggle('presenter-blank');
      else if (FORWARD.has(e.key) && !(e.key === ' ' && target.closest?.('button, summary, a')))
        move(1);
      else if (BACKWARD.has(e.key)) move(-1);
      else if (e.key === 'Home') showSection(0);
      else if (e.key === 'End') showSection(sections.length - 1);
      else return;
      e.preventDefault();
    },
    listen,
  );
  // While a scene has focus, the bar says that its keys are the scene's, and how to leave it.
  const showSceneHint = (): void => {
    const hint = bar?.querySelector<HTMLElement>('.presenter-scene-hint');
    if (!hint) return;
    const inScene = (doc.activeElement as HTMLElement | null)?.closest?.('figure.scene-frame');
    hint.hidden = !inScene;
  };
  doc.addEventListener('focusin', showSceneHint, listen);
  doc.addEventListener('focusout', () => queueMicrotask(showSceneHint), listen);
  doc.addEventListener(
    'fullscreenchange',
    () => {
      if (!doc.fullscreenElement && presenter.active()) presenter.leave();
    },
    listen,
  );
  return presenter;
}
