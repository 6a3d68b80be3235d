/**
 * The render clock: the only module that touches requestAnimationFrame. Anything that wants the screen
 * updated calls `request()`; however many requests arrive, the callback runs at most once per display
 * frame, and not at all while nothing changes (no busy loop when idle).
 */
export class RenderClock {
  private scheduled = false;
  private readonly callback: (now: number) => void;

  constructor(callback: (now: number) => void) {
    this.callback = callback;
  }

  request(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(this.tick);
  }

  private readonly tick = (now: number): void => {
    this.scheduled = false;
    this.callback(now);
  };
}
