// Wires every lesson on the page (src/lessons, rendered at build time): checkpoints, exercises
// and self-tests. They need no scene and no WebGL.
import { setUpCheckpoint } from './checkpoint';
import { setUpExercise } from './exercise';
import { setUpSelfTest } from './self-test';

export { REVEAL_EVENT } from './checkpoint';

/** Wires the lessons inside `root`. */
export function setUpLessons(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>('[data-predict]')) setUpCheckpoint(el);
  for (const el of root.querySelectorAll<HTMLElement>('[data-exercise]')) setUpExercise(el);
  for (const el of root.querySelectorAll<HTMLElement>('[data-quiz]')) setUpSelfTest(el);
}
