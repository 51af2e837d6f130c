// The web client of `probelight serve`: wires the connection, the scene, the
// PRT material, the probe image and the panel. Page parameters: `token` (the
// server's), `ks` (specular weight k_s, default 0.15 as `probelight demo`),
// `exposure` (stops, default 0), and a fixed view instead of the framing of
// the bounds: `eye=X,Y,Z`, `target=X,Y,Z`, `fov=DEG` (vertical; the same as
// `probelight render --camera eye=X,Y,Z:target=X,Y,Z:fov=DEG`).

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

import { Connection, resourceUrl, socketUrl, type ConnectionState } from "./connection";
import { Panel, RateMeter, latencyMs } from "./panel";
import { ProbePoller } from "./probeImage";
import type { FrameMessage } from "./protocol";
import { createBackdrop, createPrtMaterial, setLighting, setProbe } from "./prtMaterial";
import { frameBounds, loadScene, type LoadedScene } from "./scene";

/** Mean display colours of one rendered frame (`window.probelight.measure()`). */
export interface Measurement {
  frameIndex: number | null;
  /** Mean sRGB byte values [0, 255] over the object's pixels. */
  object: [number, number, number];
  /** Mean over the rest (the probe backdrop). */
  background: [number, number, number];
  objectPixels: number;
  totalPixels: number;
}

function numberParam(page: URL, name: string, fallback: number): number {
  const v = page.searchParams.get(name);
  const x = v === null ? NaN : Number(v);
  return Number.isFinite(x) ? x : fallback;
}

function vec3Param(page: URL, name: string): THREE.Vector3 | null {
  const v = page.searchParams.get(name)?.split(",").map(Number);
  return v !== undefined && v.length === 3 && v.every(Number.isFinite) ? new THREE.Vector3(v[0], v[1], v[2]) : null;
}

function start(): void {
  const page = new URL(window.location.href);
  const specular = Math.max(0, numberParam(page, "ks", 0.15));
  const exposure = numberParam(page, "exposure", 0);

  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.body.appendChild(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(numberParam(page, "fov", 45), window.innerWidth / window.innerHeight, 0.01, 100);
  const eye = vec3Param(page, "eye");
  const target = vec3Param(page, "target") ?? new THREE.Vector3();
  const controls = new OrbitControls(camera, renderer.domElement);
  const scene3 = new THREE.Scene();
  const backdrop = createBackdrop(null, exposure);
  scene3.add(backdrop);
  const panel = new Panel(document.body);
  const rate = new RateMeter();

  let loaded: LoadedScene | null = null;
  let material: THREE.ShaderMaterial | null = null;
  let loading = false;
  let probe: THREE.Texture | null = null;
  let pending: FrameMessage | null = null;
  let shown: FrameMessage | null = null;
  let latency: number | null = null;
  let connection: ConnectionState = "connecting";
  let error: string | null = null;
  let fps = 0;

  const poller = new ProbePoller(
    resourceUrl(page, "/probe"),
    (t) => {
      probe = t;
      setProbe(backdrop.material as THREE.ShaderMaterial, t);
      if (material !== null) setProbe(material, t);
    },
    (e) => (error = e.message),
  );

  const reload = async () => {
    if (loading) return;
    loading = true;
    try {
      const s = await loadScene(resourceUrl(page, "/scene.glb"), resourceUrl(page, "/scene.json"));
      const m = createPrtMaterial({ order: s.prt.order, channels: s.prt.channels, probe, specular, exposure });
      s.meshes.forEach((mesh) => (mesh.material = m));
      if (loaded !== null) {
        scene3.remove(loaded.root);
        loaded.meshes.forEach((mesh) => mesh.geometry.dispose());
        material?.dispose();
      }
      scene3.add(s.root);
      loaded = s;
      material = m;
      if (shown !== null) setLighting(m, shown.coefficients);
      frameBounds(s.description.bounds, camera, controls);
      if (eye !== null) {
        camera.near = 0.01;
        camera.far = 1000;
        camera.updateProjectionMatrix();
        camera.position.copy(eye);
        controls.target.copy(target);
        controls.update();
      }
      poller.start(s.description.probe?.refreshHz ?? 5);
      error = null;
    } catch (e) {
      error = (e as Error).message;
    } finally {
      loading = false;
    }
  };

  const conn = new Connection({
    url: socketUrl(page),
    // the transfer is dotted with probelight radiance SH (PROTOCOL.md, "Description")
    convention: "probelight",
    kind: "radiance",
    onHello: (_d, reconnected) => {
      // a lost connection may be a restarted server with another scene or probe: fetch both again
      if (reconnected || loaded === null) void reload();
    },
    onFrame: (f) => (pending = f),
    onState: (s) => (connection = s),
    onError: (e) => (error = e.message),
  });

  const render = () => {
    renderer.render(scene3, camera);
  };

  const measure = (): Measurement => {
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    render();
    const colour = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, colour);
    // the object's coverage: the same view with the object in flat white on black
    const target = new THREE.WebGLRenderTarget(w, h);
    const white = new THREE.MeshBasicMaterial({ color: 0xffffff });
    const saved = loaded?.meshes.map((m) => m.material) ?? [];
    loaded?.meshes.forEach((m) => (m.material = white));
    backdrop.visible = false;
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 1);
    renderer.clear();
    renderer.render(scene3, camera);
    const mask = new Uint8Array(4 * w * h);
    renderer.readRenderTargetPixels(target, 0, 0, w, h, mask);
    renderer.setRenderTarget(null);
    backdrop.visible = true;
    loaded?.meshes.forEach((m, k) => (m.material = saved[k]));
    target.dispose();
    white.dispose();
    const obj = [0, 0, 0];
    const bg = [0, 0, 0];
    let n = 0;
    for (let p = 0; p < w * h; p++) {
      const inside = mask[4 * p] > 250;
      const acc = inside ? obj : bg;
      if (inside) n++;
      for (let c = 0; c < 3; c++) acc[c] += colour[4 * p + c];
    }
    const mean = (a: number[], k: number) => a.map((x) => (k > 0 ? x / k : 0)) as [number, number, number];
    return { frameIndex: shown?.frameIndex ?? null, object: mean(obj, n), background: mean(bg, w * h - n), objectPixels: n, totalPixels: w * h };
  };

  (window as unknown as { probelight: unknown }).probelight = { measure, connection: conn };

  window.addEventListener("resize", () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  const loop = () => {
    const fresh = pending;
    if (fresh !== null) {
      shown = fresh;
      pending = null;
      if (material !== null) setLighting(material, fresh.coefficients);
    }
    controls.update();
    render();
    if (fresh !== null) latency = latencyMs(fresh.publishNs, Date.now());
    fps = rate.tick(performance.now());
    panel.show({ fps, frameIndex: shown?.frameIndex ?? null, latencyMs: latency, connection, reconnects: conn.reconnects, error });
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
}

start();
