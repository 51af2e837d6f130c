//! The NaN / Inf / negative pixel policy.
//!
//! Light probes arrive with samples that are not radiance:
//!
//! * **NaN** (bad compositing, 0/0 in a tone-mapping pass) and **±Inf**
//!   (half overflow above 65504, e.g. an unclipped sun) → replaced by **0**;
//! * **finite samples above [`MAX_RADIANCE`]** (`10³⁰`; e.g. `3.4·10³⁸`
//!   from a corrupt or hostile float file) → replaced by **0** and counted
//!   with the Infs, as overflow (see "Why a maximum" below);
//! * **finite negative** samples (ringing of lossy DWAA/DWAB compression:
//!   the shared Blender probes reach −0.003, the pmndrs ones −0.36; resampling
//!   filters with negative lobes) → clamped to **0**;
//! * everything else (finite, `0 ≤ x ≤ MAX_RADIANCE`) is kept bit for bit;
//!   `-0.0` becomes `+0.0`.
//!
//! Each of the three channels is treated on its own, and the counts of
//! [`SanitizeStats`] are of **samples** (channel values), not pixels.
//!
//! # Why 0, and not the mean of the finite 4-neighbours?
//!
//! * It is a per-sample function: branch-free, vectorised, and the result
//!   does not depend on how a frame is split across threads or on the frame's
//!   neighbours in a raw stream. It runs on every frame (4 Mpix at 30 fps).
//! * It never invents energy. A neighbour mean would guess the radiance of a
//!   pixel whose value is unknown; for an overflowed sun (`+Inf` next to
//!   65504s) that guess is still wrong by orders of magnitude, and for an
//!   isolated NaN the error of either choice is one pixel's solid angle
//!   (≈ 10⁻⁶ sr of 4π) times its radiance.
//! * The counts are reported per frame, so a user whose probe has many
//!   non-finite samples sees it rather than a silently repaired image.
//!
//! # Why a maximum, and why 10³⁰?
//!
//! A finite `f32` sample can still make the coefficients overflow: a
//! coefficient is `L_lm = Σ_p L_p Y_lm(ω_p) Δω_p`, bounded by
//! `4π · max|Y_lm| · max L`, and the projection kernels sum blocks of pixel
//! terms in `f32` before widening; with `L = 3.4·10³⁸` (`f32::MAX`) that
//! bound is past `f32::MAX` and the coefficients came out `inf`/NaN (written
//! as JSON `null`). Below `10³⁰` the bound is about `4π · 1.6 · 10³⁰ ≈
//! 2·10³¹` for every supported order (`max|Y_lm| ≤ √((2l+1)/4π) < 1.6` for
//! `l < 16`), seven orders of magnitude inside `f32`, with room for the
//! irradiance and convention scale factors (`≤ π`) and the renderer's
//! products with transfer vectors (`|T| ≤ π`). And it is far above any
//! physical radiance a probe records (the sun's disc is about `2·10⁷`
//! W·sr⁻¹·m⁻², `1.6·10⁹` cd/m²), so no real probe loses a sample.
//!
//! The frame sources of [`crate::sequence`] sanitise every frame before it
//! is handed out, so non-finite or negative values never reach the SH
//! coefficients. For EXR files on the decoder's fast path this happens
//! during decoding ([`crate::io::exr::decode_sanitized_into`]: each scan
//! line goes through [`sanitize_samples`] right after its conversion to
//! `f32`, while it is in cache), so there is one definition of the policy,
//! [`sanitize_samples`], and [`sanitize_reference`] its specification.

use rayon::prelude::*;

use crate::HdrImage;

/// Per-frame counts of replaced samples.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SanitizeStats {
    /// NaN samples, replaced by 0.
    pub nan: u64,
    /// +Inf and −Inf samples, and finite samples above [`MAX_RADIANCE`]
    /// (overflow), replaced by 0.
    pub inf: u64,
    /// Finite negative samples (not `-0.0`), clamped to 0.
    pub negative: u64,
}

impl SanitizeStats {
    /// All replaced samples.
    pub fn total(&self) -> u64 {
        self.nan + self.inf + self.negative
    }
    /// Whether nothing was replaced.
    pub fn is_clean(&self) -> bool {
        self.total() == 0
    }
}

