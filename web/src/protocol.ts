// Decoder of the probelight stream protocol, version 1: the binary frame
// message and the JSON hello / description. The specification is
// crates/protocol/PROTOCOL.md ("Binary frame message", "Description"); this
// module follows it field by field and rejects what it says a decoder must
// reject (magic, version, channel count, length), plus codes it cannot
// interpret (unknown convention or kind, order 0). Unknown flag bits are
// ignored, as the document requires.

/** The protocol version this client speaks (`PROTOCOL.md`, offset 4). */
export const PROTOCOL_VERSION = 1;

/** `PLSH` (offset 0). */
export const MAGIC = [0x50, 0x4c, 0x53, 0x48] as const;

/** Size of the fixed header before the coefficients, bytes. */
export const HEADER_BYTES = 40;

/** Flag bit 0: the change detector skipped the projection and the lighting was reused. */
export const FLAG_REUSED = 1;

/** Conventions by wire code (offset 33), as `probelight_sh::convention::Convention` names them. */
export const CONVENTIONS = ["probelight", "threejs", "unity", "webxr", "filament", "rh"] as const;
export type ConventionName = (typeof CONVENTIONS)[number];

/** Kinds by wire code (offset 34): `probelight_sh::convention::Kind`. */
export const KINDS = ["radiance", "irradiance"] as const;
export type KindName = (typeof KINDS)[number];

/** A message the decoder refuses, with the reason in `message`. */
export class ProtocolError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "ProtocolError";
  }
}

/** One decoded frame message. */
export interface FrameMessage {
  /** Flag bit 0 (`FLAG_REUSED`). */
  reused: boolean;
  /** The frame index (the source's frame number from 0, continued across loops), exact. */
  frame: bigint;
  /** `frame` as a number: exact below 2⁵³ (at 240 fps, 1.2 million years of frames). */
  frameIndex: number;
  /** Capture time, ns since the Unix epoch. */
  captureNs: bigint;
  /** Publish time, ns since the Unix epoch. */
  publishNs: bigint;
  /** SH order n (bands): n² coefficients per channel. */
  order: number;
  convention: ConventionName;
  kind: KindName;
  /** `3·n²` floats, coefficient-major: `coefficients[3i + channel]`, `i = l(l+1)+m`. */
  coefficients: Float32Array;
}

/**
 * Decodes one binary frame message (little-endian, `PROTOCOL.md` table):
 *
 * ```text
 * 0 magic "PLSH" | 4 u16 version | 6 u16 flags | 8 u64 frame | 16 u64 capture ns
 * 24 u64 publish ns | 32 u8 order | 33 u8 convention | 34 u8 kind | 35 u8 channels = 3
 * 36 u32 count = n² | 40 f32[3·count] coefficients        total 40 + 12·count bytes
 * ```
 *
 * @throws ProtocolError on a wrong magic, version, channel count, count ≠ n²,
 *   length ≠ 40 + 12·count, order 0, or an unknown convention or kind code.
 */
