//! The general fast path, for any [`Mapping`]: per-pixel directions and
//! weights precomputed once, the basis evaluated in f32 lanes.
//!
//! # Layout and why
//!
//! The valid pixels (`Ω_p > 0`) of every row are grouped into *runs* of
//! consecutive pixels (a mirror ball's row has one run, the disc's chord; a
//! cube cross has one or two). For each run the direction `(x, y, z)` and
//! weight `Ω_p` are stored as f32 structure-of-arrays, padded to a multiple
//! of 16 (the widest vector) with zero weights, so a frame reads 16 bytes of weights + 12 bytes
//! of pixel per valid pixel and nothing outside the mapped region.
//!
//! The alternative, a precomputed `Y_lm(ω_p) Ω_p` table, reads `4·order²`
//! bytes per pixel (64 B at order 4, 100 B at order 5) instead of 16: with
//! the table the projection is bound by memory bandwidth at any order,
//! while recomputing the basis costs ~`2·order²` f32 operations per pixel,
//! which AVX-512 does faster than memory can deliver the table (see
//! `benches/README.md` for the measured figures).
//!
//! # Kernel
//!
//! Per vector of 8 or 16 pixels the basis is evaluated in registers
//! (the recurrence of `lanes::basis`) and stored, with `Ω_p L_p` per channel, into
//! a block buffer of [`TERMS`] vectors (on the stack, vector-major: 19 KB
//! at order 4 with 16 lanes, within L1);
//! then the block is accumulated one group of coefficients at a time
//! (6 coefficients × 3 channels = 18 accumulators in AVX-512's 32
//! registers, 4 × 3 for 16-register ISAs), 3 FMAs per basis value loaded.
//! Measured: groups of 8 (24 accumulators) made LLVM spill 9 of them and
//! ran 18 % slower; one pass over all 48 accumulators of order 4 (the
//! previous kernel) spilled them all.
//!
//! # Accuracy
//!
//! Each f32 lane sums at most [`TERMS`] = 16 products
//! `Y_lm(ω_p) · Ω_p L_p` (one block) before the lane is added into an f64
//! accumulator. With `u = 2⁻²⁴`, the error of one coefficient is bounded by
//! `(16 + ~10) u · Σ_p |L_p Y_lm(ω_p) Ω_p|` (16 additions, plus the
//! rounding of the stored direction and weight and ~`2l` roundings in the
//! basis recurrence), i.e. `≤ 1.6·10⁻⁶` relative to `Σ_p |…|` in the worst
//! case; rounding errors of different pixels are independent, so the
//! observed error is far smaller (`~10⁻⁸` of `L00` on a 2400×1200 frame,
//! see the tests). A float32 running sum over the whole frame, by
//! contrast, loses 0.2–2 %.

use rayon::prelude::*;

use probelight_probe::Mapping;

use crate::lanes::{basis, BasisConsts, Isa};
use crate::reference::pixel_sample;
use crate::simd::{Simd, P8};

/// Padding of each run's weights: the widest vector (16 lanes).
const PAD: usize = 16;

/// Products summed by one f32 lane before it is added into f64 (vectors
/// per block).
pub const TERMS: usize = 16;

/// A run of consecutive valid pixels of one row.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Run {
    /// Index of the first pixel in the image's pixel array.
    pub pixel: usize,
    /// Number of pixels.
    pub len: usize,
    /// Offset of the run's first entry in the (padded) f32 weight arrays.
    pub data: usize,
    /// Offset of the run's first entry in the unpadded f64 samples.
    pub dense: usize,
}

/// Precomputed directions and weights of all valid pixels.
#[derive(Debug, Clone)]
pub(crate) struct GeneralWeights {
    pub runs: Vec<Run>,
    pub x: Vec<f32>,
    pub y: Vec<f32>,
    pub z: Vec<f32>,
    pub w: Vec<f32>,
    /// f64 copies for the orders without a SIMD kernel.
    pub dirs64: Vec<([f64; 3], f64)>,
    /// Ranges of `runs` processed by one task (balanced by pixel count).
    pub tasks: Vec<std::ops::Range<usize>>,
    pub valid_pixels: usize,
}

/// Pixels per task: large enough to amortise scheduling, small enough to
/// balance two to a few dozen threads.
const TASK_PIXELS: usize = 1 << 16;

