//! Filament (google/filament): `cmgen` output and
//! `IndirectLight::Builder`.
//!
//! Two conventions, two function pairs:
//!
//! ```text
//! raw    (cmgen --sh=N, IndirectLight::Builder::radiance):  c_lm = (−1)^m · L_lm      any order
//! shader (cmgen --sh-shader, Builder::irradiance(3, sh)):  s_i  = K_i · (Â_l/π) · L_i  3 bands
//! ```
//! with `K_i` the polynomial constants of [`BASIS_CONSTANTS`] and `Â_l = π,
//! 2π/3, π/4` (R&H 2001 eq. 8–9). The shader form is what Filament's
//! fragment shader evaluates as a bare polynomial and multiplies by the
//! diffuse colour, so `Σ s_i p_i(n) = E(n)/π` (the Lambertian `1/π` is
//! folded in). `s_0 = c` for a constant radiance `c`; Filament's header
//! calls `sh[0]` "the environment's average irradiance", meaning this
//! `E/π`.
//!
//! # Sources (google/filament)
//!
//! * **Basis**: `libs/ibl/src/CubemapSH.cpp`, `computeShBasis`: the
//!   associated Legendre recursion starts from `Pmm = (1 − 2m)·Pmm`, i.e.
//!   `P_m^m = (−1)^m (2m−1)!! sin^m θ` — the Condon–Shortley phase — times
//!   `cos mφ` / `sin |m|φ` with `(x, y) = sin θ (cos φ, sin φ)`, zonal
//!   axis +Z; `Ki`/`Kml` give `√2·K_l^|m|` for `m ≠ 0`. The debug table `TSH`
//!   spells it out: `Y1-1 = −√3 y/(2√π)`, `Y11 = −√3 x/(2√π)`,
//!   `Y2-1 = −√15 yz/(2√π)`, `Y21 = −√15 xz/(2√π)`. So Filament's basis is
//!   ours times `(−1)^m`. (This is why cmgen output looks y-flipped in a
//!   non-Condon–Shortley viewer: google/filament#744.)
//! * **`cmgen --sh=N`** (`tools/cmgen/src/cmgen.cpp`, `sphericalHarmonics`
//!   → `CubemapSH::computeSH(cm, N, irradiance = false)`): `Σ texel ·
//!   solidAngle · K_i · SHb_i`, the radiance coefficients in that basis
//!   ([`to_raw_sh`]), printed as `(r, g, b); // Llm` in `l(l+1)+m` order.
//!   cmgen **windows by default** (`--sh-window=auto`: sinc⁴ window,
//!   `CubemapSH::windowSH`); pass `--sh-window=no` to get unwindowed
//!   numbers comparable with [`to_raw_sh`] of an unwindowed projection.
//! * **`--sh-irradiance`**: the same times `Â_l` (`computeTruncatedCosSh`:
//!   `π, 2π/3, π/4, 0, −π/24, …`). (Older cmgen, before `libs/ibl`,
//!   multiplied by `Â_l/π`.) Not an adapter here: divide by `Â_l`, which is
//!   0 for odd `l > 1`.
//! * **`--sh-shader`** (3 bands): `computeSH(cm, 3, true)` then
//!   `preprocessSHForShader`, which multiplies by `A_i/π` with `A_i` the
//!   *signed* constants `1/(2√π), −√3/(2√π), √3/(2√π), −√3/(2√π), √15/(2√π),
//!   −√15/(2√π), √5/(4√π), −√15/(2√π), √15/(4√π)`: `(−1)^m` appears twice
//!   and cancels, leaving `K_i Â_l/π · L_i` ([`to_shader_sh`]).
//! * **`IndirectLight::Builder::irradiance(bands, sh)`**
//!   (`filament/include/filament/IndirectLight.h`): "pre-convolved by
//!   ⟨n·l⟩ and pre-multiplied by the Lambertian diffuse BRDF 1/π … pre-scaled
//!   by the reconstruction factors A_l^m", table
//!   `0.282095, −0.325735, 0.325735, −0.325735, 0.273137, −0.273137,
//!   0.078848, −0.273137, 0.136569` (= `(−1)^m K_i Â_l/π`), "the final
//!   coefficients can be generated using the cmgen tool" (`--sh-shader`).
//!   `Builder::radiance(bands, sh)` (`filament/src/details/IndirectLight.cpp`)
//!   takes the raw radiance coefficients and multiplies by that table.
//! * **Shader**: `shaders/src/light_indirect.fs`,
//!   `Irradiance_SphericalHarmonics(n) = max(0, sh0 + sh1·y + sh2·z +
//!   sh3·x + sh4·yx + sh5·yz + sh6·(3z²−1) + sh7·zx + sh8·(x²−y²))` at the
//!   world normal; `evaluateIBL`: "Fd_Lambert() is baked in the SH", `Fd =
//!   diffuseColor · irradiance`.
//!
//! # Frame
//!
//! Filament's world is right-handed, +Y up, cameras look down −Z
//! (Filament.md, "World coordinates system") — ours, so no axis change.
//! Its cubemaps use the OpenGL face layout (`Cubemap::getDirectionFor` in
//! `libs/ibl/include/ibl/Cubemap.h`: face `+X` texel `(cx, cy) ∈ [−1, 1]²`,
//! `cy` up, is direction `(1, cy, −cx)`), which is left-handed as seen from
//! inside; cmgen therefore **mirrors x by
//! default** (`CubemapUtils::mirrorCubemap`: `dst(N) = src(−N.x, N.y,
//! N.z)`; `--no-mirror` skips it) before projecting, so that the SH match
//! what Filament's skybox shows. Net effect for an equirectangular input
//! (`equirectangularToCubemap`, then the mirror): pixel `(u, v) ∈ [0, 1]²`
//! is world direction
//!
//! ```text
//! φ = π(2u − 1),  λ = π(1/2 − v):   d = (−cos λ sin φ,  sin λ,  cos λ cos φ)
//! ```
//! — image centre +Z, moving right turns toward −X, top row +Y: the
//! OpenEXR latitude–longitude convention (cmgen scales by `width − 1`, so
//! its pixel centres differ from ours by under a pixel).
//!
//! [`BASIS_CONSTANTS`]: super::BASIS_CONSTANTS
use super::{first_nine, BAND, BASIS_CONSTANTS};
use crate::{band_of, convolve::clamped_cosine_factors, order_from_len, RadianceSh, ShError};

