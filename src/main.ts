/** Composition root: enhances the pre-rendered lecture (steppers, deep links, presenter, embed). */
import 'katex/dist/katex.min.css';
import './styles/main.css';
import './styles/errata.css';
import './styles/lessons.css';
import './styles/presenter.css';
import './styles/print.css';
// The action scene's pinned copies beside its proof panels, laid out before the scene loads.
import './scenes/action/copy.css';
import { setUpContents } from './ui/contents';
import { enterEmbed, embedIdFrom } from './ui/embed';
import { setUpEmbedSnippets } from './ui/embed-snippets';
import { setUpLessons } from './ui/lessons/index';
import { watchOverflow } from './ui/overflow';
import { readPageIndex, resolveHash } from './ui/page-index';
import { createPresenter, type Presenter } from './ui/presenter';
import { setUpPresenterNotes } from './ui/presenter-notes';
import { createStepper, type Stepper } from './ui/stepper';
import { keepQuatOrder } from './ui/quat-order-setting';
import { quatOrderSwitch } from './widgets/quat-order-switch';

// The derivations' check functions (their TeX is already on the page, typeset at build time).
import { derivations } from './derivations/index';

// Before any readout is written: the page-wide quaternion order, from the address or storage.
keepQuatOrder(window);

const embedId = embedIdFrom(location.search);
if (embedId !== null) enterEmbed(document, embedId);

setUpLessons(document);

let presenter: Presenter | undefined;
const overflow = watchOverflow(document);
const steppers = new Map<string, Stepper>();
const byId = new Map(derivations.map((d) => [d.id, d]));
for (const panel of document.querySelectorAll<HTMLElement>('[data-derivation]')) {
  const d = byId.get(panel.dataset.derivation ?? '');
  if (!d) continue;
  steppers.set(
    d.id,
    createStepper(panel, d, {
      keysTakenElsewhere: () => presenter?.active() ?? false,
      onOpen: (step) => overflow.watch(step),
      onUserStep: (s, stepId) => {
        if (!presenter?.active())
          history.replaceState(
            null,
            '',
            `${location.pathname}${location.search}#${s.id}-${stepId}`,
          );
      },
    }),
  );
}

/** Opens the place a hash names: scrolls there, and opens a derivation to the named step; returns its element. */
function openHash(scroll: boolean): HTMLElement | undefined {
  const target = resolveHash(location.hash, readPageIndex(document));
  if (!target) return undefined;
  if (target.kind === 'step') steppers.get(target.derivation)?.show(target.index);
  const domId =
    target.kind === 'step'
      ? `${target.derivation}-${target.step}`
      : target.kind === 'scene'
        ? `scene-${target.id}`
        : target.kind === 'part' || target.kind === 'predict' || target.kind === 'quiz'
          ? `${target.kind}-${target.id}`
          : target.id;
  const element = document.getElementById(domId);
  // In presenter mode the deck shows the place (an element scrolled into view would move the slide).
  if (scroll && !presenter?.active())
    element?.scrollIntoView({ block: 'start', behavior: 'instant' });
  return element ?? undefined;
}

let stopRelanding = (): void => {};

/**
 * Opens the hash's place, and keeps landing on it: late fonts, and scenes mounting above the
 * target, move things, so for a few seconds it lands again whenever the page's height changes,
 * until the reader scrolls, taps or types. (On load, and for every link within the page.)
 */
function landOnHash(): HTMLElement | undefined {
  stopRelanding();
  const place = openHash(true);
  if (!location.hash) return place;
  const stop = new AbortController();
  const relander = new ResizeObserver(() => openHash(true));
  const timer = setTimeout(() => stopRelanding(), 4000);
  stopRelanding = () => {
    relander.disconnect();
    stop.abort();
    clearTimeout(timer);
  };
  relander.observe(document.body);
  for (const type of ['wheel', 'touchstart', 'keydown', 'pointerdown']) {
    addEventListener(type, () => stopRelanding(), {
      once: true,
      passive: true,
      signal: stop.signal,
    });
  }
  return place;
}

const notesWindow =
  embedId === null && new URLSearchParams(location.search).get('present') === 'notes';
if (notesWindow) setUpPresenterNotes(document);
if (embedId === null && !notesWindow) {
  presenter = createPresenter(document, steppers);
  const placeOfHash = landOnHash();
  // A link followed while presenting opens its slide.
  addEventListener('hashchange', () => {
    const place = landOnHash();
    if (presenter?.active() && place) presenter.enter(place);
  });
  const presentButton = document.querySelector<HTMLButtonElement>('[data-action="present"]');
  if (presentButton) {
    presentButton.hidden = false;
    presentButton.addEventListener('click', () => presenter?.enter());
  }
  if (new URLSearchParams(location.search).has('present')) presenter.enter(placeOfHash);
  setUpEmbedSnippets(document);
  setUpContents(document, location.hash);
  const contentsList = document.querySelector<HTMLElement>('nav.toc .toc-details ol');
  if (contentsList) contentsList.before(quatOrderSwitch(contentsList.parentElement!).element);
}
// Paper shows every step (src/styles/print.css), so every step's content must be in the page.
addEventListener('beforeprint', () => {
  for (const stepper of steppers.values()) stepper.openAll();
});

// Scenes (three.js, and each scene's file) load only when the page has scene frames.
if (document.querySelector('figure.scene-frame[data-scene]')) {
  Promise.all([import('./host/mount-scenes'), import('./scenes/index')])
    .then(([{ mountScenes }, { sceneCatalog }]) => mountScenes(document, sceneCatalog))
    .catch((error: unknown) => {
      for (const frame of document.querySelectorAll<HTMLElement>(
        'figure.scene-frame[data-scene]',
      )) {
        const note = document.createElement('p');
        note.className = 'scene-load-failed';
        note.setAttribute('role', 'status');
        note.textContent =
          'The interactive scenes could not be loaded (reload the page to try again).';
        frame.append(note);
      }
      console.warn('Scenes failed to load:', error);
    });
}

document.documentElement.dataset.ready = 'true';
