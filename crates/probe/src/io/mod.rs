//! Image file formats and raw frames.
//!
//! * [`read_image`] picks the decoder by the file's magic bytes, not its
//!   extension: OpenEXR (`76 2f 31 01`), Radiance RGBE (`#?`), PFM (`PF` / `Pf`).
//! * [`write_image`] picks the encoder by extension: `.exr` (float, ZIP) and
//!   `.pfm`. Every writer goes through [`write_atomic`], so a reader never sees
//!   a half-written file.
//! * [`raw`] reads headerless `f32` frames from any stream (ffmpeg pipes).
//!
//! Decoded images are returned as they are stored: NaN, ±Inf and negative
//! samples are left in place; [`crate::sanitize`] applies the pixel policy
//! (the frame sources of [`crate::sequence`] do this for every frame, through
//! [`ImageReader::read_sanitized_into`], which fuses it into the EXR fast
//! path's decoding).

pub mod exr;
pub mod hdr;
pub mod pfm;
pub mod raw;

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::sanitize::SanitizeStats;
use crate::{HdrImage, ProbeError};

/// A file format recognised from its first bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// OpenEXR, magic `76 2f 31 01`.
    Exr,
    /// Radiance RGBE, first line `#?RADIANCE` or `#?RGBE` (any `#?`).
    Hdr,
    /// Portable float map, `PF` (colour) or `Pf` (grey) followed by white space.
    Pfm,
}

impl ImageFormat {
    /// The format whose magic bytes start `head`, if any.
    pub fn sniff(head: &[u8]) -> Option<Self> {
        if head.starts_with(&exr::MAGIC) {
            Some(Self::Exr)
        } else if head.starts_with(b"#?") {
            Some(Self::Hdr)
        } else if head.len() >= 3 && head[0] == b'P' && (head[1] == b'F' || head[1] == b'f') && head[2].is_ascii_whitespace() {
            Some(Self::Pfm)
        } else {
            None
        }
    }

    /// The format a file name's extension suggests (case-insensitive):
    /// `exr`; `hdr`, `pic`, `rgbe`; `pfm`.
    pub fn from_extension(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "exr" => Some(Self::Exr),
            "hdr" | "pic" | "rgbe" => Some(Self::Hdr),
            "pfm" => Some(Self::Pfm),
            _ => None,
        }
    }
}

/// Reads an HDR image, choosing the decoder by the file's magic bytes.
///
/// Errors name the file: [`ProbeError::NotFound`], [`ProbeError::Truncated`],
/// [`ProbeError::CorruptHeader`], [`ProbeError::UnsupportedCompression`],
/// [`ProbeError::Channels`], [`ProbeError::UnknownFormat`], …
pub fn read_image(path: impl AsRef<Path>) -> Result<HdrImage, ProbeError> {
    let path = path.as_ref();
    decode_image(path, &read_file(path)?)
}

/// Decodes an image file already in memory; `path` only names it in errors.
pub fn decode_image(path: &Path, bytes: &[u8]) -> Result<HdrImage, ProbeError> {
    let mut img = HdrImage::new(0, 0);
    decode_image_into(path, bytes, &mut img)?;
    Ok(img)
}

/// [`decode_image`] into an existing image, reusing its pixel memory where
/// the decoder can (the EXR fast path). On error `out` is unspecified.
pub fn decode_image_into(path: &Path, bytes: &[u8], out: &mut HdrImage) -> Result<(), ProbeError> {
    *out = match ImageFormat::sniff(bytes) {
        Some(ImageFormat::Exr) => return exr::decode_into(path, bytes, out),
        Some(ImageFormat::Hdr) => hdr::decode(path, bytes)?,
        Some(ImageFormat::Pfm) => pfm::decode(path, bytes)?,
        None if bytes.is_empty() => return Err(ProbeError::Truncated { path: path.to_path_buf(), reason: "the file is empty".into() }),
        None => return Err(ProbeError::UnknownFormat { path: path.to_path_buf(), magic: bytes[..bytes.len().min(8)].to_vec() }),
    };
    Ok(())
}

/// [`decode_image_into`] followed by the pixel policy of [`crate::sanitize`],
/// returning what [`sanitize`](crate::sanitize::sanitize) would count. For
/// EXR files on the fast path the policy is applied to each scan line as it
/// is converted ([`exr::decode_sanitized_into`]), saving a pass over the
/// frame; other formats are decoded, then sanitised on the calling thread
/// ([`sanitize_samples`](crate::sanitize::sanitize_samples): a decode thread
/// must not queue behind the rayon jobs of the thread it decodes for).
pub fn decode_image_sanitized_into(path: &Path, bytes: &[u8], out: &mut HdrImage) -> Result<SanitizeStats, ProbeError> {
    if ImageFormat::sniff(bytes) == Some(ImageFormat::Exr) {
        return exr::decode_sanitized_into(path, bytes, out);
    }
    decode_image_into(path, bytes, out)?;
    Ok(crate::sanitize::sanitize_samples(bytemuck::cast_slice_mut(&mut out.pixels)))
}

