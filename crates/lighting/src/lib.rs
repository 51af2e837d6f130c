//! The one lighting stage of probelight: every front end (`probelight
//! project`, `render`, `view`, `demo`, the server, the Python package)
//! turns probe frames into lighting through [`LightingStage`], so they
//! cannot drift apart.
//!
//! ```text
//!               ┌─ change detector (thumbnail) ─┐ unchanged: reuse the last projection
//! probe frame ──┤                               ▼
//!               └─► projection ──► L_lm ──► window ──► temporal filter ──► lighting
//!                   CPU: ProjectionStage (mask, downsample, SIMD projector)
//!                   GPU: GpuProjector (upload once, downsample, compute projection)
//! ```
//!
//! * **Projection** — `L_lm = Σ_p L_p Y_lm(ω_p) Ω_p` with the exact solid
//!   angles `Ω_p` of the mapping, after optional area-exact downsampling by
//!   `K` ([`probelight_project::stage`], the CPU specification; the GPU
//!   projector of [`probelight_gpu`] is tested against it to 1e-4 of `L00`).
//! * **Window** — [`Window`] against ringing (Sloan 2008, "Stupid Spherical
//!   Harmonics (SH) Tricks"), applied to every projection.
//! * **Temporal filter** — the streaming filters of [`probelight_temporal`]
//!   at media time `t` (seconds), so a dropped frame is seen as a longer
//!   time step. Offline filters (zero-phase Gaussian) need the whole
//!   sequence: the stage passes the windowed coefficients through and the
//!   sequence ([`sequence`]) runs [`probelight_temporal::filter_offline`].
//! * **Change detector** — with [`LightingConfig::skip_threshold`], a
//!   thumbnail of each frame is compared with the last projected one
//!   ([`ChangeDetector`], whose bound is `|ΔL_lm| ≤ r·S·√((2l+1)/4π)`); a
//!   frame that changed less reuses the last projection.
//!
//! # Backends
//!
//! [`Backend::Cpu`] projects with the SIMD/multithreaded CPU projector,
//! [`Backend::Gpu`] with compute shaders, [`Backend::Auto`] (the default)
//! picks the GPU on a hardware adapter and the CPU on a software one
//! (lavapipe, llvmpipe: there the CPU projector is about 300× faster, since
//! the "GPU" is the same cores emulating barriers) or without any adapter.
//! The GPU projector uploads each frame once into a frame slot that a
//! renderer may bind for reflections and the backdrop
//! ([`LightingStage::gpu_projector`]).
//!
//! # Dominant lights
//!
//! With [`LightingConfig::lights`] (default: none, and the stage is then
//! exactly the SH stage above), every projected frame also yields `K`
//! directional lights ([`lights`]): extracted from the full-resolution frame
//! when it is submitted, tracked and smoothed with the stage's streaming
//! filter when its SH is complete, and their energy removed from the
//! projection before the window and the filter, so [`FrameLighting::lighting`]
//! is the residual SH. A frame the change detector reuses reuses the last
//! extraction too (no pass over its pixels); the tracker still sees it, at
//! its own media time. Both backends share this CPU step: it reads the
//! frame the caller holds, not the GPU's copy.
//!
//! # Glossy: the frame's GGX chain
//!
//! With [`LightingConfig::specular`] (default: none), every projected frame
//! is also prefiltered into a GGX mip chain ([`prefilter`]: the split sum of
//! Karis 2013, by filtered importance sampling), the specular half of a
//! glossy material's lighting: [`FrameLighting::specular`] is the chain of
//! the same frame as the SH (never a neighbour's), not temporally filtered
//! (the shading reads it as it reads the frame for a mirror). On the CPU
//! backend it is computed at submission from the caller's frame; on the GPU
//! backend it is computed from the frame slot the projector uploaded (no
//! second upload), submitted with the projection and read back at
//! completion into that slot's own staging buffer, so frames in flight in
//! other slots neither wait for it nor overwrite it. A frame the change
//! detector reuses reuses the last chain (the same `Arc`, no pass).
//!
//! # All-frequency: the frame's Haar-wavelet lighting
//!
//! With [`LightingConfig::wavelet`] (default: none), every frame is also
//! lit in the Haar basis of a cube ([`wavelet`]: Ng, Ramamoorthi & Hanrahan
//! 2003; with `incremental`, Overbeck et al. 2006), for all-frequency
//! shadows from transport baked with `bake --basis haar`:
//! [`FrameLighting::wavelet`] is the `K`-term lighting of the same frame as
//! the SH. It is computed on the CPU on both backends, from the frame the
//! caller holds: resampled and transformed at submission, filtered by the
//! stage's streaming filter (a second instance of it, over all `D`
//! coefficients) and approximated at completion ([`wavelet`]'s docs, "In
//! the lighting stage", say why in that order). A frame the change detector
//! reuses reuses the last coefficients; without a streaming filter it
//! shares the last frame's lighting (the same `Arc`).
//!
//! # Asynchronous use
//!
//! [`LightingStage::process`] lights one frame and waits. A pipeline that
//! overlaps frames calls [`LightingStage::submit`] (upload and dispatch,
//! not waited for) and later [`LightingStage::complete`] (wait for that
//! frame's coefficients only, window, filter); on the CPU backend `submit`
//! already computes the projection.
//!
//! # Sequences
//!
//! [`LitSequence`] ([`sequence`]) is the one loop over a probe sequence
//! every front end drives: which frame is next (in order, a shard, or paced
//! by the [`Pacer`] of [`pacer`]), its media time (`serial / fps`, unwrapped
//! across loops), the offline filters, buffer recycling.
//!
//! SH conventions (order = bands, index, axes) are
//! [`probelight_sh`'s](probelight_sh#conventions); the stage's output is
//! radiance SH in that convention. Adapters to engines sit at the edges
//! (`probelight_sh::convention`).

