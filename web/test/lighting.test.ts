/// <reference types="node" />
// The pure parts of ProbelightLighting and of the page's view: the SH
// projection of the probe image (against integrals worked by hand and three's
// own SphericalHarmonics3), the PMREM level ↔ roughness mapping (against
// three's shader's inverse), the GGX sample's mip, the framing of the bounds
// (against three's own projection), the pixel-ratio cap and its adaptation,
// the probe polling's byte budget, the ETag and the description's
// `materials`.

import assert from "node:assert/strict";
import { test } from "node:test";
import * as THREE from "three";

import { etagFrame, pollDelayMs } from "../src/probeImage";
import { latLongDirection, lodToRoughness, ProbelightLighting, projectLatLong, sampleLod } from "../src/probelightLighting";
import { parseDescription, ProtocolError } from "../src/protocol";
import { fitDistance } from "../src/scene";
import { adaptPixelRatio, cappedPixelRatio } from "../src/view";

/** A `w × h` probelight lat-long whose pixel has radiance `f(d)` (grey). */
function image(w: number, h: number, f: (d: [number, number, number]) => number): Float32Array {
  const a = new Float32Array(4 * w * h);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const v = f(latLongDirection(i, j, w, h));
      a.set([v, v, v, 1], 4 * (j * w + i));
    }
  }
  return a;
}

