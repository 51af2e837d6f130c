//! Raw `f32` frames from a stream (stdin, a pipe from ffmpeg, a file).
//!
//! A raw stream has no header: the caller gives the frame size and the
//! [`RawFormat`]; frames follow one another with no padding, each exactly
//! `width · height · 12` bytes.
//!
//! ```text
//! ffmpeg -i probe_%04d.exr -pix_fmt gbrpf32le -f rawvideo -  |  probelight … - --size 1024x512 --raw gbrpf32le
//! ```

use std::io::Read;
use std::str::FromStr;

use crate::pixels::MappedFrames;
use crate::sanitize::{sanitize_samples, SanitizeStats};
use crate::{HdrImage, ProbeError};

/// Samples per block of [`RawReader::read_sanitized_into`]: 192 KiB, so that
/// a block just read (or de-interleaved) is still in a 1 MiB L2 cache when it
/// is sanitised, and few enough `read` calls per frame (≈ 180 for 2400×1200)
/// that their cost is negligible; a multiple of 3 so blocks hold whole pixels.
pub const SANITIZE_CHUNK: usize = 3 * 16384;

/// Layout of one raw frame. All samples are little-endian `f32`, rows top to bottom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RawFormat {
    /// Interleaved `R G B` per pixel (`"rgbf32le"`, also `"rgb"`).
    #[default]
    Rgb32f,
    /// ffmpeg's planar `gbrpf32le`: a whole G plane, then B, then R,
    /// each `width · height` samples (`"gbrpf32le"`).
    Gbrpf32le,
}

impl RawFormat {
    /// The canonical name (ffmpeg's pixel-format spelling).
    pub fn name(self) -> &'static str {
        match self {
            RawFormat::Rgb32f => "rgbf32le",
            RawFormat::Gbrpf32le => "gbrpf32le",
        }
    }

    /// Bytes of one `width × height` frame, or `None` on overflow.
    pub fn frame_bytes(self, width: usize, height: usize) -> Option<usize> {
        width.checked_mul(height)?.checked_mul(12)
    }
}

impl std::fmt::Display for RawFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for RawFormat {
    type Err = ProbeError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "rgbf32le" | "rgb" | "rgbf32" => Ok(RawFormat::Rgb32f),
            "gbrpf32le" | "gbrpf32" => Ok(RawFormat::Gbrpf32le),
            _ => Err(ProbeError::RawFormat { reason: format!("unknown raw pixel format {s:?} (accepted: rgbf32le (or rgb), gbrpf32le)") }),
        }
    }
}

/// Reads consecutive raw frames of a fixed size from any [`Read`].
///
/// Buffers are reused: [`read_into`](RawReader::read_into) reads
/// [`RawFormat::Rgb32f`] straight into the image's pixel memory (one copy,
/// from the OS) and planar frames through one reused byte buffer.
pub struct RawReader<R> {
    reader: R,
    name: String,
    width: usize,
    height: usize,
    format: RawFormat,
    frame: usize,
    frame_bytes: usize,
    buf: Vec<u8>,
    /// Frames taken from a private mapping of the file instead of read
    /// ([`RawReader::map_file`]).
    mapped: Option<MappedFrames>,
}

impl<R: Read> RawReader<R> {
    /// A reader of `width × height` frames; `name` (`"stdin"`, a path)
    /// names the stream in errors.
    pub fn new(reader: R, name: impl Into<String>, width: usize, height: usize, format: RawFormat) -> Result<Self, ProbeError> {
        let frame_bytes = match format.frame_bytes(width, height) {
            Some(b) if b > 0 && width * height <= super::DEFAULT_MAX_PIXELS => b,
            _ => return Err(ProbeError::RawFormat { reason: format!("frame size {width}x{height} is zero or too large") }),
        };
        Ok(RawReader { reader, name: name.into(), width, height, format, frame: 0, frame_bytes, buf: Vec::new(), mapped: None })
    }