#![deny(rustdoc::broken_intra_doc_links)]

pub mod lights;
pub mod pacer;
pub mod prefilter;
pub mod sequence;
pub mod wavelet;

pub use pacer::{Pacer, Pacing, Tick};
pub use sequence::{check_filter, Advance, LitFrame, LitSequence, SequenceConfig, SequenceError, Shard, ShardPlan};

use std::sync::Arc;
use std::time::Instant;

use probelight_gpu::{GpuContext, GpuPrefilter, GpuProjector, PrefilterReadback, ProjectorConfig, UploadFormat};
use probelight_probe::downsample::{downsample, output_size};
use probelight_probe::mapping::{MappingSpec, ProbeAxes};
use probelight_probe::HdrImage;
use probelight_project::stage::{resampled_mapping, DownsampleMode, ProjectionConfig, ProjectionStage};
use probelight_sh::{RadianceSh, Window};
use probelight_temporal::{ChangeDetector, FilterSpec, TemporalFilter};

use lights::{Extraction, Light, LightsConfig, LightsStage};
use prefilter::cube::Cube;
use prefilter::{Prefilter, PrefilterConfig, SpecularCube};
use wavelet::{WaveletConfig, WaveletFrame, WaveletLighting, WaveletLightingError};

/// Errors of the lighting stage.
#[derive(Debug, thiserror::Error)]
pub enum LightingError {
    /// A mapping that does not fit the frames.
    #[error(transparent)]
    Mapping(#[from] probelight_probe::mapping::MappingError),
    /// Downsampling (thumbnail of the change detector).
    #[error(transparent)]
    Downsample(#[from] probelight_probe::downsample::DownsampleError),
    /// The CPU projection stage.
    #[error(transparent)]
    Stage(#[from] probelight_project::stage::StageError),
    /// SH parameters.
    #[error(transparent)]
    Sh(#[from] probelight_sh::ShError),
    /// A temporal filter or the change detector.
    #[error(transparent)]
    Temporal(#[from] probelight_temporal::TemporalError),
    /// The GPU projector or device.
    #[error(transparent)]
    Gpu(#[from] probelight_gpu::GpuError),
    /// GPU projection asked for without a GPU context.
    #[error("GPU projection needs a GPU adapter, and none is open: project on the CPU instead")]
    NoGpu,
    /// The mapping cannot be guessed from the frame size.
    #[error("cannot guess the mapping of a {0}x{1} probe from its aspect: give the mapping explicitly")]
    UnknownMapping(usize, usize),
    /// A frame whose size differs from the one the stage was built for.
    #[error("the frame is {}x{}, but the sequence started with {}x{} frames: all frames must share one size", got.0, got.1, expected.0, expected.1)]
    FrameSize {
        /// The stage's frame size (width, height).
        expected: (usize, usize),
        /// The frame's size.
        got: (usize, usize),
    },
    /// The wavelet lighting ([`LightingConfig::wavelet`]).
    #[error(transparent)]
    Wavelet(#[from] WaveletLightingError),
    /// A setting out of range or inconsistent with another.
    #[error("{0}")]
    BadSetting(String),
}

/// Where the SH projection runs (module docs, "Backends").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Backend {
    /// The GPU on a hardware adapter; the CPU on a software adapter or
    /// without one.
    #[default]
    Auto,
    /// The CPU projection stage (SIMD, rayon).
    Cpu,
    /// Compute shaders ([`GpuProjector`]); fails without a GPU context.
    Gpu,
}

impl Backend {
    /// Every backend, in declaration order.
    pub const ALL: [Self; 3] = [Self::Auto, Self::Cpu, Self::Gpu];

    /// The backend's name on command lines (`auto`, `cpu`, `gpu`).
    pub fn name(self) -> &'static str {
        match self {
            Backend::Auto => "auto",
            Backend::Cpu => "cpu",
            Backend::Gpu => "gpu",
        }
    }

    /// The backend used with `gpu` (the open context, if any): `Auto`
    /// resolved, `Gpu` refused without a context.
    pub fn resolve(self, gpu: Option<&GpuContext>) -> Result<ResolvedBackend, LightingError> {
        match (self, gpu) {
            (Backend::Cpu, _) | (Backend::Auto, None) => Ok(ResolvedBackend::Cpu),
            (Backend::Gpu, None) => Err(LightingError::NoGpu),
            (Backend::Gpu, Some(_)) => Ok(ResolvedBackend::Gpu),
            (Backend::Auto, Some(ctx)) if is_software(ctx) => Ok(ResolvedBackend::Cpu),
            (Backend::Auto, Some(_)) => Ok(ResolvedBackend::Gpu),
        }
    }
}

impl std::str::FromStr for Backend {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL.into_iter().find(|b| b.name().eq_ignore_ascii_case(s)).ok_or_else(|| format!("{s:?}: expected auto, cpu or gpu"))
    }
}

impl std::fmt::Display for Backend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The backend a stage actually runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResolvedBackend {
    /// CPU projection.
    Cpu,
    /// GPU projection.
    Gpu,
}

/// Whether `ctx` is a software adapter (wgpu's `DeviceType::Cpu`: lavapipe,
/// llvmpipe, WARP).
pub fn is_software(ctx: &GpuContext) -> bool {
    ctx.info.device_type == wgpu::DeviceType::Cpu
}

/// Options of the GPU backend only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GpuOptions {
    /// Texel format of the frame upload (f32 exact; f16 half the bytes).
    pub upload: UploadFormat,
    /// Frame slots (`1 ..= probelight_gpu::project::MAX_SLOTS`): 2 lets a
    /// pipeline upload and project frame `k + 1` while frame `k` is
    /// rendered from its own slot.
    pub slots: usize,
    /// GPU timestamps of the passes (where the adapter has them).
    pub timing: bool,
}

impl Default for GpuOptions {
    fn default() -> Self {
        GpuOptions { upload: UploadFormat::F32, slots: 1, timing: false }
    }
}

/// What the stage does to every frame: the one configuration behind every
/// command's lighting options.
#[derive(Debug, Clone, PartialEq)]
pub struct LightingConfig {
    /// The probe's mapping; `None` guesses it from the frame's aspect
    /// ([`probelight_probe::mapping::guess`]).
    pub mapping: Option<MappingSpec>,
    /// The probe's frame (axis remap, `world_from_probe`).
    pub frame: ProbeAxes,
    /// SH order (bands).
    pub order: usize,
    /// Downsampling factor `K ≥ 1` before projection.
    pub downsample: usize,
    /// Downsampling algorithm (the GPU implements [`DownsampleMode::Area`]).
    pub downsample_mode: DownsampleMode,
    /// SH window against ringing.
    pub window: Window,
    /// Temporal filter (streaming; an offline filter passes through, module docs).
    pub filter: FilterSpec,
    /// Relative change below which a frame is not re-projected
    /// ([`ChangeDetector`]); `None` projects every frame.
    pub skip_threshold: Option<f64>,
    /// Where the projection runs.
    pub backend: Backend,
    /// Options of the GPU backend.
    pub gpu: GpuOptions,
    /// Dominant lights (module docs, "Dominant lights"); the default extracts none.
    pub lights: LightsConfig,
    /// The per-frame GGX prefilter (module docs, "Glossy"); `None` (the
    /// default) prefilters nothing.
    pub specular: Option<PrefilterConfig>,
    /// The per-frame Haar-wavelet lighting (module docs, "All-frequency");
    /// `None` (the default) computes none.
    pub wavelet: Option<WaveletConfig>,
}

impl Default for LightingConfig {
    fn default() -> Self {
        LightingConfig {
            mapping: None,
            frame: ProbeAxes::Default,
            order: 4,
            downsample: 1,
            downsample_mode: DownsampleMode::Area,
            window: Window::None,
            filter: FilterSpec::None,
            skip_threshold: None,
            backend: Backend::Auto,
            gpu: GpuOptions::default(),
            lights: LightsConfig::default(),
            specular: None,
            wavelet: None,
        }
    }
}

impl LightingConfig {
    /// Checks the settings that do not depend on the frames.
    pub fn check(&self) -> Result<(), LightingError> {
        probelight_sh::check_order(self.order)?;
        self.downsample_mode.check_factor(self.downsample)?;
        self.lights.check()?;
        if let Some(specular) = &self.specular {
            specular.check()?;
        }
        if let Some(wavelet) = &self.wavelet {
            wavelet.check().map_err(|e| LightingError::BadSetting(format!("wavelet lighting: {e}")))?;
        }
        if let Some(th) = self.skip_threshold {
            if !(th.is_finite() && th >= 0.0) {
                return Err(LightingError::BadSetting(format!("the skip threshold {th} must be a finite number >= 0")));
            }
        }
        Ok(())
    }

    /// The mapping of `width × height` frames: the configured one, or the
    /// one their aspect suggests.
    pub fn resolve_mapping(&self, width: usize, height: usize) -> Result<MappingSpec, LightingError> {
        match self.mapping {
            Some(m) => Ok(m),
            None => {
                probelight_probe::mapping::guess(width, height).map(MappingSpec::new).ok_or(LightingError::UnknownMapping(width, height))
            }
        }
    }
}

/// Milliseconds of the stage's parts for one frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LightingTimings {
    /// Frame to the GPU (packing and queueing; GPU backend).
    pub upload: f64,
    /// Downsampling (CPU, or the GPU pass waited for in [`Wait::Stages`]).
    pub downsample: f64,
    /// SH projection, including reading the coefficients back (GPU); the
    /// wait for them when submitted asynchronously.
    pub project: f64,
    /// Change detection (thumbnail and comparison).
    pub detect: f64,
    /// Window and temporal filter.
    pub filter: f64,
    /// Dominant lights: extraction (at submission) and tracking.
    pub lights: f64,
    /// GGX prefilter: the CPU chain (at submission), or reading the GPU's
    /// back (at completion).
    pub specular: f64,
    /// Wavelet lighting: resampling and transform (at submission), filter
    /// and selection (at completion).
    pub wavelet: f64,
}

/// How [`LightingStage::submit`] waits on the GPU backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wait {
    /// Upload and dispatch only; [`LightingStage::complete`] waits for the
    /// coefficients.
    Async,
    /// Every pass submitted and waited for in turn, so the timings are the
    /// passes' wall-clock times.
    Stages,
}

/// A frame handed to [`LightingStage::submit`], to be completed.
#[derive(Debug)]
#[must_use = "a submitted frame is completed or discarded"]
pub struct Pending {
    slot: usize,
    ready: Option<RadianceSh>,
    reused: bool,
    timings: LightingTimings,
    /// The frame's lights, extracted at submission.
    lights: Option<Extraction>,
    /// The frame's GGX chain, if configured.
    specular: Option<PendingSpecular>,
    /// The frame's wavelet coefficients (all `D`), if configured.
    wavelet: Option<Arc<Vec<[f32; 3]>>>,
}

/// A frame's GGX chain: computed (CPU, or reused) or in its GPU slot's
/// read-back buffer.
#[derive(Debug)]
enum PendingSpecular {
    Ready(Arc<SpecularCube>),
    Gpu,
}

impl Pending {
    /// The GPU frame slot holding the frame (0 on the CPU backend).
    pub fn slot(&self) -> usize {
        self.slot
    }
}

/// The lighting of one frame.
#[derive(Debug, Clone)]
pub struct FrameLighting {
    /// The windowed projection (before the temporal filter); with lights,
    /// the windowed residual (the projection less the lights' energy).
    pub windowed: RadianceSh,
    /// The lighting: windowed and filtered (for an offline filter, equal to
    /// `windowed`; module docs).
    pub lighting: RadianceSh,
    /// The dominant lights, tracked and filtered (empty without
    /// [`LightingConfig::lights`]; unfiltered with an offline filter).
    pub lights: Vec<Light>,
    /// The frame's GGX chain (module docs, "Glossy"; `None` without
    /// [`LightingConfig::specular`]).
    pub specular: Option<Arc<SpecularCube>>,
    /// The frame's Haar-wavelet lighting (module docs, "All-frequency";
    /// `None` without [`LightingConfig::wavelet`]).
    pub wavelet: Option<Arc<WaveletFrame>>,
    /// Whether the change detector reused the last projection.
    pub reused: bool,
    /// The GPU frame slot holding the frame (0 on the CPU backend).
    pub slot: usize,
    /// Where the time went.
    pub timings: LightingTimings,
}

/// Which parts a [`LightingStage::reconfigure`] rebuilt.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Rebuilt {
    /// The projector (order, mapping, frame, downsampling, backend, upload, slots).
    pub projector: bool,
    /// The temporal filter (its state reset).
    pub filter: bool,
}

