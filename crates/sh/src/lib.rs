//! Real spherical harmonics (SH) for image-based lighting: basis evaluation,
//! rotation, windowing, clamped-cosine convolution and adapters to the SH
//! conventions of other systems. Pure math: no I/O, no allocation in hot paths.
//!
//! # Conventions
//!
//! This is the one place where probelight's SH convention is defined; every
//! other crate links here.
//!
//! * **Order** `n` is the number of *bands*: an order-`n` expansion has bands
//!   `l = 0 ..= n-1` and `n²` coefficients (Hajisharif's (2012) "order 4" = 16
//!   coefficients). See [`num_coeffs`].
//! * **Index order**: coefficient `(l, m)`, `-l <= m <= l`, lives at index
//!   `l·(l+1) + m` ([`index`]): `Y00, Y1-1, Y10, Y11, Y2-2, …`.
//! * **Axes**: world space is right-handed with **+Y up** and −Z forward
//!   (OpenGL/three.js camera convention). The basis is written in Cartesian
//!   form over a unit direction `(x, y, z)`; its polar (zonal) axis is **+Z**,
//!   with `φ = atan2(y, x)`. This is the de-facto graphics layout (Sloan,
//!   three.js, Unity, Filament all write `Y1-1 ∝ y, Y10 ∝ z, Y11 ∝ x`), which
//!   keeps the adapters in [`convention`] to signs and scale factors.
//! * **Normalisation and phase**: orthonormal over the sphere
//!   (`∫ Y_lm Y_l'm' dω = δ`), **no Condon–Shortley phase**:
//!
//!   ```text
//!   Y_lm = K_lm · P_l^|m|(z) · { √2 cos(mφ)   m > 0
//!                                1             m = 0
//!                                √2 sin(|m|φ)  m < 0 }
//!   K_lm = sqrt( (2l+1)/(4π) · (l-|m|)! / (l+|m|)! )
//!   ```
//!   where `P_l^m` is the associated Legendre function *without* the
//!   `(-1)^m` factor. Hence `Y1-1 = +0.488603·y`, `Y10 = +0.488603·z`,
//!   `Y11 = +0.488603·x`, `Y2-2 = +1.092548·xy` (identical to three.js'
//!   `SphericalHarmonics3` basis).
//! * **Coefficients are radiance coefficients**
//!   `L_lm = ∫ L(ω) Y_lm(ω) dω` (no π, no `A_l` folded in): type
//!   [`RadianceSh`]. A constant radiance `c` gives `L00 = 2√π·c`.
//!   Convolved (irradiance) coefficients are a different type,
//!   [`IrradianceSh`], so the two cannot be mixed up.
//! * **Pixel centres** (used by the image crates): pixel `(i, j)` covers
//!   `[i, i+1) × [j, j+1)` in continuous image coordinates, its centre is at
//!   `(i + 0.5, j + 0.5)`, row 0 is the top row.

#![deny(rustdoc::broken_intra_doc_links)]

pub mod basis;
mod coeffs;
pub mod convention;
pub mod convolve;
pub mod linalg;
pub mod quadrature;
pub mod rng;
pub mod rotation;
#[cfg(test)]
mod test_util;
pub mod window;

pub use basis::{eval_basis, eval_basis_f32, eval_basis_recurrence};
pub use coeffs::{IrradianceSh, RadianceSh};
pub use convolve::{clamped_cosine_factors, clamped_cosine_zonal, convolve_zonal, irradiance, zonal_rotated};
pub use rng::SplitMix64;
pub use rotation::ShRotation;
pub use window::{dering, Dering, Window};

/// Largest supported order (bands). The recurrence is stable well beyond
/// this; the limit keeps fixed-size stack buffers small.
pub const MAX_ORDER: usize = 16;

/// Number of coefficients of an order-`order` expansion: `order²`.
#[inline]
pub const fn num_coeffs(order: usize) -> usize {
    order * order
}

/// Flat index of coefficient `(l, m)`: `l·(l+1) + m`. Requires `|m| <= l`.
#[inline]
pub const fn index(l: usize, m: i32) -> usize {
    debug_assert!(m.unsigned_abs() as usize <= l);
    ((l * (l + 1)) as isize + m as isize) as usize
}