    /// Takes the frames from a private memory mapping of `file` — the file
    /// the reader reads, from its current position — instead of reading
    /// them: a frame is then a view of the page cache (no copy; see
    /// [`crate::pixels`]), sanitised in place where it holds a bad sample
    /// (copy-on-write: the file is never written). Only for interleaved
    /// little-endian frames on a regular file; anything else (a pipe, a
    /// terminal, a misaligned position, `PROBELIGHT_NO_MMAP=1`) keeps
    /// reading. Returns whether the frames are mapped.
    pub fn map_file(&mut self, file: &std::fs::File) -> bool {
        use std::io::Seek;
        if self.format != RawFormat::Rgb32f
            || cfg!(target_endian = "big")
            || std::env::var_os("PROBELIGHT_NO_MMAP").is_some_and(|v| v == "1")
        {
            return false;
        }
        let mut f = file;
        let Ok(start) = f.stream_position() else { return false };
        self.mapped = MappedFrames::new(file, start, self.frame_bytes);
        self.mapped.is_some()
    }

    /// The next frame of the mapping (`Ok(None)` at its end), as
    /// [`read_into`](Self::read_into) reports it.
    fn next_mapped(&mut self, image: &mut HdrImage) -> Result<Option<()>, ProbeError> {
        let Some(m) = self.mapped.as_mut() else { unreachable!("only called when mapped") };
        match m.next_frame() {
            Some(pixels) => {
                *image = HdrImage::from_pixels(self.width, self.height, pixels);
                self.frame += 1;
                Ok(Some(()))
            }
            None if m.remaining() == 0 => Ok(None),
            None => Err(ProbeError::RawTruncated {
                stream: self.name.clone(),
                frame: self.frame,
                got: m.remaining(),
                expected: self.frame_bytes,
            }),
        }
    }

    /// The stream's name as given.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Index of the next frame to be read, from 0.
    pub fn next_index(&self) -> usize {
        self.frame
    }

    /// Frame size `(width, height)`.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Reads the next frame into `image` (resized if needed). `Ok(false)` at
    /// a clean end of stream (no byte of a new frame);
    /// [`ProbeError::RawTruncated`] when the stream ends inside a frame.
    pub fn read_into(&mut self, image: &mut HdrImage) -> Result<bool, ProbeError> {
        if self.mapped.is_some() {
            return Ok(self.next_mapped(image)?.is_some());
        }
        let n = self.width * self.height;
        if image.width != self.width || image.height != self.height || image.pixels.len() != n {
            *image = HdrImage::new(self.width, self.height);
        }
        let got = match self.format {
            RawFormat::Rgb32f => {
                let bytes: &mut [u8] = bytemuck::cast_slice_mut(&mut image.pixels);
                let got = read_full(&mut self.reader, bytes).map_err(|e| self.io(e))?;
                if cfg!(target_endian = "big") {
                    for v in image.pixels.iter_mut().flatten() {
                        *v = f32::from_bits(v.to_bits().swap_bytes());
                    }
                }
                got
            }
            RawFormat::Gbrpf32le => {
                self.buf.resize(self.frame_bytes, 0);
                let got = read_full(&mut self.reader, &mut self.buf).map_err(|e| self.io(e))?;
                if got == self.frame_bytes {
                    let plane = 4 * n;
                    let (g, rest) = self.buf.split_at(plane);
                    let (b, r) = rest.split_at(plane);
                    let f = |s: &[u8]| f32::from_le_bytes([s[0], s[1], s[2], s[3]]);
                    for (((p, r), g), b) in image.pixels.iter_mut().zip(r.chunks_exact(4)).zip(g.chunks_exact(4)).zip(b.chunks_exact(4)) {
                        *p = [f(r), f(g), f(b)];
                    }
                }
                got
            }
        };
        if got == 0 {
            return Ok(false);
        }
        if got < self.frame_bytes {
            return Err(ProbeError::RawTruncated { stream: self.name.clone(), frame: self.frame, got, expected: self.frame_bytes });
        }
        self.frame += 1;
        Ok(true)
    }