enum Projection {
    Cpu(Box<ProjectionStage>),
    Gpu { ctx: Arc<GpuContext>, projector: Box<GpuProjector> },
}

/// The change detector and how its thumbnail is made.
struct Detector {
    detector: ChangeDetector,
    /// CPU: factor from the projected (downsampled) image; GPU: from the
    /// full frame (the downsampled image stays on the GPU).
    factor: usize,
}

/// The lighting stage (module docs).
pub struct LightingStage {
    config: LightingConfig,
    size: (usize, usize),
    spec: MappingSpec,
    gpu: Option<Arc<GpuContext>>,
    projection: Projection,
    filter: Box<dyn TemporalFilter>,
    detector: Option<Detector>,
    /// The last projection (unwindowed), reused for unchanged frames.
    last: Option<RadianceSh>,
    /// Extraction and tracking of the dominant lights, if configured.
    lights: Option<LightsStage>,
    /// The last frame's extraction, reused with its projection.
    last_lights: Option<Extraction>,
    /// The GGX prefilter, if configured.
    specular: Option<SpecularStage>,
    /// The last frame's chain, reused with its projection.
    last_specular: Option<Arc<SpecularCube>>,
    /// The wavelet lighting, if configured.
    wavelet: Option<WaveletStage>,
}

/// The wavelet lighting in the stage (module docs, "All-frequency").
struct WaveletStage {
    lighting: WaveletLighting,
    /// A second instance of the stage's streaming filter (none for
    /// `FilterSpec::None` and an offline filter), over all `D` coefficients.
    filter: Option<Box<dyn TemporalFilter>>,
    /// The last transformed coefficients, reused with the projection.
    last: Option<Arc<Vec<[f32; 3]>>>,
    /// The last frame's lighting, shared by reused frames without a filter.
    last_frame: Option<Arc<WaveletFrame>>,
    /// Scratch: the coefficients in `f64` for the filter, and back.
    scratch: Vec<[f64; 3]>,
    filtered: Vec<[f32; 3]>,
}

