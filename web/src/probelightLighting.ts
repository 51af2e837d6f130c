// `ProbelightLighting`: the stream of `probelight serve` lighting any three.js
// scene, MeshStandardMaterial and MeshPhysicalMaterial included:
//
// * `scene.environment`: a prefiltered radiance cube (three's PMREM layout:
//   a `WebGLCubeRenderTarget` whose mip `k` holds GGX-filtered radiance of
//   perceptual roughness `1 − √(1 − k/K)`, `K` the last level,
//   `PMREMGenerator.lodToRoughness`), rebuilt from the server's `/probe`
//   image each time a new one arrives (at the server's refresh rate, or
//   slower under the traffic budget: `ProbePoller`), into the same two render
//   targets every time, so that no texture, program or target is allocated
//   after the first image (the three.js #19498 trap: a new PMREM per update);
// * a `LightProbe` (irradiance), updated with every streamed frame.
//
// The prefilter (`EnvironmentPrefilter`) is ours, not three's
// `PMREMGenerator`, whose faces are at least 256² with 256 GGX samples per
// texel of the sharp levels (10⁸ texture reads per update): a 64² cube with
// 16 samples reads ~1.5·10⁵. Level 0 (roughness 0) is the probe itself;
// levels 0 < k < K integrate the GGX lobe of their roughness `r` (α = r²)
// with V = N = R by importance sampling (Karis, "Real Shading in Unreal
// Engine 4", SIGGRAPH 2013, `PrefilterEnvMap`: H from
// `cos θ = √((1 − ξ₂)/(1 + (α² − 1) ξ₂))`, L = 2(N·H)H − N, weight N·L),
// each sample read from the mip of the source cube whose texel matches the
// sample's solid angle (Colbert & Křivánek, "GPU-Based Importance Sampling",
// GPU Gems 3, ch. 20: `lod = ½ log₂(Ω_s/Ω_p) + 1`, `Ω_s = 1/(N·pdf)`,
// `pdf = D(H)/4` at V = N, `Ω_p = 4π/(6 S²)`, clamped to [0, log₂ S]).
//
// The last level K (roughness 1, which three's materials also read as the
// diffuse irradiance: `getIBLIrradiance = π · env(n, K)`) holds E_env(n)/π,
// the order-3 SH irradiance of the probe image itself (projected here on
// the CPU, `projectLatLong`), so that the diffuse light of the environment
// is that SH; the `LightProbe` then carries the difference between the
// streamed frame's SH and the image's, `L_now − L_env`, so the diffuse light
// is counted once and sums to the streamed irradiance E_now (30 fps) while
// the reflections follow the image (its refresh rate). (three weights the
// two parts a little differently: its multiple-scattering compensation
// scales the environment's diffuse by 1 − F_ss − F_ms, the LightProbe's not;
// the difference is that factor times E_now − E_env.) Without the
// environment the LightProbe carries L_now.
//
// Coordinates: the coefficients are probelight (= three.js, PROTOCOL.md)
// radiance SH in world axes; the image is probelight's lat-long (row 0 =
// +Y, centre column −Z, `u = ½(1 + atan2(x, −z)/π)`); both in three's world
// frame, Y up (the scene of `/scene.glb` is in the same world).

import * as THREE from "three";

import { Connection, resourceUrl, socketUrl, type ConnectionState } from "./connection";
import { ProbePoller, type ProbeImage } from "./probeImage";
import type { Description, FrameMessage } from "./protocol";

/** Settings of the environment prefilter. */
export interface EnvironmentPrefilterConfig {
  /** Face size of the cube, a power of two in [16, 512] (default 64). */
  size?: number;
  /** GGX samples per texel of the rough levels (default 16). */
  samples?: number;
}

