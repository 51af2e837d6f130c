//! ARCore Lighting Estimation, Environmental HDR mode:
//! `ArLightEstimate_getEnvironmentalHdrAmbientSphericalHarmonics` (C) /
//! `LightEstimate.getEnvironmentalHdrAmbientSphericalHarmonics()` (Java).
//!
//! ```text
//! out[3i + channel] = (−1)^m · L_lm,   i = l(l+1) + m,  l ≤ 2
//! ```
//! radiance coefficients `L_lm = ∫ L Y_lm dω` in a Condon–Shortley-signed
//! basis, in ARCore's world frame, which is ours.
//!
//! # What the sources say
//!
//! * ARCore C reference (`developers.google.com/ar/reference/c/group/light`):
//!   "Gets the spherical harmonics coefficients for the ambient illumination
//!   based on the inferred Environmental HDR Lighting Estimation",
//!   `out_coefficients_27`: 9 RGB triples. "Ambient" excludes the main
//!   directional light (the sample shader's header:
//!   `E(spherical harmonics) + E(main light) == E(cubemap)`). Units are
//!   ARCore's relative HDR units, not nits.
//! * ARCore `Pose` reference: the world frame is "right-handed, like OpenGL
//!   conventions", +Y against gravity — our axes, so no axis change.
//! * Meaning and sign: not documented by ARCore. They follow from the
//!   official sample google-ar/arcore-android-sdk@`samples/hello_ar_java`:
//!   `HelloArActivity.updateSphericalHarmonicsCoefficients` multiplies the
//!   raw values by `sphericalHarmonicFactors = [0.282095, −0.325735,
//!   0.325735, −0.325735, 0.273137, −0.273137, 0.078848, −0.273137,
//!   0.136569]` ("normalized SH basis functions, the Lambertian 1/π, a
//!   ⟨cos⟩ convolution"), and `environmental_hdr.frag`
//!   (`Pbr_CalculateDiffuseEnvironmentalRadiance`) evaluates
//!   `c0 + c1·y + c2·z + c3·x + c4·yx + c5·yz + c6·(3z²−1) + c7·zx +
//!   c8·(x²−y²)` at the **world** normal and multiplies by the diffuse
//!   colour. The factors are Filament's `IndirectLight::Builder::radiance`
//!   table (google/filament@`filament/src/details/IndirectLight.cpp`):
//!   `(−1)^m K_i · Â_l/π` ([`SHADER_FACTORS`]). So the raw numbers are
//!   radiance coefficients (no `Â_l`, no `π` folded in) in Filament's
//!   Condon–Shortley basis (see [`super::filament`]); the sample then shades
//!   with `E(n)/π`.
//!
//! # Open assumptions (conflicting Google sources)
//!
//! The three Google integrations of this call disagree, and no device was
//! available to settle it. This adapter follows the first (the SDK's own
//! sample, which is what ARCore documents as the reference renderer):
//!
//! 1. hello_ar_java/kotlin (above): Condon–Shortley signs, standard order.
//! 2. Sceneform (`com.google.ar.sceneform.rendering.LightProbe.
//!    setEnvironmentalHdrSphericalHarmonics`, and the 2024 "Impress"
//!    `DeeplightController` from Google) use the same factors but
//!    **swap indices 6 and 7** ("SH coefficients at indices 6 and 7 are
//!    swapped between the two implementations"), i.e. they read `raw[6]` as
//!    `L21` and `raw[7]` as `L20`.
//! 3. ARCore SDK for Unity (`GoogleARCoreInternal.LightEstimateApi.
//!    GetAmbientSH`) negates only the `z`-odd coefficients 2, 5, 7 for
//!    Unity's left-handed frame and multiplies by the all-positive
//!    Ramamoorthi–Hanrahan constants `0.886227, 1.023328, …, 0.429043`,
//!    i.e. it reads the raw numbers in **our** (non-Condon–Shortley) basis.
//!    Reading 3 differs from reading 1 by a 180° turn of the lighting about
//!    +Z ([`super`] module docs).
//!
//! A capture with one dominant light of known direction decides between
//! them: with reading 1, [`from_ambient_sh`] must put the light there.
use super::{first_nine, BAND, BASIS_CONSTANTS, CONDON_SHORTLEY};
use crate::{convolve::clamped_cosine_factors, RadianceSh};

/// Factors `(−1)^m K_i · Â_l/π` that hello_ar_java applies to the raw
/// numbers before its shader (Filament's pre-scaling for a
/// Condon–Shortley-signed input; 6 digits in the sample).
pub fn shader_factors() -> [f64; 9] {
    let a = clamped_cosine_factors(3);
    std::array::from_fn(|i| CONDON_SHORTLEY[i] * BASIS_CONSTANTS[i] * a[BAND[i]] / std::f64::consts::PI)
}