impl WaveletStage {
    fn new(c: &LightingConfig, spec: MappingSpec, (w, h): (usize, usize)) -> Result<Option<Self>, LightingError> {
        let Some(config) = c.wavelet else { return Ok(None) };
        let lighting = WaveletLighting::new(config, spec.build(w, h, &c.frame)?.as_ref())?;
        // no filter for `FilterSpec::None` (its pass-through would only copy)
        let filter = if c.filter.is_streaming() && c.filter != FilterSpec::None { Some(c.filter.streaming()?) } else { None };
        Ok(Some(Self { lighting, filter, last: None, last_frame: None, scratch: Vec::new(), filtered: Vec::new() }))
    }

    /// At submission: the frame's coefficients, or the last ones for a
    /// reused frame.
    fn submit(&mut self, image: &HdrImage, reused: bool) -> Result<Arc<Vec<[f32; 3]>>, LightingError> {
        if let (Some(last), true) = (&self.last, reused) {
            return Ok(Arc::clone(last));
        }
        let coeffs = Arc::new(self.lighting.transform(image)?.to_vec());
        self.last = Some(Arc::clone(&coeffs));
        Ok(coeffs)
    }

    /// At completion: filtered at media time `t` and approximated.
    fn complete(&mut self, coeffs: &[[f32; 3]], reused: bool, t: f64) -> Result<Arc<WaveletFrame>, LightingError> {
        if let (None, true, Some(last)) = (&self.filter, reused, &self.last_frame) {
            return Ok(Arc::clone(last));
        }
        let frame = match &mut self.filter {
            None => self.lighting.select(coeffs)?,
            Some(filter) => {
                self.scratch.clear();
                self.scratch.extend(coeffs.iter().map(|c| c.map(f64::from)));
                let y = filter.push(t, &self.scratch);
                self.filtered.clear();
                self.filtered.extend(y.iter().map(|c| c.map(|x| x as f32)));
                self.lighting.select(&self.filtered)?
            }
        };
        let frame = Arc::new(frame);
        self.last_frame = Some(Arc::clone(&frame));
        Ok(frame)
    }

