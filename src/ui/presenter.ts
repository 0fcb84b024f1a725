// Presenter mode: the page as a deck of 16:9 slides, made from the same sections (presenter-state.ts
// plans them): a section's checkpoint as a poll, its slide (title, key formula, lead sentence and
// scene), and one slide per derivation, stepped one step per press. P or the Present button starts
// it. PageDown, →, ↓ and Space (a clicker's keys) go forward press by press; PageUp, ←, ↑ back;
// Home/End jump to the first/last slide; B or . blanks the screen; R resets the slide's scene to the
// slide's start; Esc leaves to the same place in the article. While a scene has focus its arrows,
// Space, Home and End are the scene's alone, and the bar says how to leave it (Tab); PageDown and
// PageUp stay with the deck. The URL (?present#<place>) follows, so a reload keeps the place; the
// speaker notes window (?present=notes: presenter-notes.ts) follows too, and moves the deck.
import { SCENE_START_EVENT } from '../host/scene-types';
import { REVEAL_EVENT } from './lessons/checkpoint';
import { isPresenterMessage, openPresenterChannel } from './presenter-channel';
import { fitStage, formulaWidthNeeded, roomNeeded, unfitStage } from './presenter-fit';
import { buildPrintedDeck, copyPicture, drawnOn, pictureOnSlide } from './presenter-print';
import {
  deckMove,
  planDeck,
  presenterPositionText,
  pressesOf,
  type Slide,
} from './presenter-state';
import type { Stepper } from './stepper';

/** The running presenter: main.ts asks it whether it owns the keys. */
export interface Presenter {
  active(): boolean;
  /** Starts at the slide showing `place` (an element of the article), else at the section in view. */
  enter(place?: Element | null): void;
  leave(): void;
  dispose(): void;
}

const FORWARD = new Set(['PageDown', 'ArrowRight', 'ArrowDown', ' ']);
const BACKWARD = new Set(['PageUp', 'ArrowLeft', 'ArrowUp']);
/** The keys a focused scene keeps for itself. */
const SCENE_KEYS = new Set(['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', ' ', 'Home', 'End']);

const pollOf = (section: Element): HTMLElement | null =>
  section.querySelector<HTMLElement>(':scope > [data-predict]');
const frameOf = (section: Element): HTMLElement | null =>
  section.querySelector<HTMLElement>(':scope > figure.scene-frame');