/** The three.js SH basis (`SphericalHarmonics3.getBasisAt`) at unit `d`, 9 values. */
export function shBasis(x: number, y: number, z: number, out: Float64Array = new Float64Array(9)): Float64Array {
  out[0] = 0.282095;
  out[1] = 0.488603 * y;
  out[2] = 0.488603 * z;
  out[3] = 0.488603 * x;
  out[4] = 1.092548 * x * y;
  out[5] = 1.092548 * y * z;
  out[6] = 0.315392 * (3 * z * z - 1);
  out[7] = 1.092548 * x * z;
  out[8] = 0.546274 * (x * x - y * y);
  return out;
}

/** Unit direction of the centre of pixel `(i, j)` of a probelight lat-long `w × h` (module header). */
export function latLongDirection(i: number, j: number, w: number, h: number): [number, number, number] {
  const theta = (Math.PI * (j + 0.5)) / h;
  const phi = Math.PI * ((2 * (i + 0.5)) / w - 1);
  const s = Math.sin(theta);
  return [s * Math.sin(phi), Math.cos(theta), -s * Math.cos(phi)];
}

/**
 * Order-3 SH projection of a probelight lat-long (RGBA floats, `w × h`):
 * `L_i = Σ_p L(d_p) Y_i(d_p) ΔΩ_p`, `ΔΩ_p = (2π/w)(π/h) sin θ_p`, in the
 * coefficient-major layout of `LightProbe.sh.fromArray` (27 floats).
 */
export function projectLatLong(w: number, h: number, rgba: ArrayLike<number>): Float32Array {
  const acc = new Float64Array(27);
  const y = new Float64Array(9);
  for (let j = 0; j < h; j++) {
    const theta = (Math.PI * (j + 0.5)) / h;
    const dOmega = ((2 * Math.PI) / w) * (Math.PI / h) * Math.sin(theta);
    for (let i = 0; i < w; i++) {
      const d = latLongDirection(i, j, w, h);
      shBasis(d[0], d[1], d[2], y);
      const p = 4 * (j * w + i);
      for (let k = 0; k < 9; k++) {
        const b = y[k] * dOmega;
        acc[3 * k] += rgba[p] * b;
        acc[3 * k + 1] += rgba[p + 1] * b;
        acc[3 * k + 2] += rgba[p + 2] * b;
      }
    }
  }
  return Float32Array.from(acc);
}

/** `PMREMGenerator.lodToRoughness`: the perceptual roughness of mip `lod` of `maxLod`. */
export function lodToRoughness(lod: number, maxLod: number): number {
  return maxLod > 0 ? 1 - Math.sqrt(1 - lod / maxLod) : 0;
}

/**
 * The mip of the source cube (face `size`) a GGX sample of roughness `r` reads
 * at `N·H = noh` with `samples` samples (module header), clamped at 0.
 */
export function sampleLod(r: number, noh: number, samples: number, size: number): number {
  const a2 = r ** 4;
  const q = noh * noh * (a2 - 1) + 1;
  const d = a2 / (Math.PI * q * q);
  const omegaS = 4 / (samples * d);
  const omegaP = (4 * Math.PI) / (6 * size * size);
  const lod = 0.5 * Math.log2(omegaS / omegaP) + 1;
  // the source's 1×1 level at most (a zero-width lobe, r = 0, is read at level 0 by the shader)
  return Number.isFinite(lod) ? Math.min(Math.log2(size), Math.max(0, lod)) : 0;
}

const CUBE_VERTEX = /* glsl */ `
varying vec3 vDir;
void main() {
  vDir = (modelMatrix * vec4(position, 0.0)).xyz;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
  gl_Position.z = gl_Position.w;
}
`;

const PI_GLSL = "#define PL_PI 3.14159265358979\n";

/**
 * Source cube from the probelight lat-long, one bilinear read per texel: the
 * server's image is already area-averaged (probe_image.rs) at about the
 * cube's texel size (256×128: 1.4° a pixel; a 64² face: 1.4° a texel at its
 * centre).
 */