    /// Forgets the filter's history, the reused coefficients and the
    /// incremental approximation.
    fn reset(&mut self) {
        if let Some(f) = &mut self.filter {
            f.reset();
        }
        self.lighting.reset();
        self.last = None;
        self.last_frame = None;
    }
}

/// The GGX prefilter on the projection's backend (module docs, "Glossy").
enum SpecularStage {
    /// The CPU specification (built once: resampling table, kernels).
    Cpu(Box<Prefilter>),
    /// Its WGSL copy, with one read-back buffer per frame slot.
    Gpu { prefilter: Box<GpuPrefilter>, readbacks: Vec<PrefilterReadback> },
}

impl std::fmt::Debug for LightingStage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LightingStage").field("config", &self.config).field("size", &self.size).field("backend", &self.backend()).finish()
    }
}

fn ms(t0: Instant) -> f64 {
    t0.elapsed().as_secs_f64() * 1e3
}

impl LightingStage {
    /// A stage for `width × height` frames; `gpu` is the open GPU context,
    /// if any (needed by [`Backend::Gpu`]; [`Backend::Auto`] uses it on a
    /// hardware adapter).
    pub fn new(config: LightingConfig, (width, height): (usize, usize), gpu: Option<Arc<GpuContext>>) -> Result<Self, LightingError> {
        config.check()?;
        let spec = config.resolve_mapping(width, height)?;
        // the CPU's rules decide whether the mapping fits the frames
        spec.build(width, height, &config.frame)?;
        let projection = build_projection(&config, spec, (width, height), gpu.as_ref())?;
        let detector = build_detector(&config, spec, (width, height), &projection)?;
        let filter = config.filter.streaming_or_passthrough()?;
        let lights = build_lights(&config, spec, (width, height))?;
        let specular = build_specular(&config, spec, (width, height), &projection)?;
        let wavelet = WaveletStage::new(&config, spec, (width, height))?;
        Ok(LightingStage {
            config,
            size: (width, height),
            spec,
            gpu,
            projection,
            filter,
            detector,
            last: None,
            lights,
            last_lights: None,
            specular,
            last_specular: None,
            wavelet,
        })
    }

    /// The applied configuration.
    pub fn config(&self) -> &LightingConfig {
        &self.config
    }

    /// The mapping in use (resolved from the frame size when not configured).
    pub fn mapping(&self) -> MappingSpec {
        self.spec
    }

    /// The frame size the stage accepts.
    pub fn size(&self) -> (usize, usize) {
        self.size
    }

    /// The backend the projection runs on.
    pub fn backend(&self) -> ResolvedBackend {
        match self.projection {
            Projection::Cpu(_) => ResolvedBackend::Cpu,
            Projection::Gpu { .. } => ResolvedBackend::Gpu,
        }
    }

    /// Frame slots (1 on the CPU backend).
    pub fn slots(&self) -> usize {
        match &self.projection {
            Projection::Cpu(_) => 1,
            Projection::Gpu { projector, .. } => projector.slots(),
        }
    }

    /// The GPU projector (GPU backend): its frame slots hold the uploaded
    /// frames a renderer binds ([`GpuProjector::frame_view`]).
    pub fn gpu_projector(&self) -> Option<&GpuProjector> {
        match &self.projection {
            Projection::Gpu { projector, .. } => Some(projector),
            Projection::Cpu(_) => None,
        }
    }

    /// The latest GPU timestamps of the downsample and projection passes
    /// (without waiting; `None` where not measured).
    pub fn gpu_times(&mut self) -> Result<(Option<f64>, Option<f64>), LightingError> {
        match &mut self.projection {
            Projection::Gpu { ctx, projector } => Ok(projector.gpu_times(ctx)?),
            Projection::Cpu(_) => Ok((None, None)),
        }
    }

