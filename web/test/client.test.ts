/// <reference types="node" />
// The client's pure parts: the WebXR layout, the backoff, the URLs, the
// per-vertex PRT formula (against the white furnace), the RGBE decoding
// (against Radiance's `colr_color` formula on bytes written here), the
// latency arithmetic.

import assert from "node:assert/strict";
import { test } from "node:test";

import { backoffDelay, resourceUrl, socketUrl } from "../src/connection";
import { latencyMs, RateMeter } from "../src/panel";
import { decodeProbe, toProbelightRgbe } from "../src/probeImage";
import { decodeFrame, type FrameMessage } from "../src/protocol";
import { prtDiffuse, transferAttributeCount } from "../src/prtMaterial";
import { XR_SH_FLOATS, xrLightProbeCoefficients } from "../src/webxr";

/** A frame message written from PROTOCOL.md's table (as in protocol.test.ts). */
function frame(order: number, convention: number, kind = 0): FrameMessage {
  const n = order * order;
  const v = new DataView(new ArrayBuffer(40 + 12 * n));
  [0x50, 0x4c, 0x53, 0x48].forEach((b, k) => v.setUint8(k, b));
  v.setUint16(4, 1, true);
  v.setBigUint64(8, 7n, true);
  v.setUint8(32, order);
  v.setUint8(33, convention);
  v.setUint8(34, kind);
  v.setUint8(35, 3);
  v.setUint32(36, n, true);
  // coefficient i = l(l+1)+m, channel c  ->  100 l + 10 (m + l) + c
  for (let l = 0; l < order; l++) {
    for (let m = -l; m <= l; m++) {
      for (let c = 0; c < 3; c++) v.setFloat32(40 + 4 * (3 * (l * (l + 1) + m) + c), 100 * l + 10 * (m + l) + c, true);
    }
  }
  return decodeFrame(v.buffer);
}

test("WebXR layout: 27 floats C00, C1-1, C10, C11, C2-2 … C22, RGB each", () => {
  for (const order of [3, 4]) {
    const sh = xrLightProbeCoefficients(frame(order, 3));
    assert.equal(sh.length, XR_SH_FLOATS);
    const names: [number, number][] = [[0, 0], [1, -1], [1, 0], [1, 1], [2, -2], [2, -1], [2, 0], [2, 1], [2, 2]];
    names.forEach(([l, m], k) => {
      for (let c = 0; c < 3; c++) assert.equal(sh[3 * k + c], 100 * l + 10 * (m + l) + c, `C${l}${m} channel ${c}`);
    });
  }
});

test("WebXR layout refuses coefficients of another convention, kind or fewer bands", () => {
  assert.throws(() => xrLightProbeCoefficients(frame(3, 0)), /probelight radiance SH, not webxr/);
  assert.throws(() => xrLightProbeCoefficients(frame(3, 1)), /threejs/);
  assert.throws(() => xrLightProbeCoefficients(frame(3, 3, 1)), /irradiance/);
  assert.throws(() => xrLightProbeCoefficients(frame(2, 3)), /2 SH bands/);
});

test("backoff: equal jitter within [d/2, d), d = min(max, base 2^n)", () => {
  const cfg = { baseMs: 250, maxMs: 5000 };
  for (let n = 0; n < 10; n++) {
    const d = Math.min(5000, 250 * 2 ** n);
    assert.equal(backoffDelay(n, cfg, 0), d / 2);
    assert.ok(backoffDelay(n, cfg, 0.999999) < d && backoffDelay(n, cfg, 0.999999) > d * 0.99);
    const r = backoffDelay(n, cfg);
    assert.ok(r >= d / 2 && r < d, `attempt ${n}: ${r}`);
  }
  assert.equal(backoffDelay(20, cfg, 0), 2500);
});

test("URLs: /ws on the page's host with its token, ws or wss", () => {
  assert.equal(socketUrl(new URL("http://127.0.0.1:8080/?token=a%20b&ks=0")), "ws://127.0.0.1:8080/ws?token=a%20b");
  assert.equal(socketUrl(new URL("https://h.example/x/")), "wss://h.example/ws");
  assert.equal(resourceUrl(new URL("http://h:1/?token=t"), "/probe"), "http://h:1/probe?token=t");
  assert.equal(resourceUrl(new URL("http://h:1/"), "/scene.glb"), "http://h:1/scene.glb");
});

