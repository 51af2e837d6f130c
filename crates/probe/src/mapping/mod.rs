//! Probe mappings: direction ↔ pixel, and the exact solid angle of each pixel.
//!
//! | mapping | type | probe-frame convention (source) |
//! |---|---|---|
//! | lat-long | [`Equirect`] | USC / Debevec / Probulator: top row +Y, centre column −Z |
//! | mirror ball | [`MirrorBall`] | Debevec 1998, Miller & Hoffman 1984: orthographic view along −Z |
//! | angular map | [`Angular`] | Debevec's light-probe page: centre −Z, rim +Z, radius ∝ angle |
//! | cube cross / strip | [`CubeMap`] | OpenGL / RenderMan faces; OpenEXR's strip pinned empirically |
//!
//! Every mapping is built for one image size and returns **world** directions
//! (right-handed, +Y up, −Z forward; see
//! [`probelight_sh`'s conventions](probelight_sh#conventions)). A probe shot
//! or stored in another frame is described by a [`Frame`]: the mapping first
//! computes the direction `p` in the probe's own frame from the formula of its
//! convention, then returns `world_from_probe · p` (and [`Mapping::coords`]
//! applies the transpose first).
//!
//! [`MappingSpec`] is the user-facing description (`FromStr` for the CLI
//! names); [`MappingSpec::build`] checks the image's aspect and returns a
//! `Box<dyn Mapping>`. [`guess`] proposes a mapping from the aspect alone.
//!
//! # Why exact solid angles?
//!
//! The SH projection is `L_lm ≈ Σ_pixels L(ω_p) Y_lm(ω_p) Ω_p`. With the
//! common approximation `Ω_p ≈ |J(pixel centre)|·1px²` the weights do not sum
//! to 4π (off by up to ~1e-3 relative at the poles of a lat-long, and badly at
//! the rim of a mirror ball), which biases `L00` directly. Here `Ω_p` is the
//! integral of the Jacobian over the pixel (clipped to the mapped region), in
//! closed form where one exists, otherwise by Gauss–Legendre quadrature of a
//! smooth boundary integral (Green's theorem), so the weights sum to 4π to
//! rounding.

mod angular;
mod cube;
mod equirect;
mod mirror_ball;
pub(crate) mod quadrature;
mod radial;
mod spec;

pub use angular::Angular;
pub use cube::{CubeFace, CubeLayout, CubeMap};
pub use equirect::Equirect;
pub use mirror_ball::{BallCircle, MirrorBall};
pub use spec::{guess, MappingKind, MappingSpec};

use std::str::FromStr;

/// A 3×3 matrix, row-major: `m[row][col]`. Applied to column vectors.
pub type Mat3 = [[f64; 3]; 3];

/// The identity matrix.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A parameterisation of the sphere of directions by the pixels of an image
/// of a fixed size. Implementations are cheap to clone and thread-safe.
pub trait Mapping: Send + Sync {
    /// Image size `(width, height)` this mapping is laid out for.
    fn size(&self) -> (usize, usize);
    /// Unit world direction seen at continuous image coordinates `(u, v)`
    /// (pixels; `(i + 0.5, j + 0.5)` is the centre of pixel `(i, j)`), or
    /// `None` outside the mapped region (outside the ball's disc, say).
    fn direction(&self, u: f64, v: f64) -> Option<[f64; 3]>;
    /// Continuous image coordinates of a unit world direction.
    fn coords(&self, dir: [f64; 3]) -> (f64, f64);
    /// Exact solid angle (sr) covered by pixel `(i, j)`: the integral of the
    /// mapping's Jacobian over the part of the pixel inside the mapped region.
    /// Summed over all pixels it is 4π.
    fn solid_angle(&self, i: usize, j: usize) -> f64;

    /// The pixel `(i, j)` containing the direction: `coords` floored and
    /// clamped into the image (a direction on the last pixel's far edge
    /// belongs to the last pixel).
    fn pixel(&self, dir: [f64; 3]) -> (usize, usize) {
        let (w, h) = self.size();
        let (u, v) = self.coords(dir);
        let clampi = |x: f64, n: usize| (x.floor().max(0.0) as usize).min(n - 1);
        (clampi(u, w), clampi(v, h))
    }