    /// Applies a new configuration, rebuilding only what depends on the
    /// change: the projector (and change detector) for the order, mapping,
    /// frame, downsampling, backend or GPU upload/slots; the temporal
    /// filter (state reset) for the filter; the lights' tracks for any of
    /// these or the lights' settings; nothing for the window or GPU
    /// timing. Frames submitted before must be completed first (their
    /// slots belong to the old projector).
    pub fn reconfigure(&mut self, new: LightingConfig) -> Result<Rebuilt, LightingError> {
        new.check()?;
        let old = &self.config;
        let key = |c: &LightingConfig| (c.mapping, c.frame, c.order, c.downsample, c.downsample_mode, c.backend, c.gpu.upload, c.gpu.slots);
        let mut rebuilt = Rebuilt::default();
        if key(&new) != key(old) {
            let spec = new.resolve_mapping(self.size.0, self.size.1)?;
            spec.build(self.size.0, self.size.1, &new.frame)?;
            self.projection = build_projection(&new, spec, self.size, self.gpu.as_ref())?;
            self.spec = spec;
            self.last = None;
            rebuilt.projector = true;
        }
        if rebuilt.projector || new.skip_threshold != old.skip_threshold {
            self.detector = build_detector(&new, self.spec, self.size, &self.projection)?;
        }
        if new.filter != old.filter {
            self.filter = new.filter.streaming_or_passthrough()?;
            rebuilt.filter = true;
        }
        if rebuilt.projector || rebuilt.filter || new.lights != old.lights {
            self.lights = build_lights(&new, self.spec, self.size)?;
            self.last_lights = None;
        }
        if rebuilt.projector || new.specular != old.specular {
            self.specular = build_specular(&new, self.spec, self.size, &self.projection)?;
            self.last_specular = None;
        }
        if rebuilt.projector || rebuilt.filter || new.wavelet != old.wavelet {
            self.wavelet = WaveletStage::new(&new, self.spec, self.size)?;
        }
        if let Projection::Gpu { ctx, projector } = &mut self.projection {
            projector.set_timing(ctx, new.gpu.timing);
        }
        self.config = new;
        Ok(rebuilt)
    }

    /// Resets the temporal filter, the change detector, the lights' tracks
    /// and the reused chain (a seek, a new clip): the next frame starts them
    /// afresh.
    pub fn reset(&mut self) -> Result<(), LightingError> {
        self.filter = self.config.filter.streaming_or_passthrough()?;
        if let Some(d) = &mut self.detector {
            d.detector.reset();
        }
        if let Some(l) = &mut self.lights {
            l.reset();
        }
        self.last = None;
        self.last_lights = None;
        self.last_specular = None;
        if let Some(w) = &mut self.wavelet {
            w.reset();
        }
        Ok(())
    }

    /// Lights one frame taken at media time `t` (seconds) and waits for it.
    pub fn process(&mut self, image: &HdrImage, t: f64) -> Result<FrameLighting, LightingError> {
        let pending = self.submit(0, image, Wait::Async)?;
        self.complete(pending, t)
    }

    /// Hands `image` to the projection in frame `slot` (GPU; ignored on the
    /// CPU, which projects at once), extracts its lights and prefilters it
    /// (if configured). Fails on a frame of another size.
    pub fn submit(&mut self, slot: usize, image: &HdrImage, wait: Wait) -> Result<Pending, LightingError> {
        let got = (image.width, image.height);
        if got != self.size || image.pixels.len() != got.0 * got.1 {
            return Err(LightingError::FrameSize { expected: self.size, got });
        }
        // the SH the previous frame's projection left, for the peak threshold
        // of an asynchronous GPU frame (whose own is not known yet)
        let previous = if self.lights.is_some() { self.last.clone() } else { None };
        let mut pending = self.submit_projection(slot, image, wait)?;
        if let Some(stage) = &mut self.lights {
            let t0 = Instant::now();
            let extraction = match (&self.last_lights, pending.reused) {
                (Some(last), true) => last.clone(),
                _ => {
                    let hint = pending.ready.as_ref().or(previous.as_ref());
                    let e = stage.extract(image, hint, self.config.order)?;
                    self.last_lights = Some(e.clone());
                    e
                }
            };
            pending.lights = Some(extraction);
            pending.timings.lights = ms(t0);
        }
        self.submit_specular(image, &mut pending)?;
        if let Some(stage) = &mut self.wavelet {
            let t0 = Instant::now();
            pending.wavelet = Some(stage.submit(image, pending.reused)?);
            pending.timings.wavelet = ms(t0);
        }
        Ok(pending)
    }

    /// The frame's GGX chain: the last one for a reused frame, else the
    /// CPU chain now or the GPU's submitted from the frame slot.
    fn submit_specular(&mut self, image: &HdrImage, pending: &mut Pending) -> Result<(), LightingError> {
        let Some(stage) = &mut self.specular else { return Ok(()) };
        if let (Some(last), true) = (&self.last_specular, pending.reused) {
            pending.specular = Some(PendingSpecular::Ready(Arc::clone(last)));
            return Ok(());
        }
        let t0 = Instant::now();
        match (stage, &self.projection) {
            (SpecularStage::Cpu(prefilter), _) => {
                let chain = Arc::new(prefilter.prefilter(image)?.clone());
                self.last_specular = Some(Arc::clone(&chain));
                pending.specular = Some(PendingSpecular::Ready(chain));
            }
            (SpecularStage::Gpu { prefilter, readbacks }, Projection::Gpu { ctx, projector }) => {
                prefilter.submit_into(ctx, projector.frame_texture(pending.slot), &mut readbacks[pending.slot])?;
                pending.specular = Some(PendingSpecular::Gpu);
            }
            (SpecularStage::Gpu { .. }, Projection::Cpu(_)) => {
                return Err(LightingError::BadSetting("the GPU prefilter outlived the GPU projector".into()))
            }
        }
        pending.timings.specular = ms(t0);
        Ok(())
    }

