// The streamed probe image: `/probe` (PROTOCOL.md: the current probe frame as
// a small lat-long in probelight's orientation, Radiance RGBE, `ETag` = frame
// index), fetched at the server's refresh rate, decoded with three's
// HDRLoader and re-expressed with probelight's RGBE decoding, uploaded as a
// half-float texture for the reflections and the backdrop.

import * as THREE from "three";
import { HDRLoader } from "three/examples/jsm/loaders/HDRLoader.js";

/**
 * Turns three's RGBE decoding into probelight's, in place (RGBA floats).
 *
 * three's HDRLoader returns `x = c · 2^(e−128) / 255` per channel byte `c`;
 * probelight (crates/probe/src/io/hdr.rs) follows Radiance's `colr_color`
 * (`color.c`): `(c + 0.5) · 2^(e−136)`, and `e = 0` is black. The shared
 * scale `s = 2^(e−128)` is recovered from the largest channel, whose byte is
 * in [128, 255] in a normalised RGBE pixel (Ward's `setcolr`, *Graphics Gems
 * II*: `frexp` mantissa in [½, 1) × 256), so `log2(255·max) − 7` is an integer
 * up to float rounding; then `c = round(255 x / s)` exactly (float32 keeps 24
 * bits, c has 8) and the pixel becomes `(c + 0.5) · s / 256`.
 */
export function toProbelightRgbe(rgba: Float32Array): Float32Array {
  for (let p = 0; p < rgba.length; p += 4) {
    const m = Math.max(rgba[p], rgba[p + 1], rgba[p + 2]);
    // e = 0 (black) gives at most 255·2^-128/255: nothing a normalised pixel reaches
    if (!(m > 2 ** -120)) {
      rgba[p] = rgba[p + 1] = rgba[p + 2] = 0;
      continue;
    }
    const s = 2 ** (Math.floor(Math.log2(255 * m) + 1e-6) - 7);
    for (let k = 0; k < 3; k++) {
      const c = Math.round((255 * rgba[p + k]) / s);
      rgba[p + k] = ((c + 0.5) * s) / 256;
    }
  }
  return rgba;
}

/** Decodes a Radiance `.hdr` file into probelight's RGBA floats (row 0 on top). */
export function decodeProbe(buffer: ArrayBuffer): { width: number; height: number; rgba: Float32Array } {
  const loader = new HDRLoader().setDataType(THREE.FloatType);
  const t = loader.parse(buffer);
  if (t.width === undefined || t.height === undefined || !(t.data instanceof Float32Array)) {
    throw new Error("the probe image did not decode as RGBE");
  }
  return { width: t.width, height: t.height, rgba: toProbelightRgbe(t.data) };
}

/**
 * The probe texture: half floats (filterable everywhere in WebGL 2; 11
 * significant bits, clamped at 65504), bilinear, repeating in longitude (s)
 * and clamped at the poles (t), row 0 (the top, +Y) at t = 0 (no flip).
 */
function fillHalf(half: Uint16Array, rgba: Float32Array): Uint16Array {
  for (let k = 0; k < rgba.length; k++) half[k] = THREE.DataUtils.toHalfFloat(Math.min(rgba[k], 65504));
  return half;
}

export function probeTexture(width: number, height: number, rgba: Float32Array): THREE.DataTexture {
  const half = fillHalf(new Uint16Array(rgba.length), rgba);
  const t = new THREE.DataTexture(half, width, height, THREE.RGBAFormat, THREE.HalfFloatType);
  t.colorSpace = THREE.LinearSRGBColorSpace;
  t.minFilter = THREE.LinearFilter;
  t.magFilter = THREE.LinearFilter;
  t.wrapS = THREE.RepeatWrapping;
  t.wrapT = THREE.ClampToEdgeWrapping;
  t.generateMipmaps = false;
  t.flipY = false;
  t.needsUpdate = true;
  return t;
}

