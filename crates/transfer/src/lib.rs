//! Precomputed radiance transfer (PRT) baking: Hajisharif's (2012) off-line step
//! (eqs 1.8, 2.7, 1.16; Sloan, Kautz & Snyder 2002).
//!
//! Pipeline: load meshes ([`mesh::Mesh::load`]: PLY, OBJ, glTF 2.0) →
//! assemble a [`mesh::Scene`] (normals, albedo, optional ground plane) →
//! build a ray caster ([`trace::Backend::build`]) → [`bake::bake`] the
//! per-vertex SH transfer vectors → store them as a [`prt::PrtScene`]
//! (`.prt`, format in [`prt`]) → [`export`] to `.npy` or glTF.
//!
//! SH conventions (order = bands, index `l(l+1)+m`, axes) are those of
//! [probelight_sh#conventions]. Transfer vectors multiply **radiance** SH
//! coefficients: exit radiance `B = albedo/π · Σ_j L_j T_j`.
#![deny(rustdoc::broken_intra_doc_links)]

pub mod bake;
pub mod export;
pub mod mesh;
pub mod procedural;
pub mod prt;
pub mod sampling;
pub mod trace;
pub mod unshadowed;

pub use bake::{bake, BakeOptions, Progress, Transfer, TransferKind};
pub use mesh::{GroundPlane, LoadReport, Mesh, MeshError, MeshFormat, MeshLimits, Scene};
pub use prt::{PrtError, PrtScene};
pub use sampling::SamplePattern;
pub use trace::{Backend, RayCaster};
pub use unshadowed::unshadowed_transfer;

/// Errors of a bake.
#[derive(Debug, thiserror::Error)]
pub enum BakeError {
    /// The SH order is outside `1 ..= 8`.
    #[error("transfer order {0} is out of range: orders are numbers of bands, 1 ..= {max}", max = bake::MAX_TRANSFER_ORDER)]
    OrderOutOfRange(usize),
    /// Zero samples requested.
    #[error("the number of samples must be at least 1")]
    NoSamples,
    /// Shadowed or interreflected transfer was asked for without a ray caster.
    #[error("{0} transfer needs a ray caster")]
    NoRayCaster(&'static str),
    /// The backend is unavailable or failed to initialise (e.g. Embree 3 is
    /// not installed: the message names what to install).
    #[error("ray-casting backend: {0}")]
    Backend(String),
    /// [`Progress::cancel`] was called.
    #[error("bake cancelled")]
    Cancelled,
}