const close = (a: number, b: number, tol: number, what: string) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (±${tol})`);

test("the lat-long's directions follow probelight's mapping (centre column −Z, u = 0.75 +X, top row +Y)", () => {
  const [w, h] = [64, 32];
  const centre = latLongDirection(w / 2 - 0.5, h / 2 - 0.5, w, h);
  [0, 0, -1].forEach((x, k) => close(centre[k], x, 1e-12, "centre"));
  const east = latLongDirection(0.75 * w - 0.5, h / 2 - 0.5, w, h);
  [1, 0, 0].forEach((x, k) => close(east[k], x, 1e-12, "u = 0.75"));
  assert.ok(latLongDirection(10, 0, w, h)[1] > 0.99, "row 0 looks up");
});

test("SH projection of the lat-long: constant and linear radiance against their integrals", () => {
  const [w, h] = [128, 64];
  // L = 1: L00 = ∫ Y00 dΩ = 4π · 0.282095, the rest 0 (midpoint rule in θ: error O(1/h²))
  const c = projectLatLong(w, h, image(w, h, () => 1));
  close(c[0], 4 * Math.PI * 0.282095, 1e-3, "L00 of 1");
  for (let k = 3; k < 27; k++) close(c[k], 0, 1e-3, `coefficient ${k / 3 | 0} of 1`);
  // L = d_x, d_y, d_z: the band-1 coefficient of that axis is 0.488603 · 4π/3, three's order (y, z, x)
  const band1 = 0.488603 * ((4 * Math.PI) / 3);
  for (const [axis, index] of [[0, 3], [1, 1], [2, 2]] as const) {
    const s = projectLatLong(w, h, image(w, h, (d) => d[axis]));
    for (let k = 0; k < 9; k++) close(s[3 * k], k === index ? band1 : 0, 2e-3, `axis ${axis}, coefficient ${k}`);
  }
  // three's own irradiance of the projection: π L for a constant L
  const sh = new THREE.SphericalHarmonics3().fromArray(Array.from(c));
  const e = sh.getIrradianceAt(new THREE.Vector3(0.3, 0.5, -0.8).normalize(), new THREE.Vector3());
  close(e.x, Math.PI, 2e-3, "three's getIrradianceAt of 1");
});

test("PMREM levels: lodToRoughness is the inverse of three's roughnessToMip; a GGX sample's mip grows with roughness", () => {
  const maxLod = 3;
  for (let lod = 0; lod <= maxLod; lod++) {
    const r = lodToRoughness(lod, maxLod);
    close(maxLod * r * (2 - r), lod, 1e-12, `roughnessToMip(lodToRoughness(${lod}))`);
  }
  // at N·H = 1: D = 1/(π α²), Ω_s = 4πα²/N; lod = ½ log2(Ω_s/Ω_p) + 1 with Ω_p = 4π/(6 S²)
  const [n, size, r] = [32, 64, 0.5];
  close(sampleLod(r, 1, n, size), 0.5 * Math.log2((4 * Math.PI * r ** 4) / n / ((4 * Math.PI) / (6 * size * size))) + 1, 1e-9, "sampleLod");
  assert.ok(sampleLod(0.9, 1, n, size) > sampleLod(0.4, 1, n, size));
  assert.equal(sampleLod(0.01, 1, n, size), 0, "a near-mirror reads level 0");
  assert.equal(sampleLod(0, 1, n, size), 0, "a mirror (D = 0/0) reads level 0");
  assert.ok(sampleLod(1, 0.05, 1, size) <= Math.log2(size), "at most the 1×1 level");
});

test("the LightProbe takes the stream's first 27 floats (order 4 truncated, non-finite → 0)", () => {
  const scene = new THREE.Scene();
  const l = new ProbelightLighting({ renderer: {} as THREE.WebGLRenderer, scene, environment: false });
  assert.ok(scene.children.includes(l.lightProbe));
  const c = Float32Array.from({ length: 48 }, (_, k) => k + 1);
  c[4] = NaN;
  l.setCoefficients(c);
  const got = l.lightProbe.sh.toArray();
  for (let k = 0; k < 27; k++) close(got[k], k === 4 ? 0 : k + 1, 0, `coefficient float ${k}`);
  assert.equal(l.stats.frameBytes, 40 + 4 * 48);
  assert.equal(l.environment, null);
  l.dispose();
  assert.ok(!scene.children.includes(l.lightProbe));
});

test("fitDistance puts the box's extreme corner on the margin of the narrower field, any aspect", () => {
  const bounds = { min: [-1, 0, -1] as [number, number, number], max: [1, 2, 1] as [number, number, number] };
  const centre = new THREE.Vector3(0, 1, 0);
  for (const aspect of [412 / 839, 1, 16 / 9]) {
    const dir = new THREE.Vector3(0, 0.25, 1).normalize();
    const d = fitDistance(bounds, dir, 45, aspect, 0.9);
    const cam = new THREE.PerspectiveCamera(45, aspect, 0.01, 100);
    cam.position.copy(centre).addScaledVector(dir, d);
    cam.lookAt(centre);
    cam.updateMatrixWorld();
    let mx = 0;
    let my = 0;
    for (let k = 0; k < 8; k++) {
      const p = new THREE.Vector3(k & 1 ? 1 : -1, k & 2 ? 2 : 0, k & 4 ? 1 : -1).project(cam);
      mx = Math.max(mx, Math.abs(p.x));
      my = Math.max(my, Math.abs(p.y));
    }
    // inside, and tight on one axis: the horizontal one for portrait, the vertical one for wide
    assert.ok(mx <= 0.9 + 1e-9 && my <= 0.9 + 1e-9, `aspect ${aspect}: corners at ${mx}, ${my}`);
    close(Math.max(mx, my), 0.9, 1e-9, `aspect ${aspect}: the binding corner`);
    if (aspect < 1) close(mx, 0.9, 1e-9, "portrait binds across");
  }
});

test("pixel ratio: capped at 2 and at 2.5 MP, never below 1 (or the device's); adapted down by 0.8 while short of the rate", () => {
  close(cappedPixelRatio(2.625, 412, 839), 2, 0, "Pixel 7");
  close(cappedPixelRatio(1, 3840, 2160), 1, 0, "4K at 1");
  close(cappedPixelRatio(2, 1920, 1080), Math.sqrt(2.5e6 / (1920 * 1080)), 1e-12, "1080p at 2: the pixel budget");
  close(cappedPixelRatio(0.75, 800, 600), 0.75, 0, "below 1 stays");
  close(cappedPixelRatio(NaN, 800, 600), 1, 0, "no device ratio");
  assert.equal(adaptPixelRatio(2, 30, 50, 1), 1.6);
  assert.equal(adaptPixelRatio(2, 45, 50, 1), 2, "at 90 % of the target: kept");
  assert.equal(adaptPixelRatio(1.1, 10, 50, 1), 1, "the floor");
  assert.equal(adaptPixelRatio(2, 0, 50, 1), 2, "no rate measured (a background tab)");
});

test("the probe polling's delay: the refresh period, stretched by the byte budget", () => {
  close(pollDelayMs(5, 0, 150_000), 200, 1e-12, "a 304");
  close(pollDelayMs(5, 131_000, 150_000), (1000 * 131_000) / 150_000, 1e-9, "a 131 kB image at 150 kB/s");
  close(pollDelayMs(5, 10_000, 150_000), 200, 1e-12, "a small image: the refresh rate");
  close(pollDelayMs(5, 131_000, 0), 200, 1e-12, "no budget");
  close(pollDelayMs(1000, 0, 0), 1000 / 30, 1e-12, "at most 30 Hz");
  assert.equal(etagFrame('"123"'), 123);
  assert.equal(etagFrame('W/"5"'), 5);
  assert.equal(etagFrame("abc"), null);
  assert.equal(etagFrame(null), null);
});

test("the description's materials: absent is 0, a count is taken, anything else refused", () => {
  const base = { protocol: 1, order: 3, convention: "probelight", kind: "radiance", fps: 30, bounds: { min: [0, 0, 0], max: [1, 1, 1] } };
  assert.equal(parseDescription(base).materials, 0);
  assert.equal(parseDescription({ ...base, materials: 2 }).materials, 2);
  for (const bad of [-1, 1.5, "2", null]) assert.throws(() => parseDescription({ ...base, materials: bad }), ProtocolError);
});