const FROM_LATLONG = PI_GLSL + /* glsl */ `
uniform sampler2D uProbe;
varying vec3 vDir;
vec3 latLong(vec3 d) {
  d = normalize(d);
  float u = 0.5 * (1.0 + atan(d.x, -d.z) / PL_PI);
  float v = acos(clamp(d.y, -1.0, 1.0)) / PL_PI;
  return textureLod(uProbe, vec2(u, v), 0.0).rgb;
}
void main() {
  gl_FragColor = vec4(latLong(vDir), 1.0);
}
`;

/** A level 0 < k < K: GGX importance sampling of the source cube (module header). */
const GGX = PI_GLSL + /* glsl */ `
uniform samplerCube uSource;
uniform float uRoughness;
uniform float uSize;
varying vec3 vDir;
float radicalInverse(uint b) {
  b = (b << 16u) | (b >> 16u);
  b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
  b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
  b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
  b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
  return float(b) * 2.3283064365386963e-10;
}
void main() {
  vec3 n = normalize(vDir);
  // level 0, roughness 0: the source itself (the lobe is a delta, D = 0/0 below)
  if (uRoughness <= 0.0) {
    gl_FragColor = vec4(textureLod(uSource, n, 0.0).rgb, 1.0);
    return;
  }
  vec3 up = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 tx = normalize(cross(up, n));
  vec3 ty = cross(n, tx);
  float a = uRoughness * uRoughness;
  float a2 = a * a;
  float omegaP = 4.0 * PL_PI / (6.0 * uSize * uSize);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < PL_SAMPLES; i++) {
    float x1 = (float(i) + 0.5) / float(PL_SAMPLES);
    float x2 = radicalInverse(uint(i));
    float phi = 2.0 * PL_PI * x1;
    float ct = sqrt((1.0 - x2) / (1.0 + (a2 - 1.0) * x2));
    float st = sqrt(max(0.0, 1.0 - ct * ct));
    vec3 h = st * cos(phi) * tx + st * sin(phi) * ty + ct * n;
    float nol = 2.0 * ct * ct - 1.0;
    if (nol <= 0.0) continue;
    vec3 l = 2.0 * ct * h - n;
    float q = ct * ct * (a2 - 1.0) + 1.0;
    float d = a2 / (PL_PI * q * q);
    float omegaS = 4.0 / (float(PL_SAMPLES) * d);
    float lod = clamp(0.5 * log2(omegaS / omegaP) + 1.0, 0.0, log2(uSize));
    sum += textureLod(uSource, l, lod).rgb * nol;
    weight += nol;
  }
  gl_FragColor = vec4(sum / max(weight, 1e-6), 1.0);
}
`;

/** Level K: E(n)/π from SH (three.js' shGetIrradianceAt, lights_pars_begin). */
const IRRADIANCE = /* glsl */ `
uniform vec3 uSh[9];
varying vec3 vDir;
void main() {
  vec3 n = normalize(vDir);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = uSh[0] * 0.886227;
  e += uSh[1] * 2.0 * 0.511664 * y;
  e += uSh[2] * 2.0 * 0.511664 * z;
  e += uSh[3] * 2.0 * 0.511664 * x;
  e += uSh[4] * 2.0 * 0.429043 * x * y;
  e += uSh[5] * 2.0 * 0.429043 * y * z;
  e += uSh[6] * (0.743125 * z * z - 0.247708);
  e += uSh[7] * 2.0 * 0.429043 * x * z;
  e += uSh[8] * 0.429043 * (x * x - y * y);
  gl_FragColor = vec4(max(e, 0.0) * (1.0 / 3.14159265358979), 1.0);
}
`;

function cubeMaterial(fragmentShader: string, uniforms: Record<string, THREE.IUniform>, defines: Record<string, string> = {}): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    uniforms,
    defines,
    vertexShader: CUBE_VERTEX,
    fragmentShader,
    side: THREE.BackSide,
    blending: THREE.NoBlending,
    depthTest: false,
    depthWrite: false,
    toneMapped: false,
  });
}

