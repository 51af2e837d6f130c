//! The separable fast path for lat-long (equirectangular) images.
//!
//! # Math
//!
//! In the [`Equirect`] probe frame, row `j` has polar angle
//! `φ_j = π (j+½)/H` about the probe's +Y axis and column `i` has azimuth
//! `θ_i = π (2(i+½)/W − 1)`; every pixel of the row has the solid angle `Ω_j`.
//! Take the *local* frame `(a, b, c) = (−p_z, −p_x, p_y)` (a proper rotation
//! of the probe frame, zonal axis `c` = probe +Y), in which the direction is
//! `(sin φ cos λ, sin φ sin λ, cos φ)` with `λ = −θ`. In our basis
//! ([conventions](probelight_sh#conventions)) `Y_lm = P̄_lm(cos φ) · cos(mλ)`
//! (`m > 0`), `P̄_l|m|(cos φ) · sin(|m|λ)` (`m < 0`), `P̄_l0` (`m = 0`), where
//! `P̄_lm = N_lm P_l^m` holds `sin^m φ`. So
//!
//! ```text
//! C_m(j) = Σ_i L_ij cos(m λ_i),   S_m(j) = Σ_i L_ij sin(m λ_i),   m < n   (Fourier sums of row j)
//! L^loc_lm  = Σ_j Ω_j P̄_lm(cos φ_j) C_m(j)
//! L^loc_l−m = Σ_j Ω_j P̄_lm(cos φ_j) S_m(j)
//! ```
//!
//! — exactly the midpoint rule of the [reference](crate::reference), with
//! `2n − 1` multiply-adds per pixel and channel instead of `n²` plus the
//! basis. The `cos`/`sin` tables (per column) and `Ω_j P̄_lm(cos φ_j)` (per
//! row) are precomputed. The local coefficients are coefficients of
//! `f_loc(d) = L(Q d)` with `Q = world_from_probe · probe_from_local`; the
//! world coefficients are those of `f_loc(Qᵀ ω)`, i.e. the local ones rotated
//! by [`ShRotation`] with `Q`. If `world_from_probe` is a reflection
//! (`det = −1`), `Q = −Q'` with `Q'` a rotation and
//! `Y_lm(−ω) = (−1)^l Y_lm(ω)`: band `l` is multiplied by `(−1)^l` and
//! rotated by `Q'`.
//!
//! # Kernel: half-period fold, interleaved tables
//!
//! For even `W`, column `i + W/2` has `λ − π`, so `cos(m(λ−π)) = (−1)^m cos(mλ)`
//! (same for `sin`): with `e_i = L_i + L_{i+W/2}` and `o_i = L_i − L_{i+W/2}`,
//!
//! ```text
//! C_m = Σ_{i<W/2} cos(m λ_i) · (e_i if m even, o_i if m odd)     (S_m alike)
//! ```
//!
//! — one add per pixel for the fold, then one FMA per pixel per `m` and
//! `cos`/`sin` instead of two (odd `W` runs unfolded: `e = o = L`). The row
//! is read as it lies in memory, interleaved RGB (no de-interleave, no
//! conversion): the tables hold each `cos(m λ_i)` three times
//! (`tab[3i + c]`), so float `k` of the row meets its column's value and
//! vector `q` of the row always holds channel pattern `q mod 3`; three
//! accumulators per (`m`, cos/sin) then each see one fixed pattern. Tables
//! are laid out per block of 16 columns (48 floats), `m`-major inside the
//! block, so one frame streams the image once and the tables
//! (`(n−1)·2·3·W/2` floats: 115 KB at order 5, 2400 columns) from L2.
//! All `m` of a row are done in one pass (AVX-512, orders ≤ 5: 27
//! accumulators in 32 registers) or in passes over groups of `m` (AVX2 and
//! portable: 2 per pass; the row stays in L1 between passes).
//!
//! # Accumulation
//!
//! Each f32 lane sums at most [`TERMS_PER_FLUSH`] = 32 terms
//! `(L_i ± L_{i+W/2}) · cos(m λ_i)` before it is added into an f64 lane
//! (then per row into f64 `C_m(j)`, `S_m(j)`): with `u = 2⁻²⁴` the error of
//! one lane is `≤ (32 + 3) u · Σ|terms| ≈ 2.1·10⁻⁶` of the lane's absolute
//! sum (32 additions, the fold, the table and the product), in the worst
//! case; the rounding errors of the ~10⁵ lanes of a 2400×1200 frame are
//! independent, and the measured error is ~10⁻⁸ of `L00` (tests). A float32
//! running sum over the frame loses 0.2–2 % instead.

