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
//! # Mirror balls: directions in closed form
//!
//! For a [`MirrorBall`](probelight_probe::mapping::MirrorBall) (the common
//! light probe) a pixel wholly inside the disc needs no table entry: at
//! normalised disc coordinates `(x, y)` (`x = (i + ½ − c_x)/R`, `y = (c_y −
//! j − ½)/R`) its probe direction is `p = (2xs, 2ys, 2s² − 1)` with `s =
//! √(1 − x² − y²)` (Miller & Hoffman 1984; the mapping's `direction`), its
//! world direction `M p` (`M` = `world_from_probe`) and its solid angle
//! exactly `4/R²`. Such pixels form one *computed* run per row (the chord
//! minus its rim pixels); the kernel evaluates `x` from the lane index, with
//! `1 − y²` per row rounded once from f64, so `s²` loses no digits to
//! cancellation beyond the rounding of `x²`. Only the rim pixels (cut by
//! the disc: ~`2π R` of them) keep stored directions and weights. A frame
//! then reads 12 bytes of pixel per valid pixel instead of 28, and building
//! the projector evaluates ~`2π R · 256` directions instead of all `π R²`.
//! The stored path on the same mapping is the reference (tests: equal to
//! `1e-6` of `L00`).
//!
//! # Kernel
//!
//! Per vector of 8 or 16 pixels the basis is evaluated in registers
//! (the recurrence of `lanes::basis`) and stored, with `Ω_p L_p` per channel, into
//! a block buffer of [`TERMS`] vectors (on the stack, vector-major: 19 KB
//! at order 4 with AVX2's 8 lanes, 38 KB with AVX-512's 16, within L1);
//! then the block is accumulated one group of coefficients at a time
//! (6 coefficients × 3 channels = 18 accumulators in AVX-512's 32
//! registers, 4 × 3 for 16-register ISAs), 3 FMAs per basis value loaded.
//! Measured: groups of 8 (24 accumulators) made LLVM spill 9 of them and
//! ran 18 % slower; one pass over all 48 accumulators of order 4 (the
//! previous kernel) spilled them all.
//!
//! # Accuracy
//!
//! Each f32 lane sums at most [`TERMS`] = 32 products
//! `Y_lm(ω_p) · Ω_p L_p` (one block) before the lane is added into an f64
//! accumulator. With `u = 2⁻²⁴`, the error of one coefficient is bounded by
//! `(32 + ~10) u · Σ_p |L_p Y_lm(ω_p) Ω_p|` (32 additions, plus the
//! rounding of the stored direction and weight and ~`2l` roundings in the
//! basis recurrence), i.e. `≤ 2.5·10⁻⁶` relative to `Σ_p |…|` in the worst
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

/// Lane indices `0, 1, …, 15` (the computed runs' `x` offsets).
const IOTA: [f32; 16] = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0];

/// Products summed by one f32 lane before it is added into f64 (vectors
/// per block).
pub const TERMS: usize = 32;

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
    /// Directions in closed form (mirror-ball pixels wholly inside the
    /// disc; module docs): no stored entries.
    pub ball: Option<BallRow>,
}

/// A row's computed run of a mirror ball (module docs): the run's pixel
/// `k` has `x = x0 + k·dx`, and every pixel `y` and weight `4/R²`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BallRow {
    pub x0: f32,
    pub y: f32,
    /// `1 − y²`, rounded once from f64.
    pub one_minus_y2: f32,
}

/// What all computed runs share.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BallConsts {
    /// `1/R`: the step of `x` per pixel.
    pub dx: f32,
    /// `4/R²`: the solid angle of a pixel wholly inside the disc.
    pub w: f32,
    /// `world_from_probe`, row-major.
    pub rot: [[f32; 3]; 3],
}

/// A row's valid pixels, in order: stored samples or computed pixels.
enum Segment {
    /// Pixels `start ..` with their direction and solid angle.
    Stored { start: usize, samples: Vec<([f64; 3], f64)> },
    /// Pixels `start .. start + len` wholly inside a mirror ball's disc.
    Computed { start: usize, len: usize },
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
    /// Set when some runs are computed (a mirror ball).
    pub ball: Option<BallConsts>,
}

/// Pixels per task: large enough to amortise scheduling, small enough to
/// balance two to a few dozen threads.
const TASK_PIXELS: usize = 1 << 16;

