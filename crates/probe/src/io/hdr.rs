//! Radiance RGBE (`.hdr`, `.pic`) reading.
//!
//! Format (Greg Ward, "Real Pixels", Graphics Gems II, 1991; Radiance
//! `color.c`, `header.c`, `resolu.c`): a text header whose first line starts
//! with `#?` (`#?RADIANCE`, `#?RGBE`), `NAME=value` lines, a blank line, a
//! resolution line such as `-Y 512 +X 1024`, then one scan line after another,
//! each either run-length encoded per component (starts `2 2 hi lo`, width
//! 8..=32767) or flat 4-byte pixels (with the old `1 1 1 n` repeat codes).
//!
//! Decoding follows Radiance's `colr_color`: a pixel `(r, g, b, e)` is
//! `(c + 0.5) · 2^(e − 136)` per component, and `e = 0` is black. (stb_image
//! and the `image` crate omit the `+ 0.5`, i.e. they return the bottom of the
//! quantisation bin rather than its centre; the difference is below one part
//! in 256 of the pixel's largest component.)
//!
//! All eight orientations of the resolution line are handled: `-Y H +X W` is
//! the standard (rows top to bottom, left to right); `+Y` stores rows bottom
//! to top, `-X` right to left, and `±X W ±Y H` stores columns. The output is
//! always row 0 on top.
//!
//! `FORMAT=32-bit_rle_xyze` (CIE XYZ pixels) is rejected as unsupported.
//! `EXPOSURE` and `COLORCORR` lines are ignored, as stb_image, the `image`
//! crate and most renderers do: values are returned as stored.

use std::path::Path;

use super::ImageLimits;
use crate::{HdrImage, ProbeError};

/// Longest header accepted before the blank line (bytes).
const MAX_HEADER: usize = 1 << 16;

use super::corrupt_header as corrupt;

/// Reads a Radiance RGBE file.
pub fn read(path: impl AsRef<Path>) -> Result<HdrImage, ProbeError> {
    let path = path.as_ref();
    decode(path, &super::read_file(path)?)
}

/// The resolution line: which axis is the scan-line (major) axis, and the
/// direction along each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Orientation {
    /// Scan lines are rows (`±Y` first) rather than columns.
    rows: bool,
    /// Scan lines run top to bottom (rows) / left to right (columns).
    major_natural: bool,
    /// Pixels in a scan line run left to right (rows) / top to bottom (columns).
    minor_natural: bool,
}

fn parse_resolution(path: &Path, line: &str, limits: &ImageLimits) -> Result<(usize, usize, Orientation), ProbeError> {
    let bad = || corrupt(path, format!("bad resolution line {line:?} (expected like \"-Y 512 +X 1024\")"));
    let t: Vec<&str> = line.split_ascii_whitespace().collect();
    if t.len() != 4 {
        return Err(bad());
    }
    let axis = |s: &str| match s {
        "-Y" => Some(('Y', true)),
        "+Y" => Some(('Y', false)),
        "+X" => Some(('X', true)),
        "-X" => Some(('X', false)),
        _ => None,
    };
    let (a1, n1) = (axis(t[0]).ok_or_else(bad)?, t[1].parse::<usize>().map_err(|_| bad())?);
    let (a2, n2) = (axis(t[2]).ok_or_else(bad)?, t[3].parse::<usize>().map_err(|_| bad())?);
    if a1.0 == a2.0 {
        return Err(bad());
    }
    let o = Orientation { rows: a1.0 == 'Y', major_natural: a1.1, minor_natural: a2.1 };
    let (w, h) = if o.rows { (n2, n1) } else { (n1, n2) };
    limits.check(path, w, h)?;
    Ok((w, h, o))
}

/// Decodes a Radiance RGBE file in memory (`path` names it in errors),
/// under the default [`ImageLimits`].
pub fn decode(path: &Path, bytes: &[u8]) -> Result<HdrImage, ProbeError> {
    decode_with(path, bytes, &ImageLimits::default())
}