    /// Reads a GPU chain back from slot `slot` (waits for that submission only).
    fn read_specular(&mut self, slot: usize) -> Result<Arc<SpecularCube>, LightingError> {
        match (&mut self.specular, &self.projection) {
            (Some(SpecularStage::Gpu { prefilter, readbacks }), Projection::Gpu { ctx, .. }) => {
                let levels = prefilter.read_into(ctx, &mut readbacks[slot])?;
                let n = prefilter.face();
                let levels = levels.into_iter().enumerate().map(|(l, texels)| Cube { face: n >> l, texels }).collect();
                Ok(Arc::new(SpecularCube { levels }))
            }
            _ => Err(LightingError::BadSetting("a GPU chain completed after the stage moved to the CPU".into())),
        }
    }

    fn submit_projection(&mut self, slot: usize, image: &HdrImage, wait: Wait) -> Result<Pending, LightingError> {
        let mut t = LightingTimings::default();
        match &mut self.projection {
            Projection::Cpu(stage) => {
                let t0 = Instant::now();
                let slot = 0;
                let prepared = stage.prepare(image)?;
                t.downsample = ms(t0);
                let mut reused = false;
                if let Some(d) = &mut self.detector {
                    let t1 = Instant::now();
                    let small = prepared.image();
                    let decision = if d.factor == 1 {
                        d.detector.observe(&small.pixels)?
                    } else {
                        d.detector.observe(&downsample(small, d.factor)?.pixels)?
                    };
                    // the first frame only primes the detector
                    reused = !decision.reproject && self.last.is_some();
                    t.detect = ms(t1);
                }
                let t2 = Instant::now();
                let sh = if reused {
                    self.last.clone().expect("checked above")
                } else {
                    let sh = prepared.project()?.clone();
                    self.last = Some(sh.clone());
                    sh
                };
                if !reused {
                    t.project = ms(t2);
                }
                Ok(Pending { slot, ready: Some(sh), reused, timings: t, lights: None, specular: None, wavelet: None })
            }
            Projection::Gpu { ctx, projector } => {
                let mut reused = false;
                if let Some(d) = &mut self.detector {
                    let t1 = Instant::now();
                    let thumb = downsample(image, d.factor)?;
                    let decision = d.detector.observe(&thumb.pixels)?;
                    reused = !decision.reproject && self.last.is_some();
                    t.detect = ms(t1);
                }
                if reused {
                    // the renderer still binds the new frame
                    let t0 = Instant::now();
                    projector.upload(ctx, slot, image)?;
                    t.upload = ms(t0);
                    let sh = self.last.clone().expect("checked above");
                    return Ok(Pending { slot, ready: Some(sh), reused, timings: t, lights: None, specular: None, wavelet: None });
                }
                match wait {
                    Wait::Async => {
                        let t0 = Instant::now();
                        projector.upload(ctx, slot, image)?;
                        projector.submit(ctx, slot)?;
                        t.upload = ms(t0);
                        Ok(Pending { slot, ready: None, reused, timings: t, lights: None, specular: None, wavelet: None })
                    }
                    Wait::Stages => {
                        let (sh, st) = projector.project_timed(ctx, slot, image)?;
                        t.upload = st.upload_ms;
                        t.downsample = st.downsample_ms;
                        t.project = st.project_ms + st.readback_ms;
                        self.last = Some(sh.clone());
                        Ok(Pending { slot, ready: Some(sh), reused, timings: t, lights: None, specular: None, wavelet: None })
                    }
                }
            }
        }
    }

    /// Waits for a submitted frame's own coefficients (nothing else), then
    /// windows and filters them at media time `t` (seconds).
    pub fn complete(&mut self, pending: Pending, t: f64) -> Result<FrameLighting, LightingError> {
        let mut timings = pending.timings;
        let sh = match (pending.ready, &mut self.projection) {
            (Some(sh), _) => sh,
            (None, Projection::Gpu { ctx, projector }) => {
                let t0 = Instant::now();
                let sh = projector.read_coefficients(ctx, pending.slot)?;
                timings.project = ms(t0);
                self.last = Some(sh.clone());
                sh
            }
            (None, Projection::Cpu(_)) => {
                return Err(LightingError::BadSetting("a GPU frame completed after the stage moved to the CPU".into()))
            }
        };
        let (sh, lights) = match (&pending.lights, &mut self.lights) {
            (Some(extraction), Some(stage)) => {
                let t0 = Instant::now();
                let out = stage.track(t, extraction, &sh)?;
                timings.lights += ms(t0);
                (out.residual, out.lights)
            }
            _ => (sh, Vec::new()),
        };
        let specular = match pending.specular {
            None => None,
            Some(PendingSpecular::Ready(chain)) => Some(chain),
            Some(PendingSpecular::Gpu) => {
                let t0 = Instant::now();
                let chain = self.read_specular(pending.slot)?;
                self.last_specular = Some(Arc::clone(&chain));
                timings.specular += ms(t0);
                Some(chain)
            }
        };
        let wavelet = match (&pending.wavelet, &mut self.wavelet) {
            (Some(coeffs), Some(stage)) => {
                let t0 = Instant::now();
                let frame = stage.complete(coeffs, pending.reused, t)?;
                timings.wavelet += ms(t0);
                Some(frame)
            }
            _ => None,
        };
        let t0 = Instant::now();
        let windowed = self.config.window.apply(&sh);
        let lighting = RadianceSh::from_vec(self.filter.push(t, windowed.coeffs()).to_vec())?;
        timings.filter = ms(t0);
        Ok(FrameLighting { windowed, lighting, lights, specular, wavelet, reused: pending.reused, slot: pending.slot, timings })
    }