/// Reads image after image, reusing the file buffer and, through
/// [`decode_image_into`], the pixel memory: for a stream of same-size
/// frames no memory is allocated after the first (fresh memory is not free:
/// the kernel zeroes each page on first touch, which costs as much as the
/// EXR fast path's whole decode).
#[derive(Debug, Default)]
pub struct ImageReader {
    file: Vec<u8>,
}

impl ImageReader {
    /// A reader with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Reads `path` into `out`. On error `out` is unspecified.
    pub fn read_into(&mut self, path: &Path, out: &mut HdrImage) -> Result<(), ProbeError> {
        self.load(path)?;
        decode_image_into(path, &self.file, out)
    }

    /// Reads `path` into `out` and applies the pixel policy
    /// ([`decode_image_sanitized_into`]). On error `out` is unspecified.
    pub fn read_sanitized_into(&mut self, path: &Path, out: &mut HdrImage) -> Result<SanitizeStats, ProbeError> {
        self.load(path)?;
        decode_image_sanitized_into(path, &self.file, out)
    }

    /// The whole file into the reused buffer.
    fn load(&mut self, path: &Path) -> Result<(), ProbeError> {
        use std::io::Read;
        self.file.clear();
        File::open(path).and_then(|mut f| f.read_to_end(&mut self.file)).map_err(|e| ProbeError::io(path, e))?;
        Ok(())
    }
}

/// Writes an image, choosing the encoder by extension: `.exr` (32-bit float,
/// ZIP, see [`exr::write`]) or `.pfm` ([`pfm::write`]). Atomic, see [`write_atomic`].
pub fn write_image(path: impl AsRef<Path>, image: &HdrImage) -> Result<(), ProbeError> {
    let path = path.as_ref();
    match ImageFormat::from_extension(path) {
        Some(ImageFormat::Exr) => exr::write(path, image, exr::ExrWriteOptions::default()),
        Some(ImageFormat::Pfm) => pfm::write(path, image),
        _ => Err(ProbeError::UnsupportedExtension { path: path.to_path_buf() }),
    }
}

/// Writes a file atomically: `write` fills a new temporary file in the same
/// directory (so the final rename stays on one file system), whose data is
/// flushed and synced; then it is renamed over `path`. Readers see either the
/// old file or the complete new one, never a partial one. On any error the
/// temporary file is removed and `path` is untouched.
///
/// Why sync? Without `fsync` before the rename, a crash can leave a
/// zero-length file under the final name on some file systems; the cost is
/// one flush per written image, which no per-frame path pays.
pub fn write_atomic<F>(path: &Path, write: F) -> Result<(), ProbeError>
where
    F: FnOnce(&mut BufWriter<File>) -> Result<(), ProbeError>,
{
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().ok_or_else(|| ProbeError::Write { path: path.to_path_buf(), reason: "no file name".into() })?;
    let (tmp, file) = create_temp(&dir, name).map_err(|e| ProbeError::io(path, e))?;
    let result = (|| {
        let mut w = BufWriter::new(file);
        write(&mut w)?;
        w.flush().map_err(|e| ProbeError::io(path, e))?;
        let file = w.into_inner().map_err(|e| ProbeError::io(path, e.into_error()))?;
        file.sync_all().map_err(|e| ProbeError::io(path, e))?;
        drop(file);
        std::fs::rename(&tmp, path).map_err(|e| ProbeError::io(path, e))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Creates `.<name>.tmp.<pid>.<n>` exclusively in `dir`.
fn create_temp(dir: &Path, name: &std::ffi::OsStr) -> std::io::Result<(PathBuf, File)> {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".tmp.{}.{n}", std::process::id()));
        let tmp = dir.join(tmp_name);
        match File::create_new(&tmp) {
            Ok(f) => return Ok((tmp, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

/// The whole file, or an error naming it.
pub(crate) fn read_file(path: &Path) -> Result<Vec<u8>, ProbeError> {
    std::fs::read(path).map_err(|e| ProbeError::io(path, e))
}

/// A [`ProbeError::CorruptHeader`] for `path`.
pub(crate) fn corrupt_header(path: &Path, reason: impl Into<String>) -> ProbeError {
    ProbeError::CorruptHeader { path: path.to_path_buf(), reason: reason.into() }
}

/// Converts a write-side I/O error into a [`ProbeError`] naming the file.
pub(crate) fn write_err(path: &Path) -> impl Fn(std::io::Error) -> ProbeError + '_ {
    move |e| ProbeError::io(path, e)
}

/// Largest pixel count any decoder accepts (2³¹, e.g. 65536 × 32768): a
/// corrupt header must not make us allocate terabytes.
pub const MAX_PIXELS: usize = 1 << 31;

/// Checks a decoded size against [`MAX_PIXELS`] and zero.
pub(crate) fn check_size(path: &Path, width: usize, height: usize) -> Result<usize, ProbeError> {
    match width.checked_mul(height) {
        Some(n) if n > 0 && n <= MAX_PIXELS => Ok(n),
        _ => Err(ProbeError::CorruptHeader {
            path: path.to_path_buf(),
            reason: format!("image size {width}x{height} is zero or larger than {MAX_PIXELS} pixels"),
        }),
    }
}
