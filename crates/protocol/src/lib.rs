//! The stream protocol of `probelight serve`, version 1 (`PROTOCOL.md`
//! beside this crate's manifest, the specification): the binary frame
//! message, the JSON description / hello, and the client's control
//! messages. Pure data and parsing (no socket, no async runtime), so that
//! the server, the fuzz targets (`crates/fuzz-entries`) and the test-vector
//! generator (`tests/vector_gen`) share one implementation.
//!
//! Binary frame message, little-endian (PROTOCOL.md, "Binary frame message"):
//!
//! ```text
//! offset  size  field
//!  0      4     magic "PLSH"
//!  4      2     u16 version = 1
//!  6      2     u16 flags (bit 0: lighting reused)
//!  8      8     u64 frame index
//! 16      8     u64 capture time, ns since the Unix epoch
//! 24      8     u64 publish time, ns since the Unix epoch
//! 32      1     u8 order n          33  1  u8 convention code
//! 34      1     u8 kind code        35  1  u8 channels = 3
//! 36      4     u32 count = n²
//! 40      12n²  f32 coefficients c[3i + channel], i = l(l+1)+m
//! ```
//!
//! Binary lights message (PROTOCOL.md, "Binary lights message"), its own
//! version 1, sent right after the frame message it belongs to, only to a
//! client that subscribed with `"lights": true` (so a client of before never
//! sees one), when the server extracts lights (the hello's `lights` > 0):
//!
//! ```text
//! offset  size  field
//!  0      4     magic "PLLT"
//!  4      2     u16 version = 1
//!  6      2     u16 count k (0 ..= 16; 0: no light this frame)
//!  8      8     u64 frame index (that of the frame message it follows)
//! 16      40k   per light, most energetic first:
//!               +0  u64 track id (the same while the light is tracked)
//!               +8  f32 x, y, z: unit direction towards the light, in the
//!                   axes of the client's convention (as the coefficients)
//!               +20 f32 r, g, b: radiance of the light's uniform cap
//!               +32 f32 solid angle, sr
//!               +36 f32 angular radius, radians
//! ```
//!
//! A light is the lighting crate's `lights::Light` (Viriyothai & Debevec's
//! variance minimisation, tracked across frames); the irradiance it gives a
//! surface facing it is `π L sin²r` (Lagarde & de Rousiers 2014, §4.7).
//!
//! The decoder is the encoder's reference (every field read back at its
//! documented offset); the unit tests build the expected bytes by hand from
//! the table, independently of both.

use probelight_sh::convention::{Convention, Kind};
use serde::{Deserialize, Serialize};

/// `PLSH`.
pub const MAGIC: [u8; 4] = *b"PLSH";
/// Protocol version of this module.
pub const VERSION: u16 = 1;
/// Bytes before the coefficients.
pub const HEADER_LEN: usize = 40;
/// Flag bit 0: the change detector skipped the projection (lighting reused).
pub const FLAG_REUSED: u16 = 1;
/// Largest client → server message accepted (bytes).
pub const MAX_CLIENT_MESSAGE: usize = 1024;
/// `PLLT`: the lights message.
pub const LIGHTS_MAGIC: [u8; 4] = *b"PLLT";
/// Version of the lights message.
pub const LIGHTS_VERSION: u16 = 1;
/// Bytes before the lights of a lights message.
pub const LIGHTS_HEADER_LEN: usize = 16;
/// Bytes per light in a lights message.
pub const LIGHT_LEN: usize = 40;
/// Most lights in one lights message.
pub const MAX_WIRE_LIGHTS: usize = 16;

/// Errors decoding a message (a peer's bytes: never a panic).
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ProtocolError {
    /// Fewer bytes than the header or than `count` coefficients need.
    #[error("binary message of {got} bytes: expected {expected}")]
    Length {
        /// Bytes the header and `count` call for.
        expected: usize,
        /// Bytes received.
        got: usize,
    },
    /// The first 4 bytes are not `PLSH`.
    #[error("bad magic {0:02x?}: not a probelight frame message")]
    Magic([u8; 4]),
    /// Another protocol version.
    #[error("protocol version {0}, this decoder reads version 1")]
    Version(u16),
    /// A field out of its range (channels ≠ 3, count ≠ n², unknown code).
    #[error("{0}")]
    Field(String),
    /// A client message that is not one of the control messages.
    #[error("bad client message: {0}")]
    Client(String),
}

