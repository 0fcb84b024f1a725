// Play and pause for a scene whose state has a time t from 0 to 1 and a `playing` flag: play runs
// t to 1 frame by frame (from 0 again when it is at the end), pause stops it, and the animation is
// cancelled when the scene is disposed. And, for a scene's one-off animations, a slot that holds one
// animation at a time.
import type { AnimationTick, SceneView } from '../host/scene-types';
import type { Store } from '../state/store';

/** The part of a scene's state that playback moves. */
export interface TimelineState {
  readonly t: number;
  readonly playing: boolean;
}

/** Play/pause of a timeline ("Keyframe Interpolation", "Spherical Interpolation"). */
export interface Playback {
  play(): void;
  pause(): void;
  /** Plays when paused, pauses when playing (the Play button and Space). */
  toggle(): void;
}

/**
 * Playback of `state`'s t ("Keyframe Interpolation", "Spherical Interpolation"): `advance` gives the
 * next t after dt seconds. With `jumpWhenReduced` and reduced motion asked for, play jumps to the
 * other end instead of animating.
 */
export function timelinePlayback(
  view: SceneView,
  state: Store<TimelineState>,
  advance: (t: number, dtSeconds: number) => number,
  jumpWhenReduced = false,
): Playback {
  let stop: (() => void) | undefined;
  const pause = () => {
    stop?.();
    stop = undefined;
    state.set({ playing: false });
  };
  const play = () => {
    if (stop) return;
    if (jumpWhenReduced && view.reducedMotion)
      return void state.set({ t: state.get().t >= 1 ? 0 : 1 });
    if (state.get().t >= 1) state.set({ t: 0 });
    state.set({ playing: true });
    stop = view.animate((dt) => {
      const t = advance(state.get().t, dt);
      state.set({ t, playing: t < 1 });
      state.flush(); // this frame draws the new time
      if (t >= 1) stop = undefined;
      return t < 1;
    });
  };
  view.onDispose(() => {
    stop?.();
    stop = undefined;
  });
  return { play, pause, toggle: () => (stop ? pause() : play()) };
}

/** One animation at a time: a new one replaces the one running, any input can stop it. */
export interface AnimationSlot {
  /** Stops the running animation, if any, and plays `tick` (as SceneView.animate). */
  play(tick: AnimationTick): void;
  /** Stops the running animation, if any. */
  stop(): void;
}

/** An animation slot of `view` ("Euler Angles" play into lock, "Uniqueness" slerp q → −q, "Great Circle Rotation" turn, "Arcball Controller" spin). */
export function animationSlot(view: SceneView): AnimationSlot {
  let cancel: (() => void) | undefined;
  const stop = () => {
    cancel?.();
    cancel = undefined;
  };
  return {
    play(tick) {
      stop();
      cancel = view.animate(tick);
    },
    stop,
  };
}
