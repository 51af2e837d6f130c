// The status panel: render rate, the frame index on screen, the latency from
// the server's publish time to the render that first shows the frame, and the
// connection state. The values are also set as `data-*` attributes of the
// panel element, for scripts and tests.

import type { ConnectionState } from "./connection";

/**
 * Latency publish → render, ms: `Date.now()` at the render minus the message's
 * publish time (ns since the Unix epoch, PROTOCOL.md offset 24). Meaningful
 * when server and browser clocks agree (the same machine, or NTP: the offset
 * between the clocks adds to it).
 */
export function latencyMs(publishNs: bigint, nowMs: number): number {
  // split to keep the sub-millisecond part exact in a double
  const whole = publishNs / 1_000_000n;
  const frac = Number(publishNs - whole * 1_000_000n) / 1e6;
  return nowMs - (Number(whole) + frac);
}

/** Render rate over a sliding one-second window. */
export class RateMeter {
  private times: number[] = [];
  /** Records a render at `t` ms; returns renders per second over the last second. */
  tick(t: number): number {
    this.times.push(t);
    while (this.times.length > 0 && this.times[0] <= t - 1000) this.times.shift();
    return this.times.length;
  }
}

/** What the panel shows. */
export interface PanelState {
  fps: number;
  frameIndex: number | null;
  latencyMs: number | null;
  connection: ConnectionState;
  /** Re-established connections so far. */
  reconnects: number;
  /** Last error, if any. */
  error: string | null;
}

export class Panel {
  private readonly el: HTMLElement;

  constructor(parent: HTMLElement) {
    this.el = document.createElement("div");
    this.el.id = "panel";
    parent.appendChild(this.el);
  }

  show(s: PanelState): void {
    const f = s.frameIndex === null ? "–" : String(s.frameIndex);
    const l = s.latencyMs === null ? "–" : `${s.latencyMs.toFixed(1)} ms`;
    const lines = [
      `${s.fps.toFixed(0)} fps`,
      `frame ${f}`,
      `latency ${l}`,
      `${s.connection}${s.reconnects > 0 ? ` (${s.reconnects} reconnects)` : ""}`,
    ];
    if (s.error !== null) lines.push(`error: ${s.error}`);
    const text = lines.join("\n");
    if (this.el.textContent !== text) this.el.textContent = text;
    this.el.dataset.fps = s.fps.toFixed(1);
    this.el.dataset.frame = s.frameIndex === null ? "" : String(s.frameIndex);
    this.el.dataset.latency = s.latencyMs === null ? "" : s.latencyMs.toFixed(3);
    this.el.dataset.state = s.connection;
    this.el.dataset.reconnects = String(s.reconnects);
    this.el.dataset.error = s.error ?? "";
  }
}