/// The Condon–Shortley sign `(−1)^m` (equal for `±m`).
#[inline]
pub fn condon_shortley(m: i32) -> f64 {
    if m % 2 == 0 {
        1.0
    } else {
        -1.0
    }
}

/// Our radiance coefficients as Filament's raw SH (`cmgen --sh=N
/// --sh-window=no`, `IndirectLight::Builder::radiance`): all bands,
/// `out[i] = (−1)^m L_i`.
pub fn to_raw_sh(sh: &RadianceSh) -> Vec<[f32; 3]> {
    sh.coeffs().iter().enumerate().map(|(i, c)| c.map(|v| (condon_shortley(band_of(i).1) * v) as f32)).collect()
}

/// Inverse of [`to_raw_sh`]. Fails unless the length is a square `n²`,
/// `1 ≤ n ≤` [`MAX_ORDER`](crate::MAX_ORDER).
pub fn from_raw_sh(raw: &[[f32; 3]]) -> Result<RadianceSh, ShError> {
    order_from_len(raw.len())?;
    let c = raw.iter().enumerate().map(|(i, c)| c.map(|v| condon_shortley(band_of(i).1) * v as f64)).collect();
    RadianceSh::from_vec(c)
}

/// The shader pre-scaling `K_i · Â_l/π` of the 9 three-band coefficients
/// (applied to *our* `L_i`; Filament's table is this times `(−1)^m`,
/// applied to its raw ones).
pub fn shader_scale() -> [f64; 9] {
    let a = clamped_cosine_factors(3);
    std::array::from_fn(|i| BASIS_CONSTANTS[i] * a[BAND[i]] / std::f64::consts::PI)
}

/// Our radiance coefficients (first 9) as Filament's pre-scaled shader SH
/// (`cmgen --sh-shader --sh-window=no`, `IndirectLight::Builder::
/// irradiance(3, sh)`): `out[i] = K_i Â_l/π · L_i`.
pub fn to_shader_sh(sh: &RadianceSh) -> [[f32; 3]; 9] {
    let c = first_nine(sh);
    let s = shader_scale();
    std::array::from_fn(|i| c[i].map(|v| (s[i] * v) as f32))
}