impl GeneralWeights {
    /// The weights of `mapping`; `keep_f64` also keeps f64 copies of every
    /// pixel's sample (the path above the SIMD orders), which disables the
    /// computed runs.
    pub(crate) fn new(mapping: &dyn Mapping, keep_f64: bool) -> Self {
        Self::build(mapping, keep_f64, true)
    }

    /// As [`new`](Self::new); `computed = false` stores every pixel (the
    /// reference of the computed runs).
    pub(crate) fn build(mapping: &dyn Mapping, keep_f64: bool, computed: bool) -> Self {
        let (width, height) = mapping.size();
        let ball = mapping.as_mirror_ball().filter(|_| computed && !keep_f64);
        // per row: its segments, in parallel (the mapping may be slow)
        let rows: Vec<Vec<Segment>> = (0..height)
            .into_par_iter()
            .map(|j| {
                let mut segs: Vec<Segment> = Vec::new();
                for i in 0..width {
                    if ball.is_some_and(|b| b.pixel_inside_disc(i, j)) {
                        match segs.last_mut() {
                            Some(Segment::Computed { start, len }) if *start + *len == i => *len += 1,
                            _ => segs.push(Segment::Computed { start: i, len: 1 }),
                        }
                    } else if let Some(sample) = pixel_sample(mapping, i, j) {
                        match segs.last_mut() {
                            Some(Segment::Stored { start, samples }) if *start + samples.len() == i => samples.push(sample),
                            _ => segs.push(Segment::Stored { start: i, samples: vec![sample] }),
                        }
                    }
                }
                segs
            })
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
            ball: ball.map(|b| {
                let r = b.circle().radius;
                let m = b.world_from_probe();
                BallConsts { dx: (1.0 / r) as f32, w: (4.0 / (r * r)) as f32, rot: m.map(|row| row.map(|v| v as f32)) }
            }),
        };
        let mut task_start = 0;
        let mut task_pixels = 0;
        for (j, segs) in rows.into_iter().enumerate() {
            for seg in segs {
                let run = match seg {
                    Segment::Computed { start, len } => {
                        let c = ball.expect("computed runs come from a mirror ball").circle();
                        let y = (c.cy - (j as f64 + 0.5)) / c.radius;
                        let x0 = (start as f64 + 0.5 - c.cx) / c.radius;
                        let row = BallRow { x0: x0 as f32, y: y as f32, one_minus_y2: (1.0 - y * y) as f32 };
                        Run { pixel: j * width + start, len, data: g.x.len(), dense: g.valid_pixels, ball: Some(row) }
                    }
                    Segment::Stored { start, samples } => {
                        let run = Run { pixel: j * width + start, len: samples.len(), data: g.x.len(), dense: g.valid_pixels, ball: None };
                        for &(d, w) in &samples {
                            g.x.push(d[0] as f32);
                            g.y.push(d[1] as f32);
                            g.z.push(d[2] as f32);
                            g.w.push(w as f32);
                        }
                        if keep_f64 {
                            g.dirs64.extend_from_slice(&samples);
                        }
                        while !g.x.len().is_multiple_of(PAD) {
                            g.x.push(0.0);
                            g.y.push(0.0);
                            g.z.push(1.0);
                            g.w.push(0.0);
                        }
                        run
                    }
                };
                g.valid_pixels += run.len;
                task_pixels += run.len;
                g.runs.push(run);
                if task_pixels >= TASK_PIXELS {
                    g.tasks.push(task_start..g.runs.len());
                    task_start = g.runs.len();
                    task_pixels = 0;
                }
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
        // computed runs (module docs): lane offsets, the rotation, 1/R, 4/R²
        let iota = S::load(IOTA.as_ptr());
        let bc = g.ball.unwrap_or(BallConsts { dx: 0.0, w: 0.0, rot: [[0.0; 3]; 3] });
        let r = &bc.rot;
        let row = |k: usize| [S::splat(r[k][0]), S::splat(r[k][1]), S::splat(r[k][2])];
        let rot = [row(0), row(1), row(2)];
        let (dx, wball) = (S::splat(bc.dx), S::splat(bc.w));
        let (one, two) = (S::splat(1.0), S::splat(2.0));
        for run in runs {
            debug_assert!(run.ball.is_some() || g.x.len() >= run.data + run.len.div_ceil(PAD) * PAD);
            let px = pixels[run.pixel..run.pixel + run.len].as_flattened();
            let mut i = 0;
            while i < run.len {
                // (no closure here: closures do not inherit target features)
                let (x, y, z, w) = if let Some(b) = run.ball {
                    // x of each lane; lanes past the run get s = 0 and a zero pixel
                    let xn = iota.add(S::splat(i as f32)).fma(dx, S::splat(b.x0));
                    let q = S::splat(b.one_minus_y2).sub(xn.mul(xn)).max(S::zero());
                    let s = q.sqrt();
                    let (pxd, pyd, pzd) = (two.mul(xn).mul(s), S::splat(2.0 * b.y).mul(s), two.mul(q).sub(one));
                    let wx = rot[0][2].fma(pzd, rot[0][1].fma(pyd, rot[0][0].mul(pxd)));
                    let wy = rot[1][2].fma(pzd, rot[1][1].fma(pyd, rot[1][0].mul(pxd)));
                    let wz = rot[2][2].fma(pzd, rot[2][1].fma(pyd, rot[2][0].mul(pxd)));
                    (wx, wy, wz, wball)
                } else {
                    let o = run.data + i;
                    let (x, y) = (S::load(g.x.as_ptr().add(o)), S::load(g.y.as_ptr().add(o)));
                    (x, y, S::load(g.z.as_ptr().add(o)), S::load(g.w.as_ptr().add(o)))
                };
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::dispatch_order;
    use probelight_probe::mapping::{BallCircle, MirrorBall, FLIP_V, IDENTITY};

    /// Σ over all tasks of the general kernel on `g`.
    fn project(g: &GeneralWeights, order: usize, isa: Isa, pixels: &[[f32; 3]]) -> Vec<[f64; 3]> {
        let k = BasisConsts::new();
        let nc = order * order;
        let mut total = vec![[0.0f64; 3]; nc];
        for t in &g.tasks {
            let mut part = vec![[0.0f64; 3]; nc];
            dispatch_order!(order, general_task(isa, &k, g, &g.runs[t.clone()], pixels, &mut part));
            for (a, p) in total.iter_mut().zip(&part) {
                for ch in 0..3 {
                    a[ch] += p[ch];
                }
            }
        }
        total
    }

    /// Computed mirror-ball runs against stored directions and weights of
    /// the same pixels, for inscribed and off-centre discs, a rotation and a
    /// reflection, every SIMD instruction set here: equal to 1e-6 of `L00`
    /// (both are f32 evaluations of the same sum; the computed `x²` and
    /// `√(1 − r²)` differ from the rounded f64 table by a few ulp).
    #[test]
    fn computed_ball_runs_equal_stored_ones() {
        let c = std::f64::consts::FRAC_1_SQRT_2;
        let tilt = [[c, 0.0, c], [0.0, 1.0, 0.0], [-c, 0.0, c]];
        let balls = [
            MirrorBall::new(64, 64, IDENTITY).unwrap(),
            MirrorBall::new(150, 150, tilt).unwrap(),
            MirrorBall::with_circle(97, 80, BallCircle { cx: 45.3, cy: 41.7, radius: 37.2 }, FLIP_V).unwrap(),
        ];
        for ball in &balls {
            let (w, h) = ball.size();
            let mut s = 7u64;
            let pixels: Vec<[f32; 3]> = (0..w * h)
                .map(|_| {
                    s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    let v = (s >> 40) as f32 / (1u64 << 24) as f32;
                    [v, 1.0 - v, 0.25 + v * v]
                })
                .collect();
            let computed = GeneralWeights::build(ball, false, true);
            let stored = GeneralWeights::build(ball, false, false);
            assert_eq!(computed.valid_pixels, stored.valid_pixels);
            // most pixels are computed (only the rim is stored), or the test compares the stored path with itself
            let kept: usize = computed.runs.iter().filter(|r| r.ball.is_none()).map(|r| r.len).sum();
            assert!(kept * 3 < computed.valid_pixels, "{kept} of {} pixels stored", computed.valid_pixels);
            for order in [1, 2, 4, 6] {
                for isa in [Isa::Portable, Isa::Avx2, Isa::Avx512] {
                    if !isa.is_supported() {
                        continue;
                    }
                    let a = project(&computed, order, isa, &pixels);
                    let b = project(&stored, order, isa, &pixels);
                    let l00 = b[0].iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    for (i, (p, q)) in a.iter().zip(&b).enumerate() {
                        for ch in 0..3 {
                            let d = (p[ch] - q[ch]).abs() / l00;
                            assert!(d < 1e-6, "{w}x{h} order {order} {isa:?} coefficient {i}: {} vs {} ({d:.1e})", p[ch], q[ch]);
                        }
                    }
                }
            }
        }
    }
}
