//! The `.prt` file: a baked scene (mesh + per-vertex SH transfer, and from
//! version 2 its materials), versioned and checksummed. [`PrtScene::read`]
//! is the reader the renderer and the bindings use (geometry and transfer,
//! either version); [`PrtFile::read`] adds the materials
//! ([`crate::material`]: UVs, per-vertex material, materials, textures).
//!
//! # Format, version 1
//!
//! All numbers little-endian; `f32` are IEEE 754 binary32. A fixed 64-byte
//! header, five arrays, a metadata string, a checksum:
//!
//! | offset | type | field |
//! |---|---|---|
//! | 0 | `[u8; 8]` | magic `89 50 52 54 0D 0A 1A 0A` (`\x89PRT\r\n\x1a\n`, PNG-style: catches text-mode and 7-bit mangling) |
//! | 8 | `u32` | format version = 1 |
//! | 12 | `u32` | header size in bytes = 64 (arrays start here) |
//! | 16 | `u32` | SH order `n` (bands; `n²` coefficients, index `l(l+1)+m`, [probelight_sh#conventions]) |
//! | 20 | `u32` | transfer kind: 0 unshadowed, 1 shadowed, 2 interreflected |
//! | 24 | `u32` | channels `C`: 1, or 3 (R, G, B) for interreflection with coloured albedo |
//! | 28 | `u32` | vertex count `V` |
//! | 32 | `u32` | triangle count `F` |
//! | 36 | `u32` | sphere samples used `N` (0: closed form, as for unshadowed transfer) |
//! | 40 | `u32` | sample pattern: 0 stratified, 1 Hammersley |
//! | 44 | `u32` | interreflection bounces |
//! | 48 | `u64` | sample seed |
//! | 56 | `u32` | first ground-plane vertex (`0xFFFFFFFF`: no ground plane) |
//! | 60 | `u32` | metadata length `M` in bytes |
//! | 64 | `f32 × 3V` | positions `x y z` |
//! | | `f32 × 3V` | unit normals |
//! | | `f32 × 3V` | linear RGB albedo |
//! | | `u32 × 3F` | triangles (counter-clockwise) |
//! | | `f32 × V·C·n²` | transfer, `[v][c][j]` (vertex-major, then channel, then SH index) |
//! | | `u8 × M` | metadata: UTF-8 JSON object (inputs, tool version, backend; informative only) |
//! | end−4 | `u32` | CRC-32 (IEEE 802.3 polynomial, as in zlib/PNG) of every preceding byte |
//!
//! Vertex order is the input meshes' order, meshes in command-line order,
//! ground plane last. Exit radiance at vertex `v` under lighting
//! coefficients `L` (radiance SH) is `albedo[v][c]/π · Σ_j L_j[c] · T[v][c'][j]`
//! with `c' = c` when `C = 3`, else 0. Readers must reject an unknown
//! version; files are written atomically (temporary file, then rename).
//!
//! Every `f32` (positions, normals, albedo, transfer) is finite: the
//! writer ([`PrtScene::write`]) checks before it writes anything and the
//! reader ([`PrtScene::from_bytes`]) refuses a file that holds a NaN or an
//! infinity, naming the first one (array, vertex, value); the caller names
//! the file (as the CLI and the Python bindings do).
//!
//! # Format, version 2
//!
//! Version 1 plus the scene's materials. The header is 72 bytes: bytes
//! 0 .. 64 as in version 1 (version = 2, header size = 72), then
//!
//! | offset | type | field |
//! |---|---|---|
//! | 64 | `u32` | material count `K` (≥ 1) |
//! | 68 | `u32` | texture count `X` |
//!
//! The five arrays of version 1 follow (from offset 72), then, before the
//! metadata:
//!
//! | type | field |
//! |---|---|
//! | `f32 × 2V` | `TEXCOORD_0` per vertex, `u v` (glTF convention: `(0, 0)` is the first texel, `v` down) |
//! | `u32 × V` | material of each vertex (`< K`; a triangle's three corners share one) |
//! | `K` material records | see below |
//! | `X` texture records | see below |
//!
//! A material record ([`Material`]), 60 + `L` bytes:
//!
//! | type | field |
//! |---|---|
//! | `u32` | name length `L` |
//! | `u8 × L` | name, UTF-8 |
//! | `f32 × 4` | base colour factor, linear RGBA, each in `[0, 1]` |
//! | `f32` | metallic factor, `[0, 1]` |
//! | `f32` | roughness factor, `[0, 1]` |
//! | `f32 × 3` | emissive factor, linear RGB, each finite and `≥ 0` |
//! | `f32` | normal-map scale, finite |
//! | `u32 × 4` | textures (`< X`, or `0xFFFFFFFF` for none): base colour, metallic-roughness, normal, emissive |
//!
//! A texture record ([`Texture`]), 28 + `L` + `4·W·H` bytes:
//!
//! | type | field |
//! |---|---|
//! | `u32` | name length `L` |
//! | `u8 × L` | name, UTF-8 (the source image's file or glTF name) |
//! | `u32` | width `W` (≥ 1) |
//! | `u32` | height `H` (≥ 1; `W·H ≤ 2²⁸`) |
//! | `u32 × 2` | wrap S, wrap T: glTF sampler codes 33071, 33648, 10497 |
//! | `u32 × 2` | magnification, minification filter: glTF codes, 0 unspecified |
//! | `u8 × 4WH` | texels R G B A, rows top to bottom, as stored in the source image (sRGB for base colour and emissive, linear otherwise) |
//!
//! No padding anywhere; the metadata and CRC-32 close the file as in
//! version 1. Every UV and factor is checked as the `f32` of version 1 are,
//! and the ranges above; a record that runs past the end is
//! [`PrtError::Truncated`], a bad value [`PrtError::Material`].
//!
//! Readers of version 2 read version 1 ([`PrtFile::surface`] is `None`:
//! diffuse, [`PrtFile::surface_or_default`]). [`PrtFile::to_bytes`] writes
//! version 1 for a scene without materials, else version 2, so every file
//! writes back byte for byte.
//!
//! # Version 101: a Haar-wavelet section
//!
//! A file whose version field reads 101 ([`VERSION_HAAR`]) is the
//! version-1 layout above with one more block between the metadata and the
//! CRC: the Haar-wavelet transport of [`crate::prt_haar`] (specified
//! there, with its reconstruction formula). It carries no materials (a
//! version-2 file with a Haar section is not defined yet).
//! [`PrtScene::from_bytes`] and [`PrtFile::from_bytes`] read (and check)
//! every version and return the SH part; [`HaarPrt`](crate::prt_haar::HaarPrt)
//! and [`PrtFile::read_with_haar`] return both parts.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::bake::{Transfer, TransferKind};
use crate::material::{Material, MaterialError, Sampler, Surface, Texture, NO_TEXTURE};
use crate::mesh::Scene;
use crate::prt_haar::HaarTransport;
pub use crate::prt_haar::VERSION_HAAR;
use crate::sampling::SamplePattern;

