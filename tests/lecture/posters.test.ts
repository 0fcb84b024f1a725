// The posters' place in the page (src/lecture/posters.ts): each frame of a scene that has a poster
// holds it first in its picture box, before the sentence that says what the scene is.
import { describe, expect, it } from 'vitest';
import { posterTag, withPosters } from '../../src/lecture/posters';

const frame = (id: string, suffix = '') =>
  `<figure class="scene-frame" id="scene-${id}${suffix}" data-scene="${id}" data-title="T"><figcaption>Scene: T</figcaption>` +
  `<div class="scene-body"><div class="scene-viewport"><p class="scene-placeholder scene-about">About ${id}.</p></div>` +
  `<div class="scene-controls"></div></div></figure>`;

describe('withPosters', () => {
  const poster = { id: 'gimbal-lock', width: 800, height: 560 };

  it('puts the poster first in the picture box of every frame of its scene, repeated frames too', () => {
    const html = `<main>${frame('gimbal-lock')}<p>prose</p>${frame('arcball')}${frame('gimbal-lock', '--again')}</main>`;
    const out = withPosters(html, [poster]);
    const tag = posterTag(poster);
    expect(out.split(tag)).toHaveLength(3);
    expect(out).toContain(
      `<div class="scene-viewport">${tag}<p class="scene-placeholder scene-about">About gimbal-lock.</p>`,
    );
    // A scene with no poster keeps its sentence alone.
    expect(out).toContain(
      '<div class="scene-viewport"><p class="scene-placeholder scene-about">About arcball.</p>',
    );
  });

  it('writes a sized, lazy, decorative image from the posters folder', () => {
    expect(posterTag(poster)).toBe(
      '<img class="scene-poster" src="./posters/gimbal-lock.jpg" alt="" width="800" height="560" loading="lazy" decoding="async">',
    );
  });
});