/** Sets up presenter mode over the page's sections and their steppers. */
export function createPresenter(doc: Document, steppers: ReadonlyMap<string, Stepper>): Presenter {
  const sectionEls = new Map(
    Array.from(doc.querySelectorAll<HTMLElement>('[data-section]')).map((s) => [s.id, s]),
  );
  const slides = planDeck(
    [...sectionEls.values()].map((s) => ({
      id: s.id,
      poll: pollOf(s) !== null,
      scene: frameOf(s) !== null,
      derivations: Array.from(s.querySelectorAll<HTMLElement>(':scope > [data-derivation]'))
        .map((p) => p.dataset.derivation ?? '')
        .filter((id) => steppers.has(id)),
    })),
  );
  const abort = new AbortController();
  const listen = { signal: abort.signal };
  let current = -1;
  let bar: HTMLElement | null = null;
  // The slide fits again when what it holds changes size (a scene mounting, a fold opening, a step).
  const refit = new ResizeObserver(() => fit());
  const rewatch = new MutationObserver(() => watchSlide());
  // The speaker notes window (?present=notes) follows over this channel, and can move the deck.
  const channel = openPresenterChannel();

  const sectionOf = (slide: Slide): HTMLElement => sectionEls.get(slide.section)!;
  const stepperOf = (slide: Slide): Stepper | undefined =>
    slide.kind === 'derivation' ? steppers.get(slide.derivation) : undefined;
  const countOf = (slide: Slide): number =>
    pressesOf(slide, (id) => steppers.get(id)?.state().count ?? 1);
  /** The press the slide is at, read from the page: a poll revealed or not, a derivation's step. */
  function pressOf(slide: Slide): number {
    if (slide.kind === 'poll') return pollOf(sectionOf(slide))?.dataset.outcome ? 1 : 0;
    return stepperOf(slide)?.state().current ?? 0;
  }
  /** The element of the article the slide shows (where Esc lands, and the URL's #place). */
  function placeOf(slide: Slide): HTMLElement {
    const section = sectionOf(slide);
    if (slide.kind === 'poll') return pollOf(section) ?? section;
    if (slide.kind === 'scene') return frameOf(section) ?? section;
    const stepper = stepperOf(slide);
    if (!stepper) return section;
    const step = stepper.state().current;
    return step > 0
      ? (doc.getElementById(`${stepper.id}-${stepper.stepIds[step]}`) ?? stepper.element)
      : stepper.element;
  }
  /** A slide's title as the notes name it: its section's, its derivation's, or "Poll: " and its section's. */
  function titleOf(slide: Slide): string {
    const text = (el: Element | null | undefined) => el?.textContent?.trim() ?? '';
    const section = text(sectionOf(slide).querySelector('.section-head h3'));
    if (slide.kind === 'poll') return `Poll: ${section}`;
    if (slide.kind === 'derivation')
      return text(stepperOf(slide)?.element.querySelector('.derivation-head h4')) || section;
    return section;
  }

  /** The URL's place: the section for its own slide (and a derivation at its first step), else the element's id. */
  function hashOf(slide: Slide): string {
    if (slide.kind === 'scene' || slide.kind === 'text') return slide.section;
    return placeOf(slide).id || slide.section;
  }

  /** The page's query without `present`, as "a=1&b=2" (or ''). */
  function queryWithoutPresent(): string {
    const params = new URLSearchParams(doc.location.search);
    params.delete('present');
    return params.toString();
  }

  function followPlace(): void {
    const slide = slides[current];
    if (!slide) return;
    const rest = queryWithoutPresent();
    history.replaceState(
      null,
      '',
      `${doc.location.pathname}?present${rest ? `&${rest}` : ''}#${hashOf(slide)}`,
    );
    const position = presenterPositionText(
      current,
      slides.length,
      slide.kind,
      pressOf(slide),
      countOf(slide),
    );
    const label = bar?.querySelector('.presenter-position');
    if (label) label.textContent = position;
    const after = slides[current + 1];
    channel?.postMessage({
      kind: 'place',
      section: slide.section,
      place: hashOf(slide),
      position,
      next: after ? titleOf(after) : '',
    });
  }

  /** Lays the slide out on its 16:9 stage, zoomed to the window (presenter-fit.ts). */
  function fit(): void {
    const slide = slides[current];
    if (slide) fitStage(sectionOf(slide), () => roomNeeds(sectionOf(slide)));
  }

  /** What must fit on the slide: the scene's controls (and a dom scene's picture) in the scene's body; formulas in their width. */
  function roomNeeds(section: HTMLElement): number[] {
    const shown = (selector: string) =>
      [...section.querySelectorAll<HTMLElement>(selector)].filter((e) => e.getClientRects().length);
    const body = shown('.scene-body')[0];
    return [
      ...(body
        ? shown('.scene-controls, .scene-frame[data-scene-kind="dom"] .scene-viewport').map((c) =>
            roomNeeded(c, body),
          )
        : []),
      ...shown('.formula, .step-tex').map(formulaWidthNeeded),
    ];
  }

  /** Watches what sizes the slide: its parts of natural height, and the scene's frame for its mount. */
  function watchSlide(): void {
    const slide = slides[current];
    refit.disconnect();
    rewatch.disconnect();
    if (!slide) return;
    const section = sectionOf(slide);
    for (const box of section.querySelectorAll<HTMLElement>(
      ':scope > [data-predict], :scope > .slide-lead, :scope > .formulas, .slide-current, .scene-controls, .scene-viewport',
    ))
      refit.observe(box);
    const frame = frameOf(section);
    if (frame) rewatch.observe(frame, { childList: true, attributeFilter: ['class'] });
  }

  /** Sends the slide's scene to the slide's start: its first state, patched by the section's data-scene-start. */
  function startScene(section: HTMLElement): void {
    const frame = frameOf(section);
    if (!frame) return;
    frame.dataset.sceneStart = section.dataset.sceneStart ?? '[]';
    frame.dispatchEvent(new CustomEvent(SCENE_START_EVENT));
  }
  /** Slides whose scene has been started since the deck opened: coming back finds it as it was left. */
  const started = new Set<number>();

  function showSlide(i: number, at: 'first' | 'last' | number = 'first'): void {
    const previous = slides[current];
    current = Math.min(Math.max(0, i), slides.length - 1);
    const slide = slides[current]!;
    const section = sectionOf(slide);
    if (previous && sectionOf(previous) !== section) unfitStage(sectionOf(previous));
    for (const s of sectionEls.values()) s.classList.toggle('presenting', s === section);
    section.dataset.slide = slide.kind;
    for (const panel of section.querySelectorAll('[data-derivation]'))
      panel.classList.toggle(
        'slide-current',
        slide.kind === 'derivation' && panel.id === slide.derivation,
      );
    const stepper = stepperOf(slide);
    if (stepper) stepper.show(at === 'first' ? 0 : at === 'last' ? countOf(slide) - 1 : at);
    const poll = pollOf(section);
    if (slide.kind === 'poll' && poll && at === 'last' && !poll.dataset.outcome)
      poll.dispatchEvent(new CustomEvent(REVEAL_EVENT));
    // A slide that sets a start starts its scene there the first time the deck shows it.
    if (slide.kind === 'scene' && section.dataset.sceneStart && !started.has(current)) {
      started.add(current);
      startScene(section);
    }
    watchSlide();
    if (bar) {
      section.append(bar);
      bar.querySelector<HTMLElement>('[data-present="reset"]')!.hidden = slide.kind !== 'scene';
    }
    fit();
    section.scrollTop = 0;
    doc.defaultView?.scrollTo({ top: 0, behavior: 'instant' });
    followPlace();
  }

  function move(dir: 1 | -1): void {
    const slide = slides[current];
    if (!slide) return;
    const m = deckMove(current, pressOf(slide), countOf(slide), slides.length, dir);
    if (m.kind === 'stay') return;
    if (m.kind === 'slide') {
      showSlide(m.slide, m.at);
      return;
    }
    if (slide.kind === 'poll') {
      // The poll's reveal: the room has answered; this press shows the answer. An answer once shown
      // stays: back from it goes to the previous slide.
      if (dir === 1) pollOf(sectionOf(slide))?.dispatchEvent(new CustomEvent(REVEAL_EVENT));
      else if (current > 0) {
        showSlide(current - 1, 'last');
        return;
      }
    } else stepperOf(slide)?.show(m.press);
    fit();
    followPlace();
  }

  /** The slide that shows `place`: its poll, its derivation at the step shown, or its section's slide. */
  function slideAt(place: Element): { slide: number; at: 'first' | number } {
    const section = place.closest<HTMLElement>('[data-section]');
    if (!section) return { slide: -1, at: 'first' };
    // The section itself: its first slide (its poll, when it has one).
    if (place === section)
      return { slide: slides.findIndex((s) => s.section === section.id), at: 'first' };
    const panel = place.closest<HTMLElement>('[data-derivation]');
    const inPoll = place.closest('[data-predict]') !== null;
    const slide = slides.findIndex(
      (s) =>
        s.section === section.id &&
        (panel
          ? s.kind === 'derivation' && s.derivation === panel.id
          : inPoll
            ? s.kind === 'poll'
            : s.kind === 'scene' || s.kind === 'text'),
    );
    const stepper = panel ? steppers.get(panel.id) : undefined;
    return { slide, at: stepper ? stepper.state().current : 'first' };
  }

  function openNotes(): void {
    const url = new URL(doc.location.href);
    url.searchParams.set('present', 'notes');
    url.hash = '';
    doc.defaultView?.open(url.href, 'quaternions-notes', 'popup,width=900,height=700');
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
      '<button type="button" data-present="reset" title="The scene as this slide starts it">Reset scene (R)</button>' +
      '<button type="button" data-present="notes">Notes window</button>' +
      '<button type="button" data-present="print" title="One 16:9 page per slide, each scene as its picture">Print the deck</button>' +
      '<button type="button" data-present="leave">Leave (Esc)</button>';
    el.addEventListener('click', (e) => {
      const action = (e.target as HTMLElement).closest<HTMLElement>('[data-present]')?.dataset
        .present;
      if (action === 'next') move(1);
      else if (action === 'prev') move(-1);
      else if (action === 'reset') resetScene();
      else if (action === 'leave') presenter.leave();
      else if (action === 'notes') openNotes();
      else if (action === 'print') void printDeck();
    });
    return el;
  }

  /**
   * Print the deck: shows each scene's slide in turn so that its picture is drawn at its slide's
   * size and kept, comes back, and prints (beforeprint lays out the pages: presenter-print.ts).
   */
  async function printDeck(): Promise<void> {
    const back = slides[current];
    if (!back) return;
    const [backAt, backPress] = [current, pressOf(back)];
    const label = bar?.querySelector('.presenter-position');
    for (let i = 0; i < slides.length; i++) {
      const frame = frameOf(sectionOf(slides[i]!));
      if (slides[i]!.kind !== 'scene' || !frame) continue;
      showSlide(i);
      if (label) label.textContent = `Preparing the printed deck: slide ${i + 1}/${slides.length}…`;
      const picture = await pictureOnSlide(frame);
      if (picture) pictures.set(frame, picture);
    }
    showSlide(backAt, backPress);
    doc.documentElement.dataset.deckPrint = 'ready';
    doc.defaultView?.setTimeout(() => doc.defaultView?.print(), 0);
  }

  /** The pages print shows while presenting: one per slide (presenter.css). */
  let printed: HTMLElement | undefined;
  /** Each webgl scene's picture as its slide last drew it (Print the deck, or the slide on screen). */
  const pictures = new Map<HTMLElement, HTMLCanvasElement>();
  function layOutPrintedDeck(): void {
    if (!presenter.active()) return;
    for (const stepper of steppers.values()) stepper.openAll();
    const frame = slides[current] ? frameOf(sectionOf(slides[current]!)) : null;
    const canvas = frame?.querySelector('canvas');
    if (frame && canvas && drawnOn(canvas)) pictures.set(frame, copyPicture(canvas));
    if (!printed) {
      printed = doc.createElement('div');
      printed.className = 'deck-print';
      printed.setAttribute('aria-hidden', 'true');
      doc.body.append(printed);
    }
    buildPrintedDeck(printed, slides, sectionOf, roomNeeds, pictures);
    doc.body.classList.add('printing-deck');
  }

  function resetScene(): void {
    const slide = slides[current];
    if (slide?.kind === 'scene') startScene(sectionOf(slide));
  }

  const presenter: Presenter = {
    active: () => current >= 0,
    enter(place) {
      if (slides.length === 0) return;
      let target = place ? slideAt(place) : { slide: -1, at: 'first' as const };
      if (target.slide < 0) {
        const inView = [...sectionEls.values()].find((s) => s.getBoundingClientRect().bottom > 80);
        target = {
          slide: Math.max(
            0,
            slides.findIndex((s) => s.section === inView?.id),
          ),
          at: 'first',
        };
      }
      doc.body.classList.add('presenter');
      bar ??= makeBar();
      showSlide(target.slide, target.at);
      if (!doc.fullscreenElement && doc.documentElement.requestFullscreen) {
        doc.documentElement.requestFullscreen().catch(() => undefined);
      }
    },
    leave() {
      const slide = slides[current];
      if (!slide) return;
      const place = placeOf(slide);
      const section = sectionOf(slide);
      current = -1;
      started.clear();
      refit.disconnect();
      rewatch.disconnect();
      unfitStage(section);
      doc.body.classList.remove('presenter', 'presenter-blank');
      for (const s of sectionEls.values()) {
        s.classList.remove('presenting');
        delete s.dataset.slide;
        frameOf(s)?.removeAttribute('data-scene-start');
      }
      bar?.remove();
      bar = null;
      const rest = queryWithoutPresent();
      history.replaceState(
        null,
        '',
        `${doc.location.pathname}${rest ? `?${rest}` : ''}#${place.id || section.id}`,
      );
      // Back on the page at once: an instant jump (the page scrolls smoothly otherwise, which left the
      // screen blank while it travelled), and again once the window has left full screen and resized.
      const land = (): void => place.scrollIntoView({ block: 'start', behavior: 'instant' });
      land();
      // Scenes above it come back into view and mount, which moves the place: land again once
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
      refit.disconnect();
      rewatch.disconnect();
      channel?.close();
    },
  };

  channel?.addEventListener(
    'message',
    (e) => {
      if (!isPresenterMessage(e.data) || !presenter.active()) return;
      if (e.data.kind === 'hello') followPlace();
      else if (e.data.kind === 'command') {
        const c = e.data.command;
        if (c === 'next') move(1);
        else if (c === 'previous') move(-1);
        else showSlide(c === 'first' ? 0 : slides.length - 1);
      }
    },
    listen,
  );

  doc.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const target = e.target as HTMLElement;
      // A field keeps its keys, but a clicker's PageDown/PageUp are the deck's even there (a slider
      // focused by Tab would take them, and the room would see the scene move instead of the slide).
      const clicker = presenter.active() && (e.key === 'PageDown' || e.key === 'PageUp');
      if (target.closest?.('input, textarea, select') && !clicker) return;
      if (!presenter.active()) {
        if (e.key === 'p' || e.key === 'P') presenter.enter();
        return;
      }
      // A focused scene owns its keys (arrows, Space to play, Home/End to jump): a live keyboard
      // demo must not turn the slide. PageDown/PageUp (a clicker's), B, R and Esc stay with the deck.
      if (SCENE_KEYS.has(e.key) && target.closest?.('figure.scene-frame')) return;
      // While the screen is blank, a clicker's press brings the slide back, and does not move on unseen.
      if (
        doc.body.classList.contains('presenter-blank') &&
        (FORWARD.has(e.key) || BACKWARD.has(e.key))
      ) {
        doc.body.classList.remove('presenter-blank');
        e.preventDefault();
        return;
      }
      if (e.key === 'Escape') presenter.leave();
      else if (e.key === 'b' || e.key === 'B' || e.key === '.')
        doc.body.classList.toggle('presenter-blank');
      else if (e.key === 'r' || e.key === 'R') resetScene();
      else if (FORWARD.has(e.key) && !(e.key === ' ' && target.closest?.('button, summary, a')))
        move(1);
      else if (BACKWARD.has(e.key)) move(-1);
      else if (e.key === 'Home') showSlide(0);
      else if (e.key === 'End') showSlide(slides.length - 1, 'last');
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
  doc.defaultView?.addEventListener('resize', () => fit(), listen);
  doc.defaultView?.addEventListener('beforeprint', layOutPrintedDeck, listen);
  doc.defaultView?.addEventListener(
    'afterprint',
    () => {
      doc.body.classList.remove('printing-deck');
      printed?.replaceChildren();
    },
    listen,
  );
  doc.addEventListener(
    'fullscreenchange',
    () => {
      if (!doc.fullscreenElement && presenter.active()) presenter.leave();
    },
    listen,
  );
  return presenter;
}