/// [`decode`] under explicit limits. Every scan line, flat or run-length
/// encoded, takes at least 4 bytes, so a header declaring more lines than
/// the rest of the file can hold is [`ProbeError::Truncated`] before the
/// image is allocated.
pub fn decode_with(path: &Path, bytes: &[u8], limits: &ImageLimits) -> Result<HdrImage, ProbeError> {
    if !bytes.starts_with(b"#?") {
        return Err(corrupt(path, "missing the \"#?\" signature line"));
    }
    // Header: lines up to the first empty one.
    let mut pos = 0;
    let mut saw_blank = false;
    while pos < bytes.len().min(MAX_HEADER) {
        let end = match bytes[pos..].iter().position(|&c| c == b'\n') {
            Some(n) => pos + n,
            None => break,
        };
        let line = String::from_utf8_lossy(&bytes[pos..end]);
        let line = line.trim_end_matches('\r');
        pos = end + 1;
        if line.is_empty() {
            saw_blank = true;
            break;
        }
        if let Some(fmt) = line.strip_prefix("FORMAT=") {
            match fmt.trim() {
                "32-bit_rle_rgbe" => {}
                "32-bit_rle_xyze" => {
                    return Err(ProbeError::Unsupported { path: path.to_path_buf(), reason: "XYZE (CIE XYZ) pixels".into() })
                }
                f => return Err(corrupt(path, format!("unknown FORMAT={f}"))),
            }
        }
    }
    if !saw_blank {
        return Err(if bytes.len() < MAX_HEADER && !bytes[pos..].contains(&b'\n') {
            ProbeError::Truncated { path: path.to_path_buf(), reason: "the file ends inside the header".into() }
        } else {
            corrupt(path, "no blank line ends the header")
        });
    }
    let Some(n) = bytes[pos..].iter().take(64).position(|&c| c == b'\n') else {
        return Err(if bytes.len() - pos < 64 {
            ProbeError::Truncated { path: path.to_path_buf(), reason: "the file ends inside the resolution line".into() }
        } else {
            corrupt(path, "the resolution line is not terminated")
        });
    };
    let (w, h, o) = parse_resolution(path, String::from_utf8_lossy(&bytes[pos..pos + n]).trim(), limits)?;
    pos += n + 1;

    let (n_lines, len) = if o.rows { (h, w) } else { (w, h) };
    let min_bytes = n_lines.saturating_mul(4);
    if bytes.len() - pos < min_bytes {
        return Err(ProbeError::Truncated {
            path: path.to_path_buf(),
            reason: format!(
                "the header declares {n_lines} scan lines, which take at least {min_bytes} bytes, but {} follow it",
                bytes.len() - pos
            ),
        });
    }
    let mut scale = [0f32; 256];
    for (e, s) in scale.iter_mut().enumerate().skip(1) {
        *s = (e as f64 - 136.0).exp2() as f32;
    }
    let px = |q: &[u8]| {
        let f = scale[q[3] as usize];
        if q[3] == 0 {
            [0.0; 3]
        } else {
            [(q[0] as f32 + 0.5) * f, (q[1] as f32 + 0.5) * f, (q[2] as f32 + 0.5) * f]
        }
    };
    let standard = o == Orientation { rows: true, major_natural: true, minor_natural: true };
    let mut img = HdrImage::new(w, h);
    let mut line = vec![0u8; 4 * len];
    let mut src = &bytes[pos..];
    for s in 0..n_lines {
        let at = bytes.len() - src.len();
        src = read_scanline(src, &mut line).map_err(|e| match e {
            LineError::Eof => ProbeError::Truncated {
                path: path.to_path_buf(),
                reason: format!("the data ends at byte {} in scan line {s} of {n_lines}", bytes.len()),
            },
            LineError::Bad(why) => {
                ProbeError::CorruptData { path: path.to_path_buf(), reason: format!("scan line {s} (byte {at}): {why}") }
            }
        })?;
        if standard {
            for (p, q) in img.pixels[s * w..(s + 1) * w].iter_mut().zip(line.chunks_exact(4)) {
                *p = px(q);
            }
            continue;
        }
        let major = if o.major_natural { s } else { n_lines - 1 - s };
        for (t, q) in line.chunks_exact(4).enumerate() {
            let minor = if o.minor_natural { t } else { len - 1 - t };
            let (row, col) = if o.rows { (major, minor) } else { (minor, major) };
            img.pixels[row * w + col] = px(q);
        }
    }
    Ok(img)
}

