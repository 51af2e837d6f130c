//! Downsampling of probe frames: area-exact reduction by an integer factor,
//! and Hajisharif's (2012) iterated 2×2 box.
//!
//! # What an output pixel is
//!
//! Reducing a `W × H` image by a factor `K` gives `W' = ⌈W/K⌉ × H' = ⌈H/K⌉`
//! pixels ([`output_size`]). Output pixel `(o, p)` covers exactly the input
//! region `[o·sx, (o+1)·sx) × [p·sy, (p+1)·sy)` with `sx = W/W'`, `sy = H/H'`
//! (continuous pixel coordinates), and its value is the **area mean** of the
//! input over that region: input pixels straddling the region's border count
//! with the fraction of their area inside it. When `K` divides the size,
//! `sx = sy = K` and this is the plain mean of each `K × K` block; otherwise
//! `sx, sy` are slightly below `K` and the output still tiles the whole
//! input, so no row or column is dropped or padded.
//!
//! # Rebuild the mapping for the output size
//!
//! The output image spans the same continuous domain as the input, scaled by
//! `1/sx, 1/sy`, so the mapping of the output is the same mapping built for
//! `W' × H'` (a lat-long stays a lat-long: [`Equirect::new`](crate::mapping::Equirect::new)
//! accepts any size; a ball's circle scales by `1/sx`; for a cube map choose
//! `K` dividing the face size, else faces straddle output pixels and the
//! size is rejected). Its exact solid angles then describe the output pixels:
//! `Ω'(o) = ∫_{region(o)} |J| = Σ_i ∫_{region(o) ∩ pixel_i} |J|` — the sum of
//! the (fractions of the) input pixels' exact solid angles, by additivity of
//! the integral.
//!
//! **Why the SH projection at the new size is consistent.** For the mirror
//! ball the Jacobian is constant (`dω = 4 dA/R²`, see
//! [`MirrorBall`](crate::mapping::MirrorBall)), so the area mean is also the
//! solid-angle-weighted mean and `Ω'` is exactly the sum of the input
//! pixels' `Ω`: projecting the downsampled image with the exact weights of
//! the mapping at the new size equals projecting the full image with `Y_lm`
//! evaluated once per output pixel instead of once per input pixel — an
//! error of the basis' variation across `K` pixels only (`O((K·l/R)²)`),
//! never a bias in the total (`Σ Ω' = 4π` still). For mappings with a
//! varying Jacobian (lat-long, angular, cube) the area mean differs from the
//! solid-angle-weighted mean by the Jacobian's relative variation across the
//! block (`O(K/H)` at a lat-long's poles), which is of the same order.
//! Caveat for discs: an output pixel on the rim averages in input pixels
//! outside the disc, so a caller leaves those out: zero them, downsample,
//! and divide the rim by the downsampled mask (the mean over the inside
//! pixels, which its partial solid angle then weighs correctly), as
//! `probelight_project::stage` does.
//!
//! # Performance
//!
//! [`downsample`] is separable: per output row (rayon-parallel) it first
//! accumulates the ≤ ⌈sy⌉+1 weighted input rows into a `3W` float buffer
//! (a flat multiply-add the compiler vectorises), then applies the
//! horizontal taps. [`downsample_reference`] is the slow, obviously-correct
//! double loop over overlap areas in `f64`, tested against it.

use rayon::prelude::*;

use crate::HdrImage;

/// Invalid downsampling parameters.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DownsampleError {
    /// A factor of 0.
    #[error("the downsampling factor must be at least 1")]
    ZeroFactor,
    /// An empty input image.
    #[error("cannot downsample an empty {0}x{1} image")]
    Empty(usize, usize),
}

/// Output size of a reduction by `k`: `(⌈W/k⌉, ⌈H/k⌉)`.
pub fn output_size(width: usize, height: usize, k: usize) -> (usize, usize) {
    (width.div_ceil(k.max(1)), height.div_ceil(k.max(1)))
}

/// Taps of a 1-D area-exact reduction from `n` to `m` samples: for each
/// output sample the first input index and the weights (overlap / scale,
/// summing to 1).
fn taps(n: usize, m: usize) -> Vec<(usize, Vec<f32>)> {
    let s = n as f64 / m as f64;
    (0..m)
        .map(|o| {
            let (a, b) = (o as f64 * s, ((o + 1) as f64 * s).min(n as f64));
            let first = a.floor() as usize;
            let last = (b.ceil() as usize).min(n).max(first + 1);
            let w = (first..last)
                .map(|i| {
                    let ov = (b.min((i + 1) as f64) - a.max(i as f64)).max(0.0);
                    (ov / s) as f32
                })
                .collect();
            (first, w)
        })
        .collect()
}

