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

/** How a section is shown in presenter mode's deck (src/ui/presenter.ts): what the room reads. */
export interface SlideSpec {
  /** One or two short sentences for the room, in our own words ($…$ inline TeX). The long prose stays in the article and the speaker notes. */
  readonly lead: string;
  /** Which of the section's `formulas` is the slide's key formula: 0 when absent; none when the section has no formulas. */
  readonly formula?: number;
  /**
   * The scene's state when its slide is shown, store by store in the order the scene asks for them
   * (view.keep), e.g. [{ pitch: degToRad(85) }]: only the fields given change. Reset returns there.
   */
  readonly sceneStart?: readonly Readonly<Record<string, unknown>>[];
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
  /** Its slide in presenter mode. */
  readonly deck: SlideSpec;
}