    /// The taps of the probe's bilinear filter at continuous coordinates
    /// `(u, v)` ([`coords`](Mapping::coords)): the four pixels whose centres
    /// surround the point and their weights (summing to 1), with the
    /// mapping's own edge rule. Default: clamp to the image edge
    /// ([`bilinear_grid`]). Overrides: the lat-long wraps around in `u`; a
    /// cube map clamps within the face the point lies in (no filtering
    /// across a seam); the disc mappings drop the taps whose pixel does not
    /// touch the disc (their pixels hold whatever surrounded the ball) and
    /// renormalise. `shaders/mapping.wgsl` (`mapping_bilinear_taps`) is the
    /// GPU copy, tested against this through the renderer's reference.
    fn bilinear_taps(&self, u: f64, v: f64) -> [Tap; 4] {
        let (w, h) = self.size();
        bilinear_grid(u, v, (w, h), false)
    }

    /// The representative unit world direction of pixel `(i, j)`, to pair
    /// with [`solid_angle`](Mapping::solid_angle) in a projection
    /// `Σ L·Y(ω_p)·Ω_p`: `None` exactly when `Ω = 0`.
    ///
    /// Usually the direction at the pixel centre. The disc mappings override
    /// it for pixels cut by the rim (whose centre may lie outside the disc
    /// although part of the pixel is inside): there it is the normalised
    /// solid-angle-weighted mean direction of the part inside. Use this, not
    /// `direction(i + 0.5, j + 0.5)`, or the rim ring's solid angle (a
    /// fraction ~1/R of 4π, looking backwards) is lost.
    fn pixel_direction(&self, i: usize, j: usize) -> Option<[f64; 3]> {
        self.direction(i as f64 + 0.5, j as f64 + 0.5)
    }

    /// All solid angles, row-major (`j * width + i`), computed in parallel
    /// rows. Compute once per image size and reuse: this is the weight table
    /// of the SH projection.
    fn solid_angles(&self) -> Vec<f64> {
        use rayon::prelude::*;
        let (w, h) = self.size();
        let mut out = vec![0.0; w * h];
        out.par_chunks_mut(w.max(1)).enumerate().for_each(|(j, row)| {
            for (i, o) in row.iter_mut().enumerate() {
                *o = self.solid_angle(i, j);
            }
        });
        out
    }
}

/// One tap of a filter: pixel `(i, j)` and its weight.
pub type Tap = (usize, usize, f32);

/// Bilinear taps on a `w × h` pixel grid at continuous `(u, v)` (pixel
/// centres at `i + 0.5`): the pixels `⌊u − ½⌋, ⌊u − ½⌋ + 1` (and likewise in
/// `v`) with weights `(1 − f, f)`, `f` the fractional part; indices clamped
/// into the grid, or wrapped around in `u` when `wrap_u`. Computed in f32,
/// as on the GPU.
pub fn bilinear_grid(u: f64, v: f64, (w, h): (usize, usize), wrap_u: bool) -> [Tap; 4] {
    let axis = |x: f64, n: usize, wrap: bool| {
        let x = x as f32 - 0.5;
        let x0 = x.floor();
        let f = x - x0;
        let x0 = x0 as i64;
        let n = n as i64;
        let fix = |k: i64| if wrap { k.rem_euclid(n) as usize } else { k.clamp(0, n - 1) as usize };
        ((fix(x0), 1.0 - f), (fix(x0 + 1), f))
    };
    let ((i0, wi0), (i1, wi1)) = axis(u, w, wrap_u);
    let ((j0, wj0), (j1, wj1)) = axis(v, h, false);
    [(i0, j0, wi0 * wj0), (i1, j0, wi1 * wj0), (i0, j1, wi0 * wj1), (i1, j1, wi1 * wj1)]
}

/// Bilinear filtering of `image` in mapping `mapping` along unit world
/// direction `dir`: `Σ w_k L(tap_k)` over [`Mapping::bilinear_taps`]
/// (taps of weight 0 are not read).
pub fn sample_bilinear(image: &crate::HdrImage, mapping: &dyn Mapping, dir: [f64; 3]) -> [f32; 3] {
    let (u, v) = mapping.coords(dir);
    let mut out = [0.0f32; 3];
    for (i, j, w) in mapping.bilinear_taps(u, v).into_iter().filter(|t| t.2 > 0.0) {
        let p = image.get(i, j);
        for c in 0..3 {
            out[c] += w * p[c];
        }
    }
    out
}