/// The wire code of a convention (PROTOCOL.md byte 33).
pub fn convention_code(c: Convention) -> u8 {
    match c {
        Convention::Probelight => 0,
        Convention::ThreeJs => 1,
        Convention::Unity => 2,
        Convention::WebXr => 3,
        Convention::Filament => 4,
        Convention::Rh => 5,
    }
}

/// The convention of a wire code.
pub fn convention_from_code(code: u8) -> Option<Convention> {
    Convention::ALL.into_iter().find(|&c| convention_code(c) == code)
}

/// The wire code of a kind (PROTOCOL.md byte 34).
pub fn kind_code(k: Kind) -> u8 {
    match k {
        Kind::Radiance => 0,
        Kind::Irradiance => 1,
    }
}

/// The kind of a wire code.
pub fn kind_from_code(code: u8) -> Option<Kind> {
    [Kind::Radiance, Kind::Irradiance].into_iter().find(|&k| kind_code(k) == code)
}

/// One frame's lighting as sent (the decoded binary message).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameMessage {
    /// Flag bits (bit 0 [`FLAG_REUSED`]).
    pub flags: u16,
    /// Frame index, from 0, growing across loops of a finite sequence.
    pub index: u64,
    /// When the source delivered the frame, ns since the Unix epoch.
    pub capture_ns: u64,
    /// When the server published its lighting, ns since the Unix epoch.
    pub publish_ns: u64,
    /// SH order n (bands).
    pub order: u8,
    /// The coefficients' convention.
    pub convention: Convention,
    /// Radiance or irradiance.
    pub kind: Kind,
    /// `n²` RGB coefficients, index `l(l+1)+m`.
    pub coefficients: Vec<[f32; 3]>,
}

/// One light as sent (the lights message's table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WireLight {
    /// Track identity.
    pub id: u64,
    /// Unit direction towards the light, in the client's convention's axes.
    pub direction: [f32; 3],
    /// RGB radiance of the cap.
    pub radiance: [f32; 3],
    /// Solid angle, sr.
    pub solid_angle: f32,
    /// Angular radius, radians.
    pub angular_radius: f32,
}

/// One frame's lights as sent (the decoded lights message).
#[derive(Debug, Clone, PartialEq)]
pub struct LightsMessage {
    /// The index of the frame message it follows.
    pub index: u64,
    /// At most [`MAX_WIRE_LIGHTS`] lights, most energetic first.
    pub lights: Vec<WireLight>,
}

/// Size of the lights message of `k` lights: `16 + 40 k` bytes.
pub fn lights_len(k: usize) -> usize {
    LIGHTS_HEADER_LEN + LIGHT_LEN * k
}

