//! Unshadowed diffuse transfer in closed form, and its Monte Carlo reference.
//!
//! With no visibility term the transfer of a vertex with unit normal `n`,
//!
//! ```text
//! T_lm(n) = ∫_S² max(0, n·ω) · Y_lm(ω) dω ,
//! ```
//!
//! is the SH projection of the clamped cosine lobe about `n`. That lobe is
//! zonal: about +Z its coefficients are `z_l δ_m0` with
//! `z_l = 2π K_l0 ∫_0^1 t P_l(t) dt` ([`probelight_sh::clamped_cosine_zonal`]),
//! and the addition theorem rotates it to `n`:
//!
//! ```text
//! T_lm(n) = sqrt(4π/(2l+1)) · z_l · Y_lm(n) = A_l · Y_lm(n)
//! ```
//!
//! where `A_l = sqrt(4π/(2l+1)) z_l` are Ramamoorthi & Hanrahan's
//! clamped-cosine factors (*An Efficient Representation for Irradiance
//! Environment Maps*, SIGGRAPH 2001, eqs. 7–9: `A_0 = π`, `A_1 = 2π/3`,
//! `A_2 = π/4`, odd `l > 1` zero). Hence `T_00 = π·Y_00 = √π/2` for every
//! normal and `T_1m = √(π/3) · (y, z, x)_m`. This is exact: no samples, no
//! noise (the Monte Carlo bake this replaces carried ±0.7 % of noise in
//! `T_00` at 1024 stratified samples).
//!
//! [`unshadowed_monte_carlo`] is the slow reference beside it: the bake's
//! estimator with `V = 1`, summed in the same order, with the standard error
//! of the mean, for statistical tests of the closed form.

use probelight_sh::linalg::dot;
use probelight_sh::{clamped_cosine_zonal, num_coeffs, zonal_rotated};

use crate::sampling::SphereSamples;

/// Closed-form unshadowed transfer `T_j(n)`, `j = 0 .. order²`, of a unit
/// normal `n` (module docs): [`zonal_rotated`] of the clamped cosine's
/// zonal coefficients. `n` must be unit length (the scene's normals are);
/// it is not renormalised.
///
/// This is the one definition used by the bake ([`crate::bake()`], kind
/// unshadowed) and by the renderer's shadow catcher (the ground plane's
/// unshadowed irradiance).
pub fn unshadowed_transfer(order: usize, n: [f64; 3]) -> Vec<f64> {
    zonal_rotated(order, &clamped_cosine_zonal(order), n)
}

/// A Monte Carlo estimate with its standard error.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// Estimated coefficients `T̂_j = (4π/N) Σ_s max(0, n·ω_s) Y_j(ω_s)`.
    pub mean: Vec<f64>,
    /// Standard error of each coefficient for independent uniform samples:
    /// `σ_j = sqrt(Var_s[4π max(0, n·ω_s) Y_j(ω_s)] / N)` (sample variance,
    /// `N − 1` in the denominator). For the stratified and Hammersley sets
    /// the actual error is smaller (stratification with one sample per
    /// equal-area cell never increases the variance of the mean: Veach's
    /// thesis, 1997, §2.7.1), so `σ_j` is a conservative yardstick.
    pub std_error: Vec<f64>,
}

