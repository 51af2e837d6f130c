//! Temporal filtering of per-frame SH lighting coefficients against flicker.
//!
//! A light-probe video gives one coefficient vector per frame; sensor noise,
//! compression and auto-exposure make those estimates flicker, which a
//! renderer turns into visibly pulsing lighting. The filters here smooth the
//! coefficient sequence in time:
//!
//! | spec (CLI)                  | type        | what it does                                             |
//! |-----------------------------|-------------|----------------------------------------------------------|
//! | `none`                      | [`Passthrough`] | output = input                                       |
//! | `linear`                    | [`Linear`]  | mean of frames `k−1` and `k` (Hajisharif's (2012) interpolation) |
//! | `ema:SECONDS`               | [`Ema`]     | exponential smoothing, time constant in seconds          |
//! | `one-euro[:MINCUTOFF[:BETA]]` | [`OneEuro`] | speed-adaptive low-pass (Casiez et al. 2012)          |
//! | `gaussian:SIGMA`            | [`filter_offline`] | zero-phase Gaussian over the whole sequence (σ in s) |
//!
//! All streaming filters implement [`TemporalFilter`] and take timestamps in
//! seconds, so a variable frame interval is handled and the time constants
//! mean the same at 25, 30 or 60 fps. Coefficient vectors are `&[[f64; 3]]`
//! of any length (RGB per coefficient), usually `order²` radiance
//! coefficients (see [`probelight_sh`'s conventions]), but nothing here
//! depends on that.
//!
//! Every filter is *linear and applied identically to all coefficients*
//! (One-Euro shares one adaptive cutoff across the vector). A time-linear
//! filter applied to SH coefficients equals the same filter applied to the
//! radiance of every direction, so the filtered lighting is still a
//! consistent environment — no coefficient lags behind another.
//!
//! [`ChangeDetector`] decides from a thumbnail of the frame whether a new
//! projection is needed at all, with a stated bound on the coefficient error
//! that skipping allows.
//!
//! [`probelight_sh`'s conventions]: https://docs.rs/probelight-sh

#![deny(rustdoc::broken_intra_doc_links)]

mod change;
mod filters;
mod offline;
mod spec;

pub use change::{ChangeDecision, ChangeDetector};
pub use filters::{Ema, Linear, OneEuro, Passthrough, TemporalFilter};
pub use offline::{filter_offline, gaussian_offline, GAUSSIAN_TRUNCATION_SIGMAS};
pub use spec::FilterSpec;

/// Errors of the temporal crate (invalid user-supplied specs or sequences).
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TemporalError {
    /// The filter name is not one of `none`, `linear`, `ema`, `one-euro`, `gaussian`.
    #[error("unknown temporal filter {0:?}: expected none, linear, ema:SECONDS, one-euro[:MINCUTOFF[:BETA]] or gaussian:SIGMA")]
    UnknownFilter(String),
    /// A parameter is missing, not a number, or out of range.
    #[error("temporal filter {filter}: {why}")]
    BadParameter { filter: &'static str, why: String },
    /// The filter needs the whole sequence (zero-phase), so it cannot stream.
    #[error("the {0} filter is zero-phase and needs the whole sequence: use it offline")]
    NotStreaming(&'static str),
    /// `times` and `frames` of an offline sequence differ in length, or frames differ in length.
    #[error("sequence shape mismatch: {0}")]
    ShapeMismatch(String),
    /// Timestamps of an offline sequence must increase strictly.
    #[error("timestamps must increase strictly, but t[{index}] = {t} follows {prev}")]
    TimesNotIncreasing { index: usize, t: f64, prev: f64 },
    /// A change-detector threshold or thumbnail that cannot be used.
    #[error("change detector: {0}")]
    BadDetector(String),
}
