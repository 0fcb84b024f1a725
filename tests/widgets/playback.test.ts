// The animation slot: one animation at a time, a new one replaces the one running, stop cancels it.
import { describe, expect, it } from 'vitest';
import type { AnimationTick, SceneView } from '../../src/host/scene-types';
import { animationSlot } from '../../src/widgets/playback';

/** A view whose animate() only records the ticks that are playing. */
function fakeView(): { view: SceneView; playing: Set<AnimationTick> } {
  const playing = new Set<AnimationTick>();
  const animate = (tick: AnimationTick) => {
    playing.add(tick);
    return () => void playing.delete(tick);
  };
  return { view: { animate } as unknown as SceneView, playing };
}

describe('animationSlot', () => {
  it('plays one animation at a time: a new one replaces the one running', () => {
    const { view, playing } = fakeView();
    const slot = animationSlot(view);
    const first: AnimationTick = () => true;
    const second: AnimationTick = () => true;
    slot.play(first);
    expect([...playing]).toEqual([first]);
    slot.play(second);
    expect([...playing]).toEqual([second]);
  });

  it('stop cancels the running animation, and does nothing when none runs', () => {
    const { view, playing } = fakeView();
    const slot = animationSlot(view);
    slot.stop();
    slot.play(() => true);
    slot.stop();
    expect(playing.size).toBe(0);
    slot.stop();
    expect(playing.size).toBe(0);
  });
});
