// The conventions scene's paste box: the text, examples to try, and what the parser made of it
// (the format recognised, both readings of four bare numbers, or where reading stopped). Nothing the
// reader typed is lost: a failed paste keeps the last rotation and says why, and an example taken
// in place of the reader's own text can be undone with one click.
import type { SceneView } from '../../host/scene-types';
import { disclosure, elementMaker, nextId } from '../../widgets/controls';
import { formatQuat } from '../../widgets/numbers';
import { EXAMPLES } from './examples';
import type { Ambiguous, PasteFailure, PasteResult, Reading, Recognised } from './paste';
import { tool } from './tools';

/** Which reading of four bare numbers the reader chose: w first, w last, or w last in the hinted tool's axes. */
export type Pick = 0 | 1 | 'tool';

/** What the panel asks of the scene: set the text (typed, or an example), pick a reading, normalise. */
export interface PasteActions {
  setText(text: string, from: 'reader' | 'example'): void;
  restoreOwn(): void;
  pick(reading: Pick): void;
  normalise(): void;
}

/** What the panel shows: the text, the parse, the reading picked, normalising agreed, the reader's own text. */
export interface PasteView {
  readonly text: string;
  readonly result: PasteResult;
  readonly pick: Pick | null;
  readonly normalised: boolean;
  /** What the reader last typed or pasted, when an example has replaced it (else null). */
  readonly ownText: string | null;
}

/** The mounted panel: `show` renders a state. */
export interface PastePanel {
  show(v: PasteView): void;
}

/** The text around a failure, with a marker under the character where reading stopped. */
export function failureExcerpt(text: string, at: number): { line: string; marker: string } {
  const start = text.lastIndexOf('\n', Math.max(0, at - 1)) + 1;
  const endAt = text.indexOf('\n', at);
  const end = endAt < 0 ? text.length : endAt;
  const from = Math.max(start, at - 30);
  const line = `${from > start ? '…' : ''}${text.slice(from, Math.min(end, at + 30))}${end > at + 30 ? '…' : ''}`;
  const offset = at - from + (from > start ? 1 : 0);
  return { line, marker: `${' '.repeat(Math.max(0, offset))}^` };
}

