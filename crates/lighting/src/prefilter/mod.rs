//! Per-frame GGX prefiltering of probe frames for glossy and metallic
//! surfaces: the split-sum approximation (Karis, "Real Shading in Unreal
//! Engine 4", SIGGRAPH 2013) rebuilt for every frame.
//!
//! ```text
//! probe frame (any mapping) ─► cube, face n (cube::Resampler: area-weighted gather, built once)
//!        ─► solid-angle-weighted pyramid n, n/2, … 1 (cube::Pyramid)
//!        ─► GGX chain: level ℓ, face n/2^ℓ, roughness r_ℓ (ggx: filtered importance sampling)
//! shading: prefiltered(R, r) · DFG(n·v, r)  + multiple-scattering term (dfg)
//! ```
//!
//! * [`cube`] — the cube layout (the probe crate's OpenEXR strip
//!   [`CubeMap`](probelight_probe::mapping::CubeMap)), fast lookups, the
//!   mip pyramid and the resampling of any probe mapping into a cube.
//! * [`ggx`] — roughness per level (Filament's mapping), the level kernels,
//!   filtered importance sampling (Křivánek & Colbert 2008), why a 10⁵:1
//!   sun gives neither fireflies nor ringing, and the brute-force GGX
//!   integral every level is tested against.
//! * `gpu` — [`Prefilter::gpu`]: the WGSL copy ([`probelight_gpu::GpuPrefilter`])
//!   built from this module's tables, reading the frame the SH projector
//!   uploaded.
//! * [`dfg`] — the `(n·v, r)` table of the split sum's second factor and
//!   Fdez-Agüera's (2019) multiple-scattering energy compensation.
//!
//! Each level's kernel is resolved once per texel into a gather table
//! ([`ggx::LevelGather`]: the pyramid texels its samples read, their weights
//! summed), so a frame costs one sparse gather per level; the per-sample
//! filter ([`ggx::filter_level`]) is its reference and the GPU copy's
//! formulation.
//!
//! [`Prefilter`] is the per-frame entry point ([`PrefilterConfig`] → resample,
//! pyramid, chain); [`GgxChain`] starts from a cube. [`SpecularCube::sample`]
//! is the shading lookup (level blend at `lod(r)`), the specification of the
//! GPU copy in `probelight_gpu`. Everything runs on rayon's pool (rows of
//! texels in parallel); run it inside a one-thread pool for one core.

pub mod cube;
pub mod dfg;
pub mod ggx;
mod gpu;

use probelight_probe::{HdrImage, Mapping};

use self::cube::{Cube, Pyramid, Resampler};
use self::ggx::{kernel, level_roughness, level_samples, roughness_lod, KernelSample, LevelGather};
use crate::LightingError;

/// The largest face size [`PrefilterConfig::check`] accepts (6·1024² texels,
/// 72 MiB per level 0 in f32 RGB).
pub const MAX_FACE_SIZE: usize = 1024;

/// How frames are prefiltered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrefilterConfig {
    /// Face size `n` of the cube and level 0 (a power of two), default 128.
    pub face_size: usize,
    /// Levels of the GGX chain (`n / 2^(levels − 1) ≥ 1`), default 5
    /// (faces 128 … 8, perceptual roughness 0, 0.134, 0.293, 0.5, 1).
    pub levels: usize,
    /// Importance samples per texel of level 1, default 32 (Filament's
    /// `IBLPrefilterContext` default); level `ℓ` uses 4^(ℓ−1) times as many,
    /// at most 1024 ([`ggx::level_samples`]: every level costs the same).
    pub samples: u32,
}

impl Default for PrefilterConfig {
    fn default() -> Self {
        Self { face_size: 128, levels: 5, samples: 32 }
    }
}

