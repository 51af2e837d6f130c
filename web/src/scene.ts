// The baked scene: `/scene.glb` (crates/transfer/src/export.rs: POSITION,
// NORMAL, COLOR_0 = albedo, the transfer as `_PRT_k`, `asset.extras.prt`),
// `/scene.json` (PROTOCOL.md "Description"), and the orbit camera framing it.

import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

import { parseDescription, type Bounds, type Description } from "./protocol";
import { transferAttributeCount } from "./prtMaterial";

/** What `asset.extras.prt` of the glTF records about the transfer. */
export interface PrtExtras {
  order: number;
  channels: number;
  kind: string;
  attributes: number;
  /** The SH convention the transfer is dotted with (probelight radiance). */
  sh: { convention: string; kind: string; order: number };
}

/** The loaded scene: its meshes (the material is set by the caller) and the transfer's layout. */
export interface LoadedScene {
  description: Description;
  prt: PrtExtras;
  meshes: THREE.Mesh[];
  root: THREE.Object3D;
}

/** Fetches and checks `/scene.json`. */
export async function fetchDescription(url: string): Promise<Description> {
  const r = await fetch(url, { cache: "no-store" });
  if (!r.ok) throw new Error(`GET /scene.json: HTTP ${r.status}`);
  return parseDescription(await r.json(), "/scene.json");
}

/** Reads and checks `asset.extras.prt` and that every mesh carries its `_prt_k` attributes. */
export function checkPrt(asset: unknown, meshes: THREE.Mesh[]): PrtExtras {
  const prt = (asset as { extras?: { prt?: PrtExtras } } | undefined)?.extras?.prt;
  if (prt === undefined || !Number.isInteger(prt.order) || !Number.isInteger(prt.channels)) {
    throw new Error("/scene.glb has no asset.extras.prt (not a probelight export)");
  }
  if (prt.sh !== undefined && (prt.sh.convention !== "probelight" || prt.sh.kind !== "radiance")) {
    throw new Error(`/scene.glb's transfer is dotted with ${prt.sh.convention} ${prt.sh.kind} SH; this client streams probelight radiance`);
  }
  const attrs = transferAttributeCount(prt.order, prt.channels);
  for (const m of meshes) {
    for (let k = 0; k < attrs; k++) {
      if (m.geometry.getAttribute(`_prt_${k}`) === undefined) {
        throw new Error(`/scene.glb mesh "${m.name}" lacks the transfer attribute _PRT_${k}`);
      }
    }
    if (m.geometry.getAttribute("color") === undefined) {
      throw new Error(`/scene.glb mesh "${m.name}" lacks COLOR_0 (the albedo)`);
    }
  }
  return prt;
}

/** Loads `/scene.glb` and `/scene.json`. */
export async function loadScene(glbUrl: string, jsonUrl: string): Promise<LoadedScene> {
  const [gltf, description] = await Promise.all([new GLTFLoader().loadAsync(glbUrl), fetchDescription(jsonUrl)]);
  const meshes: THREE.Mesh[] = [];
  gltf.scene.traverse((o) => {
    if ((o as THREE.Mesh).isMesh) meshes.push(o as THREE.Mesh);
  });
  if (meshes.length === 0) throw new Error("/scene.glb has no mesh");
  const prt = checkPrt(gltf.asset, meshes);
  return { description, prt, meshes, root: gltf.scene };
}

/**
 * Points `camera` and `controls` at the bounds: the target at the centre, the
 * camera on +Z (looking down −Z, probelight's forward) and slightly above, at
 * the distance where the bounding sphere fills the narrower field of view
 * (`r / sin(fov/2)`) with a 10 % margin.
 */
export function frameBounds(bounds: Bounds, camera: THREE.PerspectiveCamera, controls: OrbitControls): void {
  const lo = new THREE.Vector3(...bounds.min);
  const hi = new THREE.Vector3(...bounds.max);
  const centre = lo.clone().add(hi).multiplyScalar(0.5);
  const r = Math.max(1e-3, hi.distanceTo(lo) / 2);
  const half = THREE.MathUtils.degToRad(camera.fov / 2);
  // the narrower of the vertical and horizontal half-angles
  const narrow = Math.min(half, Math.atan(Math.tan(half) * camera.aspect));
  const d = (1.1 * r) / Math.sin(narrow);
  const dir = new THREE.Vector3(0, 0.25, 1).normalize();
  camera.position.copy(centre).addScaledVector(dir, d);
  camera.near = Math.max(1e-3, d - 2 * r) * 0.5;
  camera.far = d + 4 * r;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
}