    /// [`read_into`](Self::read_into) with the pixel policy of
    /// [`crate::sanitize`] fused in: each block of [`SANITIZE_CHUNK`] samples is
    /// sanitised ([`sanitize_samples`], on the calling thread) right after it
    /// is read or de-interleaved, while it is still in cache, instead of in a
    /// second pass over the frame. `Ok(None)` at a clean end of stream;
    /// otherwise what [`sanitize`](crate::sanitize::sanitize) would count.
    /// [`read_into`](Self::read_into) followed by `sanitize` is the reference
    /// it is tested against.
    pub fn read_sanitized_into(&mut self, image: &mut HdrImage) -> Result<Option<SanitizeStats>, ProbeError> {
        if self.mapped.is_some() {
            // the scan is read-only; only 4 KiB blocks holding a bad sample are written
            return Ok(self.next_mapped(image)?.map(|()| sanitize_samples(image.pixels.as_flattened_mut())));
        }
        let n = self.width * self.height;
        if image.width != self.width || image.height != self.height || image.pixels.len() != n {
            *image = HdrImage::new(self.width, self.height);
        }
        let mut stats = SanitizeStats::default();
        let got = match self.format {
            RawFormat::Rgb32f => {
                let samples: &mut [f32] = bytemuck::cast_slice_mut(&mut image.pixels);
                let mut got = 0;
                for chunk in samples.chunks_mut(SANITIZE_CHUNK) {
                    let bytes: &mut [u8] = bytemuck::cast_slice_mut(chunk);
                    let k = read_full(&mut self.reader, bytes).map_err(|e| self.io(e))?;
                    got += k;
                    if k < bytes.len() {
                        break;
                    }
                    if cfg!(target_endian = "big") {
                        for v in chunk.iter_mut() {
                            *v = f32::from_bits(v.to_bits().swap_bytes());
                        }
                    }
                    stats += sanitize_samples(chunk);
                }
                got
            }
            RawFormat::Gbrpf32le => {
                self.buf.resize(self.frame_bytes, 0);
                let got = read_full(&mut self.reader, &mut self.buf).map_err(|e| self.io(e))?;
                if got == self.frame_bytes {
                    let plane = 4 * n;
                    let (g, rest) = self.buf.split_at(plane);
                    let (b, r) = rest.split_at(plane);
                    let f = |s: &[u8]| f32::from_le_bytes([s[0], s[1], s[2], s[3]]);
                    let px = SANITIZE_CHUNK / 3;
                    for (k, out) in image.pixels.chunks_mut(px).enumerate() {
                        let o = 4 * k * px;
                        let e = o + 4 * out.len();
                        let planes = r[o..e].chunks_exact(4).zip(g[o..e].chunks_exact(4)).zip(b[o..e].chunks_exact(4));
                        for (p, ((r, g), b)) in out.iter_mut().zip(planes) {
                            *p = [f(r), f(g), f(b)];
                        }
                        stats += sanitize_samples(bytemuck::cast_slice_mut(out));
                    }
                }
                got
            }
        };
        if got == 0 {
            return Ok(None);
        }
        if got < self.frame_bytes {
            return Err(ProbeError::RawTruncated { stream: self.name.clone(), frame: self.frame, got, expected: self.frame_bytes });
        }
        self.frame += 1;
        Ok(Some(stats))
    }

    /// Reads the next frame into a new image; `Ok(None)` at the end of the stream.
    pub fn read_frame(&mut self) -> Result<Option<HdrImage>, ProbeError> {
        let mut img = HdrImage::new(self.width, self.height);
        Ok(self.read_into(&mut img)?.then_some(img))
    }

    fn io(&self, source: std::io::Error) -> ProbeError {
        ProbeError::StreamIo { stream: self.name.clone(), source }
    }
}

/// Reads until `buf` is full or the stream ends; returns the bytes read.
fn read_full(r: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut got = 0;
    while got < buf.len() {
        match r.read(&mut buf[got..]) {
            Ok(0) => break,
            Ok(k) => got += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(got)
}

/// Encodes a frame in `format` (for tests, and for piping frames onwards).
pub fn encode(image: &HdrImage, format: RawFormat) -> Vec<u8> {
    let mut out = Vec::with_capacity(image.pixels.len() * 12);
    match format {
        RawFormat::Rgb32f => {
            for v in image.pixels.iter().flatten() {
                out.extend_from_slice(&v.to_le_bytes());
            }
        }
        RawFormat::Gbrpf32le => {
            for c in [1, 2, 0] {
                for p in &image.pixels {
                    out.extend_from_slice(&p[c].to_le_bytes());
                }
            }
        }
    }
    out
}