function cubeTarget(size: number, mipmaps: boolean): THREE.WebGLCubeRenderTarget {
  return new THREE.WebGLCubeRenderTarget(size, {
    minFilter: THREE.LinearMipmapLinearFilter,
    magFilter: THREE.LinearFilter,
    generateMipmaps: mipmaps,
    type: THREE.HalfFloatType,
    colorSpace: THREE.LinearSRGBColorSpace,
    depthBuffer: false,
  });
}

/**
 * Prefilters probe images into one PMREM-layout cube, reusing its two
 * targets, three materials and box for every image (module header).
 */
export class EnvironmentPrefilter {
  /** The prefiltered cube: set it as `scene.environment` (it stays the same object). */
  readonly texture: THREE.Texture;
  /** Face size. */
  readonly size: number;
  /** Number of the last mip level K. */
  readonly maxLod: number;
  /** Images prefiltered so far. */
  updates = 0;
  private readonly source: THREE.WebGLCubeRenderTarget;
  private readonly target: THREE.WebGLCubeRenderTarget;
  private readonly camera: THREE.CubeCamera;
  private readonly box: THREE.Mesh;
  private readonly fromLatLong: THREE.ShaderMaterial;
  private readonly ggx: THREE.ShaderMaterial;
  private readonly irradiance: THREE.ShaderMaterial;

  constructor(
    private readonly renderer: THREE.WebGLRenderer,
    config: EnvironmentPrefilterConfig = {},
  ) {
    const size = config.size ?? 64;
    if (!Number.isInteger(Math.log2(size)) || size < 16 || size > 512) {
      throw new Error(`environment size ${size}: a power of two in [16, 512]`);
    }
    const samples = Math.round(config.samples ?? 16);
    if (!(samples >= 1 && samples <= 1024)) throw new Error(`environment samples ${config.samples}: 1 to 1024`);
    this.size = size;
    this.maxLod = Math.log2(size) - 3;
    this.source = cubeTarget(size, true);
    this.target = cubeTarget(size, false);
    // the mip levels only (as PMREMGenerator._allocateTarget): no automatic mipmaps
    const mips = this.target.texture.mipmaps as unknown as { width: number; height: number }[];
    for (let lod = 0; lod <= this.maxLod; lod++) mips.push({ width: size >> lod, height: size >> lod });
    const t = this.target.texture as THREE.Texture & { isPMREMTexture?: boolean };
    t.name = "probelight environment";
    t.isPMREMTexture = true;
    this.texture = t;
    this.camera = new THREE.CubeCamera(0.1, 10, this.source);
    this.box = new THREE.Mesh(new THREE.BoxGeometry(5, 5, 5));
    this.box.frustumCulled = false;
    this.fromLatLong = cubeMaterial(FROM_LATLONG, { uProbe: { value: null } });
    this.ggx = cubeMaterial(GGX, { uSource: { value: this.source.texture }, uRoughness: { value: 0 }, uSize: { value: size } }, { PL_SAMPLES: String(samples) });
    this.irradiance = cubeMaterial(IRRADIANCE, { uSh: { value: Array.from({ length: 9 }, () => new THREE.Vector3()) } });
  }

  private renderCube(target: THREE.WebGLCubeRenderTarget, lod: number, material: THREE.ShaderMaterial): void {
    this.box.material = material;
    this.camera.renderTarget = target;
    this.camera.activeMipmapLevel = lod;
    // three's renderer uses the target's viewport unscaled at a mip (as PMREMGenerator._renderCube)
    const s = target.width >> lod;
    target.viewport.set(0, 0, s, s);
    this.camera.update(this.renderer, this.box as unknown as THREE.Object3D);
    target.viewport.set(0, 0, target.width, target.height);
  }

