// The baked scene: `/scene.glb` (crates/transfer/src/export.rs: POSITION,
// NORMAL, COLOR_0 = albedo, the transfer as `_PRT_k`, `asset.extras.prt`)
// or, where the description counts materials, `/scene-materials.glb` (the
// same with the glTF materials, which GLTFLoader turns into
// MeshStandardMaterials), `/scene.json` (PROTOCOL.md "Description"), and
// the orbit camera framing it.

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
  /** Whether the meshes carry the scene's glTF materials (from `/scene-materials.glb`). */
  materials: boolean;
}

/** Fetches and checks `/scene.json`. */
export async function fetchDescription(url: string): Promise<Description> {
  const r = await fetch(url, { cache: "no-store" });
  if (!r.ok) throw new Error(`GET /scene.json: HTTP ${r.status}`);
  return parseDescription(await r.json(), "/scene.json");
}

/** Reads and checks `asset.extras.prt` and that every mesh carries its `_prt_k` attributes. */
export function checkPrt(asset: unknown, meshes: THREE.Mesh[], attributes = true): PrtExtras {
  const prt = (asset as { extras?: { prt?: PrtExtras } } | undefined)?.extras?.prt;
  if (prt === undefined || !Number.isInteger(prt.order) || !Number.isInteger(prt.channels)) {
    throw new Error("/scene.glb has no asset.extras.prt (not a probelight export)");
  }
  if (prt.sh !== undefined && (prt.sh.convention !== "probelight" || prt.sh.kind !== "radiance")) {
    throw new Error(`/scene.glb's transfer is dotted with ${prt.sh.convention} ${prt.sh.kind} SH; this client streams probelight radiance`);
  }
  // the glTF materials' file: checked by checkTransfer where the PRT shader draws it
  // (a plain primitive has no COLOR_0: its albedo is the base colour factor)
  if (!attributes) return prt;
  checkTransfer(prt, meshes);
  for (const m of meshes) {
    if (m.geometry.getAttribute("color") === undefined) {
      throw new Error(`/scene.glb mesh "${m.name}" lacks COLOR_0 (the albedo)`);
    }
  }
  return prt;
}

/** Checks that every mesh carries the `_prt_k` attributes of the transfer `prt`. */
export function checkTransfer(prt: PrtExtras, meshes: THREE.Mesh[]): void {
  const attrs = transferAttributeCount(prt.order, prt.channels);
  for (const m of meshes) {
    for (let k = 0; k < attrs; k++) {
      if (m.geometry.getAttribute(`_prt_${k}`) === undefined) {
        throw new Error(`the scene's mesh "${m.name}" lacks the transfer attribute _PRT_${k}`);
      }
    }
  }
}

/**
 * Loads `/scene.json`, then `/scene-materials.glb` (`materialsUrl`) where
 * the description counts materials and `materialsUrl` is given, else
 * `/scene.glb` (`glbUrl`; then every mesh must carry the transfer).
 */
export async function loadScene(glbUrl: string, jsonUrl: string, materialsUrl: string | null = null): Promise<LoadedScene> {
  const description = await fetchDescription(jsonUrl);
  const materials = materialsUrl !== null && description.materials > 0;
  const gltf = await new GLTFLoader().loadAsync(materials ? materialsUrl : glbUrl);
  const meshes: THREE.Mesh[] = [];
  gltf.scene.traverse((o) => {
    if ((o as THREE.Mesh).isMesh) meshes.push(o as THREE.Mesh);
  });
  if (meshes.length === 0) throw new Error("the scene's glTF has no mesh");
  const prt = checkPrt(gltf.asset, meshes, !materials);
  return { description, prt, meshes, root: gltf.scene, materials };
}

/**
 * The camera distance from the bounds' centre `c` along the unit `dir`
 * (towards the camera) at which all eight corners of the box lie inside
 * the view with `margin` (e.g. 0.9: 90 % of the half-extents), for a
 * vertical field of view `fovDeg` and `aspect` = width / height: a corner
 * at `p − c` with view-space coordinates `(x, y)` across and `z` towards
 * the camera projects to `x / (d − z)`, inside where
 * `d ≥ z + |x| / (margin · tan(fov_h/2))` and the same for `y` with
 * `tan(fov/2)`, `tan(fov_h/2) = aspect · tan(fov/2)`. So a portrait view
 * is filled across and a landscape one from top to bottom, whichever
 * binds.
 */
export function fitDistance(bounds: Bounds, dir: THREE.Vector3, fovDeg: number, aspect: number, margin = 0.9): number {
  const lo = new THREE.Vector3(...bounds.min);
  const hi = new THREE.Vector3(...bounds.max);
  const centre = lo.clone().add(hi).multiplyScalar(0.5);
  const back = dir.clone().normalize();
  const right = new THREE.Vector3(0, 1, 0).cross(back);
  if (right.lengthSq() < 1e-12) right.set(1, 0, 0);
  right.normalize();
  const up = back.clone().cross(right);
  const tv = margin * Math.tan(THREE.MathUtils.degToRad(fovDeg) / 2);
  const th = tv * Math.max(1e-3, aspect);
  let d = 0;
  const p = new THREE.Vector3();
  for (let k = 0; k < 8; k++) {
    p.set(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z).sub(centre);
    const x = Math.abs(p.dot(right));
    const y = Math.abs(p.dot(up));
    const z = p.dot(back);
    d = Math.max(d, z + x / th, z + y / tv);
  }
  const r = Math.max(1e-3, hi.distanceTo(lo) / 2);
  // never inside the bounding sphere
  return Math.max(d, 1.05 * r);
}

/**
 * Points `camera` and `controls` at the bounds: the target at the centre,
 * the camera on +Z (looking down −Z, probelight's forward) and slightly
 * above, at `fitDistance` for the camera's aspect; near and far around the
 * bounding sphere of radius r, and the orbit's zoom (pinch, wheel) kept
 * within [0.25 d, 4 d] and outside the sphere's centre.
 */
export function frameBounds(bounds: Bounds, camera: THREE.PerspectiveCamera, controls: OrbitControls): void {
  const lo = new THREE.Vector3(...bounds.min);
  const hi = new THREE.Vector3(...bounds.max);
  const centre = lo.clone().add(hi).multiplyScalar(0.5);
  const r = Math.max(1e-3, hi.distanceTo(lo) / 2);
  const dir = new THREE.Vector3(0, 0.25, 1).normalize();
  const d = fitDistance(bounds, dir, camera.fov, camera.aspect);
  camera.position.copy(centre).addScaledVector(dir, d);
  camera.near = Math.max(1e-3, 0.02 * r);
  camera.far = 4 * d + 4 * r;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.minDistance = 0.25 * d;
  controls.maxDistance = 4 * d;
  controls.update();
}