/// Encodes a lights message (module docs' table). At most
/// [`MAX_WIRE_LIGHTS`] lights (the server's own data: checked in debug builds).
pub fn encode_lights(m: &LightsMessage) -> Vec<u8> {
    debug_assert!(m.lights.len() <= MAX_WIRE_LIGHTS, "{} lights", m.lights.len());
    let mut b = Vec::with_capacity(lights_len(m.lights.len()));
    b.extend_from_slice(&LIGHTS_MAGIC);
    b.extend_from_slice(&LIGHTS_VERSION.to_le_bytes());
    b.extend_from_slice(&(m.lights.len() as u16).to_le_bytes());
    b.extend_from_slice(&m.index.to_le_bytes());
    for l in &m.lights {
        b.extend_from_slice(&l.id.to_le_bytes());
        for v in l.direction.iter().chain(&l.radiance).chain([&l.solid_angle, &l.angular_radius]) {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    b
}

/// Decodes a lights message, rejecting a wrong magic or version, more than
/// [`MAX_WIRE_LIGHTS`] lights, a length other than `16 + 40k`, and
/// non-finite values.
pub fn decode_lights(b: &[u8]) -> Result<LightsMessage, ProtocolError> {
    if b.len() < LIGHTS_HEADER_LEN {
        return Err(ProtocolError::Length { expected: LIGHTS_HEADER_LEN, got: b.len() });
    }
    let magic: [u8; 4] = b[0..4].try_into().expect("4 bytes");
    if magic != LIGHTS_MAGIC {
        return Err(ProtocolError::Magic(magic));
    }
    let version = u16_at(b, 4);
    if version != LIGHTS_VERSION {
        return Err(ProtocolError::Version(version));
    }
    let k = u16_at(b, 6) as usize;
    if k > MAX_WIRE_LIGHTS {
        return Err(ProtocolError::Field(format!("{k} lights, at most {MAX_WIRE_LIGHTS}")));
    }
    if b.len() != lights_len(k) {
        return Err(ProtocolError::Length { expected: lights_len(k), got: b.len() });
    }
    let f = |at: usize| f32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"));
    let lights = (0..k)
        .map(|i| {
            let at = LIGHTS_HEADER_LEN + LIGHT_LEN * i;
            let v: [f32; 8] = std::array::from_fn(|j| f(at + 8 + 4 * j));
            if !v.iter().all(|x| x.is_finite()) {
                return Err(ProtocolError::Field(format!("light {i} has a non-finite value")));
            }
            Ok(WireLight {
                id: u64_at(b, at),
                direction: [v[0], v[1], v[2]],
                radiance: [v[3], v[4], v[5]],
                solid_angle: v[6],
                angular_radius: v[7],
            })
        })
        .collect::<Result<_, _>>()?;
    Ok(LightsMessage { index: u64_at(b, 8), lights })
}

/// Size of the frame message of order `n`: `40 + 12 n²` bytes.
pub fn frame_len(order: usize) -> usize {
    HEADER_LEN + 12 * order * order
}

/// Encodes a frame message (PROTOCOL.md table). `coefficients.len()` must
/// be `order²` (the server's own data: checked in debug builds).
pub fn encode_frame(m: &FrameMessage) -> Vec<u8> {
    let n = m.order as usize;
    debug_assert_eq!(m.coefficients.len(), n * n, "order {n} needs n² coefficients");
    let mut b = Vec::with_capacity(frame_len(n));
    b.extend_from_slice(&MAGIC);
    b.extend_from_slice(&VERSION.to_le_bytes());
    b.extend_from_slice(&m.flags.to_le_bytes());
    b.extend_from_slice(&m.index.to_le_bytes());
    b.extend_from_slice(&m.capture_ns.to_le_bytes());
    b.extend_from_slice(&m.publish_ns.to_le_bytes());
    b.extend_from_slice(&[m.order, convention_code(m.convention), kind_code(m.kind), 3]);
    b.extend_from_slice(&(m.coefficients.len() as u32).to_le_bytes());
    for c in &m.coefficients {
        for v in c {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    b
}

fn u16_at(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"))
}

fn u64_at(b: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(b[at..at + 8].try_into().expect("8 bytes"))
}

/// Decodes a frame message, rejecting a wrong magic, version, channel
/// count, `count ≠ n²`, unknown convention/kind codes or a length other
/// than `40 + 12·count`; unknown flag bits are kept (and ignored).
pub fn decode_frame(b: &[u8]) -> Result<FrameMessage, ProtocolError> {
    if b.len() < HEADER_LEN {
        return Err(ProtocolError::Length { expected: HEADER_LEN, got: b.len() });
    }
    let magic: [u8; 4] = b[0..4].try_into().expect("4 bytes");
    if magic != MAGIC {
        return Err(ProtocolError::Magic(magic));
    }
    let version = u16_at(b, 4);
    if version != VERSION {
        return Err(ProtocolError::Version(version));
    }
    let (order, conv, kind, channels) = (b[32], b[33], b[34], b[35]);
    if channels != 3 {
        return Err(ProtocolError::Field(format!("{channels} channels, expected 3")));
    }
    let count = u32_at(b, 36) as usize;
    if count != order as usize * order as usize {
        return Err(ProtocolError::Field(format!("count {count} is not order² = {}", order as usize * order as usize)));
    }
    let expected = HEADER_LEN + 12 * count;
    if b.len() != expected {
        return Err(ProtocolError::Length { expected, got: b.len() });
    }
    let convention = convention_from_code(conv).ok_or_else(|| ProtocolError::Field(format!("unknown convention code {conv}")))?;
    let kind = kind_from_code(kind).ok_or_else(|| ProtocolError::Field(format!("unknown kind code {kind}")))?;
    let f = |at: usize| f32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"));
    let coefficients = (0..count).map(|i| [0, 1, 2].map(|c| f(HEADER_LEN + 4 * (3 * i + c)))).collect();
    Ok(FrameMessage {
        flags: u16_at(b, 6),
        index: u64_at(b, 8),
        capture_ns: u64_at(b, 16),
        publish_ns: u64_at(b, 24),
        order,
        convention,
        kind,
        coefficients,
    })
}

/// Scene bounds (world units, +Y up).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Bounds {
    /// Smallest x, y, z.
    pub min: [f32; 3],
    /// Largest x, y, z.
    pub max: [f32; 3],
}

/// The baked transfer of the scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransferInfo {
    /// SH order of the transfer.
    pub order: usize,
    /// 1 or 3 channels.
    pub channels: usize,
    /// `unshadowed`, `shadowed` or `interreflected`.
    pub kind: String,
    /// Vertex count.
    pub vertices: usize,
}

/// The `/probe` image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbeInfo {
    /// Width (pixels).
    pub width: usize,
    /// Height (pixels).
    pub height: usize,
    /// `rgbe` (Radiance `.hdr`).
    pub format: String,
    /// Refreshes per second.
    pub refresh_hz: f64,
}

/// The description (`/scene.json`, and the hello message with `"type": "hello"`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Description {
    /// Protocol version (1).
    pub protocol: u16,
    /// SH order of the published default.
    pub order: usize,
    /// The published default convention (its CLI name).
    pub convention: String,
    /// The published default kind.
    pub kind: String,
    /// Source frame rate.
    pub fps: f64,
    /// What the source reads.
    pub source: String,
    /// The probe mapping's name.
    pub mapping: String,
    /// Scene bounds.
    pub bounds: Bounds,
    /// The scene's transfer.
    pub transfer: TransferInfo,
    /// The `/probe` image.
    pub probe: ProbeInfo,
    /// The most lights per frame the server extracts (absent: 0, none):
    /// a client may subscribe with `"lights": true` to get the lights
    /// message after each frame message (module docs).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub lights: usize,
    /// The number of glTF materials of `/scene-materials.glb` (absent: 0,
    /// a scene without materials; PROTOCOL.md, "Endpoints").
    #[serde(default, skip_serializing_if = "is_zero")]
    pub materials: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// The hello message: the description with `"type": "hello"`; for a
/// client that subscribed, `order`, `convention` and `kind` are its own.
pub fn hello_json(d: &Description) -> String {
    let mut v = serde_json::to_value(d).expect("a description serialises");
    v.as_object_mut().expect("an object").insert("type".into(), "hello".into());
    v.to_string()
}

/// A client → server control message (PROTOCOL.md, "Client → server").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClientMessage {
    /// Coefficients in this convention and kind from the next frame on.
    Subscribe {
        /// Convention.
        convention: Convention,
        /// Kind (default radiance).
        kind: Kind,
        /// Whether the lights message follows each frame message (default
        /// `false`; only where the hello's `lights` is > 0).
        lights: bool,
    },
    /// Stop frame messages.
    Pause,
    /// Restart frame messages.
    Resume,
}

