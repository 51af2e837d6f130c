//! HDR light probes: the frames that become lighting.
//!
//! * [`image`] — the in-memory HDR frame ([`HdrImage`], linear RGB `f32`).
//! * [`io`] — reading and writing OpenEXR, Radiance `.hdr`, PFM; raw float frames.
//! * [`source`] — [`source::FrameSource`], the one frame source: files, printf patterns,
//!   directories, raw streams, the synthetic sequence, frames in memory; decoded ahead.
//! * [`sequence`] — which files an input names (printf patterns, directories, natural order).
//! * [`sanitize`] — the NaN / Inf / negative pixel policy, with per-frame counts.
//! * [`mapping`] — direction ↔ pixel for mirror ball, angular map,
//!   equirectangular and cube maps, with the exact solid angle of every pixel.
//! * [`downsample`] — 2×2 box and area-exact arbitrary-factor reduction.
//! * [`synth`] — the synthetic light-probe sequence (the built-in default),
//!   with high-accuracy reference SH coefficients.
//! * [`analyze`] — probe statistics and mapping guesses (`probe info`), and
//!   reconstruction of an environment image from SH coefficients.
//!
//! Directions follow the world convention of
//! [`probelight_sh`'s conventions](probelight_sh#conventions): right-handed,
//! +Y up, −Z forward; pixel centres at `(i + 0.5, j + 0.5)`, row 0 on top.

#![deny(rustdoc::broken_intra_doc_links)]

pub mod analyze;
pub mod downsample;
pub mod error;
pub mod image;
pub mod io;
pub mod mapping;
pub mod pixels;
pub mod sanitize;
pub mod sequence;
pub mod source;
pub mod synth;

pub use error::ProbeError;
pub use image::HdrImage;
pub use mapping::Mapping;
pub use pixels::Pixels;