export function decodeFrame(data: ArrayBuffer | ArrayBufferView): FrameMessage {
  const view =
    data instanceof ArrayBuffer ? new DataView(data) : new DataView(data.buffer, data.byteOffset, data.byteLength);
  if (view.byteLength < HEADER_BYTES) {
    throw new ProtocolError(`frame message length ${view.byteLength} bytes is shorter than the ${HEADER_BYTES}-byte header`);
  }
  for (let k = 0; k < 4; k++) {
    if (view.getUint8(k) !== MAGIC[k]) {
      throw new ProtocolError("frame message does not start with the magic PLSH");
    }
  }
  const version = view.getUint16(4, true);
  if (version !== PROTOCOL_VERSION) {
    throw new ProtocolError(`frame message has protocol version ${version}, this client speaks ${PROTOCOL_VERSION}`);
  }
  const flags = view.getUint16(6, true);
  const frame = view.getBigUint64(8, true);
  const order = view.getUint8(32);
  const conventionCode = view.getUint8(33);
  const kindCode = view.getUint8(34);
  const channels = view.getUint8(35);
  const count = view.getUint32(36, true);
  if (order === 0) {
    throw new ProtocolError("frame message has SH order 0");
  }
  if (channels !== 3) {
    throw new ProtocolError(`frame message has ${channels} channels, the protocol sends 3 (RGB)`);
  }
  if (count !== order * order) {
    throw new ProtocolError(`frame message has count ${count}, order ${order} needs ${order * order}`);
  }
  const want = HEADER_BYTES + 12 * count;
  if (view.byteLength !== want) {
    throw new ProtocolError(`frame message length is ${view.byteLength} bytes, order ${order} needs 40 + 12·${count} = ${want}`);
  }
  const convention = CONVENTIONS[conventionCode];
  if (convention === undefined) {
    throw new ProtocolError(`frame message has unknown convention code ${conventionCode}`);
  }
  const kind = KINDS[kindCode];
  if (kind === undefined) {
    throw new ProtocolError(`frame message has unknown kind code ${kindCode}`);
  }
  const coefficients = new Float32Array(3 * count);
  for (let k = 0; k < coefficients.length; k++) {
    coefficients[k] = view.getFloat32(HEADER_BYTES + 4 * k, true);
  }
  return {
    reused: (flags & FLAG_REUSED) !== 0,
    frame,
    frameIndex: Number(frame),
    captureNs: view.getBigUint64(16, true),
    publishNs: view.getBigUint64(24, true),
    order,
    convention,
    kind,
    coefficients,
  };
}

/** Axis-aligned bounds of the scene, world units. */
export interface Bounds {
  min: [number, number, number];
  max: [number, number, number];
}

/** The scene's transfer (`/scene.json` `transfer`). */
export interface TransferInfo {
  order: number;
  /** 1 (grey transfer) or 3 (RGB). */
  channels: number;
  kind: string;
  vertices: number;
}

/** The probe image (`/scene.json` `probe`). */
export interface ProbeInfo {
  width: number;
  height: number;
  format: string;
  /** How often the server refreshes `/probe`, Hz. */
  refreshHz: number;
}

/** The description of `/scene.json` and of the hello message (`PROTOCOL.md`, "Description"). */
export interface Description {
  protocol: number;
  order: number;
  convention: ConventionName;
  kind: KindName;
  fps: number;
  source: string;
  mapping: string;
  bounds: Bounds;
  transfer?: TransferInfo;
  probe?: ProbeInfo;
  /** The most lights per frame the server extracts (0, or absent in the JSON: none). */
  lights: number;
  /** glTF materials of `/scene-materials.glb` (0, or absent in the JSON: none; load `/scene.glb`). */
  materials: number;
}

function field(o: Record<string, unknown>, key: string, what: string): unknown {
  if (!(key in o)) {
    throw new ProtocolError(`${what} has no "${key}"`);
  }
  return o[key];
}

function nonNegativeInt(v: unknown, what: string): number {
  if (typeof v !== "number" || !Number.isInteger(v) || v < 0) {
    throw new ProtocolError(`${what} must be a non-negative integer, got ${JSON.stringify(v)}`);
  }
  return v;
}

function finite(v: unknown, what: string): number {
  if (typeof v !== "number" || !Number.isFinite(v)) {
    throw new ProtocolError(`${what} must be a finite number, got ${JSON.stringify(v)}`);
  }
  return v;
}

function vec3(v: unknown, what: string): [number, number, number] {
  if (!Array.isArray(v) || v.length !== 3) {
    throw new ProtocolError(`${what} must be an array of 3 numbers`);
  }
  return [finite(v[0], what), finite(v[1], what), finite(v[2], what)];
}

function object(v: unknown, what: string): Record<string, unknown> {
  if (typeof v !== "object" || v === null || Array.isArray(v)) {
    throw new ProtocolError(`${what} must be a JSON object`);
  }
  return v as Record<string, unknown>;
}