  /**
   * Rebuilds the cube from `probe` (a probelight lat-long texture,
   * `probeTexture`) and `sh` (its order-3 SH, 27 floats, `projectLatLong`).
   * Restores the renderer's render target.
   */
  update(probe: THREE.Texture, sh: ArrayLike<number>): void {
    const r = this.renderer;
    const saved = { target: r.getRenderTarget(), face: r.getActiveCubeFace(), mip: r.getActiveMipmapLevel(), autoClear: r.autoClear };
    const xr = r.xr.enabled;
    r.xr.enabled = false;
    r.autoClear = false;
    this.fromLatLong.uniforms.uProbe.value = probe;
    this.renderCube(this.source, 0, this.fromLatLong);
    const shv = this.irradiance.uniforms.uSh.value as THREE.Vector3[];
    shv.forEach((v, k) => v.set(sh[3 * k], sh[3 * k + 1], sh[3 * k + 2]));
    for (let lod = 0; lod <= this.maxLod; lod++) {
      if (lod === this.maxLod) {
        this.renderCube(this.target, lod, this.irradiance);
      } else {
        this.ggx.uniforms.uRoughness.value = lodToRoughness(lod, this.maxLod);
        this.renderCube(this.target, lod, this.ggx);
      }
    }
    r.setRenderTarget(saved.target, saved.face, saved.mip);
    r.autoClear = saved.autoClear;
    r.xr.enabled = xr;
    this.updates += 1;
  }

  dispose(): void {
    this.source.dispose();
    this.target.dispose();
    this.fromLatLong.dispose();
    this.ggx.dispose();
    this.irradiance.dispose();
    this.box.geometry.dispose();
  }
}

/** Settings of `ProbelightLighting`. */
export interface ProbelightLightingConfig {
  /** The renderer (the prefilter renders with it). */
  renderer: THREE.WebGLRenderer;
  /** The scene: gets `environment` and the `LightProbe` (removed again by `dispose`). */
  scene: THREE.Scene;
  /** Keep `scene.environment` from the probe image (default true); false: the LightProbe alone. */
  environment?: boolean;
  /** The prefilter's face size and samples (`EnvironmentPrefilterConfig`). */
  size?: number;
  samples?: number;
  /** Scale of the LightProbe and of `scene.environmentIntensity` (default 1). */
  intensity?: number;
}

/** Settings of `ProbelightLighting.connect`. */
export interface ProbelightConnectConfig {
  /** The server, e.g. `http://HOST:PORT/` (with `?token=T` when it has one). */
  server: string;
  /** Probe image refresh rate, Hz (default and upper bound: the server's `refresh_hz`). */
  refreshHz?: number;
  /** Traffic budget of the probe images, bytes per second (default 150 000; 0: none). */
  maxBytesPerSecond?: number;
  onState?: (state: ConnectionState) => void;
  onError?: (error: Error) => void;
  /** Every frame, after the LightProbe took it. */
  onFrame?: (frame: FrameMessage) => void;
}

/** Traffic and update counters (`ProbelightLighting.stats`). */
export interface LightingStats {
  /** Frame messages taken, and their bytes (`40 + 12 n²` each). */
  frames: number;
  frameBytes: number;
  /** Probe images taken (environment updates) and their bytes (bodies). */
  images: number;
  imageBytes: number;
}

/** The streamed lighting of a three.js scene (module header). */
export class ProbelightLighting {
  /** The irradiance (in `scene`): `L_now − L_env`, or `L_now` without the environment. */
  readonly lightProbe = new THREE.LightProbe();
  /** The prefilter (null without the environment). */
  readonly prefilter: EnvironmentPrefilter | null;
  readonly stats: LightingStats = { frames: 0, frameBytes: 0, images: 0, imageBytes: 0 };
  private readonly scene: THREE.Scene;
  private readonly now = new Float32Array(27);
  private readonly env = new Float32Array(27);
  private haveEnv = false;
  private connection: Connection | null = null;
  private poller: ProbePoller | null = null;