/// The file magic.
pub const MAGIC: [u8; 8] = *b"\x89PRT\r\n\x1a\n";
/// The newest format version, written for scenes with materials.
pub const VERSION: u32 = 2;
/// Header size in bytes of version 1.
pub const HEADER_SIZE: usize = 64;
/// Header size in bytes of version 2.
pub const HEADER_SIZE_V2: usize = 72;

/// Errors reading or writing `.prt` files (and exports).
#[derive(Debug, thiserror::Error)]
pub enum PrtError {
    /// An I/O failure on a named file.
    #[error("\"{}\": {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The failure.
        source: std::io::Error,
    },
    /// Writing a file failed (through [`probelight_probe::io::write_atomic`];
    /// the message names the file).
    #[error(transparent)]
    Write(#[from] probelight_probe::ProbeError),
    /// Not a `.prt` file.
    #[error("not a .prt file (bad magic)")]
    BadMagic,
    /// A version this reader does not know.
    #[error(".prt format version {0} is not supported (this reader knows versions 1 to {VERSION}, and {VERSION_HAAR}: version 1 with a Haar-wavelet section)")]
    UnsupportedVersion(u32),
    /// The file is shorter than its header announces.
    #[error("truncated: {expected} bytes expected, {got} present")]
    Truncated {
        /// Bytes the header implies.
        expected: u64,
        /// Bytes present.
        got: u64,
    },
    /// The checksum does not match: the file is corrupt.
    #[error("checksum mismatch (stored {stored:#010x}, computed {computed:#010x}): the file is corrupt")]
    Checksum {
        /// CRC in the file.
        stored: u32,
        /// CRC of the content.
        computed: u32,
    },
    /// A field with an impossible value.
    #[error("invalid .prt content: {0}")]
    Invalid(String),
    /// A material, texture or UV that cannot be used (version 2).
    #[error("invalid .prt material data: {0}")]
    Material(#[from] MaterialError),
    /// A NaN or infinite value, the first one found (the file is not
    /// written, or not read).
    #[error("{what} of vertex {vertex} is {value} (not finite)")]
    NonFinite {
        /// Which array (`position`, `normal`, `albedo`, `transfer coefficient 3 channel 0`).
        what: String,
        /// The vertex.
        vertex: usize,
        /// The value.
        value: f32,
    },
}

/// A baked scene as stored in a `.prt` file.
#[derive(Clone, Debug, PartialEq)]
pub struct PrtScene {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals.
    pub normals: Vec<[f32; 3]>,
    /// Linear RGB albedo.
    pub albedo: Vec<[f32; 3]>,
    /// Triangles.
    pub triangles: Vec<[u32; 3]>,
    /// First ground-plane vertex, if the scene has one.
    pub ground_start: Option<u32>,
    /// The transfer vectors and how they were baked.
    pub transfer: Transfer,
    /// Informative UTF-8 JSON (inputs, tool version, backend).
    pub metadata: String,
}

impl PrtScene {
    /// Pairs a scene with its baked transfer.
    pub fn new(scene: &Scene, transfer: Transfer, metadata: String) -> Self {
        PrtScene {
            positions: scene.positions.clone(),
            normals: scene.normals.clone(),
            albedo: scene.albedo.clone(),
            triangles: scene.triangles.clone(),
            ground_start: scene.ground_start,
            transfer,
            metadata,
        }
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.positions.len()
    }

    /// The first NaN or infinite value, if any ([`PrtError::NonFinite`]):
    /// positions, normals, albedo, then the transfer, vertex by vertex.
    pub fn check_finite(&self) -> Result<(), PrtError> {
        for (what, arr) in [("position", &self.positions), ("normal", &self.normals), ("albedo", &self.albedo)] {
            if let Some((vertex, &value)) =
                arr.iter().enumerate().flat_map(|(i, p)| p.iter().map(move |c| (i, c))).find(|(_, c)| !c.is_finite())
            {
                return Err(PrtError::NonFinite { what: what.into(), vertex, value });
            }
        }
        let t = &self.transfer;
        if let Some(i) = t.data.iter().position(|c| !c.is_finite()) {
            let nc = t.order * t.order;
            let (vertex, channel, j) = (i / (t.channels * nc), i / nc % t.channels, i % nc);
            return Err(PrtError::NonFinite { what: format!("transfer coefficient {j} channel {channel}"), vertex, value: t.data[i] });
        }
        Ok(())
    }

    /// Serialises to the version-1 layout (see the [module docs](self)):
    /// geometry and transfer only. Does not check the values:
    /// [`write`](Self::write) does ([`check_finite`](Self::check_finite)).
    pub fn to_bytes(&self) -> Vec<u8> {
        encode(self, None, None)
    }

    /// [`to_bytes`](Self::to_bytes), with a Haar section: version 101.
    pub(crate) fn to_bytes_with(&self, haar: Option<&HaarTransport>) -> Vec<u8> {
        encode(self, None, haar)
    }

    /// [`from_bytes`](Self::from_bytes) with the Haar section of a
    /// version-101 file.
    pub(crate) fn parse(b: &[u8]) -> Result<(Self, Option<HaarTransport>), PrtError> {
        decode(b).map(|(f, haar)| (f.scene, haar))
    }

    /// Parses the bytes of a `.prt` file of either version, checking
    /// magic, version, sizes, checksum and index ranges; the materials of a
    /// version-2 file are checked and dropped (see [`PrtFile::from_bytes`]).
    pub fn from_bytes(b: &[u8]) -> Result<Self, PrtError> {
        decode(b).map(|(f, _)| f.scene)
    }

    /// Reads and validates a `.prt` file of either version.
    pub fn read(path: &Path) -> Result<Self, PrtError> {
        Self::from_bytes(&read_file(path)?)
    }

    /// Writes the file atomically (see [`write_atomic`]), after
    /// [`check_finite`](Self::check_finite): a scene holding a NaN or an
    /// infinity is refused and nothing is written.
    pub fn write(&self, path: &Path) -> Result<(), PrtError> {
        self.check_finite()?;
        write_atomic(path, &self.to_bytes())
    }
}

/// A `.prt` file: the scene and, from version 2, its materials.
#[derive(Clone, Debug, PartialEq)]
pub struct PrtFile {
    /// Geometry and transfer.
    pub scene: PrtScene,
    /// UVs, per-vertex materials, materials and textures; `None` for a
    /// version-1 file (diffuse albedo only).
    pub surface: Option<Surface>,
}

/// A scene without materials (as a version-1 file holds it).
impl From<PrtScene> for PrtFile {
    fn from(scene: PrtScene) -> Self {
        PrtFile { scene, surface: None }
    }
}

impl PrtFile {
    /// Pairs a scene (with the materials of
    /// [`Scene::build_with_materials`], if any) with its baked transfer.
    pub fn new(scene: &Scene, transfer: Transfer, metadata: String) -> Self {
        PrtFile { scene: PrtScene::new(scene, transfer, metadata), surface: scene.surface.clone() }
    }

    /// The materials, or for a version-1 file the diffuse default: one
    /// [`Material::diffuse`] of base colour 1 (the per-vertex albedo is the
    /// colour), UVs `(0, 0)`.
    pub fn surface_or_default(&self) -> Surface {
        self.surface.clone().unwrap_or_else(|| Surface::uniform(self.scene.num_vertices(), Material::diffuse("default", [1.0; 3])))
    }

    /// The format version [`to_bytes`](Self::to_bytes) writes: 1 without
    /// materials, else 2.
    pub fn version(&self) -> u32 {
        if self.surface.is_some() {
            2
        } else {
            1
        }
    }

    /// Every check of the writer: [`PrtScene::check_finite`], then the
    /// materials' invariants ([`Surface::check`]).
    pub fn check(&self) -> Result<(), PrtError> {
        self.scene.check_finite()?;
        if let Some(s) = &self.surface {
            s.check(self.scene.num_vertices(), &self.scene.triangles)?;
        }
        Ok(())
    }

    /// Serialises (version 1 without materials, else 2; [module docs](self)).
    /// Does not check the values: [`write`](Self::write) does.
    pub fn to_bytes(&self) -> Vec<u8> {
        encode(&self.scene, self.surface.as_ref(), None)
    }

    /// Parses a `.prt` file of either version ([module docs](self)).
    pub fn from_bytes(b: &[u8]) -> Result<Self, PrtError> {
        decode(b).map(|(f, _)| f)
    }

    /// Reads and validates a `.prt` file of any version, with the Haar
    /// section of a version-101 file.
    pub fn read_with_haar(path: &Path) -> Result<(Self, Option<HaarTransport>), PrtError> {
        decode(&read_file(path)?)
    }

    /// Reads and validates a `.prt` file of either version.
    pub fn read(path: &Path) -> Result<Self, PrtError> {
        Self::from_bytes(&read_file(path)?)
    }

    /// Writes the file atomically after [`check`](Self::check): nothing
    /// is written when a value is refused.
    pub fn write(&self, path: &Path) -> Result<(), PrtError> {
        self.check()?;
        write_atomic(path, &self.to_bytes())
    }
}

/// The file's bytes (named in the error).
pub(crate) fn read_file(path: &Path) -> Result<Vec<u8>, PrtError> {
    use probelight_probe::io::{read_regular_file, FileReadError};
    read_regular_file(path, u64::MAX).map_err(|e| PrtError::Io {
        path: path.to_path_buf(),
        source: match e {
            FileReadError::Io(e) => e,
            e => std::io::Error::other(e.to_string()),
        },
    })
}

fn put_u32(b: &mut Vec<u8>, x: u32) {
    b.extend_from_slice(&x.to_le_bytes());
}

fn put_f32s(b: &mut Vec<u8>, xs: &[f32]) {
    xs.iter().for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
}

fn put_name(b: &mut Vec<u8>, name: &str) {
    put_u32(b, name.len() as u32);
    b.extend_from_slice(name.as_bytes());
}

/// The bytes of version 1 (`surface` `None`) or 2 ([module docs](self)).
/// Version 1, 2 (with `surface`) or 101 (with `haar`; never both).
fn encode(scene: &PrtScene, surface: Option<&Surface>, haar: Option<&HaarTransport>) -> Vec<u8> {
    debug_assert!(surface.is_none() || haar.is_none(), "version 101 carries no materials");
    let t = &scene.transfer;
    let v = scene.positions.len();
    let texels: usize = surface.map_or(0, |s| s.textures.iter().map(|t| t.image.pixels.len()).sum());
    let mut b = Vec::with_capacity(HEADER_SIZE_V2 + v * 48 + scene.triangles.len() * 12 + t.data.len() * 4 + texels + 256);
    b.extend_from_slice(&MAGIC);
    let (version, header) = match (surface, haar) {
        (Some(_), _) => (2, HEADER_SIZE_V2),
        (None, Some(_)) => (VERSION_HAAR, HEADER_SIZE),
        (None, None) => (1, HEADER_SIZE),
    };
    for x in [
        version,
        header as u32,
        t.order as u32,
        t.kind.code(),
        t.channels as u32,
        v as u32,
        scene.triangles.len() as u32,
        t.samples as u32,
        t.pattern.code(),
        t.bounces as u32,
    ] {
        put_u32(&mut b, x);
    }
    b.extend_from_slice(&t.seed.to_le_bytes());
    put_u32(&mut b, scene.ground_start.unwrap_or(u32::MAX));
    put_u32(&mut b, scene.metadata.len() as u32);
    if let Some(s) = surface {
        put_u32(&mut b, s.materials.len() as u32);
        put_u32(&mut b, s.textures.len() as u32);
    }
    debug_assert_eq!(b.len(), header);
    for arr in [&scene.positions, &scene.normals, &scene.albedo] {
        arr.iter().for_each(|p| put_f32s(&mut b, p));
    }
    scene.triangles.iter().flatten().for_each(|&c| put_u32(&mut b, c));
    put_f32s(&mut b, &t.data);
    if let Some(s) = surface {
        s.uvs.iter().for_each(|uv| put_f32s(&mut b, uv));
        s.vertex_materials.iter().for_each(|&m| put_u32(&mut b, m));
        for m in &s.materials {
            put_name(&mut b, &m.name);
            put_f32s(&mut b, &m.base_color);
            put_f32s(&mut b, &[m.metallic, m.roughness]);
            put_f32s(&mut b, &m.emissive);
            put_f32s(&mut b, &[m.normal_scale]);
            m.textures().iter().for_each(|(_, t)| put_u32(&mut b, t.unwrap_or(NO_TEXTURE)));
        }
        for tex in &s.textures {
            put_name(&mut b, &tex.name);
            let sm = &tex.sampler;
            for x in [tex.image.width, tex.image.height, sm.wrap_s, sm.wrap_t, sm.mag_filter, sm.min_filter] {
                put_u32(&mut b, x);
            }
            b.extend_from_slice(&tex.image.pixels);
        }
    }
    b.extend_from_slice(scene.metadata.as_bytes());
    if let (None, Some(h)) = (surface, haar) {
        h.write_section(&mut b);
    }
    let crc = crc32fast::hash(&b);
    b.extend_from_slice(&crc.to_le_bytes());
    b
}

/// A bounded reader over the material sections: running past `end` is
/// [`PrtError::Truncated`] (`tail`: the metadata and checksum bytes that
/// must follow).
struct Cursor<'a> {
    b: &'a [u8],
    pos: usize,
    end: usize,
    tail: u64,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: u64) -> Result<&'a [u8], PrtError> {
        if n > (self.end - self.pos) as u64 {
            return Err(PrtError::Truncated { expected: self.pos as u64 + n + self.tail, got: self.b.len() as u64 });
        }
        let s = &self.b[self.pos..self.pos + n as usize];
        self.pos += n as usize;
        Ok(s)
    }

    fn u32(&mut self) -> Result<u32, PrtError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    fn f32(&mut self) -> Result<f32, PrtError> {
        Ok(f32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    fn name(&mut self, what: &str) -> Result<String, PrtError> {
        let n = self.u32()?;
        String::from_utf8(self.take(n as u64)?.to_vec()).map_err(|_| PrtError::Invalid(format!("the name of {what} is not UTF-8")))
    }
}

/// Parses either version ([module docs](self)).
fn decode(b: &[u8]) -> Result<(PrtFile, Option<HaarTransport>), PrtError> {
    if b.len() < 16 || b[..8] != MAGIC {
        return Err(PrtError::BadMagic);
    }
    let u32_at = |o: usize| u32::from_le_bytes(b[o..o + 4].try_into().unwrap());
    let version = u32_at(8);
    let header = match version {
        1 | VERSION_HAAR => HEADER_SIZE,
        2 => HEADER_SIZE_V2,
        v => return Err(PrtError::UnsupportedVersion(v)),
    };
    if b.len() < header + 4 {
        return Err(PrtError::Truncated { expected: (header + 4) as u64, got: b.len() as u64 });
    }
    let header_size = u32_at(12) as usize;
    if header_size != header {
        return Err(PrtError::Invalid(format!("header size {header_size} (version {version} has {header})")));
    }
    let order = u32_at(16) as usize;
    if !(1..=crate::bake::MAX_TRANSFER_ORDER).contains(&order) {
        return Err(PrtError::Invalid(format!("SH order {order}")));
    }
    let kind = TransferKind::from_code(u32_at(20)).ok_or_else(|| PrtError::Invalid(format!("transfer kind code {}", u32_at(20))))?;
    let channels = u32_at(24) as usize;
    if channels != 1 && channels != 3 {
        return Err(PrtError::Invalid(format!("{channels} channels")));
    }
    let (v, f) = (u32_at(28) as u64, u32_at(32) as u64);
    let samples = u32_at(36) as usize;
    let pattern = SamplePattern::from_code(u32_at(40)).ok_or_else(|| PrtError::Invalid(format!("sample pattern code {}", u32_at(40))))?;
    let bounces = u32_at(44) as usize;
    let seed = u64::from_le_bytes(b[48..56].try_into().unwrap());
    let ground = u32_at(56);
    let meta_len = u32_at(60) as u64;
    let nc = (order * order) as u64;
    let arrays = header as u64 + v * 36 + f * 12 + v * channels as u64 * nc * 4;
    // version 2: UVs and vertex materials have fixed sizes too
    let fixed = arrays + if version == 2 { v * 12 } else { 0 };
    // version 101: the Haar section follows the metadata (its length from its own header)
    let section = if version == VERSION_HAAR { HaarTransport::section_len(b, fixed + meta_len)? } else { 0 };
    let expected = (fixed + meta_len).saturating_add(section).saturating_add(4);
    if (b.len() as u64) < expected {
        return Err(PrtError::Truncated { expected, got: b.len() as u64 });
    }
    if version != 2 && (b.len() as u64) > expected {
        return Err(PrtError::Invalid(format!("{} trailing bytes", b.len() as u64 - expected)));
    }
    let body_end = b.len() - 4;
    let meta_end = body_end - section as usize;
    let meta_start = meta_end - meta_len as usize;
    let mut cur = Cursor { b, pos: header, end: meta_start, tail: meta_len + section + 4 };
    let vec3 = |cur: &mut Cursor, n: usize| -> Result<Vec<[f32; 3]>, PrtError> {
        let raw = cur.take(n as u64 * 12)?;
        Ok(raw.chunks_exact(12).map(|c| [0, 1, 2].map(|k| f32::from_le_bytes(c[4 * k..4 * k + 4].try_into().unwrap()))).collect())
    };
    let (v, f) = (v as usize, f as usize);
    let positions = vec3(&mut cur, v)?;
    let normals = vec3(&mut cur, v)?;
    let albedo = vec3(&mut cur, v)?;
    let triangles: Vec<[u32; 3]> = cur
        .take(f as u64 * 12)?
        .chunks_exact(12)
        .map(|c| [0, 1, 2].map(|k| u32::from_le_bytes(c[4 * k..4 * k + 4].try_into().unwrap())))
        .collect();
    let data: Vec<f32> =
        cur.take((v * channels * nc as usize) as u64 * 4)?.chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect();
    let surface = if version == 2 { Some(decode_surface(&mut cur, u32_at(64), u32_at(68), v)?) } else { None };
    if cur.pos != meta_start {
        return Err(PrtError::Invalid(format!("{} trailing bytes before the metadata", meta_start - cur.pos)));
    }
    let stored = u32::from_le_bytes(b[body_end..].try_into().unwrap());
    let computed = crc32fast::hash(&b[..body_end]);
    if stored != computed {
        return Err(PrtError::Checksum { stored, computed });
    }
    let metadata = String::from_utf8(b[meta_start..meta_end].to_vec()).map_err(|_| PrtError::Invalid("metadata is not UTF-8".into()))?;
    if let Some((i, t)) = triangles.iter().enumerate().find(|(_, t)| t.iter().any(|&k| k as usize >= v)) {
        return Err(PrtError::Invalid(format!("triangle {i} {t:?} indexes past {v} vertices")));
    }
    let ground_start = (ground != u32::MAX).then_some(ground);
    if ground_start.is_some_and(|g| g as usize > v) {
        return Err(PrtError::Invalid(format!("ground plane starts at vertex {ground} of {v}")));
    }
    let scene = PrtScene {
        positions,
        normals,
        albedo,
        triangles,
        ground_start,
        transfer: Transfer { order, kind, channels, samples, pattern, seed, bounces, data },
        metadata,
    };
    let file = PrtFile { scene, surface };
    file.check()?;
    let haar = (section > 0).then(|| HaarTransport::from_section(&b[meta_end..body_end], v)).transpose()?;
    Ok((file, haar))
}

/// The version-2 sections after the transfer: `k` materials, `x` textures.
fn decode_surface(cur: &mut Cursor, k: u32, x: u32, v: usize) -> Result<Surface, PrtError> {
    let uvs: Vec<[f32; 2]> = cur
        .take(v as u64 * 8)?
        .chunks_exact(8)
        .map(|c| [f32::from_le_bytes(c[..4].try_into().unwrap()), f32::from_le_bytes(c[4..].try_into().unwrap())])
        .collect();
    let vertex_materials: Vec<u32> = cur.take(v as u64 * 4)?.chunks_exact(4).map(|c| u32::from_le_bytes(c.try_into().unwrap())).collect();
    if k == 0 {
        return Err(PrtError::Invalid("a version-2 file with no materials".into()));
    }
    let mut materials = Vec::new();
    for i in 0..k {
        let name = cur.name(&format!("material {i}"))?;
        let mut f = [0.0f32; 10];
        for x in &mut f {
            *x = cur.f32()?;
        }
        let mut tex = [None; 4];
        for t in &mut tex {
            *t = Some(cur.u32()?).filter(|&t| t != NO_TEXTURE);
        }
        materials.push(Material {
            name,
            base_color: [f[0], f[1], f[2], f[3]],
            base_color_texture: tex[0],
            metallic: f[4],
            roughness: f[5],
            metallic_roughness_texture: tex[1],
            normal_texture: tex[2],
            normal_scale: f[9],
            emissive: [f[6], f[7], f[8]],
            emissive_texture: tex[3],
        });
    }
    let mut textures = Vec::new();
    for i in 0..x {
        let name = cur.name(&format!("texture {i}"))?;
        let mut h = [0u32; 6];
        for x in &mut h {
            *x = cur.u32()?;
        }
        let (w, ht) = (h[0], h[1]);
        if w == 0 || ht == 0 || w as u64 * ht as u64 > crate::material::MAX_TEXTURE_PIXELS {
            return Err(PrtError::Material(MaterialError::Invalid(format!("texture {i} \"{name}\" is {w}×{ht} texels"))));
        }
        let pixels = cur.take(4 * w as u64 * ht as u64)?.to_vec();
        let sampler = Sampler { wrap_s: h[2], wrap_t: h[3], mag_filter: h[4], min_filter: h[5] };
        textures.push(Texture { name, image: probelight_probe::io::texture::Rgba8 { width: w, height: ht, pixels }, sampler });
    }
    Ok(Surface { uvs, vertex_materials, materials, textures })
}

/// Writes `bytes` to `path` atomically through the workspace's one
/// implementation, [`probelight_probe::io::write_atomic`] (a synced
/// temporary file in the same directory, then a rename): a failure (or a
/// crash) leaves either the old file or none, never a partial one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), PrtError> {
    probelight_probe::io::write_atomic(path, |w| w.write_all(bytes).map_err(|e| probelight_probe::ProbeError::io(path, e)))
        .map_err(PrtError::Write)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> PrtScene {
        PrtScene {
            positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            normals: vec![[0.0, 0.0, 1.0]; 3],
            albedo: vec![[0.8, 0.5, 0.2]; 3],
            triangles: vec![[0, 1, 2]],
            ground_start: None,
            transfer: Transfer {
                order: 2,
                kind: TransferKind::Interreflected,
                channels: 3,
                samples: 100,
                pattern: SamplePattern::Hammersley,
                seed: 42,
                bounces: 2,
                data: (0..36).map(|i| i as f32 * 0.25).collect(),
            },
            metadata: r#"{"tool":"test"}"#.into(),
        }
    }

    #[test]
    fn roundtrip_and_layout() {
        let s = sample();
        let b = s.to_bytes();
        assert_eq!(b.len(), 64 + 3 * 36 + 12 + 36 * 4 + 15 + 4);
        assert_eq!(&b[..8], &MAGIC);
        assert_eq!(u32::from_le_bytes(b[16..20].try_into().unwrap()), 2);
        // first normal's z at 64 + 36 + 8
        assert_eq!(f32::from_le_bytes(b[108..112].try_into().unwrap()), 1.0);
        assert_eq!(PrtScene::from_bytes(&b).unwrap(), s);
    }

    /// Version 2's layout: the counts at 64 and 68, the sections after the
    /// transfer, a material record of 60 + L bytes, a texture record of
    /// 28 + L + 4WH bytes; and without materials the same scene is version 1.
    #[test]
    fn version_2_layout() {
        let mut m = Material::diffuse("ab", [0.5, 0.25, 1.0]);
        m.emissive_texture = Some(0);
        let tex = Texture {
            name: "t".into(),
            image: probelight_probe::io::texture::Rgba8 { width: 2, height: 1, pixels: vec![1, 2, 3, 4, 5, 6, 7, 8] },
            sampler: Sampler::default(),
        };
        let surface = Surface { uvs: vec![[0.5, 0.25]; 3], vertex_materials: vec![0; 3], materials: vec![m], textures: vec![tex] };
        let f = PrtFile { scene: sample(), surface: Some(surface) };
        let b = f.to_bytes();
        let v1 = sample().to_bytes();
        let (meta, sections) = (15, 72 + 3 * 36 + 12 + 36 * 4);
        assert_eq!(b.len(), v1.len() + 8 + 3 * 12 + (60 + 2) + (28 + 1 + 8));
        assert_eq!(u32::from_le_bytes(b[8..12].try_into().unwrap()), 2);
        assert_eq!(u32::from_le_bytes(b[12..16].try_into().unwrap()), 72);
        assert_eq!((u32::from_le_bytes(b[64..68].try_into().unwrap()), u32::from_le_bytes(b[68..72].try_into().unwrap())), (1, 1));
        assert_eq!(&b[72..sections], &v1[64..64 + sections - 72], "the version-1 arrays, moved by 8 bytes");
        assert_eq!(f32::from_le_bytes(b[sections + 4..sections + 8].try_into().unwrap()), 0.25);
        let mat = sections + 3 * 12;
        assert_eq!(&b[mat..mat + 6], b"\x02\0\0\0ab");
        assert_eq!(f32::from_le_bytes(b[mat + 6 + 4..mat + 6 + 8].try_into().unwrap()), 0.25);
        assert_eq!(&b[mat + 46..mat + 62], &[0xFF; 12].iter().chain(&[0, 0, 0, 0]).copied().collect::<Vec<u8>>()[..]);
        let texture = mat + 62;
        assert_eq!(&b[texture + 5..texture + 13], &[2, 0, 0, 0, 1, 0, 0, 0]);
        assert_eq!(&b[texture + 29..texture + 37], &[1, 2, 3, 4, 5, 6, 7, 8]);
        assert_eq!(b.len() - 4 - meta, texture + 37);
        assert_eq!(PrtFile::from_bytes(&b).unwrap(), f);
        assert_eq!(PrtScene::from_bytes(&b).unwrap(), sample());
        let plain = PrtFile { scene: sample(), surface: None };
        assert_eq!((plain.version(), plain.to_bytes()), (1, v1));
    }

    #[test]
    fn corruption_is_detected() {
        let b = sample().to_bytes();
        let mut c = b.clone();
        c[200] ^= 1;
        assert!(matches!(PrtScene::from_bytes(&c), Err(PrtError::Checksum { .. })));
        assert!(matches!(PrtScene::from_bytes(&b[..b.len() - 10]), Err(PrtError::Truncated { .. })));
        let mut v = b.clone();
        v[8] = 9;
        assert!(matches!(PrtScene::from_bytes(&v), Err(PrtError::UnsupportedVersion(9))));
        assert!(matches!(PrtScene::from_bytes(b"ply\nformat"), Err(PrtError::BadMagic)));
    }

    /// A non-finite value is neither written nor read, and the message
    /// names the array, the vertex and the value.
    #[test]
    fn non_finite_values_are_neither_written_nor_read() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("nan.prt");
        let mut s = sample();
        // vertex 1, channel 2, coefficient 3 of an order-2, 3-channel transfer
        s.transfer.data[(3 + 2) * 4 + 3] = f32::NAN;
        let e = s.write(&p).unwrap_err();
        assert_eq!(e.to_string(), "transfer coefficient 3 channel 2 of vertex 1 is NaN (not finite)");
        assert!(!p.exists(), "nothing written");
        let e = PrtScene::from_bytes(&s.to_bytes()).unwrap_err();
        assert!(matches!(e, PrtError::NonFinite { vertex: 1, .. }), "{e}");
        let mut s = sample();
        s.albedo[2][1] = f32::INFINITY;
        assert_eq!(PrtScene::from_bytes(&s.to_bytes()).unwrap_err().to_string(), "albedo of vertex 2 is inf (not finite)");
        assert!(s.write(&p).is_err() && !p.exists());
    }

    #[test]
    fn atomic_write_leaves_no_temp() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("a.prt");
        sample().write(&p).unwrap();
        assert_eq!(PrtScene::read(&p).unwrap(), sample());
        let names: Vec<_> = std::fs::read_dir(d.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 1, "{names:?}");
        // a failure names the file and leaves nothing behind
        let bad = d.path().join("missing-dir").join("b.prt");
        let e = sample().write(&bad).unwrap_err();
        assert!(matches!(e, PrtError::Write(_)) && e.to_string().contains("b.prt"), "{e}");
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
    }
}