impl PrefilterConfig {
    /// The default chain at face size `n` (`render --specular-size`): 5
    /// levels, fewer below 64 so that the smallest face stays 4 texels;
    /// checked ([`check`](Self::check)).
    pub fn with_face_size(n: usize) -> Result<Self, LightingError> {
        let levels = (n.max(1).trailing_zeros() as usize).saturating_sub(1).min(5);
        let config = PrefilterConfig { face_size: n, levels, ..PrefilterConfig::default() };
        config.check()?;
        Ok(config)
    }

    /// Checks the sizes.
    pub fn check(&self) -> Result<(), LightingError> {
        let n = self.face_size;
        if !n.is_power_of_two() || !(2..=MAX_FACE_SIZE).contains(&n) {
            return Err(LightingError::BadSetting(format!(
                "the specular cube's face size must be a power of two in 2..={MAX_FACE_SIZE} (got {n})"
            )));
        }
        if self.levels < 2 || self.levels > n.trailing_zeros() as usize + 1 {
            return Err(LightingError::BadSetting(format!(
                "a {n}² specular cube has 2 to {} GGX levels (got {})",
                n.trailing_zeros() + 1,
                self.levels
            )));
        }
        if self.samples == 0 {
            return Err(LightingError::BadSetting("the GGX prefilter needs at least 1 sample per texel".into()));
        }
        Ok(())
    }
}

/// The GGX chain of one frame: `levels[ℓ]` has face `n / 2^ℓ` and holds the
/// prefiltered radiance at perceptual roughness [`ggx::level_roughness`]`(ℓ)`.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecularCube {
    /// The levels, level 0 (mirror) first.
    pub levels: Vec<Cube>,
}

impl SpecularCube {
    /// Perceptual roughness of level `level`.
    pub fn roughness(&self, level: usize) -> f32 {
        level_roughness(level, self.levels.len())
    }

    /// The shading lookup: prefiltered radiance along unit `dir` at
    /// perceptual roughness `r`: bilinear in levels `⌊lod⌋`, `⌊lod⌋ + 1` at
    /// `lod = (L − 1)·r(2 − r)`, blended linearly (as a GPU's trilinear
    /// filter over the chain).
    pub fn sample(&self, dir: [f32; 3], roughness: f32) -> [f32; 3] {
        let lod = roughness_lod(roughness, self.levels.len());
        let l0 = (lod.floor() as usize).min(self.levels.len() - 1);
        let f = lod - l0 as f32;
        let p = Cube::locate(dir);
        let a = self.levels[l0].bilinear(p);
        if f <= 0.0 || l0 + 1 == self.levels.len() {
            return a;
        }
        let b = self.levels[l0 + 1].bilinear(p);
        [0, 1, 2].map(|k| a[k] + f * (b[k] - a[k]))
    }
}

/// Cube → GGX chain: the pyramid and the level kernels, built once.
#[derive(Debug, Clone)]
pub struct GgxChain {
    config: PrefilterConfig,
    pyramid: Pyramid,
    kernels: Vec<Vec<KernelSample>>,
    /// The kernels resolved per texel (the fast path; `ggx::filter_level`
    /// is its reference), built by the first [`filter`](GgxChain::filter):
    /// a chain whose only use is the GPU copy's tables never builds them.
    gathers: Vec<LevelGather>,
    /// The pyramid flattened for the gathers.
    flat: Vec<[f32; 3]>,
    out: SpecularCube,
}

impl GgxChain {
    /// The pyramid for faces of `config.face_size` and one kernel per level
    /// above 0.
    pub fn new(config: &PrefilterConfig) -> Result<Self, LightingError> {
        config.check()?;
        let n = config.face_size;
        let kernels: Vec<Vec<KernelSample>> =
            (1..config.levels).map(|l| kernel(level_roughness(l, config.levels), level_samples(config.samples, l), n)).collect();
        let out = SpecularCube { levels: (0..config.levels).map(|l| Cube::new(n >> l)).collect() };
        Ok(Self { config: *config, pyramid: Pyramid::new(n), kernels, gathers: Vec::new(), flat: Vec::new(), out })
    }

