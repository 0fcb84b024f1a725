// "Save picture" on every scene: a PNG of the scene as it is now, at 2× its size on the page, with
// its title above and its readouts below, for a lecturer's slides. The title and readouts are also
// written into the file as text (png-text.ts).
import { composePicture } from './compose';
import { withText } from './png-text';

/** How much larger than on the page the saved picture is. */
export const PICTURE_SCALE = 2;

/** What a scene slot gives its Save picture button. */
export interface PictureSource {
  readonly id: string;
  readonly frame: HTMLElement;
  /** What the picture shows: the viewport of a webgl scene; a dom scene's viewport and controls together. */
  readonly picture: HTMLElement;
  readonly controls: HTMLElement;
  /** The on-screen canvas, and the same picture drawn again at `scale` (undefined: no WebGL picture). */
  renderAt(scale: number): { canvas: HTMLCanvasElement; picture: HTMLCanvasElement } | undefined;
}

/** The scene's title, as its frame's caption gives it (without the "Scene:" label). */
export function sceneTitle(frame: HTMLElement): string {
  return frame.dataset.title ?? frame.querySelector('figcaption')?.textContent ?? '';
}

/**
 * The readouts the scene shows now, one per line, in order (hidden and empty ones left out): those
 * drawn on the picture first (widgets/controls.ts pictureReadouts), then the controls'.
 */
export function sceneReadouts(body: HTMLElement): string[] {
  return [...body.querySelectorAll<HTMLElement>('.scene-readout')]
    .filter((el) => el.getClientRects().length > 0)
    .map((el) => el.innerText.trim())
    .filter((text) => text !== '');
}

/** How long "Saved …" stays over the picture's corner. */
const SAVED_NOTE_MS = 4000;

/** The file name a scene's picture is saved under. */
export const pictureFileName = (id: string): string => `quaternions-${id}.png`;

/** The PNG bytes of the scene's picture, with its title and readouts written in as text. */
export async function scenePicture(source: PictureSource): Promise<Uint8Array> {
  const title = sceneTitle(source.frame);
  const readouts = sceneReadouts(source.controls.parentElement ?? source.controls);
  const drawn = source.renderAt(PICTURE_SCALE);
  const canvas = await composePicture({
    title,
    picture: source.picture,
    // A picture that holds the controls shows their readouts already.
    readouts: source.picture.contains(source.controls) ? [] : readouts,
    substitutes: new Map(drawn ? [[drawn.canvas, drawn.picture]] : []),
    scale: PICTURE_SCALE,
  });
  const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
  if (!blob) throw new Error('the browser could not encode the picture');
  const png = new Uint8Array(await blob.arrayBuffer());
  return withText(png, {
    Title: title,
    Description: readouts.join('\n'),
    Software: 'Quaternions, interactively',
  });
}

/** Hands `bytes` to the browser as a download named `name`. */
function download(doc: Document, bytes: Uint8Array, name: string): void {
  const url = URL.createObjectURL(new Blob([bytes as BlobPart], { type: 'image/png' }));
  const link = doc.createElement('a');
  link.href = url;
  link.download = name;
  link.hidden = true;
  doc.body.append(link);
  link.click();
  link.remove();
  // The download has read the URL by the time a later task runs; a minute leaves room for slow disks.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/** Adds the Save picture button at the top right of the scene's frame, with the note under it that says how saving went; returns their removal. */
export function addSaveButton(source: PictureSource): () => void {
  const doc = source.frame.ownerDocument;
  const tools = doc.createElement('div');
  tools.className = 'scene-tools';
  const button = doc.createElement('button');
  button.type = 'button';
  button.className = 'scene-tool button-quiet button-small';
  button.textContent = 'Save picture';
  const title = sceneTitle(source.frame);
  button.setAttribute('aria-label', `Save picture of “${title}” (PNG)`);
  const status = doc.createElement('span');
  status.className = 'scene-tool-status';
  status.setAttribute('role', 'status');
  tools.append(button, status);
  source.frame.querySelector('figcaption')?.after(tools);

  const save = async () => {
    button.disabled = true;
    status.textContent = 'Saving…';
    try {
      const name = pictureFileName(source.id);
      download(doc, await scenePicture(source), name);
      const saved = (status.textContent = `Saved ${name}.`);
      // The note covers a corner of the picture: it goes after a moment (a failure's stays).
      setTimeout(() => status.textContent === saved && (status.textContent = ''), SAVED_NOTE_MS);
    } catch (error) {
      const why = error instanceof Error ? error.message : String(error);
      status.textContent = `Could not save the picture: ${why}.`;
    } finally {
      button.disabled = false;
    }
  };
  const onClick = () => void save();
  button.addEventListener('click', onClick);
  return () => {
    button.removeEventListener('click', onClick);
    tools.remove();
  };
}
