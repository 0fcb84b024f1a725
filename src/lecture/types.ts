// The registry's types: every slide of the lecture has a place in one section.
import type { SceneId } from '../scenes/index';

/** The lecture's three parts, in the agenda's order. */
export type PartId = 'shortcomings' | 'operations' | 'rotations';

/** A part of the lecture ("Agenda"). */
export interface Part {
  readonly id: PartId;
  readonly title: string;
}

/** The interactive scene a section's frame holds. */
export interface SceneRef {
  /** Embed id and DOM id of the frame, e.g. 'gimbal-lock': a key of the scene catalog. */
  readonly id: SceneId;
  /** What the scene shows, e.g. 'Euler angles and gimbal lock'. */
  readonly title: string;
  /** One or two sentences on what the reader does there: the frame's text before it mounts, and in print. */
  readonly about: string;
}

/** One section of the page: a slide, or a run of slides on one idea. */
export interface Section {
  /** Deep link (#id) and embed id; lowercase-kebab. */
  readonly id: string;
  readonly title: string;
  readonly part: PartId;
  /** The lecture slide titles this section covers, exactly as in the lecture text, in order. */
  readonly slides: readonly string[];
  /** Short prose in our own words, as paragraphs; $…$ is inline TeX. */
  readonly prose: readonly string[];
  /** The slides' formulas (correct versions), as display TeX. */
  readonly formulas: readonly string[];
  readonly scene?: SceneRef;
  /** Ids of the derivation panels shown in this section (src/derivations). */
  readonly derivations: readonly string[];
}
