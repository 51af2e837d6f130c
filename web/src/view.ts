// The canvas' pixel ratio: the device's (2.6 on a Pixel 7) costs 7× the
// fragments of ratio 1; the page caps it and lowers it while the frame rate
// is short of its target.

/** Settings of the pixel ratio. */
export interface PixelRatioConfig {
  /** Upper bound of the ratio (default 2). */
  max: number;
  /** Upper bound of the drawing buffer, pixels (default 2.5 · 10⁶: 1080p plus margin). */
  maxPixels: number;
  /** Lower bound the adaptation stops at (default 1, or the device's where lower). */
  min: number;
}

export const DEFAULT_PIXEL_RATIO: PixelRatioConfig = { max: 2, maxPixels: 2.5e6, min: 1 };

/**
 * The starting ratio: `min(device, max, √(maxPixels / (w·h)))` for a
 * canvas of `w × h` CSS pixels, and never below `min(device, min)`.
 */
export function cappedPixelRatio(device: number, w: number, h: number, config: PixelRatioConfig = DEFAULT_PIXEL_RATIO): number {
  const dev = Number.isFinite(device) && device > 0 ? device : 1;
  const area = Math.max(1, w * h);
  const r = Math.min(dev, config.max, Math.sqrt(config.maxPixels / area));
  return Math.max(Math.min(dev, config.min), r);
}

/**
 * Adapts the ratio to the measured frame rate: one step of ×0.8 down
 * (to `floor` at least) when `fps` is below 0.85 · `target`; unchanged
 * otherwise (it never climbs back: a browser's rate falls to 0 in a
 * background tab and would make it oscillate).
 */
export function adaptPixelRatio(current: number, fps: number, target: number, floor: number): number {
  if (!(fps > 0) || fps >= 0.85 * target || current <= floor) return current;
  return Math.max(floor, Math.round(current * 0.8 * 100) / 100);
}
