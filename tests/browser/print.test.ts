// The printed handout, as Chromium prints the page to PDF (A4): every scene as its picture with its
// readouts, at most two pictures to a page, every derivation in its final state, and no derivation
// that fits on a page cut by a page break. The PDF is kept in test-results/ for a person to read.
import { mkdir, writeFile } from 'node:fs/promises';
import { beforeAll, expect, it } from 'vitest';
import { PRINT_BOX } from '../../src/host/print-scenes';
import { describeInBrowser, sharedApp } from './harness';
import { readPdf, squeezed, type PdfPage } from './pdf-pages';

/** A4 with the handout's 15 mm margins (print.css), in CSS pixels: 180 × 267 mm. */
const PRINTABLE = { width: 680, height: 1009 };

/** What the page showed of a scene frame when it printed. */
interface FrameShown {
  id: string;
  caption: string;
  kind: string;
  state: string;
  frames: number;
  readout: string;
}

/** A derivation panel: its head's plain text (the runs between formulas), how many steps it has, and its printed height. */
interface DerivationShown {
  id: string;
  head: string[];
  steps: number;
  height: number;
}

describeInBrowser('printed handout', { timeout: 300_000 }, () => {
  const app = sharedApp('');
  let pages: PdfPage[] = [];
  let frames: FrameShown[] = [];
  let derivations: DerivationShown[] = [];
  let overflows: string[] = [];

  beforeAll(async () => {
    const { page } = app();
    // Printing mounts every scene in the print task, once their code has loaded (while idle).
    await page.waitForFunction(() => window.__sceneStats?.printReady === true);
    const pdf = await page.pdf({ format: 'A4', preferCSSPageSize: true });
    await mkdir('test-results', { recursive: true });
    await writeFile('test-results/handout.pdf', pdf);
    frames = await page.$$eval('figure.scene-frame[data-scene]', (all) =>
      all.map((f) => ({
        id: f.id,
        caption: f.querySelector('figcaption')?.textContent ?? '',
        kind: (f as HTMLElement).dataset.sceneKind ?? '',
        state: (f as HTMLElement).dataset.sceneState ?? '',
        frames: Number((f as HTMLElement).dataset.frames ?? 0),
        // The first readout on show (a hidden one is not printed).
        readout:
          [...f.querySelectorAll<HTMLElement>('.scene-readout')].find(
            (r) => r.getClientRects().length > 0,
          )?.innerText ?? '',
      })),
    );
    // The printed layout, measured at the printable width (the steps are all in the page now),
    // with the pictures held as beforeprint holds them: at their size on this 1280 px screen.
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    await page.setViewportSize({ width: PRINTABLE.width, height: PRINTABLE.height });
    await page.emulateMedia({ media: 'print' });
    overflows = await page.$$eval('figure.scene-frame[data-scene]', (all) =>
      all.flatMap((f) => {
        const viewport = f.querySelector<HTMLElement>('.scene-viewport');
        if (!viewport?.style.getPropertyValue('--print-width')) return [];
        const inside = f.getBoundingClientRect();
        const picture = viewport.getBoundingClientRect();
        const held = parseFloat(viewport.style.getPropertyValue('--print-width'));
        const zoom = parseFloat(viewport.style.getPropertyValue('--print-zoom'));
        const over = Math.round(picture.right - (inside.right - 1));
        // Held: the labels over the picture were placed for the size it was drawn at.
        const off = Math.abs(picture.width - held * zoom);
        return [
          ...(over > 0 ? [`${f.id}: ${over} px past the frame`] : []),
          ...(off > 1 ? [`${f.id}: ${picture.width} px wide, not its held ${held} × ${zoom}`] : []),
        ];
      }),
    );
    await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
    derivations = await page.$$eval('section.derivation', (all) =>
      all.map((d) => ({
        id: d.id,
        head: (() => {
          // A formula prints as glyphs in an order of their own: keep the text around formulas.
          const head = d.querySelector('.derivation-head')!.cloneNode(true) as HTMLElement;
          for (const formula of head.querySelectorAll('.katex')) formula.replaceWith('\u0000');
          return (head.textContent ?? '').split('\u0000');
        })(),
        steps: d.querySelectorAll('.step').length,
        height: d.getBoundingClientRect().height,
      })),
    );
    await page.emulateMedia({ media: null });
    pages = await readPdf(new Uint8Array(pdf), PRINT_BOX.width / 2);
  }, 300_000);

  /** The first page whose text holds `text` (compared without whitespace), or -1. */
  const pageWith = (text: string): number =>
    pages.findIndex((p) => p.text.includes(squeezed(text)));

  /** Where a derivation's head is in `text`: its runs of plain text in order, a formula's glyphs apart. */
  const headIn = (text: string, head: string[]): number =>
    text.search(
      new RegExp(
        head
          .map(squeezed)
          .filter((run) => run !== '')
          .map((run) => run.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'))
          .join('[^]{0,80}?'),
      ),
    );

  it('mounted and drew every scene to print it', () => {
    expect(frames.length).toBeGreaterThan(10);
    for (const f of frames) {
      expect({ id: f.id, state: f.state }).toEqual({ id: f.id, state: 'mounted' });
      if (f.kind === 'webgl')
        expect({ id: f.id, drawn: f.frames > 0 }).toEqual({ id: f.id, drawn: true });
    }
  });

  it('prints each scene’s caption with its picture (not an empty frame) and its readouts', () => {
    for (const f of frames) {
      const at = pageWith(f.caption);
      expect({ id: f.id, found: at >= 0 }).toEqual({ id: f.id, found: true });
      if (f.kind === 'webgl') {
        const pictures = pages[at]!.pictures;
        expect({ id: f.id, pictures: pictures.length > 0 }).toEqual({ id: f.id, pictures: true });
        // Drawn, not blank: shading, lines and colours.
        for (const p of pictures) expect(p.colours).toBeGreaterThan(8);
      }
      // The key numbers: the first readout, on the caption's page or the next one.
      if (f.readout) {
        const near = pages[at]!.text + (pages[at + 1]?.text ?? '');
        expect({ id: f.id, readout: near.includes(squeezed(f.readout)) }).toEqual({
          id: f.id,
          readout: true,
        });
      }
    }
  });

  it('prints each picture at the size it was drawn, zoomed to fit inside its frame', () => {
    expect(overflows).toEqual([]);
  });

  it('prints at most one scene picture per half page', () => {
    for (const [n, p] of pages.entries())
      expect({ page: n + 1, pictures: Math.min(p.pictures.length, 3) }).toEqual({
        page: n + 1,
        pictures: Math.min(p.pictures.length, 2),
      });
  });

  it('prints every derivation in its final state: all its steps', () => {
    expect(derivations.length).toBeGreaterThan(20);
    const all = pages.map((p) => p.text).join('');
    for (const d of derivations) {
      const at = headIn(all, d.head);
      expect({ id: d.id, found: at >= 0 }).toEqual({ id: d.id, found: true });
      expect(all.indexOf(`Step${d.steps}`, at)).toBeGreaterThan(at);
    }
  });

  it('keeps each derivation that fits on a page on one page', () => {
    // Where every derivation's head is printed: a panel's text runs from its head to the next one.
    const heads = derivations.map((d) => ({
      d,
      page: pages.findIndex((p) => headIn(p.text, d.head) >= 0),
    }));
    const fitting = heads.filter(({ d }) => d.height < PRINTABLE.height * 0.95);
    expect(fitting.length).toBeGreaterThan(10);
    for (const { d, page } of fitting) {
      const text = pages[page]!.text;
      const start = headIn(text, d.head);
      const next = heads
        .filter((h) => h.page === page && h.d !== d)
        .map((h) => headIn(text, h.d.head))
        .filter((i) => i > start);
      const end = next.length > 0 ? Math.min(...next) : text.length;
      // Its last step is on the page its head is on, before the next panel begins.
      const last = new RegExp(`Step${d.steps}(?!\\d)`).test(text.slice(start, end));
      expect({ id: d.id, page: page + 1, lastStepOnSamePage: last }).toEqual({
        id: d.id,
        page: page + 1,
        lastStepOnSamePage: true,
      });
    }
  });

  it('prints no control that only works on screen', () => {
    for (const p of pages) expect(p.text).not.toContain('Savepicture');
  });
});