/// Parses a client's text message: exactly one of the control messages,
/// conventions and kinds by their exact names (`probelight`, `threejs`,
/// `unity`, `webxr`, `filament`, `rh`; `radiance`, `irradiance`), no other
/// fields. Longer than [`MAX_CLIENT_MESSAGE`] bytes is an error as well.
pub fn parse_client(text: &str) -> Result<ClientMessage, ProtocolError> {
    let bad = |why: String| ProtocolError::Client(why);
    if text.len() > MAX_CLIENT_MESSAGE {
        return Err(bad(format!("{} bytes, at most {MAX_CLIENT_MESSAGE}", text.len())));
    }
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    let obj = v.as_object().ok_or_else(|| bad("not a JSON object".into()))?;
    let field = |k: &str| -> Result<Option<&str>, ProtocolError> {
        match obj.get(k) {
            None => Ok(None),
            Some(serde_json::Value::String(s)) => Ok(Some(s.as_str())),
            Some(_) => Err(bad(format!("\"{k}\" must be a string"))),
        }
    };
    let ty = field("type")?.ok_or_else(|| bad("no \"type\"".into()))?;
    let allowed: &[&str] = match ty {
        "subscribe" => &["type", "convention", "kind", "lights"],
        "pause" | "resume" => &["type"],
        t => return Err(bad(format!("unknown type {t:?}"))),
    };
    if let Some(k) = obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        return Err(bad(format!("unknown field {k:?} in a {ty} message")));
    }
    Ok(match ty {
        "subscribe" => {
            let name = field("convention")?.ok_or_else(|| bad("subscribe needs \"convention\"".into()))?;
            let convention =
                Convention::ALL.into_iter().find(|c| c.name() == name).ok_or_else(|| bad(format!("unknown convention {name:?}")))?;
            let kind = match field("kind")? {
                None | Some("radiance") => Kind::Radiance,
                Some("irradiance") => Kind::Irradiance,
                Some(k) => return Err(bad(format!("unknown kind {k:?}"))),
            };
            let lights = match obj.get("lights") {
                None => false,
                Some(serde_json::Value::Bool(b)) => *b,
                Some(_) => return Err(bad("\"lights\" must be true or false".into())),
            };
            ClientMessage::Subscribe { convention, kind, lights }
        }
        "pause" => ClientMessage::Pause,
        _ => ClientMessage::Resume,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(order: u8, convention: Convention, kind: Kind, flags: u16) -> FrameMessage {
        let n = order as usize * order as usize;
        FrameMessage {
            flags,
            index: 0x0102_0304_0506_0708,
            capture_ns: 1_766_000_000_123_456_789,
            publish_ns: 1_766_000_000_125_000_000,
            order,
            convention,
            kind,
            coefficients: (0..n).map(|i| [0, 1, 2].map(|c| (3 * i + c) as f32 * 0.125 - 1.0)).collect(),
        }
    }

    /// The header written out by hand from PROTOCOL.md's table (literal
    /// bytes, not through the encoder's code): order 3, threejs, irradiance,
    /// reused.
    #[test]
    fn header_bytes_match_the_table() {
        let m = sample(3, Convention::ThreeJs, Kind::Irradiance, FLAG_REUSED);
        let b = encode_frame(&m);
        #[rustfmt::skip]
        let header: [u8; 40] = [
            0x50, 0x4C, 0x53, 0x48,                         // "PLSH"
            0x01, 0x00,                                     // version 1
            0x01, 0x00,                                     // flags: reused
            0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01, // index 0x0102030405060708
            0x15, 0xCD, 0xB2, 0xB8, 0xA4, 0x17, 0x82, 0x18, // capture 1766000000123456789 = 0x188217A4B8B2CD15
            0x40, 0x59, 0xCA, 0xB8, 0xA4, 0x17, 0x82, 0x18, // publish 1766000000125000000 = 0x188217A4B8CA5940
            0x03, 0x01, 0x01, 0x03,                         // order 3, threejs, irradiance, 3 channels
            0x09, 0x00, 0x00, 0x00,                         // count 9
        ];
        assert_eq!(&b[..40], &header[..]);
        assert_eq!(b.len(), 148, "40 + 12·9");
        // c[3i + channel] = (3i + channel)/8 − 1: c[0] = −1.0 = 0xBF800000, c[1] = −0.875 = 0xBF600000
        assert_eq!(&b[40..48], &[0x00, 0x00, 0x80, 0xBF, 0x00, 0x00, 0x60, 0xBF]);
        // the last float, index 26: 26/8 − 1 = 2.25 = 0x40100000
        assert_eq!(&b[144..148], &[0x00, 0x00, 0x10, 0x40]);
    }

    #[test]
    fn sizes_are_40_plus_12_n_squared() {
        assert_eq!(frame_len(3), 148);
        assert_eq!(frame_len(4), 232);
        for n in 1..=8u8 {
            assert_eq!(encode_frame(&sample(n, Convention::Probelight, Kind::Radiance, 0)).len(), frame_len(n as usize));
        }
    }

    #[test]
    fn decode_inverts_encode_for_every_code() {
        for c in Convention::ALL {
            for k in [Kind::Radiance, Kind::Irradiance] {
                let m = sample(4, c, k, 0);
                assert_eq!(decode_frame(&encode_frame(&m)).unwrap(), m);
            }
        }
    }

    #[test]
    fn decoder_rejects_what_the_spec_says() {
        let good = encode_frame(&sample(3, Convention::Probelight, Kind::Radiance, 0));
        let mut bad = good.clone();
        bad[0] = b'X';
        assert!(matches!(decode_frame(&bad), Err(ProtocolError::Magic(_))));
        let mut bad = good.clone();
        bad[4] = 2;
        assert_eq!(decode_frame(&bad), Err(ProtocolError::Version(2)));
        let mut bad = good.clone();
        bad[35] = 1;
        assert!(matches!(decode_frame(&bad), Err(ProtocolError::Field(_))));
        let mut bad = good.clone();
        bad[36] = 16;
        assert!(matches!(decode_frame(&bad), Err(ProtocolError::Field(_))));
        assert_eq!(decode_frame(&good[..147]), Err(ProtocolError::Length { expected: 148, got: 147 }));
        assert_eq!(decode_frame(&good[..10]), Err(ProtocolError::Length { expected: 40, got: 10 }));
        let mut long = good.clone();
        long.push(0);
        assert!(matches!(decode_frame(&long), Err(ProtocolError::Length { .. })));
        let mut bad = good.clone();
        bad[33] = 6;
        assert!(matches!(decode_frame(&bad), Err(ProtocolError::Field(_))));
        // unknown flag bits are ignored
        let mut flags = good;
        flags[7] = 0x80;
        assert_eq!(decode_frame(&flags).unwrap().flags, 0x8000);
    }

    fn sample_lights() -> LightsMessage {
        LightsMessage {
            index: 0x0102_0304_0506_0708,
            lights: vec![
                WireLight { id: 5, direction: [0.0, 0.6, -0.8], radiance: [1000.0, 950.0, 850.0], solid_angle: 0.25, angular_radius: 0.5 },
                WireLight {
                    id: 0x1_0000_0002,
                    direction: [1.0, 0.0, 0.0],
                    radiance: [2.0, 1.0, 0.5],
                    solid_angle: 1.5,
                    angular_radius: -0.0,
                },
            ],
        }
    }

    /// The lights message written out by hand from the table (literal bytes).
    #[test]
    fn lights_bytes_match_the_table() {
        let b = encode_lights(&sample_lights());
        assert_eq!(b.len(), 96, "16 + 40·2");
        assert_eq!(lights_len(2), 96);
        #[rustfmt::skip]
        let want: [u8; 56] = [
            0x50, 0x4C, 0x4C, 0x54,                         // "PLLT"
            0x01, 0x00,                                     // version 1
            0x02, 0x00,                                     // 2 lights
            0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01, // frame index 0x0102030405060708
            0x05, 0, 0, 0, 0, 0, 0, 0,                      // light 0: id 5
            0x00, 0x00, 0x00, 0x00,                         //   x 0.0
            0x9A, 0x99, 0x19, 0x3F,                         //   y 0.6 = 0x3F19999A
            0xCD, 0xCC, 0x4C, 0xBF,                         //   z −0.8 = 0xBF4CCCCD
            0x00, 0x00, 0x7A, 0x44,                         //   r 1000 = 0x447A0000
            0x00, 0x80, 0x6D, 0x44,                         //   g 950 = 0x446D8000
            0x00, 0x80, 0x54, 0x44,                         //   b 850 = 0x44548000
            0x00, 0x00, 0x80, 0x3E,                         //   solid angle 0.25 = 0x3E800000
            0x00, 0x00, 0x00, 0x3F,                         //   angular radius 0.5 = 0x3F000000
        ];
        assert_eq!(&b[..56], &want[..]);
        // light 1's id, 0x100000002, little-endian
        assert_eq!(&b[56..64], &[0x02, 0, 0, 0, 0x01, 0, 0, 0]);
        assert_eq!(decode_lights(&b).unwrap(), sample_lights());
        let none = LightsMessage { index: 3, lights: vec![] };
        assert_eq!(encode_lights(&none).len(), 16);
        assert_eq!(decode_lights(&encode_lights(&none)).unwrap(), none);
    }

    #[test]
    fn lights_decoder_rejects_what_the_spec_says() {
        let good = encode_lights(&sample_lights());
        let mut bad = good.clone();
        bad[3] = b'H';
        assert!(matches!(decode_lights(&bad), Err(ProtocolError::Magic(_))), "a frame message's magic");
        let mut bad = good.clone();
        bad[4] = 2;
        assert_eq!(decode_lights(&bad), Err(ProtocolError::Version(2)));
        let mut bad = good.clone();
        bad[6] = 17;
        assert!(matches!(decode_lights(&bad), Err(ProtocolError::Field(_))));
        let mut bad = good.clone();
        bad[6] = 3;
        assert_eq!(decode_lights(&bad), Err(ProtocolError::Length { expected: 136, got: 96 }));
        assert_eq!(decode_lights(&good[..95]), Err(ProtocolError::Length { expected: 96, got: 95 }));
        assert_eq!(decode_lights(&good[..8]), Err(ProtocolError::Length { expected: 16, got: 8 }));
        let mut nan = good.clone();
        nan[16 + 8 + 12..16 + 8 + 16].copy_from_slice(&f32::NAN.to_le_bytes());
        assert!(matches!(decode_lights(&nan), Err(ProtocolError::Field(_))));
        // and the frame decoder refuses a lights message: an old client's decoder rejects it
        assert!(matches!(decode_frame(&good), Err(ProtocolError::Magic(_))));
    }

    #[test]
    fn the_description_says_lights_only_when_there_are() {
        let d = Description {
            protocol: 1,
            order: 3,
            convention: "probelight".into(),
            kind: "radiance".into(),
            fps: 30.0,
            source: "s".into(),
            mapping: "latlong".into(),
            bounds: Bounds { min: [0.0; 3], max: [1.0; 3] },
            transfer: TransferInfo { order: 3, channels: 1, kind: "shadowed".into(), vertices: 3 },
            probe: ProbeInfo { width: 4, height: 2, format: "rgbe".into(), refresh_hz: 1.0 },
            lights: 0,
            materials: 0,
        };
        assert!(!hello_json(&d).contains("lights"));
        assert!(!hello_json(&d).contains("materials"));
        assert!(hello_json(&Description { materials: 2, ..d.clone() }).contains("\"materials\":2"));
        let with = Description { lights: 2, ..d };
        assert!(hello_json(&with).contains("\"lights\":2"));
        let back: Description = serde_json::from_str(&hello_json(&with)).unwrap();
        assert_eq!(back.lights, 2);
    }

    #[test]
    fn client_messages() {
        assert_eq!(
            parse_client(r#"{"type": "subscribe", "convention": "threejs"}"#),
            Ok(ClientMessage::Subscribe { convention: Convention::ThreeJs, kind: Kind::Radiance, lights: false })
        );
        assert_eq!(
            parse_client(r#"{"type": "subscribe", "convention": "threejs", "lights": true}"#),
            Ok(ClientMessage::Subscribe { convention: Convention::ThreeJs, kind: Kind::Radiance, lights: true })
        );
        assert!(parse_client(r#"{"type": "subscribe", "convention": "threejs", "lights": 1}"#).is_err());
        assert_eq!(
            parse_client(r#"{"type":"subscribe","convention":"webxr","kind":"irradiance"}"#),
            Ok(ClientMessage::Subscribe { convention: Convention::WebXr, kind: Kind::Irradiance, lights: false })
        );
        assert_eq!(parse_client(r#"{"type":"pause"}"#), Ok(ClientMessage::Pause));
        assert_eq!(parse_client(r#"{"type":"resume"}"#), Ok(ClientMessage::Resume));
        for bad in [
            "",
            "not json",
            r#"{"type":"dance"}"#,
            r#"{"type":"subscribe","convention":"three"}"#,
            r#"{"type":"subscribe","convention":"threejs","kind":"x"}"#,
            r#"{"type":"pause","extra":1}"#,
            "[1,2]",
        ] {
            assert!(parse_client(bad).is_err(), "{bad:?}");
        }
        let big = format!(r#"{{"type":"pause","pad":"{}"}}"#, "x".repeat(1100));
        assert!(parse_client(&big).unwrap_err().to_string().contains("at most 1024"));
    }
}
