//! The per-frame wavelet lighting (Ng, Ramamoorthi & Hanrahan 2003), the
//! all-frequency sibling of the SH projection:
//!
//! ```text
//! probe frame (any mapping) ─► cube 6×N² ─► Haar per face ─► K largest terms ─► ℓ (sparse, RGB)
//!   resample: area-weighted,     haar::forward    area-weighted ranking     (optionally incremental,
//!   exact solid angles                                                      Overbeck et al. 2006)
//! ```
//!
//! * [`resample`] — frame → texel radiances `L_t`, the solid-angle-weighted
//!   mean of the pixels in each texel ([`CubeResampler`]).
//! * [`probelight_wavelet::haar::forward`] — `ℓ = H L`, orthonormal, so with
//!   transport baked as `τ = H(T ⊙ Ω)` the shading `Σ τ_k ℓ_k` is the
//!   integral `∫ T L dω` ([`probelight_wavelet`] conventions).
//! * Selection — the `K` largest terms by `|ℓ_k|·Ω(support_k)` (Ng 2003 §5.2's
//!   area weighting, [`probelight_wavelet::select`]), or unweighted, or all.
//! * [`coherence`] — with [`WaveletConfig::incremental`], the approximation
//!   is kept across frames and each frame adds the `K` largest terms of the
//!   residual ([`Incremental`]).
//!
//! The result feeds [`probelight_wavelet::shade()`] with transport rows of
//! the same cube size (on the GPU: `probelight_gpu::wavelet_shade`).
//!
//! # In the lighting stage
//!
//! With `LightingConfig::wavelet` the stage lights every frame this way
//! beside its SH ([`FrameLighting::wavelet`](crate::FrameLighting::wavelet)):
//! [`transform`](WaveletLighting::transform) at submission, from the frame
//! the caller holds, on the CPU on both backends (the resampling is one
//! pass over the pixels with precomputed tables, well within a frame's
//! budget, and its result is the sparse vector the shading needs on any
//! device); the stage's streaming temporal filter on all `D` coefficients
//! at completion (the filters are linear or per-coefficient, and `H` is
//! linear, so filtering `ℓ` is filtering the cube's radiance: the filtered
//! lighting is then approximated, never a filter of a changing set of
//! kept terms); then [`select`](WaveletLighting::select). A frame the
//! change detector reuses reuses the last coefficients (no pass over its
//! pixels); an offline filter (run by the sequence on the SH) leaves the
//! wavelet lighting unfiltered.

pub mod coherence;
pub mod resample;

pub use coherence::Incremental;
pub use resample::{resample_reference, CubeResampler};

use probelight_probe::{HdrImage, Mapping};
use probelight_wavelet::{haar, Cube, SparseVector, Terms, WaveletError};

/// Errors of the wavelet lighting.
#[derive(Debug, thiserror::Error)]
pub enum WaveletLightingError {
    /// Bad parameters (cube size, terms) or inconsistent sizes.
    #[error(transparent)]
    Wavelet(#[from] WaveletError),
    /// A frame of another size than the mapping was built for.
    #[error("frame is {}x{}, the wavelet lighting was set up for {}x{}", got.0, got.1, expected.0, expected.1)]
    FrameSize {
        /// The mapping's image size.
        expected: (usize, usize),
        /// The frame's size.
        got: (usize, usize),
    },
}

/// How frames become wavelet lighting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveletConfig {
    /// Cube face size `N` (a power of two ≤ 64): the baked transport's.
    pub face_size: usize,
    /// `K`: the terms kept per frame (or per update, when incremental).
    pub terms: Terms,
    /// Rank terms by `|ℓ_k|` times the solid angle of their support (Ng
    /// 2003's area weighting) instead of `|ℓ_k|`.
    pub area_weighted: bool,
    /// Keep the approximation across frames and add the `K` largest terms
    /// of the residual each frame (Overbeck et al. 2006).
    pub incremental: bool,
}

impl WaveletConfig {
    /// Checks the face size (a power of two in `1 ..= 64`) and `K ≥ 1`.
    pub fn check(&self) -> Result<(), WaveletError> {
        Cube::new(self.face_size)?;
        if self.terms == Terms::Count(0) {
            return Err(WaveletError::BadTerms("0".into()));
        }
        Ok(())
    }
}