/// Inverse of [`to_shader_sh`]: order-3 radiance coefficients.
pub fn from_shader_sh(sh: &[[f32; 3]; 9]) -> RadianceSh {
    let s = shader_scale();
    RadianceSh::from_vec((0..9).map(|i| sh[i].map(|v| v as f64 / s[i])).collect()).expect("9 coefficients")
}

#[cfg(test)]
mod tests {
    use super::super::tests::{assert_shades_e_over_pi, delta, random_sh};
    use super::*;
    use crate::{eval_basis, num_coeffs};
    use std::f64::consts::PI;

    /// `Irradiance_SphericalHarmonics` of `light_indirect.fs` (before the
    /// `max`), channel `ch`.
    fn filament_shader(sh: &[[f32; 3]; 9], ch: usize, n: [f64; 3]) -> f64 {
        let s = |i: usize| sh[i][ch] as f64;
        let [x, y, z] = n;
        s(0) + s(1) * y
            + s(2) * z
            + s(3) * x
            + s(4) * y * x
            + s(5) * y * z
            + s(6) * (3.0 * z * z - 1.0)
            + s(7) * z * x
            + s(8) * (x * x - y * y)
    }

    /// Real SH with the Condon–Shortley phase, written from the textbook
    /// recurrence (`P_m^m = (−1)^m (2m−1)!! (1−z²)^{m/2}`, `P_{m+1}^m =
    /// (2m+1) z P_m^m`, `(l−m) P_l^m = (2l−1) z P_{l−1}^m − (l+m−1)
    /// P_{l−2}^m`), independent of the crate's basis code.
    #[allow(clippy::needless_range_loop)]
    fn condon_shortley_basis(order: usize, d: [f64; 3]) -> Vec<f64> {
        let [x, y, z] = d;
        let (phi, s) = (y.atan2(x), (1.0 - z * z).max(0.0).sqrt());
        let fact = |n: usize| (1..=n).map(|k| k as f64).product::<f64>();
        let mut out = vec![0.0; num_coeffs(order)];
        for m in 0..order {
            let mut p = vec![0.0; order];
            p[m] = (if m % 2 == 1 { -1.0 } else { 1.0 }) * (1..=m).map(|k| (2 * k - 1) as f64).product::<f64>() * s.powi(m as i32);
            if m + 1 < order {
                p[m + 1] = (2 * m + 1) as f64 * z * p[m];
            }
            for l in m + 2..order {
                p[l] = ((2 * l - 1) as f64 * z * p[l - 1] - (l + m - 1) as f64 * p[l - 2]) / (l - m) as f64;
            }
            for l in m..order {
                let k = ((2 * l + 1) as f64 / (4.0 * PI) * fact(l - m) / fact(l + m)).sqrt();
                let base = l * (l + 1);
                if m == 0 {
                    out[base] = k * p[l];
                } else {
                    out[base + m] = 2f64.sqrt() * k * p[l] * (m as f64 * phi).cos();
                    out[base - m] = 2f64.sqrt() * k * p[l] * (m as f64 * phi).sin();
                }
            }
        }
        out
    }

    #[test]
    fn raw_is_the_projection_onto_filaments_basis() {
        // Filament's debug table TSH (3 bands) and, to order 6, the
        // Condon–Shortley basis above: raw(delta at d)_i = Y^CS_i(d), since a
        // unit delta's coefficients are the basis values. Rounding: 1e-6 (f32).
        let d = crate::linalg::normalize([0.3, -0.5, 0.7]);
        let [x, y, z] = d;
        let r = PI.sqrt();
        let tsh = [
            1.0 / (2.0 * r),
            -(3f64.sqrt()) * y / (2.0 * r),
            3f64.sqrt() * z / (2.0 * r),
            -(3f64.sqrt()) * x / (2.0 * r),
            15f64.sqrt() * y * x / (2.0 * r),
            -(15f64.sqrt()) * y * z / (2.0 * r),
            5f64.sqrt() * (3.0 * z * z - 1.0) / (4.0 * r),
            -(15f64.sqrt()) * z * x / (2.0 * r),
            15f64.sqrt() * (x * x - y * y) / (4.0 * r),
        ];
        let order = 6;
        let mut y_ours = vec![0.0; num_coeffs(order)];
        eval_basis(order, d, &mut y_ours);
        let delta6 = RadianceSh::from_vec(y_ours.iter().map(|v| [*v; 3]).collect()).unwrap();
        let raw = to_raw_sh(&delta6);
        let cs = condon_shortley_basis(order, d);
        for i in 0..num_coeffs(order) {
            assert!((raw[i][0] as f64 - cs[i]).abs() < 1e-6, "i {i}: {} vs {}", raw[i][0], cs[i]);
            if i < 9 {
                assert!((cs[i] - tsh[i]).abs() < 1e-12, "TSH i {i}");
            }
        }
        let back = from_raw_sh(&raw).unwrap();
        crate::test_util::assert_close(back.coeffs(), delta6.coeffs(), 1e-6, "raw round trip (f32)");
        assert_eq!(from_raw_sh(&raw[..8]).unwrap_err(), ShError::NotSquare(8));
    }