test("PRT diffuse: white furnace (L = 1, unshadowed) reflects the albedo", () => {
  // radiance 1: L00 = 4π Y00 = 2√π; unshadowed transfer of a normal n:
  // T_00 = ∫ max(n·ω, 0) Y00 dω = π Y00 = √π/2, so albedo/π · L00 T00 = albedo.
  const sqrtPi = Math.sqrt(Math.PI);
  const lighting = new Float32Array(27);
  lighting.set([2 * sqrtPi, 2 * sqrtPi, 2 * sqrtPi], 0);
  const grey = new Float32Array(9);
  grey[0] = sqrtPi / 2;
  // band-1 transfer for n = +Y: (2π/3) Y_1,0(n) at index 2, zero against a constant light
  grey[2] = ((2 * Math.PI) / 3) * Math.sqrt(3 / (4 * Math.PI));
  const albedo: [number, number, number] = [0.8, 0.5, 0.25];
  prtDiffuse(grey, 3, 1, lighting, albedo).forEach((x, c) => assert.ok(Math.abs(x - albedo[c]) < 1e-6, `${x}`));
  // the same transfer in 3 channels, scaled per channel
  const rgb = new Float32Array(27);
  [1, 0.5, 2].forEach((s, c) => grey.forEach((t, j) => (rgb[9 * c + j] = s * t)));
  const out = prtDiffuse(rgb, 3, 3, lighting, [1, 1, 1]);
  [1, 0.5, 2].forEach((s, c) => assert.ok(Math.abs(out[c] - s) < 1e-6));
  // lighting of a lower order leaves the higher transfer bands out
  assert.ok(Math.abs(prtDiffuse(grey, 3, 1, lighting.subarray(0, 3), albedo)[0] - 0.8) < 1e-6);
});

test("transfer attributes: ceil(C n² / 4) vec4s", () => {
  assert.equal(transferAttributeCount(3, 1), 3);
  assert.equal(transferAttributeCount(3, 3), 7);
  assert.equal(transferAttributeCount(4, 3), 12);
});

/** A flat (not run-length encoded) Radiance file of one row of pixels `(r, g, b, e)`. */
function hdrFile(pixels: number[][]): ArrayBuffer {
  const head = new TextEncoder().encode(`#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X ${pixels.length}\n`);
  const b = new Uint8Array(head.length + 4 * pixels.length);
  b.set(head, 0);
  pixels.forEach((p, k) => b.set(p, head.length + 4 * k));
  return b.buffer;
}

test("probe RGBE: three's HDRLoader output re-expressed as Radiance's (c + 0.5) 2^(e-136)", () => {
  // normalised pixels: the largest byte in [128, 255]; plus black (e = 0)
  const px = [
    [128, 0, 7, 128],
    [255, 255, 255, 136],
    [200, 130, 129, 120],
    [17, 128, 3, 150],
    [0, 0, 0, 0],
    [250, 1, 128, 100],
    [128, 128, 128, 129],
    [140, 255, 90, 200],
  ];
  const img = decodeProbe(hdrFile(px));
  assert.equal(img.width, 8);
  assert.equal(img.height, 1);
  px.forEach(([r, g, b, e], k) => {
    for (const [c, byte] of [r, g, b].entries()) {
      const want = e === 0 ? 0 : (byte + 0.5) * 2 ** (e - 136);
      const got = img.rgba[4 * k + c];
      assert.ok(Math.abs(got - want) <= 1e-6 * Math.abs(want), `pixel ${k} channel ${c}: ${got} vs ${want}`);
    }
  });
  // an already-converted value is not what three returns: the conversion is not the identity
  const x = new Float32Array([1, 0, 0, 1]);
  toProbelightRgbe(x);
  assert.ok(Math.abs(x[0] - (255.5 / 256)) < 1e-7);
});

test("latency: now - publish (ns) in ms, exact below a microsecond", () => {
  assert.equal(latencyMs(1_766_050_000_125_000_000n, 1_766_050_000_150), 25);
  assert.ok(Math.abs(latencyMs(1_766_050_000_125_250_000n, 1_766_050_000_150) - 24.75) < 1e-9);
});

test("rate meter counts renders over the last second", () => {
  const r = new RateMeter();
  let n = 0;
  for (let t = 0; t <= 2000; t += 1000 / 30) n = r.tick(t);
  assert.ok(n >= 29 && n <= 31, `${n}`);
});