/** Builds the paste box into `parent`. */
export function pastePanel(view: SceneView, parent: HTMLElement, act: PasteActions): PastePanel {
  const doc = view.frame.ownerDocument;
  const el = elementMaker(doc);
  const id = nextId('conventions-paste');
  const label = el(
    'label',
    'conventions-paste-label',
    'Paste a rotation from your code or console',
  );
  label.htmlFor = id;
  const box = el('textarea', 'conventions-paste');
  box.id = id;
  box.rows = 3;
  box.spellcheck = false;
  box.autocomplete = 'off';
  const result = el('div', 'conventions-result');
  result.id = `${id}-result`;
  result.setAttribute('aria-live', 'polite');
  box.setAttribute('aria-describedby', result.id);
  const own = el('button', 'scene-button button-quiet conventions-own', 'Back to what you pasted');
  own.type = 'button';
  own.hidden = true;
  view.listen(own, 'click', () => {
    act.restoreOwn();
    box.focus(); // the button hides itself: the reader is back at their text
  });
  parent.append(label, box, own);
  const examples = disclosure(view, parent, 'Nothing to paste? Try what a tool prints');
  const list = el('div', 'conventions-examples');
  for (const e of EXAMPLES) {
    const b = el('button', 'scene-button button-quiet conventions-example', e.label);
    b.type = 'button';
    view.listen(b, 'click', () => act.setText(e.text, 'example'));
    list.append(b);
  }
  examples.append(list);
  parent.append(result);
  view.listen(box, 'input', () => act.setText(box.value, 'reader'));

  const line = (cls: string, text: string) => el('p', cls, text);
  // The result's buttons live only until the next render, so their listeners go with them (a
  // view.listen per render would pile up until the scene is disposed). Each has a key, so that the
  // one that had focus has it again after the render (the reader's place for Tab is kept).
  const action = (
    parent: HTMLElement,
    key: string,
    text: string,
    onClick: () => void,
  ): HTMLButtonElement => {
    const row = el('div', 'scene-buttons');
    const b = el('button', 'scene-button', text);
    b.type = 'button';
    b.dataset.key = key;
    b.addEventListener('click', onClick);
    row.append(b);
    parent.append(row);
    return b;
  };

  const recognised = (r: Recognised, v: PasteView): HTMLElement[] => {
    const name = r.format.toolId === null ? '' : tool(r.format.toolId).name;
    const who = name === '' || r.format.label.startsWith(name) ? '' : ` (${name})`;
    const also = r.alsoFrom.length
      ? `; ${r.alsoFrom.map((t) => tool(t).name).join(' and ')} write it the same way`
      : '';
    const out = [line('conventions-found', `Recognised: ${r.format.label}${who}${also}.`)];
    if (r.notUnit && !v.normalised) {
      const ask = el('div', 'conventions-ask');
      ask.append(
        line(
          '',
          `These numbers have length |q| = ${r.lengthText}, not 1, so they are not a rotation as written. A rotation needs a unit quaternion: divide by |q|?`,
        ),
      );
      action(ask, 'normalise', 'Normalise it (q / |q|)', act.normalise);
      out.push(ask);
      return out;
    }
    out.push(
      line(
        'conventions-rotation',
        `It is ${r.description}: q = ${formatQuat(r.q, 4)} in the lecture’s axes.`,
      ),
    );
    for (const n of r.notes) out.push(line('conventions-note', n));
    return out;
  };

  const readingCard = (
    r: Reading,
    i: Pick,
    heading: string,
    button: string,
    v: PasteView,
  ): HTMLElement => {
    const card = el('div', `conventions-reading${v.pick === i ? ' is-picked' : ''}`);
    card.append(el('h4', '', heading));
    card.append(line('', `${r.description}: q = ${formatQuat(r.q, 4)} in the lecture’s axes`));
    if (r.notUnit)
      card.append(line('conventions-note', `|q| = ${r.lengthText}, shown normalised.`));
    const b = action(card, `pick-${i}`, button, () => act.pick(i));
    b.setAttribute('aria-pressed', String(v.pick === i));
    b.classList.toggle('button-quiet', v.pick !== i);
    return card;
  };

  const ambiguous = (a: Ambiguous, v: PasteView): HTMLElement[] => {
    const picked =
      v.pick === 'tool' && a.toolReading
        ? `w last, in ${tool(a.toolReading.toolId).name}’s axes`
        : `w ${v.pick === 0 ? 'first' : 'last'}`;
    const out = [
      line('conventions-found', `Four bare numbers: w could be first or last. ${a.hint}`),
      line(
        'conventions-ask-line',
        v.pick === null
          ? 'Which does your tool print? Decide first, then look at the picture.'
          : `The picture shows it read ${picked}.`,
      ),
    ];
    const likely = (i: 0 | 1) => (a.likely === i ? ': the likelier' : '');
    const [first, last] = a.readings;
    const cards = el('div', 'conventions-readings');
    cards.append(
      readingCard(
        first,
        0,
        `If w is first, ${first.label}${likely(0)}`,
        `My tool writes ${first.label}`,
        v,
      ),
      readingCard(
        last,
        1,
        `If w is last, ${last.label}${likely(1)}`,
        `My tool writes ${last.label}`,
        v,
      ),
    );
    if (a.toolReading) {
      const name = tool(a.toolReading.toolId).name;
      cards.append(
        readingCard(
          a.toolReading.reading,
          'tool',
          `If it is ${name}’s, ${last.label} in ${name}’s own axes`,
          `It came from ${name}`,
          v,
        ),
      );
    }
    out.push(cards);
    const f = a.fingerprint;
    for (const t of [f.verdict, f.cosine, f.identity]) if (t) out.push(line('conventions-note', t));
    return out;
  };

  const failed = (f: PasteFailure, text: string): HTMLElement[] => {
    const msg = line('conventions-error', f.message);
    msg.setAttribute('role', 'alert');
    const out: HTMLElement[] = [msg];
    if (text.trim() !== '') {
      const { line: excerpt, marker } = failureExcerpt(text, f.at);
      const pre = el('pre', 'conventions-excerpt', `${excerpt}\n${marker}`);
      pre.setAttribute('aria-hidden', 'true');
      out.push(pre);
    }
    out.push(line('conventions-note', 'The picture keeps the last rotation that was read.'));
    return out;
  };

  return {
    show(v) {
      if (box.value !== v.text) box.value = v.text;
      own.hidden = v.ownText === null;
      const r = v.result;
      box.setAttribute('aria-invalid', String(!r.ok));
      const focused = (doc.activeElement as HTMLElement | null)?.dataset?.key;
      const parts = !r.ok
        ? failed(r, v.text)
        : r.kind === 'recognised'
          ? recognised(r, v)
          : ambiguous(r, v);
      const hadFocus = focused !== undefined && result.contains(doc.activeElement);
      result.replaceChildren(...parts);
      if (hadFocus) result.querySelector<HTMLElement>(`[data-key="${focused}"]`)?.focus();
    },
  };
}
