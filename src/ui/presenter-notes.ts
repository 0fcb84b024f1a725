// Speaker notes (?present=notes): a second window for the lecturer's laptop while the deck is on the
// projector. It shows where the deck is, the section's full prose (the slides keep only the lead,
// the key formula and the picture) and the next slide's title, follows the deck over presenter-channel.ts,
// and its keys and buttons move the deck.
import {
  commandForKey,
  isPresenterMessage,
  openPresenterChannel,
  type PresenterCommand,
} from './presenter-channel';

/** Replaces the page with the notes view; returns its removal. */
export function setUpPresenterNotes(doc: Document): () => void {
  const sections = Array.from(doc.querySelectorAll<HTMLElement>('[data-section]'));
  const channel = openPresenterChannel();
  const abort = new AbortController();
  const titleOf = (s: HTMLElement | undefined) =>
    s?.querySelector('.section-head h3')?.textContent?.trim() ?? '';

  doc.body.classList.add('presenter-notes');
  const view = doc.createElement('main');
  view.className = 'notes-view';
  view.setAttribute('aria-label', 'Speaker notes');
  view.innerHTML =
    '<p class="notes-position" role="status"></p>' +
    '<h1 class="notes-title"></h1>' +
    '<div class="notes-prose"></div>' +
    '<p class="notes-next"></p>' +
    '<div class="notes-actions">' +
    '<button type="button" data-command="previous">Previous</button>' +
    '<button type="button" data-command="next">Next</button></div>';
  doc.body.append(view);
  const position = view.querySelector<HTMLElement>('.notes-position')!;
  const title = view.querySelector<HTMLElement>('.notes-title')!;
  const prose = view.querySelector<HTMLElement>('.notes-prose')!;
  const next = view.querySelector<HTMLElement>('.notes-next')!;

  const show = (id: string | undefined, deckPosition?: string, nextSlide?: string) => {
    const i = sections.findIndex((s) => s.id === id);
    if (!channel) {
      position.textContent =
        'This browser cannot link windows (no BroadcastChannel): the notes cannot follow the deck.';
      return;
    }
    if (i < 0) {
      position.textContent = 'Waiting for the presenter window: open the page and press P there.';
      return;
    }
    // Where the deck is ("Slide 6/76 · step 3/9"), and the section it belongs to.
    position.textContent = `${deckPosition ? `${deckPosition} · ` : ''}section ${i + 1}/${sections.length}`;
    title.textContent = titleOf(sections[i]);
    prose.replaceChildren(
      ...[...(sections[i]!.querySelector('.prose')?.children ?? [])].map((p) => p.cloneNode(true)),
    );
    const after = sections[i + 1];
    // The deck names its next slide; a deck that does not, the next section.
    const nextTitle = nextSlide ?? (after ? titleOf(after) : '');
    next.textContent = nextTitle ? `Next: ${nextTitle}` : 'Next: the end of the lecture.';
    view.dataset.section = sections[i]!.id;
  };
  show(undefined);

  const send = (command: PresenterCommand) => channel?.postMessage({ kind: 'command', command });
  channel?.addEventListener(
    'message',
    (e) => {
      if (isPresenterMessage(e.data) && e.data.kind === 'place')
        show(e.data.section, e.data.position, e.data.next);
    },
    { signal: abort.signal },
  );
  channel?.postMessage({ kind: 'hello' });
  view.addEventListener(
    'click',
    (e) => {
      const command = (e.target as HTMLElement).closest<HTMLElement>('[data-command]')?.dataset
        .command;
      if (command === 'next' || command === 'previous') send(command);
    },
    { signal: abort.signal },
  );
  doc.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      if (e.key === ' ' && (e.target as HTMLElement).closest?.('button')) return;
      const command = commandForKey(e.key);
      if (!command) return;
      e.preventDefault();
      send(command);
    },
    { signal: abort.signal },
  );
  return () => {
    abort.abort();
    channel?.close();
    view.remove();
    doc.body.classList.remove('presenter-notes');
  };
}