impl Default for WaveletConfig {
    /// 6×32², `K = 200`, area-weighted, not incremental.
    fn default() -> Self {
        Self { face_size: 32, terms: Terms::Count(200), area_weighted: true, incremental: false }
    }
}

/// One frame's wavelet lighting.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveletFrame {
    /// The lighting approximation `ℓ̂` to shade with.
    pub lighting: SparseVector<[f32; 3]>,
    /// The terms that changed this frame: `lighting` itself when not
    /// incremental, the update `δ` when incremental.
    pub update: SparseVector<[f32; 3]>,
}

/// The per-frame wavelet lighting of one mapping and frame size.
#[derive(Debug, Clone)]
pub struct WaveletLighting {
    config: WaveletConfig,
    cube: Cube,
    weights: Option<Vec<f32>>,
    resampler: CubeResampler,
    coeffs: Vec<[f32; 3]>,
    incremental: Option<Incremental>,
}

impl WaveletLighting {
    /// The lighting for frames laid out by `mapping` (tables built here,
    /// once).
    pub fn new(config: WaveletConfig, mapping: &dyn Mapping) -> Result<Self, WaveletLightingError> {
        let cube = Cube::new(config.face_size)?;
        let weights = config.area_weighted.then(|| cube.support_solid_angles().into_iter().map(|w| w as f32).collect());
        let resampler = CubeResampler::new(mapping, &cube);
        let coeffs = vec![[0.0; 3]; cube.texels()];
        let incremental = config.incremental.then(|| Incremental::new(cube.texels()));
        Ok(Self { config, cube, weights, resampler, coeffs, incremental })
    }

    /// The configuration.
    pub fn config(&self) -> &WaveletConfig {
        &self.config
    }

    /// The cube.
    pub fn cube(&self) -> &Cube {
        &self.cube
    }

    /// All `D` coefficients `ℓ = H L` of the last frame (before selection).
    pub fn coefficients(&self) -> &[[f32; 3]] {
        &self.coeffs
    }

    /// Lights one frame: resample, transform, select (or update).
    pub fn process(&mut self, image: &HdrImage) -> Result<WaveletFrame, WaveletLightingError> {
        self.transform(image)?;
        let Self { config, weights, coeffs, incremental, .. } = self;
        select(config, weights.as_deref(), incremental.as_mut(), coeffs)
    }

    /// The first half of [`process`](Self::process): resamples `image` and
    /// transforms it, `ℓ = H L` (all `D` terms, also kept as
    /// [`coefficients`](Self::coefficients)).
    pub fn transform(&mut self, image: &HdrImage) -> Result<&[[f32; 3]], WaveletLightingError> {
        self.resampler.resample(image, &mut self.coeffs)?;
        haar::forward(&mut self.coeffs, self.cube.face_size());
        Ok(&self.coeffs)
    }

    /// The second half of [`process`](Self::process): the `K` terms of
    /// `coeffs` (all `D` of a frame's coefficients, e.g. from
    /// [`transform`](Self::transform) and then temporally filtered), or the
    /// incremental update towards them.
    pub fn select(&mut self, coeffs: &[[f32; 3]]) -> Result<WaveletFrame, WaveletLightingError> {
        if coeffs.len() != self.cube.texels() {
            return Err(WaveletError::Length { what: "wavelet coefficients", expected: self.cube.texels(), got: coeffs.len() }.into());
        }
        select(&self.config, self.weights.as_deref(), self.incremental.as_mut(), coeffs)
    }

    /// Forgets the incremental approximation (a cut in the sequence).
    pub fn reset(&mut self) {
        if let Some(inc) = &mut self.incremental {
            inc.reset();
        }
    }
}

/// The selection of [`WaveletLighting::select`] on its parts.
fn select(
    config: &WaveletConfig,
    weights: Option<&[f32]>,
    incremental: Option<&mut Incremental>,
    coeffs: &[[f32; 3]],
) -> Result<WaveletFrame, WaveletLightingError> {
    match incremental {
        None => {
            let lighting = SparseVector::largest(coeffs, weights, config.terms)?;
            Ok(WaveletFrame { update: lighting.clone(), lighting })
        }
        Some(inc) => {
            let update = inc.update(coeffs, weights, config.terms)?;
            let lighting = SparseVector::largest(inc.approximation(), None, Terms::All)?;
            Ok(WaveletFrame { lighting, update })
        }
    }
}