    #[test]
    fn delta_along_x_shader_hand_values() {
        // Hand: unit delta from +X. Ours: L00 = 0.282095, L11 = 0.488603,
        // L20 = −0.315392, L22 = 0.546274. Raw: L11 → −0.488603. Shader:
        //   s0 = 0.282095²           = 1/(4π) = 0.0795775
        //   s3 = 0.488603² · 2/3     = 1/(2π) = 0.1591549
        //   s6 = −0.315392² · 1/4             = −0.0248680
        //   s8 = 0.546274² · 1/4              = 0.0746039
        // Irradiance_SphericalHarmonics(+X) = s0 + s3 − s6 + s8 = 0.3382043
        //   = (1 + 2 + 5/4)/(4π): E/π of the 3-band delta facing it.
        let sh = delta([1.0, 0.0, 0.0]);
        let raw = to_raw_sh(&sh);
        assert!((raw[3][0] as f64 + 0.488603).abs() < 1e-6 && (raw[8][0] as f64 - 0.546274).abs() < 1e-6);
        let s = to_shader_sh(&sh);
        let expect = [1.0 / (4.0 * PI), 0.0, 0.0, 1.0 / (2.0 * PI), 0.0, 0.0, -0.0248680, 0.0, 0.0746039];
        for i in 0..9 {
            for (ch, k) in [1.0, 2.0, 0.5].iter().enumerate() {
                assert!((s[i][ch] as f64 - k * expect[i]).abs() < 1e-6, "i {i} ch {ch}: {}", s[i][ch]);
            }
        }
        let e = filament_shader(&s, 0, [1.0, 0.0, 0.0]);
        assert!((e - 4.25 / (4.0 * PI)).abs() < 1e-6, "{e}");
    }

    #[test]
    fn builder_radiance_and_cmgen_shader_path_agree_with_to_shader() {
        // IndirectLight::Builder::radiance: raw × its 6-digit table (same
        // numbers as ARCore's sample; 1e-6 relative). cmgen --sh-shader:
        // computeSH(irradiance) = Â_l · raw, then preprocessSHForShader ×
        // (signed A_i)/π with A_i = (−1)^m K_i (f32 rounding: 1e-6).
        let sh = random_sh(31);
        let raw = to_raw_sh(&sh);
        let shader = to_shader_sh(&sh);
        let a = clamped_cosine_factors(3);
        for i in 0..9 {
            let signed_k = condon_shortley(band_of(i).1) * BASIS_CONSTANTS[i];
            for ch in 0..3 {
                let r = raw[i][ch] as f64;
                let builder = r * super::super::arcore::SHADER_FACTORS[i];
                let cmgen = (a[BAND[i]] * r) * signed_k / PI;
                let ours = shader[i][ch] as f64;
                assert!((builder - ours).abs() < 2e-6 * (1.0 + r.abs()), "Builder::radiance i {i}: {builder} vs {ours}");
                assert!((cmgen - ours).abs() < 1e-6, "cmgen --sh-shader i {i}: {cmgen} vs {ours}");
            }
        }
    }

    #[test]
    fn shader_equals_our_irradiance_over_pi_and_round_trip() {
        for seed in 0..4 {
            let sh = random_sh(33 + seed);
            let s = to_shader_sh(&sh);
            // f32 coefficients of size ≲ 1: 1e-6.
            assert_shades_e_over_pi(&sh, 1e-6, "Irradiance_SphericalHarmonics", |ch, n| filament_shader(&s, ch, n));
            let back = from_shader_sh(&s);
            crate::test_util::assert_close(back.coeffs(), sh.coeffs(), 1e-5, "shader round trip (f32)");
        }
    }
}
