//! The generator of the protocol's test vectors (`tests/vectors/`): fixed
//! messages, their encoded bytes (`NAME.bin`; the hello text message `hello.txt`) and a JSON sidecar with the
//! decoded values (`NAME.json`), so that every decoder (the web client's
//! `web/src/protocol.ts` among them) is tested on the same bytes as the
//! encoder. The integration test `tests/vectors.rs` checks that the files
//! on disk are what the encoder writes (`PROBELIGHT_UPDATE=1`
//! rewrites them). Test code, not part of the library.
//!
//! Sidecar fields of a valid frame: `valid: true`, `bytes`, `flags`,
//! `index` / `capture_ns` / `publish_ns` as **decimal strings** (u64 does
//! not fit a JavaScript number: read them with `getBigUint64`), `order`,
//! `convention`, `kind` (names), `coefficients` (`n²` × `[r, g, b]`, each
//! the f32 value written exactly as a double). An invalid vector has
//! `valid: false` and `reason` (what a decoder must reject it for).
//!
//! The lights messages' vectors ([`lights`]) go to their own directory,
//! `tests/vectors-lights/` (a decoder of frame messages reads every
//! `.bin` of `tests/vectors/`): sidecar `valid`, `bytes`, `index` (decimal
//! string), `lights` (per light `id` as a decimal string, `direction`,
//! `radiance`, `solid_angle`, `angular_radius`, each f32 written exactly as
//! a double), or `valid: false` and `reason`.

use probelight_sh::convention::{Convention, Kind};
use serde_json::json;

use probelight_protocol::{
    encode_frame, encode_lights, hello_json, Bounds, Description, FrameMessage, LightsMessage, ProbeInfo, TransferInfo, WireLight,
    FLAG_REUSED,
};

/// One test vector: its file stem, bytes and sidecar.
#[derive(Debug, Clone)]
pub struct Vector {
    /// File stem (`NAME.bin` or `NAME.txt`, and `NAME.json`).
    pub name: &'static str,
    /// Extension of the message file: `bin` (binary frames), `txt` (the
    /// hello: a text message).
    pub ext: &'static str,
    /// The message bytes (for the hello: UTF-8 JSON text).
    pub bytes: Vec<u8>,
    /// The sidecar JSON.
    pub sidecar: serde_json::Value,
}

fn frame(order: u8, convention: Convention, kind: Kind, flags: u16, index: u64) -> FrameMessage {
    let n = order as usize * order as usize;
    FrameMessage {
        flags,
        index,
        capture_ns: 1_766_050_000_000_000_000 + index * 33_333_333,
        publish_ns: 1_766_050_000_000_000_000 + index * 33_333_333 + 1_234_567,
        order,
        convention,
        kind,
        // values that are not all exact in binary (1/3, 0.1) and of both signs
        coefficients: (0..n).map(|i| [0, 1, 2].map(|c| ((3 * i + c) as f32 - 7.0) / 3.0 + 0.1)).collect(),
    }
}

/// The sidecar of a valid frame message of `bytes` bytes.
pub fn frame_sidecar(m: &FrameMessage, bytes: usize) -> serde_json::Value {
    json!({
        "valid": true,
        "bytes": bytes,
        "flags": m.flags,
        "index": m.index.to_string(),
        "capture_ns": m.capture_ns.to_string(),
        "publish_ns": m.publish_ns.to_string(),
        "order": m.order,
        "convention": m.convention.name(),
        "kind": m.kind.name(),
        "coefficients": m.coefficients.iter().map(|c| c.map(f64::from)).collect::<Vec<_>>(),
    })
}

/// The description used by the hello vector and tests.
pub fn sample_description() -> Description {
    Description {
        protocol: 1,
        order: 4,
        convention: "probelight".into(),
        kind: "radiance".into(),
        fps: 30.0,
        source: "synthetic probe sequence (256x128 equirect, 240 frames)".into(),
        mapping: "equirect".into(),
        bounds: Bounds { min: [-3.0, 0.0, -3.0], max: [3.0, 2.0, 3.0] },
        transfer: TransferInfo { order: 4, channels: 3, kind: "interreflected".into(), vertices: 1234 },
        probe: ProbeInfo { width: 256, height: 128, format: "rgbe".into(), refresh_hz: 5.0 },
        lights: 0,
        materials: 0,
    }
}