impl GeneralWeights {
    pub(crate) fn new(mapping: &dyn Mapping, keep_f64: bool) -> Self {
        let (width, height) = mapping.size();
        // per row: list of (i, dir, Ω), in parallel (the mapping may be slow)
        let rows: Vec<Vec<(usize, [f64; 3], f64)>> = (0..height)
            .into_par_iter()
            .map(|j| (0..width).filter_map(|i| pixel_sample(mapping, i, j).map(|(d, w)| (i, d, w))).collect())
            .collect();
        let mut g = GeneralWeights {
            runs: Vec::new(),
            x: Vec::new(),
            y: Vec::new(),
            z: Vec::new(),
            w: Vec::new(),
            dirs64: Vec::new(),
            tasks: Vec::new(),
            valid_pixels: 0,
        };
        let mut task_start = 0;
        let mut task_pixels = 0;
        for (j, row) in rows.iter().enumerate() {
            let mut k = 0;
            while k < row.len() {
                let mut e = k + 1;
                while e < row.len() && row[e].0 == row[e - 1].0 + 1 {
                    e += 1;
                }
                let run = Run { pixel: j * width + row[k].0, len: e - k, data: g.x.len(), dense: g.valid_pixels };
                for &(_, d, w) in &row[k..e] {
                    g.x.push(d[0] as f32);
                    g.y.push(d[1] as f32);
                    g.z.push(d[2] as f32);
                    g.w.push(w as f32);
                    if keep_f64 {
                        g.dirs64.push((d, w));
                    }
                }
                while !g.x.len().is_multiple_of(PAD) {
                    g.x.push(0.0);
                    g.y.push(0.0);
                    g.z.push(1.0);
                    g.w.push(0.0);
                }
                g.valid_pixels += run.len;
                task_pixels += run.len;
                g.runs.push(run);
                if task_pixels >= TASK_PIXELS {
                    g.tasks.push(task_start..g.runs.len());
                    task_start = g.runs.len();
                    task_pixels = 0;
                }
                k = e;
            }
        }
        if task_start < g.runs.len() || g.tasks.is_empty() {
            g.tasks.push(task_start..g.runs.len());
        }
        g
    }
}

/// Accumulates the first `nv` vectors of the block buffer for coefficients
/// `c0 .. c0 + CNT` into `acc64`.
///
/// # Safety
/// `S`'s instruction set; `nv <= TERMS`.
#[inline(always)]
unsafe fn accumulate<S: Simd, const NC: usize, const CNT: usize>(
    yb: &[[S; NC]; TERMS],
    wb: &[[S; 3]; TERMS],
    nv: usize,
    c0: usize,
    acc64: &mut [[S::Acc64; 3]; NC],
) {
    // SAFETY: see the function's contract.
    unsafe {
        let mut a = [[S::zero(); 3]; CNT];
        for v in 0..nv {
            let w = wb[v];
            for c in 0..CNT {
                let y = yb[v][c0 + c];
                for ch in 0..3 {
                    a[c][ch] = y.fma(w[ch], a[c][ch]);
                }
            }
        }
        for c in 0..CNT {
            for ch in 0..3 {
                a[c][ch].add_to64(&mut acc64[c0 + c][ch]);
            }
        }
    }
}

/// Accumulates the block buffer into `acc64`, coefficient group by group.
///
/// # Safety
/// As [`accumulate`].
#[inline(always)]
unsafe fn accumulate_all<S: Simd, const NC: usize>(
    yb: &[[S; NC]; TERMS],
    wb: &[[S; 3]; TERMS],
    nv: usize,
    acc64: &mut [[S::Acc64; 3]; NC],
) {
    let group = if S::LANES == 16 { 6 } else { 4 };
    let mut c0 = 0;
    // SAFETY: forwarded from the caller.
    unsafe {
        while c0 < NC {
            let cnt = group.min(NC - c0);
            match cnt {
                1 => accumulate::<S, NC, 1>(yb, wb, nv, c0, acc64),
                2 => accumulate::<S, NC, 2>(yb, wb, nv, c0, acc64),
                3 => accumulate::<S, NC, 3>(yb, wb, nv, c0, acc64),
                4 => accumulate::<S, NC, 4>(yb, wb, nv, c0, acc64),
                5 => accumulate::<S, NC, 5>(yb, wb, nv, c0, acc64),
                6 => accumulate::<S, NC, 6>(yb, wb, nv, c0, acc64),
                7 => accumulate::<S, NC, 7>(yb, wb, nv, c0, acc64),
                _ => accumulate::<S, NC, 8>(yb, wb, nv, c0, acc64),
            }
            c0 += cnt;
        }
    }
}

