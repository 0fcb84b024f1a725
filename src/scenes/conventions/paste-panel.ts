// The conventions scene's paste box: the text, a menu of examples, and what the parser made of it
// (the format recognised, both readings of four bare numbers, or where reading stopped). Nothing the
// reader typed is ever replaced: a failed paste keeps the last rotation and says why.
import type { SceneView } from '../../host/scene-types';
import { elementMaker, nextId, selectControl } from '../../widgets/controls';
import { formatQuat, formatShort } from '../../widgets/numbers';
import { EXAMPLES } from './examples';
import type { Ambiguous, PasteFailure, PasteResult, Reading, Recognised } from './paste';
import { tool } from './tools';

/** What the panel asks of the scene: set the text, pick a reading, agree to normalise. */
export interface PasteActions {
  setText(text: string): void;
  pick(reading: 0 | 1): void;
  normalise(): void;
}

/** What the panel shows: the text, the parse, the reading picked and whether normalising is agreed. */
export interface PasteView {
  readonly text: string;
  readonly result: PasteResult;
  readonly pick: 0 | 1 | null;
  readonly normalised: boolean;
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
  const el = elementMaker(view.frame.ownerDocument);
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
  result.setAttribute('aria-live', 'polite');
  box.setAttribute('aria-describedby', `${id}-result`);
  result.id = `${id}-result`;
  parent.append(label, box);
  const examples = selectControl(
    view,
    parent,
    'Or try',
    [['', 'an example from a tool…'], ...EXAMPLES.map((e) => [e.id, e.label] as const)],
    (value) => {
      const e = EXAMPLES.find((x) => x.id === value);
      if (e) act.setText(e.text);
      examples.show('');
    },
  );
  examples.element.classList.add('conventions-examples');
  parent.append(result);
  view.listen(box, 'input', () => act.setText(box.value));

  const line = (cls: string, text: string) => el('p', cls, text);
  // The result's buttons live only until the next render, so their listeners go with them (a
  // view.listen per render would pile up until the scene is disposed).
  const action = (parent: HTMLElement, text: string, onClick: () => void): HTMLButtonElement => {
    const row = el('div', 'scene-buttons');
    const b = el('button', 'scene-button', text);
    b.type = 'button';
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
          `These numbers have length |q| = ${formatShort(r.length, 6)}, not 1, so they are not a rotation as written. A rotation needs a unit quaternion: divide by |q|?`,
        ),
      );
      action(ask, 'Normalise it (q / |q|)', act.normalise);
      out.push(ask);
      return out;
    }
    out.push(
      line(
        'conventions-rotation',
        `It is ${r.description}: q = ${formatQuat(r.q, 4)} in the lecture’s convention.`,
      ),
    );
    for (const n of r.notes) out.push(line('conventions-note', n));
    if (r.notUnit)
      out.push(line('conventions-note', `Normalised from |q| = ${formatShort(r.length, 6)}.`));
    return out;
  };

  const readingCard = (r: Reading, i: 0 | 1, a: Ambiguous, v: PasteView): HTMLElement => {
    const card = el('div', `conventions-reading${v.pick === i ? ' is-picked' : ''}`);
    card.append(el('h4', '', `Read as ${r.label}${a.likely === i ? ' (the likelier)' : ''}`));
    card.append(line('', `${r.description}: q = ${formatQuat(r.q, 4)}`));
    if (r.notUnit)
      card.append(line('conventions-note', `|q| = ${formatShort(r.length, 6)}, shown normalised.`));
    const b = action(
      card,
      v.pick === i ? 'Shown in the picture' : `My tool writes ${r.label}`,
      () => act.pick(i),
    );
    b.disabled = v.pick === i;
    return card;
  };

  const ambiguous = (a: Ambiguous, v: PasteView): HTMLElement[] => {
    const out = [
      line('conventions-found', `Four bare numbers: w could be first or last. ${a.hint}`),
      line(
        'conventions-ask-line',
        v.pick === null
          ? 'Which does your tool print? Decide first, then look at the picture.'
          : '',
      ),
    ];
    const cards = el('div', 'conventions-readings');
    cards.append(readingCard(a.readings[0], 0, a, v), readingCard(a.readings[1], 1, a, v));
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
      const r = v.result;
      box.setAttribute('aria-invalid', String(!r.ok));
      const parts = !r.ok
        ? failed(r, v.text)
        : r.kind === 'recognised'
          ? recognised(r, v)
          : ambiguous(r, v);
      result.replaceChildren(...parts);
    },
  };
}
