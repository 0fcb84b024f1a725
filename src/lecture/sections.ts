// The slide registry: every slide of the lecture has a place in one section, in the lecture's
// order. The table of contents, deep links, presenter mode and embed ids are generated from it.
import { shortcomingsSections } from './sections-shortcomings';
import { operationsSections } from './sections-operations';
import { actionSections } from './sections-rotations';
import { appliedSections } from './sections-rotations-applied';
import type { Part, Section } from './types';

/** The lecture's three parts, in the agenda's order ("Agenda"). */
export const parts: readonly Part[] = [
  { id: 'shortcomings', title: 'Shortcomings of other rotation methods' },
  { id: 'operations', title: 'Quaternion operations' },
  { id: 'rotations', title: 'Rotations with quaternions' },
];

/** Every section of the page, in the lecture's order, from "Euler Angles" to "Arcball Version". */
export const sections: readonly Section[] = [
  ...shortcomingsSections,
  ...operationsSections,
  ...actionSections,
  ...appliedSections,
];