/// Area-exact reduction by the integer factor `k` (see the module docs):
/// each output pixel is the area mean of the input region it covers.
/// `k = 1` returns a copy.
pub fn downsample(img: &HdrImage, k: usize) -> Result<HdrImage, DownsampleError> {
    check(img, k)?;
    let (w, h) = (img.width, img.height);
    let (ow, oh) = output_size(w, h, k);
    if k == 1 {
        return Ok(img.clone());
    }
    let tx = taps(w, ow);
    let uniform = (w % k == 0).then_some(k);
    let ty = taps(h, oh);
    let src: &[f32] = img.pixels.as_flattened();
    let mut out = HdrImage::new(ow, oh);
    out.pixels.par_chunks_mut(ow).zip(ty.par_iter()).for_each_init(
        || vec![0f32; 3 * w],
        |buf, (orow, (y0, wy))| {
            // vertical pass: buf = Σ_r wy[r] · row(y0 + r)
            buf.iter_mut().for_each(|b| *b = 0.0);
            for (r, &c) in wy.iter().enumerate() {
                let row = &src[(y0 + r) * 3 * w..(y0 + r + 1) * 3 * w];
                for (b, &s) in buf.iter_mut().zip(row) {
                    *b += c * s;
                }
            }
            // horizontal pass; K divides W: uniform taps over K whole pixels
            if let Some(k) = uniform {
                let c = 1.0 / k as f32;
                for (o, block) in orow.iter_mut().zip(buf.chunks_exact(3 * k)) {
                    let mut acc = [0f32; 3];
                    for p in block.chunks_exact(3) {
                        acc[0] += p[0];
                        acc[1] += p[1];
                        acc[2] += p[2];
                    }
                    *o = acc.map(|v| v * c);
                }
                return;
            }
            for (o, (x0, wx)) in orow.iter_mut().zip(&tx) {
                let mut acc = [0f32; 3];
                for (q, &c) in wx.iter().enumerate() {
                    let p = &buf[3 * (x0 + q)..3 * (x0 + q) + 3];
                    acc[0] += c * p[0];
                    acc[1] += c * p[1];
                    acc[2] += c * p[2];
                }
                *o = acc;
            }
        },
    );
    Ok(out)
}

/// Slow reference of [`downsample`]: for every output pixel, the `f64` sum
/// over all input pixels of value × overlap area of the two squares, divided
/// by the region's area.
pub fn downsample_reference(img: &HdrImage, k: usize) -> Result<HdrImage, DownsampleError> {
    check(img, k)?;
    let (w, h) = (img.width, img.height);
    let (ow, oh) = output_size(w, h, k);
    let (sx, sy) = (w as f64 / ow as f64, h as f64 / oh as f64);
    let overlap = |a0: f64, a1: f64, i: usize| (a1.min(i as f64 + 1.0) - a0.max(i as f64)).max(0.0);
    let mut out = HdrImage::new(ow, oh);
    for p in 0..oh {
        for o in 0..ow {
            let (x0, x1, y0, y1) = (o as f64 * sx, (o + 1) as f64 * sx, p as f64 * sy, (p + 1) as f64 * sy);
            let mut acc = [0f64; 3];
            for j in 0..h {
                let oy = overlap(y0, y1, j);
                if oy == 0.0 {
                    continue;
                }
                for i in 0..w {
                    let a = oy * overlap(x0, x1, i);
                    let v = img.get(i, j);
                    for c in 0..3 {
                        acc[c] += a * v[c] as f64;
                    }
                }
            }
            *out.get_mut(o, p) = acc.map(|v| (v / (sx * sy)) as f32);
        }
    }
    Ok(out)
}

/// One step of Hajisharif's (2012) 2×2 box filter: [`downsample`] with `k = 2`.
/// Even sizes average each 2×2 block; an odd width or height `n` becomes
/// `⌈n/2⌉` output pixels of `n/⌈n/2⌉` (< 2) input pixels each, area-weighted,
/// so the output still covers the whole image (no row/column dropped).
pub fn box_2x2(img: &HdrImage) -> Result<HdrImage, DownsampleError> {
    downsample(img, 2)
}

/// `levels` iterations of [`box_2x2`] (Hajisharif's (2012) pyramid). For sizes
/// divisible by `2^levels` this equals `downsample(img, 2^levels)` exactly;
/// otherwise the per-level rounding of odd sizes makes it differ slightly
/// from the one-step reduction.
pub fn box_2x2_iterated(img: &HdrImage, levels: usize) -> Result<HdrImage, DownsampleError> {
    let mut cur = img.clone();
    for _ in 0..levels {
        cur = box_2x2(&cur)?;
    }
    Ok(cur)
}

fn check(img: &HdrImage, k: usize) -> Result<(), DownsampleError> {
    if k == 0 {
        return Err(DownsampleError::ZeroFactor);
    }
    if img.width == 0 || img.height == 0 || img.pixels.len() != img.width * img.height {
        return Err(DownsampleError::Empty(img.width, img.height));
    }
    Ok(())
}
