//! WebXR Lighting Estimation: `XRLightEstimate.sphericalHarmonicsCoefficients`
//! (from `XRFrame.getLightEstimate(lightProbe)`).
//!
//! ```text
//! out[3i + channel] = (−1)^m · L_lm     (as Chrome on Android delivers it)
//! ```
//!
//! # Confirmed from the sources
//!
//! * Layout — spec (immersive-web/lighting-estimation@`index.bs`, "WebXR
//!   Lighting Estimation API Level 1", and MDN's page for the attribute):
//!   a `Float32Array` of 27 elements, "every 3 elements defining the red,
//!   green, and blue components respectively of a single coefficient", in
//!   the order `C00, C1-1, C10, C11, C2-2, C2-1, C20, C21, C22`, "where
//!   C_l^m is the coefficient of spherical harmonic Y_l^m". Only the first
//!   triple is mandatory; the rest may be 0 (privacy, platform). The frame
//!   is the light probe's `probeSpace`.
//! * Frame — WebXR spaces are right-handed, +X right, +Y up, −Z forward
//!   (WebXR Device API, "Spaces"): our axes. Chromium's
//!   `third_party/blink/renderer/modules/xr/xr_light_probe.cc` gives
//!   `probeSpace` the native origin of the `local` reference space
//!   ("lighting estimations are always generated from the local space
//!   origin. This is the case for ARCore").
//! * Values — Chromium passes the platform's numbers through untouched:
//!   `device/vr/android/arcore/arcore_impl.cc` (`GetLightProbe`) writes
//!   `ArLightEstimate_getEnvironmentalHdrAmbientSphericalHarmonics` straight
//!   into the mojom `XRSphericalHarmonics` (9 RGB tuples), and blink's
//!   `xr_light_estimate.cc` copies them coefficient-major into the array.
//!   (The OpenXR backend, `openxr_light_estimator_android.cc`, likewise
//!   forwards `XR_ANDROID_light_estimation`'s ambient
//!   `XrSphericalHarmonicsANDROID`.) So on Chrome/ARCore the array *is*
//!   ARCore's ambient SH — radiance, ambient only (no main light), relative
//!   HDR units; see [`super::arcore`].
//!
//! # Assumptions (not settled by the spec)
//!
//! * The spec does not say whether `C_l^m` are radiance or irradiance
//!   coefficients, nor the normalisation or sign of `Y_l^m`. This adapter
//!   takes the numbers as Chrome/ARCore produce them: radiance coefficients
//!   in the Condon–Shortley-signed basis (reading 1 of
//!   [`super::arcore`], with its open questions).
//! * three.js' `XREstimatedLight` (mrdoob/three.js@
//!   `examples/jsm/webxr/XREstimatedLight.js`) copies the array straight
//!   into `LightProbe.sh.fromArray(...)`, i.e. reads it as three.js
//!   radiance coefficients **without** the Condon–Shortley sign
//!   ([`super::threejs`]). If ARCore's numbers carry that sign (reading 1),
//!   three.js shows the ambient lighting turned 180° about +Z (tested
//!   below: [`super::threejs::from_sh3_array`] of our output is our
//!   lighting rotated by π about +Z). To feed a three.js `LightProbe`
//!   yourself, use [`super::threejs::to_sh3_array`].
use super::arcore;
use crate::RadianceSh;

/// Our radiance coefficients (first 9, our axes = `probeSpace` axes) as
/// `sphericalHarmonicsCoefficients`, `out[3i + channel] = (−1)^m L_i`.
pub fn to_sh_coefficients(sh: &RadianceSh) -> [f32; 27] {
    arcore::to_ambient_sh(sh)
}

/// Inverse of [`to_sh_coefficients`]: order-3 radiance coefficients in our
/// basis, in `probeSpace` axes. Fails on an array that is not 27 long (the
/// spec's length).
pub fn from_sh_coefficients(a: &[f32]) -> Result<RadianceSh, crate::ShError> {
    let a: &[f32; 27] = a.try_into().map_err(|_| crate::ShError::WrongLength { order: 3, expected: 27, got: a.len() })?;
    Ok(arcore::from_ambient_sh(a))
}

#[cfg(test)]
mod tests {
    use super::super::tests::{assert_coefficient_major, delta, random_sh};
    use super::super::threejs;
    use super::*;
    use crate::ShRotation;

    #[test]
    fn delta_from_the_right_hand_values() {
        // Hand: unit delta light from +X (right of the `local` origin's
        // forward view). Ours: L00 = 0.282095, L11 = +0.488603, L20 =
        // −0.315392, L22 = +0.546274. Condon–Shortley: L11 → −0.488603.
        let a = to_sh_coefficients(&delta([1.0, 0.0, 0.0]));
        let expect = [0.282095, 0.0, 0.0, -0.488603, 0.0, 0.0, -0.315392, 0.0, 0.546274];
        assert_coefficient_major(&a, &expect, 1e-6, "WebXR");
    }

    #[test]
    fn round_trip_and_length_check() {
        let sh = random_sh(21);
        let back = from_sh_coefficients(&to_sh_coefficients(&sh)).unwrap();
        crate::test_util::assert_close(back.coeffs(), sh.coeffs(), 1e-6, "WebXR round trip (f32)");
        assert_eq!(from_sh_coefficients(&[0.0; 9]).unwrap_err(), crate::ShError::WrongLength { order: 3, expected: 27, got: 9 });
    }

    #[test]
    fn threejs_fromarray_reading_is_turned_by_pi_about_z() {
        // What XREstimatedLight does (`sh.fromArray(coefficients)`) to our
        // output equals rotating our lighting by π about +Z (exactly, up to
        // f32 rounding and the rotation's 1e-12).
        let sh = random_sh(22);
        let as_threejs = threejs::from_sh3_array(&to_sh_coefficients(&sh));
        let rz = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];
        let turned = ShRotation::new(3, rz).rotate(&sh);
        crate::test_util::assert_close(as_threejs.coeffs(), turned.coeffs(), 1e-6, "three.js reading vs Rz(π)");
    }
}
