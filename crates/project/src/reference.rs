//! The reference projector: the specification every fast path is tested
//! against.
//!
//! # The quadrature
//!
//! ```text
//! L_lm = Σ_pixels L_p · Y_lm(ω_p) · Ω_p
//! ```
//!
//! with `L_p` the pixel's radiance, `ω_p` the world direction through the
//! pixel centre `(i + ½, j + ½)` and `Ω_p` the **exact** solid angle of the
//! pixel ([`Mapping::solid_angle`]). Reading the image as piecewise constant
//! radiance, the exact integral is `Σ_p L_p ∫_pixel Y_lm dω`; the midpoint
//! rule replaces `∫_pixel Y_lm dω` by `Y_lm(ω_p) Ω_p`. Its error per pixel is
//! `Ω_p (Y_lm(ω̄_p) − Y_lm(ω_p)) + O(Ω_p δ_p² |∇²Y_lm|)` where `ω̄_p` is the
//! pixel's solid-angle centroid and `δ_p` its angular size: zero for `l = 0`
//! (the weights sum to 4π to rounding, so a constant environment `c` gives
//! `L00 = 2√π c` exactly), and of relative size `~ (l δ)²/24` for smooth
//! lighting — `δ = 0.15°` on a 2400×1200 lat-long, i.e. `< 10⁻⁶` up to
//! `l = 7`. Near a mirror ball's rim, where the Jacobian varies fastest and
//! `ω_p` is off the centroid by a first-order amount, the error is of first
//! order in `δ` there; those pixels carry little solid angle each but
//! together the outer ring holds most of the back hemisphere, which is why
//! mirror-ball projections blur the back (a property of the capture, not of
//! the quadrature alone).
//!
//! *Rim pixels* (cut by the edge of a mirror ball's or angular map's disc)
//! take [`Mapping::pixel_direction`]: the mapping's solid-angle-weighted
//! mean direction of the part inside (the centre may lie outside). Should a
//! mapping give no direction for a pixel with `Ω_p > 0`, the normalised
//! mean of the valid directions on a 4×4 grid of sub-pixel points is used
//! (32×32, then 256×256 when no point of the coarser grid is inside), so no
//! solid angle is lost. Pixels with `Ω_p = 0` are skipped. [`pixel_sample`]
//! is that rule, and the fast paths use it too.

use probelight_probe::{HdrImage, Mapping};
use probelight_sh::{check_order, eval_basis, num_coeffs, RadianceSh, MAX_ORDER};

use crate::ProjectError;

/// Sub-pixel grids tried in turn for the direction of rim pixels (see the
/// module docs).
const RIM_GRIDS: [usize; 3] = [4, 32, 256];

/// Direction and solid angle (sr) of pixel `(i, j)` for the projection, or
/// `None` when the pixel carries no solid angle (see the module docs for rim
/// pixels).
pub fn pixel_sample(mapping: &dyn Mapping, i: usize, j: usize) -> Option<([f64; 3], f64)> {
    let w = mapping.solid_angle(i, j);
    if w.is_nan() || w <= 0.0 {
        return None;
    }
    if let Some(d) = mapping.pixel_direction(i, j) {
        return Some((d, w));
    }
    for grid in RIM_GRIDS {
        let mut s = [0.0f64; 3];
        for a in 0..grid {
            for b in 0..grid {
                let u = i as f64 + (a as f64 + 0.5) / grid as f64;
                let v = j as f64 + (b as f64 + 0.5) / grid as f64;
                if let Some(d) = mapping.direction(u, v) {
                    for k in 0..3 {
                        s[k] += d[k];
                    }
                }
            }
        }
        let n = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
        if n > 0.0 {
            return Some(([s[0] / n, s[1] / n, s[2] / n], w));
        }
    }
    // No sub-pixel point is inside: the mapped sliver of this pixel is
    // thinner than 1/(2·256) pixel and its solid angle is dropped.
    None
}
/// Checks that `image` has the size `mapping` is laid out for.
pub(crate) fn check_size(mapping: (usize, usize), image: &HdrImage) -> Result<(), ProjectError> {
    if mapping != (image.width, image.height) || image.pixels.len() != image.width * image.height {
        return Err(ProjectError::SizeMismatch { expected: mapping, got: (image.width, image.height) });
    }
    Ok(())
}

/// Reference projection: a plain f64 loop over all pixels through the
/// [`Mapping`] trait (slow: evaluates the mapping for every pixel of every
/// frame). `order` is the number of bands (`1 ..= MAX_ORDER`).
pub fn project_reference(mapping: &dyn Mapping, order: usize, image: &HdrImage) -> Result<RadianceSh, ProjectError> {
    check_order(order)?;
    check_size(mapping.size(), image)?;
    let n = num_coeffs(order);
    let mut out = RadianceSh::zeros(order);
    let acc = out.coeffs_mut();
    let mut y = [0.0f64; num_coeffs(MAX_ORDER)];
    for j in 0..image.height {
        for i in 0..image.width {
            let Some((d, w)) = pixel_sample(mapping, i, j) else {
                continue;
            };
            eval_basis(order, d, &mut y[..n]);
            let p = image.get(i, j);
            for (a, yc) in acc.iter_mut().zip(&y[..n]) {
                for k in 0..3 {
                    a[k] += p[k] as f64 * yc * w;
                }
            }
        }
    }
    Ok(out)
}