/// Keeps the taps whose pixel touches the disc of `circle` (the closest
/// point of the pixel square within the radius: exactly the pixels of
/// non-zero solid angle) and renormalises them; all dropped (a point far
/// outside), the nearest pixel to `(u, v)` alone.
pub(crate) fn disc_taps(taps: [Tap; 4], circle: &BallCircle, (u, v): (f64, f64), (w, h): (usize, usize)) -> [Tap; 4] {
    let touches = |i: usize, j: usize| {
        let dx = (circle.cx as f32).clamp(i as f32, i as f32 + 1.0) - circle.cx as f32;
        let dy = (circle.cy as f32).clamp(j as f32, j as f32 + 1.0) - circle.cy as f32;
        dx * dx + dy * dy < (circle.radius * circle.radius) as f32
    };
    let mut out = taps;
    let mut sum = 0.0f32;
    for t in &mut out {
        if !touches(t.0, t.1) {
            t.2 = 0.0;
        }
        sum += t.2;
    }
    if sum > 0.0 {
        for t in &mut out {
            t.2 /= sum;
        }
        out
    } else {
        let clampi = |x: f64, n: usize| (x.floor().max(0.0) as usize).min(n - 1);
        let (i, j) = (clampi(u, w), clampi(v, h));
        [(i, j, 1.0), (i, j, 0.0), (i, j, 0.0), (i, j, 0.0)]
    }
}

/// Invalid mapping parameters or a mapping that does not fit an image.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MappingError {
    /// The mapping cannot be laid out on an image of this size.
    #[error("{mapping} needs {why}, got {width}x{height}")]
    BadSize {
        /// Mapping name (CLI spelling).
        mapping: &'static str,
        /// Image width.
        width: usize,
        /// Image height.
        height: usize,
        /// The requirement that failed, e.g. `width = 2·height`.
        why: String,
    },
    /// A `world_from_probe` matrix that is not orthonormal
    /// (`M·Mᵀ = I` within 1e-9).
    #[error("world_from_probe must be a rotation (orthonormal 3x3), got {0:?}")]
    NotOrthonormal(Mat3),
    /// A parameter out of range (ball circle outside the image, …).
    #[error("{mapping}: {why}")]
    BadParameter {
        /// Mapping name.
        mapping: &'static str,
        /// What is wrong.
        why: String,
    },
    /// A mapping name the CLI does not know.
    #[error("unknown mapping {0:?}: expected mirror-ball, angular, equirect (latlong), cube-cross or cube-strip")]
    UnknownMapping(String),
    /// A frame name the CLI does not know.
    #[error("unknown probe frame {0:?}: expected default, pbrt, openexr or rotate-y:DEGREES")]
    UnknownFrame(String),
}