impl std::ops::AddAssign for SanitizeStats {
    fn add_assign(&mut self, o: Self) {
        self.nan += o.nan;
        self.inf += o.inf;
        self.negative += o.negative;
    }
}

impl std::ops::Add for SanitizeStats {
    type Output = Self;
    fn add(mut self, o: Self) -> Self {
        self += o;
        self
    }
}

impl std::fmt::Display for SanitizeStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} NaN, {} Inf, {} negative samples replaced", self.nan, self.inf, self.negative)
    }
}

/// The largest sample kept (module docs, "Why a maximum"): larger finite
/// samples are replaced by 0 and counted in [`SanitizeStats::inf`].
pub const MAX_RADIANCE: f32 = 1e30;

/// Bits of [`MAX_RADIANCE`]: a sample is kept iff its bits, read as `u32`,
/// are at most this (non-negative floats order like their bit patterns).
const MAX_BITS: u32 = MAX_RADIANCE.to_bits();

/// Samples per parallel task (256 KiB), large enough that scheduling is
/// negligible, small enough that per-task `u32` counts cannot overflow.
const CHUNK: usize = 1 << 16;

/// Applies the policy to `image` in place (multithreaded), returning the counts.
pub fn sanitize(image: &mut HdrImage) -> SanitizeStats {
    let samples: &mut [f32] = bytemuck::cast_slice_mut(&mut image.pixels);
    if samples.len() <= CHUNK {
        return sanitize_samples(samples);
    }
    samples.par_chunks_mut(CHUNK).map(sanitize_samples).reduce(SanitizeStats::default, |a, b| a + b)
}

/// Applies the policy to a slice of samples on the calling thread.
///
/// Branch-free on the IEEE 754 bit patterns: a sample is kept iff its bits,
/// read as `u32`, are at most those of [`MAX_RADIANCE`] (sign clear, so
/// ≥ +0, and no larger than the maximum, so finite); NaN has
/// `|bits| > 0x7f800000`, ±Inf `|bits| = 0x7f800000`. Blocks of [`BLOCK`] samples are first scanned
/// read-only (one compare and OR per sample, vectorised); only blocks that
/// hold a sample to replace are rewritten, so a clean frame costs one read.
pub fn sanitize_samples(samples: &mut [f32]) -> SanitizeStats {
    let mut s = SanitizeStats::default();
    for block in samples.chunks_mut(BLOCK) {
        let dirty = block.iter().fold(0u32, |acc, x| acc | (x.to_bits() > MAX_BITS) as u32);
        if dirty == 0 {
            continue;
        }
        let (mut nan, mut inf, mut neg) = (0u32, 0u32, 0u32);
        for x in block.iter_mut() {
            let bits = x.to_bits();
            let abs = bits & 0x7fff_ffff;
            nan = nan.wrapping_add((abs > 0x7f80_0000) as u32);
            inf = inf.wrapping_add(((abs == 0x7f80_0000) | ((bits > MAX_BITS) & (bits < 0x7f80_0000))) as u32);
            neg = neg.wrapping_add(((bits > 0x8000_0000) & (abs < 0x7f80_0000)) as u32);
            let keep = (bits <= MAX_BITS) as u32;
            *x = f32::from_bits(bits & keep.wrapping_neg());
        }
        s += SanitizeStats { nan: nan.into(), inf: inf.into(), negative: neg.into() };
    }
    s
}

/// Samples scanned at once by [`sanitize_samples`] (4 KiB).
pub const BLOCK: usize = 1024;

