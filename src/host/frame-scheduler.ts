// Render on demand: one requestAnimationFrame for the whole page, asked for only while some scene
// wants a frame. An idle page has no frame pending at all. No DOM here: the frame source is injected.

/** Something the scheduler may give frames to: a mounted scene slot. */
export interface FrameClient {
  /** True when the client would draw now (near the viewport, and dirty or animating). */
  wantsFrame(): boolean;
  /** Draws one frame; dtSeconds is the time since the previous frame (0 on the first). */
  drawFrame(dtSeconds: number): void;
}

/** requestAnimationFrame's shape, so tests can drive frames by hand. */
export type RequestFrame = (callback: (timeMs: number) => void) => number;
export type CancelFrame = (handle: number) => void;

/** The page's single on-demand frame loop. */
export class FrameScheduler {
  private readonly clients = new Set<FrameClient>();
  private handle: number | undefined;
  private lastTimeMs: number | undefined;
  /** Number of frame callbacks run, whether or not a client drew (for tests and ?debug). */
  ticks = 0;
  /** With ?debug: told after each frame its rAF time and how long its draws took (JS, in ms). */
  onTick: ((timeMs: number, jsMs: number) => void) | undefined;

  constructor(
    private readonly requestFrame: RequestFrame,
    private readonly cancelFrame: CancelFrame = () => {},
  ) {}

  /** Adds a client; it gets frames once it wants them and `request()` is called. */
  add(client: FrameClient): void {
    this.clients.add(client);
  }

  /** Removes a client; the loop stops when no client wants frames. */
  remove(client: FrameClient): void {
    this.clients.delete(client);
  }

  /** True while a frame is pending. */
  get pending(): boolean {
    return this.handle !== undefined;
  }

  /** Makes sure a frame is pending if any client wants one; call after anything changed. */
  request(): void {
    if (this.handle !== undefined) return;
    if (![...this.clients].some((c) => c.wantsFrame())) {
      this.lastTimeMs = undefined; // the loop went idle: the next frame starts a fresh clock
      return;
    }
    this.handle = this.requestFrame((t) => this.run(t));
  }

  /** Stops the loop; clients stay registered. */
  stop(): void {
    if (this.handle !== undefined) this.cancelFrame(this.handle);
    this.handle = undefined;
    this.lastTimeMs = undefined;
  }

  private run(timeMs: number): void {
    this.handle = undefined;
    this.ticks++;
    // Clamp dt so a tab that slept does not jump an animation to its end in one frame.
    const dt =
      this.lastTimeMs === undefined
        ? 0
        : Math.min(0.1, Math.max(0, (timeMs - this.lastTimeMs) / 1000));
    this.lastTimeMs = timeMs;
    const start = this.onTick && performance.now();
    for (const client of [...this.clients]) {
      if (client.wantsFrame()) client.drawFrame(dt);
    }
    if (start !== undefined) this.onTick?.(timeMs, performance.now() - start);
    this.request();
  }
}