/// hello_ar_java's `sphericalHarmonicFactors`, as printed in the sample.
pub const SHADER_FACTORS: [f64; 9] = [0.282095, -0.325735, 0.325735, -0.325735, 0.273137, -0.273137, 0.078848, -0.273137, 0.136569];

/// Our radiance coefficients (first 9) as ARCore's 27 ambient floats,
/// `out[3i + channel] = (−1)^m L_i`.
pub fn to_ambient_sh(sh: &RadianceSh) -> [f32; 27] {
    let c = first_nine(sh);
    std::array::from_fn(|k| (CONDON_SHORTLEY[k / 3] * c[k / 3][k % 3]) as f32)
}

/// Inverse of [`to_ambient_sh`]: order-3 radiance coefficients in our basis
/// and axes.
pub fn from_ambient_sh(a: &[f32; 27]) -> RadianceSh {
    let c = (0..9).map(|i| [0, 1, 2].map(|ch| CONDON_SHORTLEY[i] * a[3 * i + ch] as f64)).collect();
    RadianceSh::from_vec(c).expect("9 coefficients")
}

#[cfg(test)]
mod tests {
    use super::super::tests::{assert_coefficient_major, assert_shades_e_over_pi, delta, random_sh};
    use super::*;
    use std::f64::consts::PI;

    /// hello_ar_java's `Pbr_CalculateDiffuseEnvironmentalRadiance`
    /// (`environmental_hdr.frag`), before its `max(·, 0)`, on the raw
    /// array pre-multiplied by `sphericalHarmonicFactors` as
    /// `updateSphericalHarmonicsCoefficients` does: radiance leaving a
    /// white Lambertian surface with world normal `n`.
    fn hello_ar_diffuse(raw: &[f32; 27], ch: usize, n: [f64; 3]) -> f64 {
        let c = |i: usize| raw[3 * i + ch] as f64 * SHADER_FACTORS[i];
        let [x, y, z] = n;
        c(0) + c(1) * y
            + c(2) * z
            + c(3) * x
            + c(4) * y * x
            + c(5) * y * z
            + c(6) * (3.0 * z * z - 1.0)
            + c(7) * z * x
            + c(8) * (x * x - y * y)
    }

    #[test]
    fn factors_are_the_samples_table() {
        // 6 printed digits: |exact − printed| < 1e-6.
        for (e, p) in shader_factors().iter().zip(SHADER_FACTORS) {
            assert!((e - p).abs() < 1e-6, "{e} vs {p}");
        }
    }

    #[test]
    fn delta_from_above_hand_values_and_sample_shader() {
        // Hand: unit delta light from +Y (the ceiling). Ours: L_i = Y_i(0,1,0):
        // L00 = 0.282095, L1-1 = +0.488603, L20 = −0.315392, L22 = −0.546274.
        // ARCore (Condon–Shortley): L1-1 → −0.488603, even-m unchanged.
        let a = to_ambient_sh(&delta([0.0, 1.0, 0.0]));
        let expect = [0.282095, -0.488603, 0.0, 0.0, 0.0, 0.0, -0.315392, 0.0, -0.546274];
        assert_coefficient_major(&a, &expect, 1e-6, "ARCore");
        // hello_ar's shader at n = +Y: 0.282095² + 0.325735·0.488603
        //   + 0.078848·0.315392 + 0.136569·0.546274 = 0.338204
        //   = (1 + 2 + 5/4)/(4π); facing away (n = −Y): (1 − 2 + 5/4)/(4π)
        //   = 0.019894. 6-digit factors: 2e-6.
        let up = hello_ar_diffuse(&a, 0, [0.0, 1.0, 0.0]);
        let down = hello_ar_diffuse(&a, 0, [0.0, -1.0, 0.0]);
        assert!((up - 4.25 / (4.0 * PI)).abs() < 2e-6, "{up}");
        assert!((down - 0.25 / (4.0 * PI)).abs() < 2e-6, "{down}");
    }

    #[test]
    fn sample_shader_equals_our_irradiance_over_pi_and_round_trip() {
        // The sample's shading of our exported numbers must be E(n)/π of our
        // coefficients (its 6-digit factors times |c| ≲ 1: 5e-6).
        let sh = random_sh(11);
        let a = to_ambient_sh(&sh);
        assert_shades_e_over_pi(&sh, 5e-6, "hello_ar", |ch, n| hello_ar_diffuse(&a, ch, n));
        let back = from_ambient_sh(&a);
        crate::test_util::assert_close(back.coeffs(), sh.coeffs(), 1e-6, "ARCore round trip (f32)");
    }
}