  constructor(config: ProbelightLightingConfig) {
    this.scene = config.scene;
    const intensity = config.intensity ?? 1;
    this.lightProbe.name = "probelight irradiance";
    this.lightProbe.intensity = intensity;
    this.scene.add(this.lightProbe);
    this.prefilter = config.environment === false ? null : new EnvironmentPrefilter(config.renderer, { size: config.size, samples: config.samples });
    if (this.prefilter !== null) this.scene.environmentIntensity = intensity;
  }

  /** The environment cube (null without the environment, or before the first image). */
  get environment(): THREE.Texture | null {
    return this.haveEnv && this.prefilter !== null ? this.prefilter.texture : null;
  }

  /** One streamed frame: probelight (= three.js) radiance SH, `3 n²` floats, n ≥ 1 (bands past 3 dropped). */
  setCoefficients(coefficients: ArrayLike<number>): void {
    const m = Math.min(27, coefficients.length - (coefficients.length % 3));
    this.now.fill(0);
    for (let k = 0; k < m; k++) this.now[k] = Number.isFinite(coefficients[k]) ? coefficients[k] : 0;
    this.stats.frames += 1;
    this.stats.frameBytes += 40 + 4 * coefficients.length;
    this.apply();
  }

  /** One probe image (`ProbePoller`): prefilters it into the environment. */
  setProbe(texture: THREE.Texture, image: ProbeImage, bytes = 0): void {
    this.stats.images += 1;
    this.stats.imageBytes += bytes;
    if (this.prefilter === null) return;
    this.env.set(projectLatLong(image.width, image.height, image.rgba));
    this.prefilter.update(texture, this.env);
    if (!this.haveEnv) {
      this.haveEnv = true;
      this.scene.environment = this.prefilter.texture;
    }
    this.apply();
  }

  private apply(): void {
    const c = this.lightProbe.sh.coefficients;
    const env = this.haveEnv;
    for (let k = 0; k < 9; k++) {
      const e = (ch: number) => (env ? this.env[3 * k + ch] : 0);
      c[k].set(this.now[3 * k] - e(0), this.now[3 * k + 1] - e(1), this.now[3 * k + 2] - e(2));
    }
  }

  /**
   * Opens the stream of `config.server` (the WebSocket, reconnecting with
   * backoff) and polls its `/probe` image: the LightProbe follows every
   * frame, the environment every new image. Returns `this`.
   */
  connect(config: ProbelightConnectConfig): this {
    this.close();
    const page = new URL(config.server, typeof window !== "undefined" ? window.location.href : undefined);
    if (this.prefilter !== null) {
      const poller = new ProbePoller(
        resourceUrl(page, "/probe"),
        (t, img) => this.setProbe(t, img, poller.bytes - this.stats.imageBytes),
        (e) => config.onError?.(e),
      );
      if (config.maxBytesPerSecond !== undefined) poller.maxBytesPerSecond = config.maxBytesPerSecond;
      this.poller = poller;
    }
    let started = false;
    this.connection = new Connection({
      url: socketUrl(page),
      convention: "probelight",
      kind: "radiance",
      // the first hello of a connection (a reconnect may be another server): (re)start the polling
      onHello: (d: Description, reconnected: boolean) => {
        if (started && !reconnected) return;
        started = true;
        const hz = d.probe?.refreshHz ?? 5;
        this.poller?.start(Math.min(hz, config.refreshHz ?? hz));
      },
      onFrame: (f) => {
        this.setCoefficients(f.coefficients);
        config.onFrame?.(f);
      },
      onState: config.onState,
      onError: config.onError,
    });
    return this;
  }

  /** Stops the stream and the polling (the lighting stays as it is). */
  close(): void {
    this.connection?.close();
    this.poller?.stop();
    this.connection = null;
    this.poller = null;
  }

  /** `close`, then removes the LightProbe and the environment from the scene and frees the GPU resources. */
  dispose(): void {
    this.close();
    this.scene.remove(this.lightProbe);
    this.lightProbe.dispose();
    if (this.prefilter !== null && this.scene.environment === this.prefilter.texture) this.scene.environment = null;
    this.prefilter?.dispose();
  }
}
