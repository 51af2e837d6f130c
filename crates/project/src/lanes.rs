//! The f32 SIMD building blocks: lane vectors, the SH basis evaluated on 8
//! directions at once, and run-time instruction-set dispatch.
//!
//! The kernels themselves are written once over [`Simd`] (a portable
//! 8-lane array, AVX2 `__m256`, AVX-512 `__m512`) and compiled per
//! instruction set inside `#[target_feature]` wrappers, picked once at run
//! time ([`Isa::detect`]): LLVM's auto-vectoriser turned plain array loops
//! into gathers and scalar code (12–50 Mpix/s), hence explicit vectors.

/// Largest order with a SIMD kernel; higher orders use the f64 fallback.
pub const MAX_SIMD_ORDER: usize = 8;

/// Instruction set the kernels run with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Isa {
    /// Baseline code (SSE2 on x86-64; whatever the target has elsewhere).
    Portable,
    /// AVX2 + FMA (x86-64 only).
    Avx2,
    /// AVX-512 F/VL + AVX2 + FMA (x86-64 only).
    Avx512,
}

impl Isa {
    /// The best instruction set of this CPU.
    pub fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512vl")
                && std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                return Isa::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                return Isa::Avx2;
            }
        }
        Isa::Portable
    }

    /// Whether this CPU can run code for `self`.
    pub fn is_supported(self) -> bool {
        match self {
            Isa::Portable => true,
            Isa::Avx2 => matches!(Isa::detect(), Isa::Avx2 | Isa::Avx512),
            Isa::Avx512 => Isa::detect() == Isa::Avx512,
        }
    }
}

use crate::simd::Simd;

/// Recurrence constants of the normalised associated Legendre factors
/// `P̄_lm = N_lm Q_l^m(z)` (`Q_l^m = P_l^m / sin^m θ`, `N_l0 = K_l0`,
/// `N_lm = √2 K_lm`), indexed by `l(l+1)+m`, `m >= 0`:
///
/// ```text
/// P̄_mm     = N_mm (2m−1)!!                               (diag)
/// P̄_lm     = a_lm z P̄_{l−1,m} − b_lm P̄_{l−2,m}           (l > m)
/// a_lm     = (2l−1)/(l−m) · N_lm / N_{l−1,m}
/// b_lm     = (l+m−1)/(l−m) · N_lm / N_{l−2,m}              (0 for l = m+1)
/// Y_l0 = P̄_l0,  Y_lm = P̄_lm Re((x+iy)^m),  Y_l−m = P̄_lm Im((x+iy)^m)
/// ```
///
/// the recurrence of [`probelight_sh::eval_basis_recurrence`] with the
/// normalisation folded into the constants (computed in f64, rounded once).
#[derive(Debug, Clone)]
pub(crate) struct BasisConsts {
    diag: [f32; MAX_SIMD_ORDER],
    a: [f32; MAX_SIMD_ORDER * MAX_SIMD_ORDER],
    b: [f32; MAX_SIMD_ORDER * MAX_SIMD_ORDER],
}

impl BasisConsts {
    pub(crate) fn new() -> Self {
        use probelight_sh::basis::norm_k;
        let n = |l: usize, m: usize| {
            if m == 0 {
                norm_k(l, 0)
            } else {
                std::f64::consts::SQRT_2 * norm_k(l, m)
            }
        };
        let mut k =
            Self { diag: [0.0; MAX_SIMD_ORDER], a: [0.0; MAX_SIMD_ORDER * MAX_SIMD_ORDER], b: [0.0; MAX_SIMD_ORDER * MAX_SIMD_ORDER] };
        let mut dfact = 1.0f64; // (2m−1)!!
        for m in 0..MAX_SIMD_ORDER {
            if m > 0 {
                dfact *= (2 * m - 1) as f64;
            }
            k.diag[m] = (n(m, m) * dfact) as f32;
            for l in m + 1..MAX_SIMD_ORDER {
                let i = l * (l + 1) + m;
                let (lf, mf) = (l as f64, m as f64);
                k.a[i] = ((2.0 * lf - 1.0) / (lf - mf) * n(l, m) / n(l - 1, m)) as f32;
                if l >= m + 2 {
                    k.b[i] = ((lf + mf - 1.0) / (lf - mf) * n(l, m) / n(l - 2, m)) as f32;
                }
            }
        }
        k
    }
}