use probelight_probe::mapping::{Equirect, Mapping};
use probelight_sh::linalg::{det, mat_mul};
use probelight_sh::{eval_basis, ShRotation};

use crate::lanes::{BasisConsts, Isa, MAX_SIMD_ORDER};
use crate::simd::{Simd, BLOCK, P8};
use crate::ProjectError;

/// Terms summed by one f32 lane before it is added into f64.
pub const TERMS_PER_FLUSH: usize = 32;

/// Precomputed tables of the separable projection.
#[derive(Debug, Clone)]
pub(crate) struct LatLongWeights {
    pub width: usize,
    /// Columns per folded half row (`W/2`; `W` when `W` is odd).
    half: usize,
    /// `W` is even: fold column `i` with `i + W/2`.
    fold: bool,
    /// Per block of 16 columns (48 floats), for `m = 1..n`: 48 × `cos(m λ_i)`
    /// then 48 × `sin(m λ_i)` (each value three times, once per channel),
    /// zero past `half`.
    table: Vec<f32>,
    /// `Ω_j P̄_lm(cos φ_j)` at `j·n² + l(l+1)+m` (`m >= 0` entries used).
    factors: Vec<f64>,
    pub tasks: Vec<std::ops::Range<usize>>,
    /// `Q` (or `−Q` for a reflection) as an SH rotation.
    rotation: ShRotation,
    /// `world_from_probe` is a reflection: negate odd bands before rotating.
    reflect: bool,
}

/// `probe_from_local`: columns are the local axes in probe coordinates,
/// `a = −Z_p`, `b = −X_p`, `c = +Y_p` (so `p = M·d_loc`).
const PROBE_FROM_LOCAL: [[f64; 3]; 3] = [[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]];

/// Rows per task: about 64 k pixels.
fn rows_per_task(width: usize) -> usize {
    ((1usize << 16) / width.max(1)).max(1)
}

impl LatLongWeights {
    pub(crate) fn new(e: &Equirect, order: usize) -> Result<Self, ProjectError> {
        let (width, height) = e.size();
        let fold = width % 2 == 0;
        let half = if fold { width / 2 } else { width };
        let blocks = (3 * half).div_ceil(BLOCK);
        let per_block = order.saturating_sub(1) * 2 * BLOCK;
        let mut table = vec![0.0f32; blocks * per_block];
        for (b, tb) in table.chunks_mut(per_block.max(1)).enumerate() {
            for f in 0..BLOCK {
                let i = (b * BLOCK + f) / 3;
                if i >= half {
                    break;
                }
                let lambda = -std::f64::consts::PI * (2.0 * (i as f64 + 0.5) / width as f64 - 1.0);
                for m in 1..order {
                    let (s, c) = (m as f64 * lambda).sin_cos();
                    tb[(m - 1) * 2 * BLOCK + f] = c as f32;
                    tb[(m - 1) * 2 * BLOCK + BLOCK + f] = s as f32;
                }
            }
        }
        let nc = order * order;
        let mut factors = vec![0.0f64; height * nc];
        for (j, f) in factors.chunks_mut(nc).enumerate() {
            let phi = std::f64::consts::PI * (j as f64 + 0.5) / height as f64;
            // at λ = 0 the m >= 0 entries are P̄_lm(cos φ)
            eval_basis(order, [phi.sin(), 0.0, phi.cos()], f);
            let w = e.solid_angle(0, j);
            f.iter_mut().for_each(|v| *v *= w);
        }
        let rpt = rows_per_task(width);
        let tasks = (0..height).step_by(rpt).map(|j| j..(j + rpt).min(height)).collect();
        let mut q = mat_mul(&e.world_from_probe(), &PROBE_FROM_LOCAL);
        let reflect = det(&q) < 0.0;
        if reflect {
            q.iter_mut().flatten().for_each(|v| *v = -*v);
        }
        let rotation = ShRotation::try_new(order, q)?;
        Ok(Self { width, half, fold, table, factors, tasks, rotation, reflect })
    }