/**
 * Checks and types a parsed description (the `/scene.json` body, or a hello
 * without its `type`).
 *
 * @throws ProtocolError when `protocol` is not 1 or a field is missing or mistyped.
 */
export function parseDescription(json: unknown, what = "description"): Description {
  const o = object(json, what);
  const protocol = nonNegativeInt(field(o, "protocol", what), `${what} protocol`);
  if (protocol !== PROTOCOL_VERSION) {
    throw new ProtocolError(`${what} has protocol ${protocol}, this client speaks ${PROTOCOL_VERSION}`);
  }
  const convention = field(o, "convention", what);
  if (!CONVENTIONS.includes(convention as ConventionName)) {
    throw new ProtocolError(`${what} has unknown convention ${JSON.stringify(convention)}`);
  }
  const kind = field(o, "kind", what);
  if (!KINDS.includes(kind as KindName)) {
    throw new ProtocolError(`${what} has unknown kind ${JSON.stringify(kind)}`);
  }
  const bounds = object(field(o, "bounds", what), `${what} bounds`);
  const d: Description = {
    protocol,
    order: nonNegativeInt(field(o, "order", what), `${what} order`),
    convention: convention as ConventionName,
    kind: kind as KindName,
    fps: finite(field(o, "fps", what), `${what} fps`),
    source: typeof o.source === "string" ? o.source : "",
    mapping: typeof o.mapping === "string" ? o.mapping : "",
    bounds: { min: vec3(bounds.min, `${what} bounds.min`), max: vec3(bounds.max, `${what} bounds.max`) },
    lights: o.lights === undefined ? 0 : nonNegativeInt(o.lights, `${what} lights`),
    materials: o.materials === undefined ? 0 : nonNegativeInt(o.materials, `${what} materials`),
  };
  if (o.transfer !== undefined) {
    const t = object(o.transfer, `${what} transfer`);
    d.transfer = {
      order: nonNegativeInt(field(t, "order", `${what} transfer`), `${what} transfer.order`),
      channels: nonNegativeInt(field(t, "channels", `${what} transfer`), `${what} transfer.channels`),
      kind: String(t.kind ?? ""),
      vertices: nonNegativeInt(field(t, "vertices", `${what} transfer`), `${what} transfer.vertices`),
    };
  }
  if (o.probe !== undefined) {
    const p = object(o.probe, `${what} probe`);
    d.probe = {
      width: nonNegativeInt(field(p, "width", `${what} probe`), `${what} probe.width`),
      height: nonNegativeInt(field(p, "height", `${what} probe`), `${what} probe.height`),
      format: String(p.format ?? ""),
      refreshHz: finite(field(p, "refresh_hz", `${what} probe`), `${what} probe.refresh_hz`),
    };
  }
  return d;
}

/**
 * Decodes the hello (a text message: the description with `"type": "hello"`).
 *
 * @throws ProtocolError on invalid JSON, another `type`, or a bad description.
 */
export function decodeHello(text: string): Description {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    throw new ProtocolError(`hello is not JSON: ${(e as Error).message}`);
  }
  const o = object(json, "hello");
  if (o.type !== "hello") {
    throw new ProtocolError(`text message of type ${JSON.stringify(o.type)}, expected "hello"`);
  }
  return parseDescription(o, "hello");
}

/**
 * The client → server subscribe message (`PROTOCOL.md`, "Client → server").
 * `lights: true` asks for the lights message after each frame message: send
 * it only to a server whose hello has `lights` > 0 (a server of before closes
 * the connection on the unknown field).
 */
export function subscribeMessage(convention: ConventionName, kind: KindName = "radiance", lights = false): string {
  return JSON.stringify(lights ? { type: "subscribe", convention, kind, lights: true } : { type: "subscribe", convention, kind });
}

/** `PLLT` (offset 0 of the lights message). */
export const LIGHTS_MAGIC = [0x50, 0x4c, 0x4c, 0x54] as const;

