//! Convolution of SH radiance with zonal (rotationally symmetric) kernels:
//! clamped cosine (irradiance) and general zonal lobes.
//!
//! # Funk–Hecke
//!
//! A zonal kernel `h(n·ω)` has SH coefficients only at `m = 0`,
//! `z_l = ∫ h(ω_z) Y_l0(ω) dω = 2π K_l0 ∫_{-1}^{1} h(t) P_l(t) dt`. Its
//! convolution with a function `L` on the sphere,
//!
//! ```text
//! (L ∗ h)(n) = ∫ L(ω) h(n·ω) dω  =  Σ_lm  sqrt(4π/(2l+1)) · z_l · L_lm · Y_lm(n)
//! ```
//!
//! (Funk–Hecke theorem; Driscoll & Healy 1994, Theorem 1; Sloan, *Stupid
//! Spherical Harmonics Tricks*, GDC 2008, §"Convolution"). The factor
//! `sqrt(4π/(2l+1)) z_l` multiplies every `m` of band `l`.
//!
//! # Irradiance
//!
//! With `h(t) = max(0, t)` (clamped cosine, Lambert), the convolution is the
//! irradiance `E(n) = ∫ L(ω) max(0, n·ω) dω` and the per-band factors are
//! (Ramamoorthi & Hanrahan, *An Efficient Representation for Irradiance
//! Environment Maps*, SIGGRAPH 2001, eq. 8–9):
//!
//! ```text
//! A_0 = π,   A_1 = 2π/3,   A_l = 0 for odd l > 1,
//! A_l = 2π (−1)^(l/2 − 1) / ((l+2)(l−1)) · l! / (2^l ((l/2)!)²)   for even l
//! ```
//! (`A_2 = π/4`, `A_4 = −π/24`, `A_6 = π/64`). Diffuse exitance is
//! `ρ/π · E` for albedo `ρ`. The odd bands `l > 1` vanish exactly, the even
//! ones decay as `l^(-5/2)`, so order 3 (9 coefficients) already captures
//! irradiance to within a few percent for typical lighting (Ramamoorthi &
//! Hanrahan 2001, §3).

use std::f64::consts::PI;

use crate::{eval_basis, num_coeffs, IrradianceSh, RadianceSh};

/// The clamped-cosine factors `A_l`, `l = 0 ..order` (module docs; R&H 2001
/// eq. 8–9). `l!/(2^l ((l/2)!)²) = Π_{k=1}^{l/2} (2k−1)/(2k)` is computed as
/// that product, which is exact in floating point up to rounding and never
/// overflows.
pub fn clamped_cosine_factors(order: usize) -> Vec<f64> {
    (0..order)
        .map(|l| match l {
            0 => PI,
            1 => 2.0 * PI / 3.0,
            _ if l % 2 == 1 => 0.0,
            _ => {
                let half = l / 2;
                let central: f64 = (1..=half).map(|k| (2 * k - 1) as f64 / (2 * k) as f64).product();
                let sign = if half % 2 == 1 { 1.0 } else { -1.0 }; // (−1)^(l/2 − 1)
                2.0 * PI * sign / (((l + 2) * (l - 1)) as f64) * central
            }
        })
        .collect()
}

/// The Funk–Hecke factor `sqrt(4π/(2l+1))` of band `l`.
#[inline]
pub fn funk_hecke_scale(l: usize) -> f64 {
    (4.0 * PI / (2 * l + 1) as f64).sqrt()
}

/// Zonal SH coefficients `z_l = ∫ max(0, ω_z) Y_l0(ω) dω` of the clamped
/// cosine lobe around +Z, `l = 0 .. order`: `z_l = A_l · sqrt((2l+1)/(4π))`
/// (`z_0 = √π/2`, `z_1 = √(π/3)`, `z_2 = √(5π)/8`). Rotated to a normal `n`
/// ([`zonal_rotated`]) these are the unshadowed diffuse transfer
/// coefficients `T_lm = sqrt(4π/(2l+1)) z_l Y_lm(n)`.
pub fn clamped_cosine_zonal(order: usize) -> Vec<f64> {
    clamped_cosine_factors(order).iter().enumerate().map(|(l, a)| a / funk_hecke_scale(l)).collect()
}