/// One task of the general SIMD path: the runs `runs`, accumulated into
/// `out` (`NC` coefficients × RGB, overwritten).
///
/// # Safety
/// The CPU supports `S`'s instruction set.
#[inline(always)]
unsafe fn task<S: Simd, const N: usize, const NC: usize>(
    k: &BasisConsts,
    g: &GeneralWeights,
    runs: &[Run],
    pixels: &[[f32; 3]],
    out: &mut [[f64; 3]],
) {
    let lanes = S::LANES;
    // SAFETY: `S`'s instruction set (caller). Weight arrays are padded to
    // a multiple of 16 per run, so the loads at `o` are in bounds; pixel
    // loads read `3·lanes` floats of the run, or a zero-padded copy of its
    // tail.
    unsafe {
        // the block: basis values and Ω·L of `TERMS` vectors, vector-major
        let mut yb = [[S::zero(); NC]; TERMS];
        let mut wb = [[S::zero(); 3]; TERMS];
        let mut acc64 = [[S::zero64(); 3]; NC];
        let mut nv = 0;
        for run in runs {
            debug_assert!(g.x.len() >= run.data + run.len.div_ceil(PAD) * PAD);
            let px = pixels[run.pixel..run.pixel + run.len].as_flattened();
            let mut i = 0;
            while i < run.len {
                let o = run.data + i;
                // (no closure here: closures do not inherit target features)
                let (x, y) = (S::load(g.x.as_ptr().add(o)), S::load(g.y.as_ptr().add(o)));
                let (z, w) = (S::load(g.z.as_ptr().add(o)), S::load(g.w.as_ptr().add(o)));
                let rgb = if i + lanes <= run.len {
                    S::load_rgb(px.as_ptr().add(3 * i))
                } else {
                    let mut t = [0.0f32; 48];
                    t[..px.len() - 3 * i].copy_from_slice(&px[3 * i..]);
                    S::load_rgb(t.as_ptr())
                };
                basis::<S, N, NC>(k, x, y, z, &mut yb[nv]);
                wb[nv] = [w.mul(rgb[0]), w.mul(rgb[1]), w.mul(rgb[2])];
                nv += 1;
                if nv == TERMS {
                    accumulate_all::<S, NC>(&yb, &wb, nv, &mut acc64);
                    nv = 0;
                }
                i += lanes;
            }
        }
        accumulate_all::<S, NC>(&yb, &wb, nv, &mut acc64);
        let mut l = [0.0f64; 16];
        for (o, a) in out.iter_mut().zip(&acc64) {
            for ch in 0..3 {
                S::store64(&a[ch], &mut l);
                o[ch] = l[..lanes].iter().sum();
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::*;
    use std::arch::x86_64::{__m256, __m512};

    /// # Safety
    /// The CPU supports AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn task_avx2<const N: usize, const NC: usize>(
        k: &BasisConsts,
        g: &GeneralWeights,
        runs: &[Run],
        pixels: &[[f32; 3]],
        out: &mut [[f64; 3]],
    ) {
        // SAFETY: forwarded from the caller.
        unsafe { task::<__m256, N, NC>(k, g, runs, pixels, out) }
    }

    /// # Safety
    /// The CPU supports AVX-512F, AVX2 and FMA.
    #[target_feature(enable = "avx512f,avx2,fma")]
    pub(super) unsafe fn task_avx512<const N: usize, const NC: usize>(
        k: &BasisConsts,
        g: &GeneralWeights,
        runs: &[Run],
        pixels: &[[f32; 3]],
        out: &mut [[f64; 3]],
    ) {
        // SAFETY: forwarded from the caller.
        unsafe { task::<__m512, N, NC>(k, g, runs, pixels, out) }
    }
}

/// One task of the general SIMD path on instruction set `isa`.
pub(crate) fn general_task<const N: usize, const NC: usize>(
    isa: Isa,
    k: &BasisConsts,
    g: &GeneralWeights,
    runs: &[Run],
    pixels: &[[f32; 3]],
    out: &mut [[f64; 3]],
) {
    match isa {
        // SAFETY: `Isa::Avx512`/`Isa::Avx2` are only selected when
        // `Isa::is_supported` holds (detection or `set_isa`).
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { x86::task_avx512::<N, NC>(k, g, runs, pixels, out) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::task_avx2::<N, NC>(k, g, runs, pixels, out) },
        // SAFETY: the portable vector needs no instruction set.
        _ => unsafe { task::<P8, N, NC>(k, g, runs, pixels, out) },
    }
}

/// f64 fallback task for orders above [`MAX_SIMD_ORDER`](crate::lanes::MAX_SIMD_ORDER).
pub(crate) fn general_task_f64(order: usize, g: &GeneralWeights, runs: &[Run], pixels: &[[f32; 3]], out: &mut [[f64; 3]]) {
    let n = order * order;
    let mut y = [0.0f64; probelight_sh::num_coeffs(probelight_sh::MAX_ORDER)];
    out.fill([0.0; 3]);
    for run in runs {
        for (p, (d, w)) in pixels[run.pixel..run.pixel + run.len].iter().zip(&g.dirs64[run.dense..run.dense + run.len]) {
            probelight_sh::eval_basis(order, *d, &mut y[..n]);
            for (o, yc) in out.iter_mut().zip(&y[..n]) {
                for ch in 0..3 {
                    o[ch] += p[ch] as f64 * yc * w;
                }
            }
        }
    }
}
