// The registry's types: every slide of the lecture has a place in one section.

/** The lecture's three parts, in the agenda's order. */
export type PartId = 'shortcomings' | 'operations' | 'rotations';

/** A part of the lecture ("Agenda"). */
export interface Part {
  readonly id: PartId;
  readonly title: string;
}

/** The interactive scene a section's frame holds (or will hold). */
export interface SceneRef {
  /** Embed id and DOM id of the frame, e.g. 'gimbal-lock'. */
  readonly id: string;
  /** What the scene shows, e.g. 'Euler angles and gimbal lock'. */
  readonly title: string;
}

/** A visible note where the app corrects the slide (ERRATA.md). */
export interface ErratumNote {
  readonly number: number;
  /** "The slide has …; correct is …". May contain $inline TeX$. */
  readonly note: string;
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
  readonly errata?: readonly ErratumNote[];
  readonly scene?: SceneRef;
  /** Ids of the derivation panels shown in this section (src/derivations). */
  readonly derivations: readonly string[];
}