/// Irradiance coefficients `E_lm = A_l · L_lm`: `E(n) = Σ E_lm Y_lm(n)`
/// is `∫ L(ω) max(0, n·ω) dω` for the band-limited `L` (module docs).
pub fn irradiance(radiance: &RadianceSh) -> IrradianceSh {
    let a = clamped_cosine_factors(radiance.order());
    let coeffs = scale_bands(radiance.coeffs(), |l| a[l]);
    IrradianceSh::from_convolved(radiance.order(), coeffs).expect("same order as the input")
}

/// Convolution with a zonal kernel given by its zonal coefficients `zonal[l]`
/// (`z_l` of the kernel about +Z, as [`clamped_cosine_zonal`] returns):
/// `(L ∗ h)_lm = sqrt(4π/(2l+1)) · z_l · L_lm`. Bands `l >= zonal.len()`
/// are zero in the result (the kernel has no energy there).
pub fn convolve_zonal(radiance: &RadianceSh, zonal: &[f64]) -> RadianceSh {
    let coeffs = scale_bands(radiance.coeffs(), |l| zonal.get(l).map_or(0.0, |z| funk_hecke_scale(l) * z));
    RadianceSh::from_vec(coeffs).expect("same length as the input")
}

/// SH coefficients (`order²` values, one channel) of the zonal function
/// `h(axis·ω)` whose coefficients about +Z are `zonal` (addition theorem):
/// `c_lm = sqrt(4π/(2l+1)) · z_l · Y_lm(axis)`, `axis` unit length. Bands
/// beyond `zonal.len()` are zero.
pub fn zonal_rotated(order: usize, zonal: &[f64], axis: [f64; 3]) -> Vec<f64> {
    let mut y = vec![0.0; num_coeffs(order)];
    eval_basis(order, axis, &mut y);
    for l in 0..order {
        let s = zonal.get(l).map_or(0.0, |z| funk_hecke_scale(l) * z);
        y[l * l..(l + 1) * (l + 1)].iter_mut().for_each(|v| *v *= s);
    }
    y
}

