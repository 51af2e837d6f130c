//! Portable float map (PFM) reading and writing.
//!
//! Format (Paul Debevec's HDRShop definition; netpbm `pfm`): a text header
//! `PF` (RGB) or `Pf` (grey), white space, width, white space, height, white
//! space, a scale, exactly one white-space byte, then `f32` samples. The sign
//! of the scale gives the byte order (negative: little-endian, positive:
//! big-endian); its magnitude is a multiplier applied to every sample when it
//! is not 1 (as pbrt's reader does). **Rows are stored bottom to top**; the
//! image returned has row 0 on top. Grey files decode to `[v, v, v]`.
//!
//! [`write()`] writes `PF`, scale `-1` (little-endian), bottom row first.

use std::io::Write;
use std::path::Path;

use super::ImageLimits;
use crate::{HdrImage, ProbeError};

use super::corrupt_header as corrupt;

/// Reads a PFM file.
pub fn read(path: impl AsRef<Path>) -> Result<HdrImage, ProbeError> {
    let path = path.as_ref();
    decode(path, &super::read_file(path)?)
}

/// Decodes a PFM file in memory (`path` names it in errors), under the
/// default [`ImageLimits`].
pub fn decode(path: &Path, bytes: &[u8]) -> Result<HdrImage, ProbeError> {
    decode_with(path, bytes, &ImageLimits::default())
}

/// [`decode`] under explicit limits. The samples are uncompressed, so a
/// header declaring more than the file holds is [`ProbeError::Truncated`]
/// before the image is allocated.
pub fn decode_with(path: &Path, bytes: &[u8], limits: &ImageLimits) -> Result<HdrImage, ProbeError> {
    let channels = match bytes.get(..2) {
        Some(b"PF") => 3,
        Some(b"Pf") => 1,
        _ => return Err(corrupt(path, "missing the \"PF\"/\"Pf\" signature")),
    };
    // Three white-space separated tokens after the signature.
    let mut pos = 2;
    let mut tokens = [""; 3];
    for (k, tok) in tokens.iter_mut().enumerate() {
        let ws = bytes[pos..].iter().take_while(|c| c.is_ascii_whitespace()).count();
        if ws == 0 && pos < bytes.len() {
            return Err(corrupt(path, format!("no white space before header field {}", k + 1)));
        }
        pos += ws;
        let len = bytes[pos..].iter().take(64).take_while(|c| !c.is_ascii_whitespace()).count();
        if pos + len >= bytes.len() {
            return Err(ProbeError::Truncated { path: path.to_path_buf(), reason: "the file ends inside the header".into() });
        }
        *tok = std::str::from_utf8(&bytes[pos..pos + len]).map_err(|_| corrupt(path, "header is not ASCII"))?;
        pos += len;
    }
    pos += 1; // the single white-space byte before the samples
    let dim = |s: &str, what: &str| s.parse::<usize>().map_err(|_| corrupt(path, format!("bad {what} {s:?}")));
    let (w, h) = (dim(tokens[0], "width")?, dim(tokens[1], "height")?);
    let scale: f32 = tokens[2].parse().map_err(|_| corrupt(path, format!("bad scale {:?}", tokens[2])))?;
    if scale == 0.0 || !scale.is_finite() {
        return Err(corrupt(path, format!("scale {scale} (must be finite and non-zero; its sign gives the byte order)")));
    }
    let n = limits.check(path, w, h)?;
    let need = n.saturating_mul(channels * 4);
    let data = &bytes[pos..];
    if data.len() < need {
        return Err(ProbeError::Truncated {
            path: path.to_path_buf(),
            reason: format!("{w}x{h} {} needs {need} bytes of samples, the file has {}", tokens_kind(channels), data.len()),
        });
    }
    let little = scale < 0.0;
    let mul = scale.abs();
    let get = |b: &[u8]| {
        let b = [b[0], b[1], b[2], b[3]];
        let v = if little { f32::from_le_bytes(b) } else { f32::from_be_bytes(b) };
        if mul == 1.0 {
            v
        } else {
            v * mul
        }
    };
    let mut img = HdrImage::new(w, h);
    let row_bytes = w * channels * 4;
    for (k, src) in data[..need].chunks_exact(row_bytes).enumerate() {
        let row = &mut img.pixels[(h - 1 - k) * w..(h - k) * w];
        if channels == 3 {
            for (p, s) in row.iter_mut().zip(src.chunks_exact(12)) {
                *p = [get(&s[0..4]), get(&s[4..8]), get(&s[8..12])];
            }
        } else {
            for (p, s) in row.iter_mut().zip(src.chunks_exact(4)) {
                let v = get(s);
                *p = [v, v, v];
            }
        }
    }
    Ok(img)
}

fn tokens_kind(channels: usize) -> &'static str {
    if channels == 3 {
        "RGB (PF)"
    } else {
        "grey (Pf)"
    }
}

/// Writes an RGB PFM (`PF`, little-endian, bottom row first), atomically.
pub fn write(path: impl AsRef<Path>, image: &HdrImage) -> Result<(), ProbeError> {
    let path = path.as_ref();
    if image.width == 0 || image.height == 0 || image.pixels.len() != image.width * image.height {
        return Err(ProbeError::Write {
            path: path.to_path_buf(),
            reason: format!("image is {}x{} with {} pixels", image.width, image.height, image.pixels.len()),
        });
    }
    super::write_atomic(path, |w| {
        let err = super::write_err(path);
        write!(w, "PF\n{} {}\n-1.0\n", image.width, image.height).map_err(&err)?;
        let mut buf = Vec::with_capacity(image.width * 12);
        for row in image.pixels.chunks_exact(image.width).rev() {
            buf.clear();
            for p in row {
                for c in p {
                    buf.extend_from_slice(&c.to_le_bytes());
                }
            }
            w.write_all(&buf).map_err(&err)?;
        }
        Ok(())
    })
}
