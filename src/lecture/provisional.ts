// A stand-in registry used only while src/lecture/sections.ts does not exist yet: one section per
// scene id fixed in the brief, so the page (and its scene frames) can be built and tested early.
import type { Part, Section } from './types';

/** The agenda's three parts. */
export const provisionalParts: Part[] = [
  { id: 'shortcomings', title: 'Shortcomings of other rotation methods' },
  { id: 'operations', title: 'Quaternion operations' },
  { id: 'rotations', title: 'Rotations with quaternions' },
];

const scenes: [Section['part'], string, string][] = [
  ['shortcomings', 'gimbal-lock', 'Euler angles and gimbal lock'],
  ['shortcomings', 'cardan-orders', 'Cardan angles in different orders'],
  ['shortcomings', 'keyframe-interpolation', 'Keyframe interpolation'],
  ['shortcomings', 'great-circle', 'Great circle rotation'],
  ['operations', 'complex-plane', 'Complex numbers as points in the plane'],
  ['operations', 'three-vs-four', 'From three coordinates to four'],
  ['operations', 'quaternion-calculator', 'Quaternion calculator'],
  ['rotations', 'action', 'The action of a quaternion'],
  ['rotations', 'q-and-minus-q', 'q and −q'],
  ['rotations', 'quaternion-matrix', 'Quaternion and rotation matrix'],
  ['rotations', 'interpolation', 'Spherical interpolation'],
  ['rotations', 'why-quaternions', 'Why quaternions'],
  ['rotations', 'arcball', 'The arcball'],
];

/** One placeholder section per scene. */
export const provisionalSections: Section[] = scenes.map(([part, id, title]) => ({
  id: `section-${id}`,
  title,
  part,
  slides: [],
  prose: ['The text of this section is being written.'],
  formulas: [],
  scene: { id, title },
  derivations: [],
}));