    /// Local-frame coefficients → world coefficients (see the module docs).
    pub(crate) fn to_world(&self, coeffs: &mut [[f64; 3]]) {
        if self.reflect {
            for (i, c) in coeffs.iter_mut().enumerate() {
                if probelight_sh::band_of(i).0 % 2 == 1 {
                    c.iter_mut().for_each(|v| *v = -*v);
                }
            }
        }
        self.rotation.apply(coeffs);
    }
}

/// f64 lane accumulators of one row: `[m][cos, sin][channel phase]`.
type RowAcc<S> = [[[<S as Simd>::Acc64; 3]; 2]; MAX_SIMD_ORDER];

/// One block of 48 floats (16 columns) of a pass: `pa`, `pb` the row and
/// its partner half, `tb` the block's table (closures would not inherit the
/// caller's target features, so these are functions).
///
/// # Safety
/// `S`'s instruction set; 48 floats readable at `pa`, `pb`, and the block's
/// table at `tb`.
#[inline(always)]
unsafe fn block<S: Simd, const FOLD: bool, const CNT: usize, const FIRST: bool>(
    pa: *const f32,
    pb: *const f32,
    tb: *const f32,
    m0: usize,
    a32: &mut [[[S; 3]; 2]; CNT],
) {
    // SAFETY: see the function's contract.
    unsafe {
        for q in 0..BLOCK / S::LANES {
            let ph = q % 3;
            let x = S::load(pa.add(q * S::LANES));
            let (e, o) = if FOLD {
                let y = S::load(pb.add(q * S::LANES));
                (x.add(y), x.sub(y))
            } else {
                (x, x)
            };
            for k in 0..CNT {
                let v = if k % 2 == 0 { e } else { o };
                if FIRST && k == 0 {
                    a32[0][0][ph] = v.add(a32[0][0][ph]);
                    continue;
                }
                let tp = tb.add((m0 + k - 1) * 2 * BLOCK + q * S::LANES);
                a32[k][0][ph] = v.fma(S::load(tp), a32[k][0][ph]);
                a32[k][1][ph] = v.fma(S::load(tp.add(BLOCK)), a32[k][1][ph]);
            }
        }
    }
}

/// Adds the f32 accumulators of a pass into the row's f64 ones and clears them.
///
/// # Safety
/// `S`'s instruction set.
#[inline(always)]
unsafe fn flush<S: Simd, const CNT: usize>(a32: &mut [[[S; 3]; 2]; CNT], acc: &mut RowAcc<S>, m0: usize) {
    // SAFETY: see the function's contract.
    unsafe {
        for k in 0..CNT {
            for cs in 0..2 {
                for ph in 0..3 {
                    a32[k][cs][ph].add_to64(&mut acc[m0 + k][cs][ph]);
                    a32[k][cs][ph] = S::zero();
                }
            }
        }
    }
}