/// The policy written plainly, one branch per case: the reference
/// [`sanitize`] is tested against.
pub fn sanitize_reference(image: &mut HdrImage) -> SanitizeStats {
    let mut s = SanitizeStats::default();
    for x in image.pixels.iter_mut().flatten() {
        if x.is_nan() {
            s.nan += 1;
            *x = 0.0;
        } else if x.is_infinite() {
            s.inf += 1;
            *x = 0.0;
        } else if *x < 0.0 {
            s.negative += 1;
            *x = 0.0;
        } else if *x > MAX_RADIANCE {
            s.inf += 1;
            *x = 0.0;
        } else if *x == 0.0 {
            *x = 0.0; // -0.0 → +0.0
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every special class, including signalling NaNs, negative NaNs,
    /// subnormals of both signs, and ±0, against the reference.
    #[test]
    fn fast_equals_reference_on_special_values() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            1e-45,
            -1e-45,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
            f32::from_bits(0x7f80_0001), // signalling NaN
            f32::from_bits(0xffc0_0000),
            65504.0,
            -0.003,
            MAX_RADIANCE,
            f32::from_bits(MAX_RADIANCE.to_bits() + 1),
            -f32::from_bits(MAX_RADIANCE.to_bits() + 1),
            3.4e38,
        ];
        // Long enough to cross a CHUNK boundary and use the parallel path.
        let n = 3 * CHUNK + 7;
        let pixels: Vec<[f32; 3]> =
            (0..n).map(|i| [specials[i % specials.len()], specials[(i * 7 + 3) % specials.len()], i as f32 - 5.0]).collect();
        let mut a = HdrImage { width: n, height: 1, pixels: pixels.into() };
        let mut b = a.clone();
        let sa = sanitize(&mut a);
        let sb = sanitize_reference(&mut b);
        assert_eq!(sa, sb);
        for (p, q) in a.pixels.iter().zip(&b.pixels) {
            assert_eq!(p.map(f32::to_bits), q.map(f32::to_bits));
        }
        assert!(a.pixels.iter().flatten().all(|v| v.is_finite() && v.to_bits() >> 31 == 0));
        assert!(sa.nan > 0 && sa.inf > 0 && sa.negative > 0);
    }

    /// A large clean image with a few bad samples in scattered blocks: the
    /// read-only scan must skip clean blocks and still find every bad one.
    #[test]
    fn sparse_bad_samples_in_clean_image() {
        let n = 5 * CHUNK + 123;
        let mut a = HdrImage { width: n, height: 1, pixels: (0..n).map(|i| [i as f32, 1.0, 0.5]).collect() };
        let bad = [(0, 0, f32::NAN), (BLOCK / 3, 1, -1.0), (3 * BLOCK + 1, 2, f32::INFINITY), (n - 1, 2, -0.0), (2 * CHUNK, 0, -f32::NAN)];
        for &(i, c, v) in &bad {
            a.pixels[i][c] = v;
        }
        let mut b = a.clone();
        assert_eq!(sanitize(&mut a), sanitize_reference(&mut b));
        assert_eq!(sanitize_reference(&mut a.clone()), SanitizeStats::default(), "idempotent");
        assert_eq!(a, b);
        assert_eq!(a.pixels[3 * BLOCK + 1][2], 0.0);
    }

    /// Finite but huge samples: above the maximum replaced and counted as
    /// overflow (with the Infs), the maximum itself kept; huge negatives are
    /// negatives.
    #[test]
    fn samples_above_the_maximum_are_overflow() {
        let above = f32::from_bits(MAX_RADIANCE.to_bits() + 1);
        let mut img = HdrImage { width: 2, height: 1, pixels: vec![[3.4e38, MAX_RADIANCE, above], [-3.4e38, 1e29, f32::MAX]].into() };
        let s = sanitize(&mut img);
        assert_eq!(s, SanitizeStats { nan: 0, inf: 3, negative: 1 });
        assert_eq!(img.pixels, vec![[0.0, MAX_RADIANCE, 0.0], [0.0, 1e29, 0.0]]);
    }

    /// Counted by hand on a tiny image.
    #[test]
    fn counts_by_hand() {
        let mut img = HdrImage {
            width: 2,
            height: 2,
            pixels: vec![[f32::NAN, 1.0, 2.0], [f32::INFINITY, -0.5, 0.0], [-0.0, f32::NEG_INFINITY, f32::NAN], [3.0, 4.0, -1e-30]].into(),
        };
        let s = sanitize(&mut img);
        assert_eq!(s, SanitizeStats { nan: 2, inf: 2, negative: 2 });
        assert_eq!(img.pixels, vec![[0.0, 1.0, 2.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [3.0, 4.0, 0.0]]);
    }
}
