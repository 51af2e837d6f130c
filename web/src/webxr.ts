// Streamed lighting for WebXR pages: the coefficients in the layout of the
// WebXR Lighting Estimation API's `XRLightProbe` estimate
// (`XRLightEstimate.sphericalHarmonicsCoefficients`, W3C *WebXR Lighting
// Estimation API Level 1*, §"XRLightEstimate": a Float32Array of 27
// elements, 9 coefficients C00, C1−1, C10, C11, C2−2, C2−1, C20, C21, C22,
// each an RGB triple), so an AR page can light its content from a real HDR
// probe instead of the device's camera-based estimate.
//
// The server converts (PROTOCOL.md: subscribe with convention `webxr`;
// probelight_sh::convention `webxr`: `(−1)^m L_lm`, probeSpace axes = ours,
// 3 bands), so this module only checks and slices: coefficient i = l(l+1)+m
// is at `[3i + channel]` in both the message and the WebXR array.
//
// Built on its own as `dist/webxr.js` (an ES module, also served by
// `probelight serve` beside the client): an AR page imports it with
// `import { streamXRLighting } from "./webxr.js"` (web/README.md).

import { Connection, type ConnectionState, socketUrl } from "./connection";
import type { FrameMessage } from "./protocol";

/** Floats of `XRLightEstimate.sphericalHarmonicsCoefficients`: 9 coefficients × RGB. */
export const XR_SH_FLOATS = 27;

/**
 * The 27 floats of a frame subscribed in the `webxr` convention, in WebXR's
 * order (C00 … C22, RGB each).
 *
 * @throws Error when the frame is in another convention or kind (its
 *   coefficients are not WebXR's), or has fewer than 3 bands.
 */
export function xrLightProbeCoefficients(frame: FrameMessage): Float32Array {
  if (frame.convention !== "webxr" || frame.kind !== "radiance") {
    throw new Error(`frame ${frame.frameIndex} is ${frame.convention} ${frame.kind} SH, not webxr radiance: subscribe with convention webxr`);
  }
  if (frame.order < 3) {
    throw new Error(`frame ${frame.frameIndex} has ${frame.order} SH bands, WebXR takes 3`);
  }
  // higher bands, if any, follow the first 9 coefficients: dropping them is the order-3 truncation
  return frame.coefficients.slice(0, XR_SH_FLOATS);
}

/** Settings of `streamXRLighting`. */
export interface StreamedXRLightingConfig {
  /** The server's page URL (`http://HOST:PORT/`, with `?token=…` when it has one). */
  server: string | URL;
  /**
   * Called with each frame's 27 floats, where the page would use
   * `frame.getLightEstimate(probe).sphericalHarmonicsCoefficients` (e.g.
   * three.js: `lightProbe.sh.fromArray(sh)`, as three's `XREstimatedLight` does).
   */
  onLighting: (sh: Float32Array, frame: FrameMessage) => void;
  onState?: (state: ConnectionState) => void;
  onError?: (e: Error) => void;
}

/** A running stream of WebXR lighting. */
export interface StreamedXRLighting {
  /** The latest 27 floats, or null before the first frame. */
  latest(): Float32Array | null;
  /** Stops the stream (closes the WebSocket, no more reconnects). */
  close(): void;
}

/**
 * Connects to `probelight serve`'s `/ws`, subscribes to the `webxr`
 * convention and calls `onLighting` with every frame's coefficients; it
 * reconnects with backoff when the server restarts (connection.ts).
 */
export function streamXRLighting(config: StreamedXRLightingConfig): StreamedXRLighting {
  let latest: Float32Array | null = null;
  const page = new URL(config.server.toString(), globalThis.location?.href);
  const conn = new Connection({
    url: socketUrl(page),
    convention: "webxr",
    kind: "radiance",
    onFrame: (f) => {
      try {
        latest = xrLightProbeCoefficients(f);
        config.onLighting(latest, f);
      } catch (e) {
        config.onError?.(e as Error);
      }
    },
    onState: config.onState,
    onError: config.onError,
  });
  return { latest: () => latest, close: () => conn.close() };
}