/// One pass over a row for `m = m0 .. m0 + CNT` (`m0` even; `FIRST`: `m0 = 0`,
/// whose sine sums vanish), adding into `acc`. `row` holds `3W` floats.
///
/// # Safety
/// The CPU supports `S`'s instruction set.
#[inline(always)]
unsafe fn pass<S: Simd, const N: usize, const FOLD: bool, const CNT: usize, const FIRST: bool>(
    t: &LatLongWeights,
    row: &[f32],
    m0: usize,
    acc: &mut RowAcc<S>,
) {
    debug_assert!(m0.is_multiple_of(2) && m0 + CNT <= N && row.len() == 3 * t.width);
    // blocks per flush: each block adds LANES / 16 terms to every lane
    let flush_blocks = TERMS_PER_FLUSH * S::LANES / 16;
    let n = 3 * t.half;
    let per_block = (N - 1) * 2 * BLOCK;
    let full = n / BLOCK;
    // SAFETY: `S`'s instruction set (caller). Block `b < full` reads floats
    // `b·48 .. b·48 + 48 ≤ n` of `row` (and of `row[n..]`, `2n = 3W`, when
    // folding); the table holds `ceil(n/48)` blocks. The tail block is
    // copied into zero-padded buffers.
    unsafe {
        let mut a32 = [[[S::zero(); 3]; 2]; CNT];
        let pa = row.as_ptr();
        let pb = if FOLD { pa.add(n) } else { pa };
        let tab = t.table.as_ptr();
        let mut b = 0;
        while b < full {
            let end = (b + flush_blocks).min(full);
            while b < end {
                block::<S, FOLD, CNT, FIRST>(pa.add(b * BLOCK), pb.add(b * BLOCK), tab.add(b * per_block), m0, &mut a32);
                b += 1;
            }
            flush::<S, CNT>(&mut a32, acc, m0);
        }
        if n > full * BLOCK {
            let r = n - full * BLOCK;
            let mut ta = [0.0f32; BLOCK];
            let mut tb = [0.0f32; BLOCK];
            ta[..r].copy_from_slice(&row[full * BLOCK..n]);
            if FOLD {
                tb[..r].copy_from_slice(&row[n + full * BLOCK..2 * n]);
            }
            block::<S, FOLD, CNT, FIRST>(ta.as_ptr(), tb.as_ptr(), tab.add(full * per_block), m0, &mut a32);
            flush::<S, CNT>(&mut a32, acc, m0);
        }
    }
}

/// The Fourier sums `C_m`, `S_m` (per channel) of one row of `3W` floats.
///
/// # Safety
/// The CPU supports `S`'s instruction set.
#[inline(always)]
unsafe fn row_sums<S: Simd, const N: usize, const FOLD: bool>(t: &LatLongWeights, row: &[f32]) -> ([[f64; 3]; N], [[f64; 3]; N]) {
    // SAFETY: forwarded from the caller.
    unsafe {
        let mut acc: RowAcc<S> = [[[S::zero64(); 3]; 2]; MAX_SIMD_ORDER];
        // m per pass: AVX-512 keeps all accumulators of orders <= 5 in its
        // 32 registers; 16-register ISAs do 2 m per pass
        let group = if S::LANES == 16 {
            if N <= 5 {
                N
            } else {
                4
            }
        } else {
            2
        };
        let mut m0 = 0;
        while m0 < N {
            let cnt = group.min(N - m0);
            match (cnt, m0 == 0) {
                (1, true) => pass::<S, N, FOLD, 1, true>(t, row, m0, &mut acc),
                (2, true) => pass::<S, N, FOLD, 2, true>(t, row, m0, &mut acc),
                (3, true) => pass::<S, N, FOLD, 3, true>(t, row, m0, &mut acc),
                (4, true) => pass::<S, N, FOLD, 4, true>(t, row, m0, &mut acc),
                (5, true) => pass::<S, N, FOLD, 5, true>(t, row, m0, &mut acc),
                (1, false) => pass::<S, N, FOLD, 1, false>(t, row, m0, &mut acc),
                (2, false) => pass::<S, N, FOLD, 2, false>(t, row, m0, &mut acc),
                (3, false) => pass::<S, N, FOLD, 3, false>(t, row, m0, &mut acc),
                (4, false) => pass::<S, N, FOLD, 4, false>(t, row, m0, &mut acc),
                _ => unreachable!("pass group {cnt}"),
            }
            m0 += cnt;
        }
        // lane i of phase ph holds floats k ≡ ph·LANES + i (mod 3): channel k mod 3
        let mut sums = [[[0.0f64; 3]; 2]; N];
        let mut lanes = [0.0f64; 16];
        for m in 0..N {
            for cs in 0..2 {
                for ph in 0..3 {
                    S::store64(&acc[m][cs][ph], &mut lanes);
                    for (i, v) in lanes[..S::LANES].iter().enumerate() {
                        sums[m][cs][(ph * S::LANES + i) % 3] += v;
                    }
                }
            }
        }
        (std::array::from_fn(|m| sums[m][0]), std::array::from_fn(|m| sums[m][1]))
    }
}

