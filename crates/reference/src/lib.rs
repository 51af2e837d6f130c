//! Ground truth for the real-time renderer: a CPU path tracer of the same
//! `.prt` scene, seen by the same camera and shaded with the same
//! materials and backdrop semantics as [`probelight_render`], lit by the
//! **full-resolution** probe frame instead of its SH projection — so that
//! the difference between a `render` frame and a `reference` frame is the
//! real-time method's error and nothing else.
//!
//! * [`environment`]: the probe frame as a light — `L(ω)` the probe pixel
//!   in its own mapping, importance sampling by a piecewise-constant
//!   density over luminance × solid angle ([`distribution`]) rebuilt per
//!   frame in `O(pixels)`, MIS compensation (Karlík et al. 2019), the exact
//!   unoccluded irradiance for the shadow catcher.
//! * [`distribution`]: the piecewise-constant 2-D distribution (alias
//!   table; inversion as its reference); [`latlong`]: the sampling grid's
//!   direction ↔ cell maps in the hot loop.
//! * [`bsdf`]: scattering behind the [`Bsdf`] trait (Lambert, the
//!   renderer's mirror term, their sum; GGX with visible-normal sampling
//!   and the glTF metallic-roughness material the scene's materials are
//!   shaded with, [`ReferenceRenderer::set_materials`]).
//! * [`integrator`]: one camera sample — the renderer's outcome per hit
//!   (object, shadow-catching ground, backdrop), next-event estimation and
//!   BSDF sampling combined by the power heuristic, optional bounces.
//! * [`wavefront`]: the same integrator over a batch of samples, each
//!   kind of ray cast together (bit-for-bit the one-sample loop's result).
//! * [`renderer`]: [`ReferenceRenderer`] — tiles over all threads,
//!   counter-based random streams per sample ([`rng`]: deterministic per
//!   seed, independent of the thread count), the mean and the variance of
//!   every pixel.
//!
//! What is shared with the renderer rather than repeated here: the camera
//! and its rays ([`probelight_render::Camera`]), the scene's validation and
//! vertex data ([`probelight_render::PreparedScene`]), the probe's bilinear
//! lookup for the backdrop, the plate lookup, the shadow ratio, the ray
//! casters of [`probelight_transfer::trace`] (obvhs, or Embree 3 at run
//! time), the mappings and their exact solid angles
//! ([`probelight_probe::mapping`]).
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use std::sync::Arc;
//! use probelight_probe::mapping::{ProbeAxes, MappingKind, MappingSpec};
//! use probelight_reference::{ReferenceRenderer, ReferenceSettings};
//! let scene = probelight_transfer::PrtScene::read("bunny.prt".as_ref())?;
//! let mut r = ReferenceRenderer::new(&scene, ReferenceSettings { width: 320, height: 240, spp: 256, ..Default::default() })?;
//! let probe = Arc::new(probelight_probe::io::read_image("sky.exr")?);
//! r.set_probe_frame(probe, &MappingSpec::new(MappingKind::Equirect), &ProbeAxes::Default)?;
//! let camera = r.camera(&probelight_render::CameraSpec::default());
//! let image = r.render(&camera, 0, &|_| {}, None)?;
//! probelight_render::output::write_exr_rgba("ref.exr".as_ref(), &image.color)?;
//! # Ok(()) }
//! ```

#![deny(rustdoc::broken_intra_doc_links)]

pub mod bsdf;
pub mod distribution;
pub mod environment;
pub mod integrator;
pub mod latlong;
pub mod renderer;
pub mod rng;
pub mod wavefront;

pub use bsdf::Bsdf;
pub use environment::{Environment, EnvironmentConfig, ProbeGeometry};
pub use renderer::{PixelFilter, ReferenceImage, ReferenceRenderer, ReferenceSettings, Tracing, MAX_BOUNCES, MAX_SPP};

/// Errors of the reference renderer.
#[derive(Debug, thiserror::Error)]
pub enum ReferenceError {
    /// An invalid setting or image (size, samples, bounces).
    #[error("{0}")]
    BadOption(String),
    /// The scene or a shared setting the renderer refuses.
    #[error(transparent)]
    Render(#[from] probelight_render::RenderError),
    /// A probe size that does not fit its mapping, or a bad probe frame.
    #[error(transparent)]
    Mapping(#[from] probelight_probe::mapping::MappingError),
    /// The ray-casting backend is unavailable or failed.
    #[error(transparent)]
    Backend(#[from] probelight_transfer::BakeError),
    /// [`ReferenceRenderer::render`] before any probe frame was set.
    #[error("no probe frame set")]
    NoProbe,
    /// Cancelled through the flag given to [`ReferenceRenderer::render`].
    #[error("rendering cancelled")]
    Cancelled,
}