/// The slow reference of [`unshadowed_transfer`]: the bake's Monte Carlo
/// estimator with visibility 1 over `samples` (same sums in the same order
/// as the shadowed bake, so a vertex that no ray can hit gets bit-identical
/// shadowed transfer, as f32).
pub fn unshadowed_monte_carlo(samples: &SphereSamples, n: [f64; 3]) -> Estimate {
    let nc = num_coeffs(samples.order);
    let w = samples.weight();
    let mut acc = vec![0.0f64; nc];
    let mut sq = vec![0.0f64; nc];
    for (s, d) in samples.dirs.iter().enumerate() {
        let c = dot(n, *d);
        if c > 0.0 {
            for ((a, q), yj) in acc.iter_mut().zip(sq.iter_mut()).zip(samples.basis(s)) {
                *a += c * yj;
                *q += (c * yj) * (c * yj);
            }
        }
    }
    let count = samples.len() as f64;
    let mean: Vec<f64> = acc.iter().map(|a| a * w).collect();
    // f_s = 4π c Y: Var = (Σ f² − N·mean²)/(N − 1), standard error sqrt(Var/N)
    let four_pi = 4.0 * std::f64::consts::PI;
    let std_error = sq
        .iter()
        .zip(&mean)
        .map(|(q, m)| {
            let var = ((four_pi * four_pi * q - count * m * m) / (count - 1.0).max(1.0)).max(0.0);
            (var / count).sqrt()
        })
        .collect();
    Estimate { mean, std_error }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::SamplePattern;
    use probelight_sh::rotation::axis_angle;
    use probelight_sh::{eval_basis, ShRotation};
    use std::f64::consts::PI;

    fn normals() -> Vec<[f64; 3]> {
        let s = 1.0 / 3f64.sqrt();
        vec![[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.48, -0.6, 0.64], [s, -s, s], [-0.6, 0.0, -0.8]]
    }

    #[test]
    fn low_bands_match_the_analytic_values() {
        // T_00 = π Y_00 = √π/2 for every normal; T_1m = A_1 Y_1m(n) with
        // A_1 = 2π/3, Y_1m = √(3/4π)(y, z, x), i.e. √(π/3)(y, z, x); band 3
        // vanishes (A_3 = 0); T_2,0 = (π/4) Y_20(n). Rounding only: 1e-14.
        for n in normals() {
            let t = unshadowed_transfer(4, n);
            assert!((t[0] - PI.sqrt() / 2.0).abs() < 1e-14, "n {n:?}: T00 {}", t[0]);
            let k = (PI / 3.0).sqrt();
            for (j, c) in [(1, n[1]), (2, n[2]), (3, n[0])] {
                assert!((t[j] - k * c).abs() < 1e-14, "n {n:?} j {j}: {} vs {}", t[j], k * c);
            }
            let y20 = 0.25 * (5.0 / PI).sqrt() * (3.0 * n[2] * n[2] - 1.0);
            assert!((t[6] - PI / 4.0 * y20).abs() < 1e-14);
            assert!(t[9..16].iter().all(|v| v.abs() < 1e-15), "odd band 3: {:?}", &t[9..16]);
        }
    }

    #[test]
    fn closed_form_agrees_with_monte_carlo_within_its_standard_error() {
        // 4·10⁴ stratified samples (and Hammersley), order 6, 7 normals:
        // |closed − MC| ≤ 5σ_j + 1e-6 for all 36 coefficients. σ_j is the
        // iid standard error, an upper bound for these sets (see
        // `Estimate::std_error`); at 5σ an iid estimator would fail one of
        // the 2·7·36 comparisons with probability ~3e-4 (these sets err by
        // at most 0.1σ, measured). σ is ≈ 0.01 here, while a convention
        // slip (axis, π, band scale, sign) errs by > 0.2.
        // The 1e-6 floor covers coefficients whose integrand is zero (σ = 0).
        let order = 6;
        for pattern in [SamplePattern::Stratified, SamplePattern::Hammersley] {
            let samples = SphereSamples::new(pattern, 40_000, 11, order);
            for n in normals() {
                let exact = unshadowed_transfer(order, n);
                let mc = unshadowed_monte_carlo(&samples, n);
                for (j, (&e, (&m, &s))) in exact.iter().zip(mc.mean.iter().zip(&mc.std_error)).enumerate() {
                    assert!(s < 0.02, "σ {s}");
                    assert!((e - m).abs() <= 5.0 * s + 1e-6, "{pattern:?} n {n:?} j {j}: closed {e} vs MC {m} ± {s}");
                }
            }
        }
    }

    #[test]
    fn rotation_equivariant() {
        // T(R n) = D(R) T(n): the closed form rotated by the SH rotation of
        // R (ShRotation, independent code: Ivanic–Ruedenberg recurrences)
        // equals the closed form at the rotated normal. Rounding: 1e-13.
        let order = 8;
        let rots = [axis_angle([0.0, 1.0, 0.0], 0.7), axis_angle([0.6, 0.0, 0.8], -2.1), axis_angle([1.0 / 3f64.sqrt(); 3], 2.5)];
        for r in rots {
            for n in normals() {
                let rn = [0, 1, 2].map(|i| r[i][0] * n[0] + r[i][1] * n[1] + r[i][2] * n[2]);
                let mut t = unshadowed_transfer(order, n);
                ShRotation::new(order, r).apply_scalar(&mut t);
                let direct = unshadowed_transfer(order, rn);
                for j in 0..num_coeffs(order) {
                    assert!((t[j] - direct[j]).abs() < 1e-13, "j {j}: {} vs {}", t[j], direct[j]);
                }
            }
        }
    }

    #[test]
    fn equals_a_l_times_the_basis() {
        // The A_l form of R&H 2001 eq. 7–9 (independent of z_l): 1e-14.
        let order = 8;
        let a = probelight_sh::clamped_cosine_factors(order);
        for n in normals() {
            let mut y = vec![0.0; num_coeffs(order)];
            eval_basis(order, n, &mut y);
            let t = unshadowed_transfer(order, n);
            for j in 0..num_coeffs(order) {
                let l = probelight_sh::band_of(j).0;
                assert!((t[j] - a[l] * y[j]).abs() < 1e-14);
            }
        }
    }
}