/// Inverse of [`index`]: the `(l, m)` of flat index `i`.
#[inline]
pub fn band_of(i: usize) -> (usize, i32) {
    let l = (i as f64).sqrt().floor() as usize;
    // guard against rounding at perfect squares
    let l = if (l + 1) * (l + 1) <= i {
        l + 1
    } else if l * l > i {
        l - 1
    } else {
        l
    };
    (l, i as i32 - (l * (l + 1)) as i32)
}

/// Errors of the SH crate (invalid user-supplied parameters).
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ShError {
    /// The order (number of bands) is outside `1 ..= MAX_ORDER`.
    #[error("SH order {0} is out of range: orders are numbers of bands, 1 ..= {max}", max = MAX_ORDER)]
    OrderOutOfRange(usize),
    /// A coefficient vector does not hold `order²` entries.
    #[error("expected {expected} SH coefficients (order {order}), got {got}")]
    WrongLength { order: usize, expected: usize, got: usize },
    /// A coefficient count that is not a perfect square.
    #[error("{0} coefficients is not a perfect square, so it is not an SH order")]
    NotSquare(usize),
    /// A matrix given as a rotation is not orthonormal (`max_error` is the
    /// largest entry of `|rᵀr - I|`) or is a reflection (`det < 0`).
    #[error("not a rotation matrix: max |rᵀr - I| = {max_error:e}, det = {det}")]
    NotRotation { max_error: f64, det: f64 },
    /// A window name that is not one of `none`, `hanning`, `lanczos`,
    /// `gaussian[:S]`, `dering`.
    #[error("unknown SH window {0:?}: expected none, hanning, lanczos, gaussian[:SIGMA_RADIANS] or dering")]
    UnknownWindow(String),
    /// A convention name that is not one of
    /// [`Convention::ALL`](convention::Convention::ALL).
    #[error("unknown SH convention {0:?}: expected probelight, threejs, unity, webxr, filament or rh")]
    UnknownConvention(String),
    /// A kind name that is not `radiance` or `irradiance`.
    #[error("unknown SH kind {0:?}: expected radiance or irradiance")]
    UnknownKind(String),
    /// Coefficients of a convention and kind whose band `band` was
    /// multiplied by zero (the clamped cosine has `A_l = 0` for odd `l ≥ 3`),
    /// so the radiance cannot be recovered.
    #[error("{convention} {kind} coefficients cannot be turned back into radiance: band {band} was multiplied by 0 (clamped-cosine A_l = 0 for odd l >= 3)")]
    NotInvertible { convention: &'static str, kind: &'static str, band: usize },
    /// A window parameter that is not a finite non-negative number.
    #[error("invalid SH window parameter in {0:?}: sigma must be a finite number >= 0 (radians)")]
    InvalidWindowParameter(String),
}

/// Validates a user-supplied order.
pub fn check_order(order: usize) -> Result<usize, ShError> {
    if (1..=MAX_ORDER).contains(&order) {
        Ok(order)
    } else {
        Err(ShError::OrderOutOfRange(order))
    }
}

/// The order whose coefficient count is `n` (`n` must be a perfect square).
pub fn order_from_len(n: usize) -> Result<usize, ShError> {
    let o = (n as f64).sqrt().round() as usize;
    if o * o == n && o >= 1 {
        check_order(o)
    } else {
        Err(ShError::NotSquare(n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn index_roundtrip() {
        let mut i = 0;
        for l in 0..MAX_ORDER {
            for m in -(l as i32)..=(l as i32) {
                assert_eq!(index(l, m), i);
                assert_eq!(band_of(i), (l, m));
                i += 1;
            }
        }
    }
    #[test]
    fn order_checks() {
        assert!(check_order(0).is_err());
        assert_eq!(check_order(4), Ok(4));
        assert_eq!(order_from_len(16), Ok(4));
        assert_eq!(order_from_len(15), Err(ShError::NotSquare(15)));
    }
}