/// All `N²` basis functions at `S::LANES` unit directions (`x`, `y`, `z`
/// lanes) into `out` (`NC = N²`). See [`BasisConsts`] for the recurrence;
/// `(c, s) = (Re, Im)(x + iy)^m` by complex multiplication.
///
/// # Safety
/// The CPU supports `S`'s instruction set.
#[inline(always)]
pub(crate) unsafe fn basis<S: Simd, const N: usize, const NC: usize>(k: &BasisConsts, x: S, y: S, z: S, out: &mut [S; NC]) {
    debug_assert_eq!(N * N, NC);
    // SAFETY: forwarded from the caller.
    unsafe {
        let mut c = S::splat(1.0);
        let mut s = S::zero();
        for m in 0..N {
            if m > 0 {
                let nc = c.fms(x, s.mul(y));
                let ns = c.fma(y, s.mul(x));
                c = nc;
                s = ns;
            }
            let mut p2 = S::zero();
            let mut p1 = S::splat(k.diag[m]);
            for l in m..N {
                if l > m {
                    let idx = l * (l + 1) + m;
                    let p = S::splat(k.a[idx]).mul(z).fms(p1, S::splat(k.b[idx]).mul(p2));
                    p2 = p1;
                    p1 = p;
                }
                let base = l * (l + 1);
                if m == 0 {
                    out[base] = p1;
                } else {
                    out[base + m] = p1.mul(c);
                    out[base - m] = p1.mul(s);
                }
            }
        }
    }
}

/// Calls `$f::<N, N²>(args…)` for a run-time `order` in `1 ..= 8`.
macro_rules! dispatch_order {
    ($order:expr, $f:ident ( $($arg:expr),* $(,)? )) => {
        match $order {
            1 => $f::<1, 1>($($arg),*),
            2 => $f::<2, 4>($($arg),*),
            3 => $f::<3, 9>($($arg),*),
            4 => $f::<4, 16>($($arg),*),
            5 => $f::<5, 25>($($arg),*),
            6 => $f::<6, 36>($($arg),*),
            7 => $f::<7, 49>($($arg),*),
            8 => $f::<8, 64>($($arg),*),
            o => unreachable!("no SIMD kernel for order {o}"),
        }
    };
}
pub(crate) use dispatch_order;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::P8;

    #[test]
    fn lane_basis_matches_f64_recurrence() {
        // f32 recurrence vs the f64 reference: |error| ≤ 2e-6 · max|Y_l|
        // (a few dozen f32 roundings of values ≤ ~1.3 at order 8).
        let k = BasisConsts::new();
        let mut s = 1u64;
        let mut rnd = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut dirs = [[0.0f64; 3]; 8];
        for d in dirs.iter_mut() {
            let v = [rnd(), rnd(), rnd()];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            *d = [v[0] / n, v[1] / n, v[2] / n];
        }
        dirs[0] = [0.0, 0.0, 1.0];
        dirs[1] = [0.0, 0.0, -1.0];
        let lane = |c: usize| P8(std::array::from_fn(|i| dirs[i][c] as f32));
        let mut v = [P8([0.0; 8]); 64];
        // SAFETY: the portable vector needs no instruction set.
        unsafe { basis::<P8, 8, 64>(&k, lane(0), lane(1), lane(2), &mut v) };
        let out: Vec<[f32; 8]> = v.iter().map(|p| p.0).collect();
        let mut r = [0.0f64; 64];
        for (i, d) in dirs.iter().enumerate() {
            let d32 = [d[0] as f32 as f64, d[1] as f32 as f64, d[2] as f32 as f64];
            probelight_sh::eval_basis_recurrence(8, d32, &mut r);
            for c in 0..64 {
                assert!((out[c][i] as f64 - r[c]).abs() < 2e-6, "coeff {c} lane {i}: {} vs {}", out[c][i], r[c]);
            }
        }
    }
}