    /// Drops a submitted frame (a pipeline skipped it), collecting its GPU
    /// coefficients so that its slot is free again; the filter never sees it.
    pub fn discard(&mut self, pending: Pending) -> Result<(), LightingError> {
        if let (None, Projection::Gpu { ctx, projector }) = (&pending.ready, &mut self.projection) {
            if pending.slot < projector.slots() {
                projector.read_coefficients(ctx, pending.slot)?;
            }
        }
        if let Some(PendingSpecular::Gpu) = pending.specular {
            self.read_specular(pending.slot)?;
        }
        Ok(())
    }
}

trait StreamingOrPassthrough {
    fn streaming_or_passthrough(&self) -> Result<Box<dyn TemporalFilter>, LightingError>;
}

impl StreamingOrPassthrough for FilterSpec {
    /// The streaming filter, or a pass-through for an offline filter (run
    /// by the caller over the whole sequence).
    fn streaming_or_passthrough(&self) -> Result<Box<dyn TemporalFilter>, LightingError> {
        if self.is_streaming() {
            Ok(self.streaming()?)
        } else {
            Ok(FilterSpec::None.streaming()?)
        }
    }
}

fn build_projection(
    c: &LightingConfig,
    spec: MappingSpec,
    (width, height): (usize, usize),
    gpu: Option<&Arc<GpuContext>>,
) -> Result<Projection, LightingError> {
    let projection =
        ProjectionConfig { spec, frame: c.frame, width, height, order: c.order, downsample: c.downsample, mode: c.downsample_mode };
    let (pw, ph) = projection.projected_size();
    if pw < 2 || ph < 1 {
        return Err(LightingError::BadSetting(format!(
            "downsampling a {width}x{height} probe by {} leaves nothing to project",
            c.downsample
        )));
    }
    match c.backend.resolve(gpu.map(|g| g.as_ref()))? {
        ResolvedBackend::Cpu => Ok(Projection::Cpu(Box::new(ProjectionStage::new(&projection)?))),
        ResolvedBackend::Gpu => {
            let ctx = Arc::clone(gpu.expect("resolved to the GPU with a context"));
            let config = ProjectorConfig { projection, upload: c.gpu.upload, slots: c.gpu.slots };
            let mut projector = GpuProjector::new(&ctx, config)?;
            projector.set_timing(&ctx, c.gpu.timing);
            Ok(Projection::Gpu { ctx, projector: Box::new(projector) })
        }
    }
}

/// The lights' extraction and tracking (if configured), on the full-resolution
/// frames, smoothed with the stage's filter (none for an offline filter,
/// which the caller runs on the SH alone).
fn build_lights(c: &LightingConfig, spec: MappingSpec, (w, h): (usize, usize)) -> Result<Option<LightsStage>, LightingError> {
    if !c.lights.enabled() {
        return Ok(None);
    }
    let filter = if c.filter.is_streaming() { c.filter } else { FilterSpec::None };
    Ok(Some(LightsStage::new(c.lights, spec.build(w, h, &c.frame)?, filter)?))
}

/// The GGX prefilter (if configured) on the projection's backend: on the
/// GPU, built from the CPU's tables, with a read-back buffer per slot.
fn build_specular(
    c: &LightingConfig,
    spec: MappingSpec,
    (w, h): (usize, usize),
    projection: &Projection,
) -> Result<Option<SpecularStage>, LightingError> {
    let Some(config) = &c.specular else { return Ok(None) };
    let mut prefilter = Prefilter::new(config, spec.build(w, h, &c.frame)?.as_ref())?;
    Ok(Some(match projection {
        Projection::Cpu(_) => {
            prefilter.build_tables();
            SpecularStage::Cpu(Box::new(prefilter))
        }
        Projection::Gpu { ctx, projector } => {
            let gpu = prefilter.gpu(ctx)?;
            let readbacks = (0..projector.slots()).map(|_| gpu.readback(ctx)).collect();
            SpecularStage::Gpu { prefilter: Box::new(gpu), readbacks }
        }
    }))
}

/// The change detector (if configured): its thumbnail holds about 8 cells
/// per band across the projected image, fine enough for the detector's
/// bound to be tight.
fn build_detector(
    c: &LightingConfig,
    spec: MappingSpec,
    (w, h): (usize, usize),
    projection: &Projection,
) -> Result<Option<Detector>, LightingError> {
    let Some(threshold) = c.skip_threshold else {
        return Ok(None);
    };
    let (pw, ph) = output_size(w, h, c.downsample);
    let target = (8 * c.order).max(16);
    let k = (pw / target).max(1);
    let (factor, size) = match projection {
        Projection::Cpu(_) => (k, output_size(pw, ph, k)),
        Projection::Gpu { .. } => (k * c.downsample, output_size(w, h, k * c.downsample)),
    };
    let mapping = resampled_mapping(spec, &c.frame, (w, h), size)?;
    let detector = ChangeDetector::new(threshold, mapping.solid_angles())?;
    Ok(Some(Detector { detector, factor }))
}