/// Multiplies band `l` of `c` by `factor(l)`.
pub(crate) fn scale_bands(c: &[[f64; 3]], factor: impl Fn(usize) -> f64) -> Vec<[f64; 3]> {
    c.iter()
        .enumerate()
        .map(|(i, v)| {
            let f = factor(crate::band_of(i).0);
            [v[0] * f, v[1] * f, v[2] * f]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::{dot, tangent_frame};
    use crate::quadrature::{gauss_legendre, SphereQuadrature};
    use crate::rotation::ShRotation;
    use crate::test_util::{project, Rng};

    /// `2π ∫_a^1 h(t) Y_l0(t) dt` by an `n`-point Gauss–Legendre rule on [a, 1].
    fn zonal_by_quadrature(order: usize, lower: f64, n: usize, h: impl Fn(f64) -> f64) -> Vec<f64> {
        let (x, w) = gauss_legendre(n);
        let mut z = vec![0.0; order];
        let mut y = vec![0.0; num_coeffs(order)];
        for (x, w) in x.iter().zip(&w) {
            let t = lower + (x + 1.0) * 0.5 * (1.0 - lower);
            let wt = w * 0.5 * (1.0 - lower);
            eval_basis(order, [(1.0 - t * t).sqrt(), 0.0, t], &mut y);
            for l in 0..order {
                z[l] += 2.0 * PI * wt * h(t) * y[l * (l + 1)];
            }
        }
        z
    }

    /// `∫ L(ω) max(0, n·ω) dω` over the hemisphere around `n` by
    /// Gauss–Legendre in `cos θ ∈ [0, 1]` × uniform φ (`n_t` × `n_p` nodes).
    fn brute_irradiance(n: [f64; 3], n_t: usize, n_p: usize, l: impl Fn([f64; 3]) -> [f64; 3]) -> [f64; 3] {
        let [t, b] = tangent_frame(n);
        let nn = n;
        let (x, w) = gauss_legendre(n_t);
        let mut e = [0.0; 3];
        for (x, w) in x.iter().zip(&w) {
            let c = (x + 1.0) * 0.5;
            let s = (1.0 - c * c).sqrt();
            for j in 0..n_p {
                let (sp, cp) = ((j as f64 + 0.5) * 2.0 * PI / n_p as f64).sin_cos();
                let d = [0, 1, 2].map(|k| s * cp * t[k] + s * sp * b[k] + c * nn[k]);
                let v = l(d);
                for k in 0..3 {
                    e[k] += 0.5 * w * 2.0 * PI / n_p as f64 * c * v[k];
                }
            }
        }
        e
    }

    fn normals() -> Vec<[f64; 3]> {
        let s = 1.0 / 3f64.sqrt();
        vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [s, -s, s], [0.6, 0.0, -0.8]]
    }

    #[test]
    fn a_l_matches_direct_integration() {
        // z_l = 2π ∫_0^1 t Y_l0(t) dt is a polynomial integral on [0, 1]:
        // Gauss–Legendre with 16 nodes is exact up to degree 31 > l + 1, so
        // the closed form must agree to rounding (1e-13).
        let order = 16;
        let direct = zonal_by_quadrature(order, 0.0, 16, |t| t);
        let closed = clamped_cosine_zonal(order);
        for l in 0..order {
            assert!((direct[l] - closed[l]).abs() < 1e-13, "l {l}: {} vs {}", direct[l], closed[l]);
        }
        let a = clamped_cosine_factors(7);
        let expect = [PI, 2.0 * PI / 3.0, PI / 4.0, 0.0, -PI / 24.0, 0.0, PI / 64.0];
        for l in 0..7 {
            assert!((a[l] - expect[l]).abs() < 1e-15, "A_{l} = {}", a[l]);
        }
    }

    #[test]
    fn white_furnace() {
        // L = 1: L00 = 2√π and E(n) = ∫_hemisphere cos = π exactly for
        // every normal and every order (higher bands are zero): 1e-14.
        for order in 1..=8 {
            let mut l = RadianceSh::zeros(order);
            l.coeffs_mut()[0] = [2.0 * PI.sqrt(); 3];
            let e = irradiance(&l);
            for n in normals() {
                for v in e.eval(n) {
                    assert!((v - PI).abs() < 1e-14, "order {order} n {n:?}: {v}");
                }
            }
        }
    }

    #[test]
    fn irradiance_of_band_limited_radiance_is_exact() {
        // For band-limited L (random, order 5), L(ω)(n·ω) is a polynomial on
        // the hemisphere: 8 × 16 nodes integrate it exactly, and the SH
        // irradiance is exact too (A_l for l < order suffices). 1e-12.
        let mut rng = Rng::new(3);
        let order = 5;
        let c: Vec<[f64; 3]> = (0..num_coeffs(order)).map(|_| [rng.next() - 0.3, rng.next() - 0.3, rng.next() - 0.3]).collect();
        let l = RadianceSh::from_vec(c).unwrap();
        let e = irradiance(&l);
        for n in normals() {
            let brute = brute_irradiance(n, 8, 16, |d| l.eval(d));
            let sh = e.eval(n);
            for k in 0..3 {
                assert!((brute[k] - sh[k]).abs() < 1e-12, "n {n:?}: {brute:?} vs {sh:?}");
            }
        }
    }

    #[test]
    fn irradiance_of_smooth_lobe_environment() {
        // L(ω) = exp(4 (d·ω) − 4) per channel with different lobe axes d
        // (an analytic, not band-limited sky). Its SH coefficients fall as
        // I_l(4)/I_0(4) (~1e-6 at l = 12), so order 12 projected with a
        // degree-60 rule (aliasing ~1e-15) and convolved must match the
        // brute-force hemisphere integral (smooth integrand: 40 × 80 nodes
        // converge to ~1e-14). The error left is the first dropped band,
        // |A_12 L_12,m Y_12,m| ≈ 0.009 · 1e-6: absolute 1e-7, for E between
        // 0.0065 (facing away) and ~1.2 (facing the lobe).
        let axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.48, -0.6, 0.64]];
        let env = |w: [f64; 3]| axes.map(|d| (4.0 * (d[0] * w[0] + d[1] * w[1] + d[2] * w[2]) - 4.0).exp());
        let order = 12;
        let l = RadianceSh::from_vec(project(order, &SphereQuadrature::for_degree(60), env)).unwrap();
        let e = irradiance(&l);
        for n in normals() {
            let brute = brute_irradiance(n, 40, 80, env);
            let sh = e.eval(n);
            for k in 0..3 {
                let err = (brute[k] - sh[k]).abs();
                assert!(err < 1e-7, "n {n:?} channel {k}: {} vs {} (error {err:e})", brute[k], sh[k]);
            }
        }
    }

    #[test]
    fn zonal_convolution_matches_brute_force() {
        // Kernel h(t) = t³ − 0.5 t (band-limited: bands 1 and 3). Its z_l by
        // exact 1D quadrature; g(n) = ∫ L(ω) h(n·ω) dω by the exact sphere
        // rule for degree order−1+3. 1e-12.
        let h = |t: f64| t * t * t - 0.5 * t;
        let order = 6;
        let zonal = zonal_by_quadrature(order, -1.0, 8, h);
        let mut rng = Rng::new(5);
        let c: Vec<[f64; 3]> = (0..num_coeffs(order)).map(|_| [rng.next() - 0.5, rng.next(), 0.1]).collect();
        let l = RadianceSh::from_vec(c).unwrap();
        let g = convolve_zonal(&l, &zonal);
        let q = SphereQuadrature::for_degree(order - 1 + 3);
        for n in normals() {
            let mut brute = [0.0; 3];
            for (d, w) in q.iter() {
                let v = l.eval(d);
                let k = h(dot(n, d));
                for c in 0..3 {
                    brute[c] += w * k * v[c];
                }
            }
            let sh = g.eval(n);
            for c in 0..3 {
                assert!((brute[c] - sh[c]).abs() < 1e-12, "n {n:?}: {brute:?} vs {sh:?}");
            }
        }
        // a kernel shorter than the order zeroes the missing bands
        let short = convolve_zonal(&l, &zonal[..2]);
        assert!(short.coeffs()[4..].iter().all(|v| *v == [0.0; 3]));
    }

    #[test]
    fn rotated_zonal_equals_sh_rotation() {
        // The addition-theorem coefficients of the clamped cosine about n
        // must equal the +Z zonal vector rotated by any rotation taking +Z
        // to n (ShRotation, independent code). Rounding only: 1e-13.
        let order = 8;
        let z = clamped_cosine_zonal(order);
        let mut rng = Rng::new(9);
        for _ in 0..5 {
            let r = rng.rotation();
            let n = [r[0][2], r[1][2], r[2][2]]; // r · (0, 0, 1)
            let mut c = zonal_rotated(order, &z, [0.0, 0.0, 1.0]);
            for l in 0..order {
                // about +Z only m = 0 is non-zero, and equals z_l · sqrt(4π/(2l+1)) · Y_l0(+Z) = z_l
                assert!((c[l * (l + 1)] - z[l]).abs() < 1e-14);
            }
            ShRotation::new(order, r).apply_scalar(&mut c);
            let direct = zonal_rotated(order, &z, n);
            for i in 0..num_coeffs(order) {
                assert!((c[i] - direct[i]).abs() < 1e-13, "coeff {i}: {} vs {}", c[i], direct[i]);
            }
        }
    }
}
