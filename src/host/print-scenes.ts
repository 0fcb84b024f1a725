// Scenes on paper. The browser lays a printed page out again, narrower, and runs no script and no
// frame while it prints: a canvas keeps the pixels it was drawn with, while the labels over it
// would move with the new layout. So before printing, each webgl scene is drawn once more and its
// picture held at the size it was drawn at, zoomed as a whole to fit PRINT_BOX (print.css), at
// PRINT_RATIO device pixels per CSS pixel; after printing it is let go. A dom scene (forms, SVG) lays itself out on paper as on screen.
import type { SceneSlot } from './scene-slot';

/**
 * The largest a scene's picture prints, in CSS pixels: 15.9 × 10.6 cm. As wide as a scene frame's
 * inside on A4 or Letter with the handout's margins, and under half of the page's printable
 * height, so a page holds at most two pictures.
 */
export const PRINT_BOX = { width: 600, height: 400 } as const;

/** Device pixels per CSS pixel of a printed picture: sharper than most screens' pictures. */
const PRINT_RATIO = 2;

/** The class a frame carries while its picture is held for printing. */
const HELD = 'scene-print-held';

/** Draws each mounted webgl scene now and holds its picture's size for the printed layout. */
export function holdForPrint(slots: readonly SceneSlot[]): void {
  for (const slot of slots) {
    if (!slot.isMounted || !slot.usesWebGL || slot.fault !== undefined) continue;
    slot.setResolution(PRINT_RATIO);
    slot.drawFrame(0);
    const viewport = slot.viewport;
    const width = viewport.clientWidth;
    const height = viewport.clientHeight;
    if (width === 0 || height === 0) continue;
    const zoom = Math.min(1, PRINT_BOX.width / width, PRINT_BOX.height / height);
    viewport.style.setProperty('--print-width', `${width}px`);
    viewport.style.setProperty('--print-height', `${height}px`);
    viewport.style.setProperty('--print-zoom', zoom.toFixed(4));
    slot.frame.classList.add(HELD);
  }
}

/** Lets every held picture follow the page's layout again. */
export function releaseAfterPrint(slots: readonly SceneSlot[]): void {
  for (const slot of slots) {
    if (!slot.frame.classList.contains(HELD)) continue;
    slot.frame.classList.remove(HELD);
    slot.setResolution(); // the screen's ratio again; drawn on the next frame it is near
    for (const name of ['--print-width', '--print-height', '--print-zoom'])
      slot.viewport.style.removeProperty(name);
  }
}