/** The lights message's own version (offset 4). */
export const LIGHTS_VERSION = 1;

/** Bytes before the lights, and per light. */
export const LIGHTS_HEADER_BYTES = 16;
export const LIGHT_BYTES = 40;

/** Most lights in one message. */
export const MAX_LIGHTS = 16;

/** One light of a lights message: a uniform spherical cap. */
export interface WireLight {
  /** Track identity: the same while the light is tracked. */
  id: bigint;
  /** Unit direction towards the light, in the subscribed convention's axes. */
  direction: [number, number, number];
  /** RGB radiance of the cap. */
  radiance: [number, number, number];
  /** Solid angle, sr: `2π(1 − cos r)`. */
  solidAngle: number;
  /** Angular radius `r`, radians. */
  angularRadius: number;
}

/** One decoded lights message. */
export interface LightsMessage {
  /** The index of the frame message it follows. */
  frame: bigint;
  /** Most energetic first. */
  lights: WireLight[];
}

function viewOf(data: ArrayBuffer | ArrayBufferView): DataView {
  return data instanceof ArrayBuffer ? new DataView(data) : new DataView(data.buffer, data.byteOffset, data.byteLength);
}

/** Whether a binary message starts with the lights message's magic `PLLT`. */
export function isLightsMessage(data: ArrayBuffer | ArrayBufferView): boolean {
  const view = viewOf(data);
  return view.byteLength >= 4 && LIGHTS_MAGIC.every((b, k) => view.getUint8(k) === b);
}

/**
 * Decodes one binary lights message (little-endian, `PROTOCOL.md`, "Binary
 * lights message"):
 *
 * ```text
 * 0 magic "PLLT" | 4 u16 version = 1 | 6 u16 count k ≤ 16 | 8 u64 frame
 * 16 + 40j: u64 id | f32 x y z | f32 r g b | f32 solid angle | f32 angular radius
 * ```
 *
 * @throws ProtocolError on a wrong magic, version or length, a count above
 *   16, or a non-finite value.
 */
export function decodeLights(data: ArrayBuffer | ArrayBufferView): LightsMessage {
  const view = viewOf(data);
  if (view.byteLength < LIGHTS_HEADER_BYTES) {
    throw new ProtocolError(`lights message length ${view.byteLength} bytes is shorter than the ${LIGHTS_HEADER_BYTES}-byte header`);
  }
  if (!isLightsMessage(view)) {
    throw new ProtocolError("lights message does not start with the magic PLLT");
  }
  const version = view.getUint16(4, true);
  if (version !== LIGHTS_VERSION) {
    throw new ProtocolError(`lights message has version ${version}, this client reads ${LIGHTS_VERSION}`);
  }
  const count = view.getUint16(6, true);
  if (count > MAX_LIGHTS) {
    throw new ProtocolError(`lights message has count ${count}, at most ${MAX_LIGHTS}`);
  }
  const want = LIGHTS_HEADER_BYTES + LIGHT_BYTES * count;
  if (view.byteLength !== want) {
    throw new ProtocolError(`lights message length is ${view.byteLength} bytes, ${count} lights need 16 + 40·${count} = ${want}`);
  }
  const lights: WireLight[] = [];
  for (let j = 0; j < count; j++) {
    const at = LIGHTS_HEADER_BYTES + LIGHT_BYTES * j;
    const f: number[] = [];
    for (let k = 0; k < 8; k++) f.push(view.getFloat32(at + 8 + 4 * k, true));
    if (!f.every(Number.isFinite)) {
      throw new ProtocolError(`lights message: light ${j} has a non-finite value`);
    }
    lights.push({
      id: view.getBigUint64(at, true),
      direction: [f[0], f[1], f[2]],
      radiance: [f[3], f[4], f[5]],
      solidAngle: f[6],
      angularRadius: f[7],
    });
  }
  return { frame: view.getBigUint64(8, true), lights };
}