/// The sidecar of a valid lights message of `bytes` bytes.
pub fn lights_sidecar(m: &LightsMessage, bytes: usize) -> serde_json::Value {
    json!({
        "valid": true,
        "bytes": bytes,
        "index": m.index.to_string(),
        "lights": m.lights.iter().map(|l| json!({
            "id": l.id.to_string(),
            "direction": l.direction.map(f64::from),
            "radiance": l.radiance.map(f64::from),
            "solid_angle": f64::from(l.solid_angle),
            "angular_radius": f64::from(l.angular_radius),
        })).collect::<Vec<_>>(),
    })
}

/// The lights messages' vectors (`tests/vectors-lights/`).
pub fn lights() -> Vec<Vector> {
    let sun = WireLight {
        id: 1,
        direction: [0.5735764, 0.819_152, 0.0],
        radiance: [1000.0 / 3.0, 950.0, 850.1],
        solid_angle: 0.0059829,
        angular_radius: 0.0436332,
    };
    let lamp = WireLight {
        id: (1 << 40) + 7,
        direction: [0.0, 0.25881904, -0.9659258],
        radiance: [20.0, 9.0, 2.0],
        solid_angle: 0.24,
        angular_radius: 0.2793,
    };
    let mut out = Vec::new();
    for (name, m) in [
        ("lights_none", LightsMessage { index: 0, lights: vec![] }),
        ("lights_sun", LightsMessage { index: 41, lights: vec![sun] }),
        ("lights_sun_lamp", LightsMessage { index: 1 << 33, lights: vec![sun, lamp] }),
    ] {
        let bytes = encode_lights(&m);
        let sidecar = lights_sidecar(&m, bytes.len());
        out.push(Vector { name, ext: "bin", bytes, sidecar });
    }
    let good = encode_lights(&LightsMessage { index: 5, lights: vec![sun, lamp] });
    let mut bad_magic = good.clone();
    bad_magic[0..4].copy_from_slice(b"PLSH");
    let mut bad_version = good.clone();
    bad_version[4] = 2;
    let truncated = good[..good.len() - 4].to_vec();
    let mut bad_count = good.clone();
    bad_count[6] = 17;
    let mut bad_value = good.clone();
    bad_value[16 + 8..16 + 12].copy_from_slice(&f32::INFINITY.to_le_bytes());
    for (name, bytes, reason) in [
        ("lights_bad_magic", bad_magic, "magic"),
        ("lights_bad_version", bad_version, "version"),
        ("lights_bad_truncated", truncated, "length"),
        ("lights_bad_count", bad_count, "count"),
        ("lights_bad_value", bad_value, "finite"),
    ] {
        out.push(Vector { name, ext: "bin", bytes, sidecar: json!({"valid": false, "reason": reason}) });
    }
    out
}

/// Every vector.
pub fn all() -> Vec<Vector> {
    let mut out = Vec::new();
    let frames = [
        ("frame_o3_probelight", frame(3, Convention::Probelight, Kind::Radiance, 0, 0)),
        ("frame_o4_probelight", frame(4, Convention::Probelight, Kind::Radiance, 0, 41)),
        ("frame_o3_threejs", frame(3, Convention::ThreeJs, Kind::Radiance, 0, 7)),
        ("frame_o3_webxr_irradiance_reused", frame(3, Convention::WebXr, Kind::Irradiance, FLAG_REUSED, 1 << 33)),
        // an unknown flag bit: a decoder ignores it
        ("frame_o2_unity_unknown_flag", frame(2, Convention::Unity, Kind::Radiance, 0x8000, 3)),
    ];
    for (name, m) in frames {
        let bytes = encode_frame(&m);
        let sidecar = frame_sidecar(&m, bytes.len());
        out.push(Vector { name, ext: "bin", bytes, sidecar });
    }
    let good = encode_frame(&frame(3, Convention::Probelight, Kind::Radiance, 0, 5));
    let mut bad_magic = good.clone();
    bad_magic[0..4].copy_from_slice(b"PLSX");
    let mut bad_version = good.clone();
    bad_version[4] = 2;
    let truncated = good[..good.len() - 4].to_vec();
    let mut bad_count = good.clone();
    bad_count[36] = 16;
    let mut bad_channels = good.clone();
    bad_channels[35] = 4;
    for (name, bytes, reason) in [
        ("bad_magic", bad_magic, "magic"),
        ("bad_version", bad_version, "version"),
        ("bad_truncated", truncated, "length"),
        ("bad_count", bad_count, "count"),
        ("bad_channels", bad_channels, "channels"),
    ] {
        out.push(Vector { name, ext: "bin", bytes, sidecar: json!({"valid": false, "reason": reason}) });
    }
    let hello = hello_json(&sample_description());
    let sidecar = serde_json::from_str(&hello).expect("valid JSON");
    out.push(Vector { name: "hello", ext: "txt", bytes: hello.into_bytes(), sidecar });
    out
}