    /// The configuration.
    pub fn config(&self) -> &PrefilterConfig {
        &self.config
    }

    /// Builds the per-texel gather tables now rather than at the first
    /// [`filter`](GgxChain::filter) (about 0.3 s and 43 MB for the default
    /// 128² chain, BENCHMARKS.md).
    pub fn build_tables(&mut self) {
        if self.gathers.is_empty() {
            let n = self.config.face_size;
            self.gathers = self.kernels.iter().enumerate().map(|(l, k)| LevelGather::new(&self.pyramid, k, n >> (l + 1))).collect();
        }
    }

    /// Bytes of the per-texel gather tables of levels 1… (8 bytes per
    /// distinct tap and 4 per texel; 0 before they are built).
    pub fn table_bytes(&self) -> usize {
        self.gathers.iter().map(|g| 8 * g.taps() + 4 * (g.texels() + 1)).sum()
    }

    /// The kernel of level `ℓ ≥ 1` at index `ℓ − 1` (uploaded by the GPU copy).
    pub fn kernels(&self) -> &[Vec<KernelSample>] {
        &self.kernels
    }

    /// The pyramid of the last filtered cube.
    pub fn pyramid(&self) -> &Pyramid {
        &self.pyramid
    }

    /// Prefilters `cube` (face [`PrefilterConfig::face_size`]).
    pub fn filter(&mut self, cube: &Cube) -> Result<&SpecularCube, LightingError> {
        if cube.face != self.config.face_size || cube.texels.len() != 6 * cube.face * cube.face {
            return Err(LightingError::BadSetting(format!(
                "the GGX chain was built for {0}² faces, got a cube of {1}² faces",
                self.config.face_size, cube.face
            )));
        }
        self.pyramid.base_mut().texels.copy_from_slice(&cube.texels);
        self.filter_base();
        Ok(&self.out)
    }

    /// Rebuilds the pyramid from its base and filters every level.
    fn filter_base(&mut self) {
        self.build_tables();
        self.pyramid.rebuild();
        self.out.levels[0].texels.copy_from_slice(&self.pyramid.levels[0].texels);
        self.pyramid.flatten(&mut self.flat);
        for (l, g) in self.gathers.iter().enumerate() {
            g.apply(&self.flat, &mut self.out.levels[l + 1]);
        }
    }
}

/// Probe frame → GGX chain, for frames of one mapping and size.
#[derive(Debug, Clone)]
pub struct Prefilter {
    resampler: Resampler,
    chain: GgxChain,
}

impl Prefilter {
    /// Builds the resampling table from `mapping` (its size is the frame
    /// size) and the chain.
    pub fn new(config: &PrefilterConfig, mapping: &dyn Mapping) -> Result<Self, LightingError> {
        let chain = GgxChain::new(config)?;
        Ok(Self { resampler: Resampler::new(mapping, config.face_size), chain })
    }

    /// The cube → chain part.
    pub fn chain(&self) -> &GgxChain {
        &self.chain
    }

    /// The resampling table.
    pub fn resampler(&self) -> &Resampler {
        &self.resampler
    }

    /// Builds the chain's per-texel gather tables now
    /// ([`GgxChain::build_tables`]), so that the first frame does not wait.
    pub fn build_tables(&mut self) {
        self.chain.build_tables();
    }

    /// Prefilters one frame (of the mapping's size).
    pub fn prefilter(&mut self, image: &HdrImage) -> Result<&SpecularCube, LightingError> {
        let expected = self.resampler.size();
        let got = (image.width, image.height);
        if got != expected || image.pixels.len() != got.0 * got.1 {
            return Err(LightingError::FrameSize { expected, got });
        }
        self.resampler.resample(image, self.chain.pyramid.base_mut());
        self.chain.filter_base();
        Ok(&self.chain.out)
    }
}