/// One task of the separable path: rows `rows`, local-frame coefficients
/// into `out` (overwritten).
///
/// # Safety
/// The CPU supports `S`'s instruction set.
#[inline(always)]
unsafe fn task<S: Simd, const N: usize>(t: &LatLongWeights, rows: std::ops::Range<usize>, pixels: &[[f32; 3]], out: &mut [[f64; 3]]) {
    out.fill([0.0; 3]);
    let nc = N * N;
    for j in rows {
        let row = pixels[j * t.width..(j + 1) * t.width].as_flattened();
        // SAFETY: forwarded from the caller.
        let (cm, sm) = unsafe {
            if t.fold {
                row_sums::<S, N, true>(t, row)
            } else {
                row_sums::<S, N, false>(t, row)
            }
        };
        add_row(&t.factors[j * nc..(j + 1) * nc], &cm, &sm, out);
    }
}

/// Adds one row's contribution `Ω_j P̄_lm(cos φ_j) · (C_m, S_m)` to the
/// local-frame coefficients (see the module docs).
#[inline(always)]
fn add_row<const N: usize>(factors: &[f64], cm: &[[f64; 3]; N], sm: &[[f64; 3]; N], out: &mut [[f64; 3]]) {
    for m in 0..N {
        for l in m..N {
            let base = l * (l + 1);
            let w = factors[base + m];
            for ch in 0..3 {
                out[base + m][ch] += w * cm[m][ch];
                if m > 0 {
                    out[base - m][ch] += w * sm[m][ch];
                }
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
    pub(super) unsafe fn task_avx2<const N: usize>(
        t: &LatLongWeights,
        rows: std::ops::Range<usize>,
        pixels: &[[f32; 3]],
        out: &mut [[f64; 3]],
    ) {
        // SAFETY: forwarded from the caller.
        unsafe { task::<__m256, N>(t, rows, pixels, out) }
    }

    /// # Safety
    /// The CPU supports AVX-512F, AVX2 and FMA.
    #[target_feature(enable = "avx512f,avx2,fma")]
    pub(super) unsafe fn task_avx512<const N: usize>(
        t: &LatLongWeights,
        rows: std::ops::Range<usize>,
        pixels: &[[f32; 3]],
        out: &mut [[f64; 3]],
    ) {
        // SAFETY: forwarded from the caller.
        unsafe { task::<__m512, N>(t, rows, pixels, out) }
    }
}

/// One task of the separable path on instruction set `isa` (local-frame
/// coefficients of rows `rows` into `out`). `_k` is unused (uniform kernel
/// signature).
pub(crate) fn latlong_task<const N: usize, const NC: usize>(
    isa: Isa,
    _k: &BasisConsts,
    t: &LatLongWeights,
    rows: std::ops::Range<usize>,
    pixels: &[[f32; 3]],
    out: &mut [[f64; 3]],
) {
    match isa {
        // SAFETY: `Isa::Avx512`/`Isa::Avx2` are only selected when
        // `Isa::is_supported` holds (detection or `set_isa`).
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { x86::task_avx512::<N>(t, rows, pixels, out) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::task_avx2::<N>(t, rows, pixels, out) },
        // SAFETY: the portable vector needs no instruction set.
        _ => unsafe { task::<P8, N>(t, rows, pixels, out) },
    }
}
