// Where a small plot's parts go for a given width, in CSS pixels: the drawing box, the title, the
// x labels and the legend rows (wrapped when they do not fit). The plots draw in CSS pixels, one
// viewBox unit a pixel, so their text is PLOT_FONT_PX high at every width. Pure: no DOM.
import type { PlotBox } from './speed-plot';

/** Text size of every plot label, CSS px: readable on a laptop and on a phone (the plots of "Keyframe Interpolation", "Uniqueness" and "Spherical Interpolation"). */
export const PLOT_FONT_PX = 12;
/** Room right of the box, so an end label anchored there is not cut. */
const RIGHT = 10;
/** Baseline of the title line. */
const TITLE_Y = 13;
/** The legend: swatch length, gap to its text, gap between entries, line height. */
const SWATCH = 16;
const SWATCH_GAP = 4;
const ENTRY_GAP = 14;
const LEGEND_LINE = 17;

/** What a plot needs room for (the axes of "Keyframe Interpolation", "Uniqueness", "Spherical Interpolation"). */
export interface PlotFrameSpec {
  /** Room left of the box for the y labels, CSS px. */
  readonly left: number;
  /** Height of the drawing box against its width, so the curves keep their look at every width. */
  readonly boxAspect: number;
  /** The least height of the drawing box, CSS px. */
  readonly minBoxHeight: number;
  /** Whether a title line sits above the box. */
  readonly titled: boolean;
}

/** One legend entry: its swatch runs from x to x + 16 at y − 4; its text starts at textX on baseline y. */
export interface LegendPlace {
  readonly x: number;
  readonly textX: number;
  readonly y: number;
}

/** The places of a plot's parts at one width (the axes of "Keyframe Interpolation", "Uniqueness", "Spherical Interpolation"). */
export interface PlotLayout {
  readonly width: number;
  readonly height: number;
  readonly box: PlotBox;
  /** Baseline of the title. */
  readonly titleY: number;
  /** Baseline of the labels under the x axis. */
  readonly xLabelY: number;
  readonly legend: readonly LegendPlace[];
}

/** A text's width estimated from its length, for when it cannot be measured (not yet rendered). */
export const estimatedTextWidth = (text: string): number => 0.6 * PLOT_FONT_PX * text.length;

/**
 * Lays a plot out `width` CSS px wide (the axes of "Keyframe Interpolation", "Uniqueness",
 * "Spherical Interpolation"): the box fills the width at its aspect, the legend entries (of the given text
 * widths) follow in centred rows under the x labels, starting a new row where one would overflow.
 */
export function plotLayout(
  width: number,
  spec: PlotFrameSpec,
  legendWidths: readonly number[],
): PlotLayout {
  const top = spec.titled ? TITLE_Y + 11 : 10;
  const boxWidth = Math.max(1, width - spec.left - RIGHT);
  const height = Math.max(spec.minBoxHeight, Math.round(boxWidth * spec.boxAspect));
  const box = { left: spec.left, top, width: boxWidth, height };
  const xLabelY = top + height + 15;
  const entry = (w: number) => SWATCH + SWATCH_GAP + w;
  const rows: number[][] = [];
  for (let i = 0; i < legendWidths.length; i++) {
    const row = rows[rows.length - 1];
    const used = row ? row.reduce((s, j) => s + entry(legendWidths[j]!) + ENTRY_GAP, 0) : 0;
    if (row && used + entry(legendWidths[i]!) <= width - 8) row.push(i);
    else rows.push([i]);
  }
  const legend: LegendPlace[] = [];
  rows.forEach((row, r) => {
    const rowWidth =
      row.reduce((s, j) => s + entry(legendWidths[j]!), 0) + ENTRY_GAP * (row.length - 1);
    let x = Math.max(4, (width - rowWidth) / 2);
    const y = xLabelY + LEGEND_LINE * (r + 1) + 1;
    for (const j of row) {
      legend[j] = { x, textX: x + SWATCH + SWATCH_GAP, y };
      x += entry(legendWidths[j]!) + ENTRY_GAP;
    }
  });
  const last = legend.length > 0 ? Math.max(...legend.map((p) => p.y)) : xLabelY;
  return { width, height: Math.ceil(last + 5), box, titleY: TITLE_Y, xLabelY, legend };
}