enum LineError {
    Eof,
    Bad(String),
}

/// Decodes one scan line of `out.len() / 4` pixels into `out` (RGBE bytes),
/// returning the rest of the input.
fn read_scanline<'a>(src: &'a [u8], out: &mut [u8]) -> Result<&'a [u8], LineError> {
    let len = out.len() / 4;
    let new_rle = (8..=0x7fff).contains(&len) && src.len() >= 4 && src[0] == 2 && src[1] == 2 && src[2] & 0x80 == 0;
    if !new_rle {
        return read_flat(src, out);
    }
    let stated = ((src[2] as usize) << 8) | src[3] as usize;
    if stated != len {
        return Err(LineError::Bad(format!("run-length scan line of {stated} pixels in an image {len} wide")));
    }
    let mut src = &src[4..];
    for c in 0..4 {
        let mut x = 0;
        while x < len {
            let (&n, rest) = src.split_first().ok_or(LineError::Eof)?;
            src = rest;
            if n > 128 {
                let run = (n - 128) as usize;
                let (&v, rest) = src.split_first().ok_or(LineError::Eof)?;
                src = rest;
                if x + run > len {
                    return Err(LineError::Bad("a run overruns the scan line".into()));
                }
                for i in x..x + run {
                    out[4 * i + c] = v;
                }
                x += run;
            } else {
                let n = n as usize;
                if n == 0 || x + n > len {
                    return Err(LineError::Bad(format!("a literal of {n} bytes at pixel {x} of {len}")));
                }
                if src.len() < n {
                    return Err(LineError::Eof);
                }
                for (i, &v) in src[..n].iter().enumerate() {
                    out[4 * (x + i) + c] = v;
                }
                src = &src[n..];
                x += n;
            }
        }
    }
    Ok(src)
}

/// Flat pixels with Radiance's old repeat code `1 1 1 n` (repeat the
/// previous pixel `n << shift` times, `shift` growing by 8 per consecutive code).
fn read_flat<'a>(mut src: &'a [u8], out: &mut [u8]) -> Result<&'a [u8], LineError> {
    let len = out.len() / 4;
    let mut x = 0;
    let mut shift = 0;
    while x < len {
        if src.len() < 4 {
            return Err(LineError::Eof);
        }
        let q = [src[0], src[1], src[2], src[3]];
        src = &src[4..];
        if q[0] == 1 && q[1] == 1 && q[2] == 1 {
            if x == 0 {
                return Err(LineError::Bad("a repeat code at the start of a scan line".into()));
            }
            let n = (q[3] as usize).checked_shl(shift).unwrap_or(usize::MAX);
            if n > len - x {
                return Err(LineError::Bad("a repeat overruns the scan line".into()));
            }
            let prev: [u8; 4] = out[4 * (x - 1)..4 * x].try_into().unwrap();
            for i in x..x + n {
                out[4 * i..4 * i + 4].copy_from_slice(&prev);
            }
            x += n;
            shift += 8;
        } else {
            out[4 * x..4 * x + 4].copy_from_slice(&q);
            x += 1;
            shift = 0;
        }
    }
    Ok(src)
}