/// The frame a probe's own axes are in, as a `world_from_probe` rotation.
///
/// The mapping formulas give a direction `p` in the probe's frame; the world
/// direction is `world_from_probe · p`. Presets:
///
/// * [`Frame::Default`]: identity. The probe is already in probelight's world
///   frame (+Y up, −Z forward): right for USC/Probulator lat-longs, for
///   Debevec's mirror balls and angular maps, and for cube maps.
/// * [`Frame::PbrtZUp`]: pbrt-v2's lat-long (`s = φ/2π`, `t = θ/π`,
///   `θ = acos z`, `φ = atan2(y, x)`, +Z on the top row; `mmp/pbrt-v2`
///   `src/lights/infinite.cpp` l.119-120). pbrt's world is left-handed with
///   +Z up here; it is mapped to ours by `(x, y, z)_pbrt → (x, z, y)` (up
///   becomes +Y, the swap fixes the handedness). Composed with the USC
///   formula that [`Equirect`] evaluates this is a rotation by +90° about Y:
///   the left column of a pbrt map looks along +X, the quarter column along
///   +Z. (pbrt scenes usually add `Rotate -90 1 0 0` on top: that is a
///   property of the scene, apply it with [`Frame::Matrix`].)
/// * [`Frame::OpenExr`]: OpenEXR's lat-long (`ImfEnvmap.h`, quoted in the
///   openexr crate's `envmap.rs`): the left column has longitude +π, the
///   right column −π, `(lat 0, lon 0)` is +Z and `(lat 0, lon π/2)` is +X,
///   latitude ±π/2 is ±Y. Against USC this is a rotation by 180° about Y.
///   Checked against `OrientationLatLong.exr` / `OrientationCube.exr`
///   (test `map_openexr`). OpenEXR places the *centres* of the first and
///   last rows on the poles (rows spaced π/(H−1)); probelight keeps its
///   pixel-area convention (rows spaced π/H), a difference of at most half a
///   pixel at the borders.
/// * [`Frame::RotateY`]: the default frame turned by the given angle in
///   degrees about +Y (right-handed: +90° takes −Z to −X), to align a probe's
///   forward direction with a scene's.
/// * [`Frame::Matrix`]: any orthonormal matrix (a reflection, `det = −1`, is
///   allowed: it flips the image as seen from inside).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Frame {
    /// Identity: the probe is in world axes.
    #[default]
    Default,
    /// pbrt-v2's Z-up lat-long convention.
    PbrtZUp,
    /// OpenEXR's lat-long convention (`ImfEnvmap.h`).
    OpenExr,
    /// Rotated about +Y by this many degrees.
    RotateY(f64),
    /// An arbitrary orthonormal `world_from_probe` matrix.
    Matrix(Mat3),
}

impl Frame {
    /// The `world_from_probe` matrix, validated to be orthonormal.
    pub fn world_from_probe(&self) -> Result<Mat3, MappingError> {
        let m = match *self {
            Frame::Default => IDENTITY,
            Frame::PbrtZUp => rotate_y(90.0),
            Frame::OpenExr => rotate_y(180.0),
            Frame::RotateY(deg) => rotate_y(deg),
            Frame::Matrix(m) => m,
        };
        check_orthonormal(&m)?;
        Ok(m)
    }
}

impl FromStr for Frame {
    type Err = MappingError;
    /// `default` (also `usc`, `world`), `pbrt` (`pbrt-z-up`), `openexr`
    /// (`exr`), `rotate-y:DEGREES`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim().to_ascii_lowercase();
        match t.as_str() {
            "default" | "usc" | "world" | "y-up" => Ok(Frame::Default),
            "pbrt" | "pbrt-z-up" | "pbrtzup" => Ok(Frame::PbrtZUp),
            "openexr" | "exr" => Ok(Frame::OpenExr),
            _ => t
                .strip_prefix("rotate-y:")
                .and_then(|d| d.trim().parse::<f64>().ok())
                .filter(|d| d.is_finite())
                .map(Frame::RotateY)
                .ok_or_else(|| MappingError::UnknownFrame(s.to_string())),
        }
    }
}

/// Rotation by `deg` degrees about +Y (right-handed):
/// `x' = x cos a + z sin a`, `z' = −x sin a + z cos a`.
pub fn rotate_y(deg: f64) -> Mat3 {
    let (s, c) = deg.to_radians().sin_cos();
    // snap the exact quarter turns so presets are exact permutations
    let snap = |v: f64| if v.abs() < 1e-15 { 0.0 } else { v };
    let (s, c) = (snap(s), snap(c));
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// `m · v`.
#[inline]
pub fn mul(m: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// `mᵀ · v` (the inverse of an orthonormal `m`).
#[inline]
pub fn mul_transpose(m: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

fn check_orthonormal(m: &Mat3) -> Result<(), MappingError> {
    let finite = m.iter().flatten().all(|v| v.is_finite());
    let ok = finite
        && (0..3).all(|a| {
            (0..3).all(|b| {
                let dot: f64 = (0..3).map(|k| m[a][k] * m[b][k]).sum();
                (dot - if a == b { 1.0 } else { 0.0 }).abs() < 1e-9
            })
        });
    if ok {
        Ok(())
    } else {
        Err(MappingError::NotOrthonormal(*m))
    }
}

/// Normalises a direction; `None` for a zero or non-finite vector.
pub(crate) fn normalize(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (n > 0.0 && n.is_finite()).then(|| [v[0] / n, v[1] / n, v[2] / n])
}