/** A decoded probe image and the frame it shows. */
export interface ProbeImage {
  width: number;
  height: number;
  /** Linear RGBA floats, probelight's lat-long (row 0 = +Y, centre column −Z). */
  rgba: Float32Array;
  /** The frame index of the image (its `ETag`), or null where the server sent none. */
  frameIndex: number | null;
}

/** The default traffic budget of a `ProbePoller`, bytes per second. */
export const DEFAULT_PROBE_BYTES_PER_SECOND = 150_000;

/**
 * The delay before the next poll, ms: the refresh period `1000 / hz`
 * (`hz` clamped to [0.1, 30]), stretched after a fetch of `bytes` so that
 * the images average at most `budget` bytes per second
 * (`1000 · bytes / budget`; a `304` costs no budget).
 */
export function pollDelayMs(hz: number, bytes: number, budget: number): number {
  const period = 1000 / Math.max(0.1, Math.min(hz > 0 ? hz : 1, 30));
  return budget > 0 && bytes > 0 ? Math.max(period, (1000 * bytes) / budget) : period;
}

/** The frame index of an `ETag` header (`"123"`), or null. */
export function etagFrame(etag: string | null): number | null {
  const m = etag === null ? null : /^(?:W\/)?"?(\d{1,16})"?$/.exec(etag.trim());
  return m === null ? null : Number(m[1]);
}

/**
 * Polls `/probe` (conditional on its `ETag`) and hands each new image to
 * `onTexture` (the texture, and the decoded floats for a CPU use such as
 * the SH projection of `ProbelightLighting`), at the server's refresh rate
 * or slower where the image's size would exceed `maxBytesPerSecond`
 * (`pollDelayMs`).
 */
export class ProbePoller {
  private etag: string | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private texture: THREE.DataTexture | null = null;
  /** Bytes of image bodies received so far (headers and `304`s not counted). */
  bytes = 0;
  /** Images received so far. */
  images = 0;
  /** Traffic budget, bytes per second (0: none, poll at the refresh rate). */
  maxBytesPerSecond = DEFAULT_PROBE_BYTES_PER_SECOND;

  constructor(
    private readonly url: string,
    private readonly onTexture: (t: THREE.DataTexture, image: ProbeImage) => void,
    private readonly onError: (e: Error) => void = () => undefined,
  ) {}

  /** Starts (or restarts, forgetting the ETag: after a server restart) polling at `hz`. */
  start(hz: number): void {
    this.stop();
    this.etag = null;
    const tick = async () => {
      const got = await this.poll();
      this.timer = setTimeout(tick, pollDelayMs(hz, got, this.maxBytesPerSecond));
    };
    void tick();
  }

  stop(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  /** One conditional fetch; the bytes of the new image (0 when none was loaded). */
  async poll(): Promise<number> {
    try {
      const headers: Record<string, string> = this.etag !== null ? { "If-None-Match": this.etag } : {};
      const r = await fetch(this.url, { headers, cache: "no-store" });
      if (r.status === 304) return 0;
      if (!r.ok) throw new Error(`GET /probe: HTTP ${r.status}`);
      const body = await r.arrayBuffer();
      const img = decodeProbe(body);
      this.etag = r.headers.get("ETag");
      this.bytes += body.byteLength;
      this.images += 1;
      const old = this.texture;
      if (old !== null && old.image.width === img.width && old.image.height === img.height) {
        // the same size: new texels into the same texture (one GPU texture for the whole run)
        fillHalf(old.image.data as Uint16Array, img.rgba);
        old.needsUpdate = true;
      } else {
        this.texture = probeTexture(img.width, img.height, img.rgba);
        old?.dispose();
      }
      this.onTexture(this.texture!, { ...img, frameIndex: etagFrame(this.etag) });
      return body.byteLength;
    } catch (e) {
      this.onError(e as Error);
      return 0;
    }
  }
}