/// The RGBE bytes of one linear RGB value (Radiance `color.c`, `setcolr`):
/// with `v = max(r, g, b)` and `v = m · 2^e`, `m ∈ [0.5, 1)`, the mantissas
/// are `⌊c · 256 · m / v⌋` and the exponent byte `e + 128`; `v < 1e-32` (or
/// not finite and positive) is black `(0, 0, 0, 0)`. [`decode`] returns the
/// centre of that bin, so a value comes back within one part in 256 of `v`.
pub fn rgbe_of(c: [f32; 3]) -> [u8; 4] {
    let c = c.map(|x| if x.is_finite() { x.max(0.0) as f64 } else { 0.0 });
    let v = c[0].max(c[1]).max(c[2]);
    if v.is_nan() || v < 1e-32 {
        return [0; 4];
    }
    // frexp: v = m · 2^e with m in [0.5, 1)
    let mut e = v.log2().floor() as i32 + 1;
    let mut m = v / (e as f64).exp2();
    if m >= 1.0 {
        m *= 0.5;
        e += 1;
    } else if m < 0.5 {
        m *= 2.0;
        e -= 1;
    }
    if e > 127 {
        return [255, 255, 255, 255];
    }
    let scale = m * 256.0 / v;
    let q = |x: f64| ((x * scale) as i64).clamp(0, 255) as u8;
    [q(c[0]), q(c[1]), q(c[2]), (e + 128).clamp(0, 255) as u8]
}

/// Encodes `image` as a Radiance RGBE file: the `#?RADIANCE` header with
/// `FORMAT=32-bit_rle_rgbe`, the standard resolution line `-Y H +X W`, and
/// each scan line run-length encoded per component (the "new" RLE of
/// Radiance `color.c`, `fwritecolrs`: `2 2 hi lo`, then per component runs
/// `128 + n, value` for `n ≥ 4` equal bytes and literal blocks `n, bytes…`,
/// `n ≤ 127`); widths outside `8 ..= 32767`, which that RLE cannot carry,
/// are written flat.
pub fn encode(image: &HdrImage) -> Vec<u8> {
    let (w, h) = (image.width, image.height);
    let mut out = format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n").into_bytes();
    out.reserve(4 * w * h);
    let rle = (8..=0x7fff).contains(&w);
    let mut comp = vec![0u8; w];
    for row in image.pixels.chunks_exact(w.max(1)).take(h) {
        let rgbe: Vec<[u8; 4]> = row.iter().map(|&p| rgbe_of(p)).collect();
        if !rle {
            out.extend(rgbe.iter().flatten());
            continue;
        }
        out.extend_from_slice(&[2, 2, (w >> 8) as u8, (w & 0xff) as u8]);
        for k in 0..4 {
            for (c, p) in comp.iter_mut().zip(&rgbe) {
                *c = p[k];
            }
            write_rle_component(&comp, &mut out);
        }
    }
    out
}

/// One component of a scan line in Radiance's run-length code (see [`encode`]).
fn write_rle_component(data: &[u8], out: &mut Vec<u8>) {
    const MIN_RUN: usize = 4;
    let mut i = 0;
    while i < data.len() {
        // the next run of at least MIN_RUN equal bytes, from i
        let mut run_start = i;
        let mut run_len = 0;
        while run_start < data.len() {
            run_len = 1;
            while run_start + run_len < data.len() && run_len < 127 && data[run_start + run_len] == data[run_start] {
                run_len += 1;
            }
            if run_len >= MIN_RUN {
                break;
            }
            run_start += run_len;
        }
        if run_len < MIN_RUN {
            run_start = data.len();
        }
        // literal bytes before the run
        while i < run_start {
            let n = (run_start - i).min(127);
            out.push(n as u8);
            out.extend_from_slice(&data[i..i + n]);
            i += n;
        }
        if run_start < data.len() {
            out.extend_from_slice(&[128 + run_len as u8, data[run_start]]);
            i = run_start + run_len;
        }
    }
}
