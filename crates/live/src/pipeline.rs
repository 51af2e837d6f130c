//! [`LivePipeline`]: one probe frame in, one rendered frame out, at the
//! probe's pace.
//!
//! Per fresh frame (the [`Pacer`] says which):
//!
//! 1. **decode** — taken from the [`LiveSource`]'s decode-ahead thread;
//! 2. **upload / downsample / project** — on the GPU ([`GpuProjector`]:
//!    the frame uploaded once, area-exact downsampling by `K`, the compute
//!    projection, coefficients read back) or on the CPU
//!    ([`ProjectionStage`]: the disc mask, [`probelight_probe::downsample::downsample`],
//!    the fastest projector); both compute `L_lm = Σ_p L_p Y_lm(ω_p) Ω_p` with the
//!    same exact solid angles (the GPU is tested against the CPU in
//!    `probelight_gpu`);
//! 3. **filter** — the SH window ([`Window`], against ringing) and the
//!    streaming temporal filter ([`probelight_temporal`]) at media time
//!    `t = k / fps`, so dropped frames are seen as a longer time step;
//! 4. **render** — the PRT renderer ([`Renderer`]): the lighting written,
//!    the probe image bound (reflections, backdrop: the projector's slot on
//!    the GPU backend, the renderer's own upload on the CPU backend), the
//!    scene drawn; its **readback** (headless only) copies the image to the
//!    CPU.
//!
//! Repeated frames (pipeline ahead of the probe) skip 1–3 and only render
//! when the camera or a setting changed.
//!
//! # Scheduling
//!
//! With the GPU backend each frame is uploaded **once**, into a
//! [`GpuProjector`] frame slot that the projection reads and the renderer
//! binds for reflections and the backdrop ([`Renderer::set_probe_view`]).
//! [`Scheduling::Overlapped`] (the default) gives the projector two slots
//! and works one frame ahead: right after frame `k`'s render is submitted
//! (not waited for), frame `k + 1` ([`Pacer::next_index`]) is fetched,
//! packed, uploaded into the other slot and its projection submitted, so
//! the CPU's packing overlaps the GPU's rendering and the GPU always has
//! the next frame queued; lighting frame `k + 1` then waits only for its
//! own projection. A frame the pacer skips is discarded. In real time the
//! next frame is taken only if the decode thread has it already
//! ([`LiveSource::try_fetch`]), so a slow source never stalls the display.
//! [`Scheduling::Serial`] waits for every stage in turn, so that
//! [`StageTimings`] are the stages' wall-clock times and add up (the
//! benchmark's per-stage table); overlapped, they are the CPU-side costs
//! and the stalls ([`StageTimings`]). With [`LiveSettings::gpu_timing`] the
//! passes are also timed on the GPU itself (timestamp queries).
//!
//! # Live settings
//!
//! [`LivePipeline::set_settings`] compares the new [`LiveSettings`] with
//! the applied ones and rebuilds only what depends on the change
//! ([`Rebuilds`] counts it): the projector for order, downsampling factor,
//! backend, scheduling or upload format; the temporal filter (its state
//! reset) for the filter; the renderer for the transfer; nothing for the
//! window, `k_s`, the backdrop, GPU timing or the exposure. A change of the lighting re-lights the
//! current frame, any change redraws it, so it shows while paused.
//!
//! *Why read the coefficients back?* The temporal filter and the window run
//! on the CPU (`n² × 3` values, microseconds; one definition of each, in
//! `probelight_sh` and `probelight_temporal`), and the renderer takes its
//! lighting in its own buffer layout; the read-back is 16 `n²` bytes,
//! mapped asynchronously in the projection's own submission.

use std::sync::Arc;
use std::time::{Duration, Instant};

use probelight_gpu::{GpuContext, GpuProjector, ProjectorConfig, UploadFormat};
use probelight_probe::mapping::{Frame, MappingSpec};
use probelight_probe::HdrImage;
use probelight_project::stage::ProjectionStage;
use probelight_render::{Backdrop, Camera, CameraSpec, RenderSettings, Renderer};
use probelight_sh::{RadianceSh, Window};
use probelight_temporal::{FilterSpec, TemporalFilter};
use probelight_transfer::PrtScene;

use crate::pacer::{Pacer, Pacing, Tick};
use crate::{LiveSource, SourceFrame};
use crate::LiveError;

/// Where the SH projection runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ProjectionBackend {
    /// Compute shaders ([`GpuProjector`]).
    #[default]
    Gpu,
    /// The CPU projection stage ([`ProjectionStage`]: SIMD, rayon).
    Cpu,
}

/// The settings a user changes while the pipeline runs.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveSettings {
    /// SH order (bands) of the projection, `1 ..= 8`; bands beyond the
    /// baked transfer's order are ignored by the renderer.
    pub order: usize,
    /// Downsampling factor `K ≥ 1` before projection.
    pub downsample: usize,
    /// SH window.
    pub window: Window,
    /// Streaming temporal filter.
    pub filter: FilterSpec,
    /// Index of the transfer ([`LivePipeline::scenes`]) rendered.
    pub transfer: usize,
    /// Specular weight `k_s`.
    pub specular: f32,
    /// Backdrop.
    pub backdrop: Backdrop,
    /// Exposure (stops) for display and PNG output.
    pub exposure: f32,
    /// Projection backend.
    pub backend: ProjectionBackend,
    /// How consecutive frames are scheduled (module docs).
    pub scheduling: Scheduling,
    /// Texel format of the frame upload (GPU backend): f32 is exact, f16
    /// halves the bytes per frame (texels rounded to 11 significant bits,
    /// clamped at ±65504; [`UploadFormat`]).
    pub upload: UploadFormat,
    /// GPU timestamps of the passes ([`StageTimings::gpu_project`] …; where
    /// the adapter has timestamp queries). Off by default: some drivers
    /// (lavapipe) serialise submissions that write timestamps, which
    /// defeats the overlap.
    pub gpu_timing: bool,
}

/// How the stages of consecutive frames are scheduled (module docs,
/// "Scheduling").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scheduling {
    /// One frame ahead on the GPU backend: frame `k + 1` is uploaded and
    /// projected while frame `k` renders; nothing is waited for but the
    /// coefficients.
    #[default]
    Overlapped,
    /// Every stage submitted and waited for in turn (per-stage timings).
    Serial,
}

impl Default for LiveSettings {
    fn default() -> Self {
        LiveSettings {
            order: 4,
            downsample: 1,
            window: Window::None,
            filter: FilterSpec::None,
            transfer: 0,
            specular: 0.0,
            backdrop: Backdrop::Environment,
            exposure: 0.0,
            backend: ProjectionBackend::Gpu,
            scheduling: Scheduling::Overlapped,
            upload: UploadFormat::F32,
            gpu_timing: false,
        }
    }
}

/// Milliseconds of each stage of the last processed frame. `decode` ran on
/// the decode thread, overlapped with earlier frames, and `wait` is how
/// long the pipeline stalled for it.
///
/// [`Scheduling::Serial`]: wall clock with each stage waited for, so they
/// add up to the frame time. [`Scheduling::Overlapped`] (`overlapped`
/// set): what the pipeline's thread spent — `upload` packing and queueing
/// the frame, `project` waiting for its coefficients, `render` recording
/// and submitting the draw — while the GPU works in parallel; frames per
/// second are then measured over many frames, not summed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimings {
    /// Whether the frame ran overlapped (see the type docs).
    pub overlapped: bool,
    /// Decoding the frame (decode thread).
    pub decode: f64,
    /// Waiting for the decode thread.
    pub wait: f64,
    /// Frame to the GPU, once: the projector's slot (GPU backend) or the
    /// renderer's probe texture (CPU backend).
    pub upload: f64,
    /// Downsampling (GPU pass or CPU).
    pub downsample: f64,
    /// SH projection, including reading the coefficients back.
    pub project: f64,
    /// Window and temporal filter.
    pub filter: f64,
    /// Drawing the scene (submitted and waited for).
    pub render: f64,
    /// Copying the rendered image to the CPU (headless output only).
    pub readback: f64,
    /// GPU time of the downsampling pass (timestamp queries, with
    /// [`LiveSettings::gpu_timing`]; 0 without it, when the adapter has
    /// none, for the CPU backend, or at K = 1).
    pub gpu_downsample: f64,
    /// GPU time of the projection passes (timestamps, as above).
    pub gpu_project: f64,
    /// GPU time of the render pass (timestamps, as above).
    pub gpu_render: f64,
}

impl StageTimings {
    /// Sum of the stages on the pipeline's thread (all but `decode`).
    pub fn total(&self) -> f64 {
        self.wait + self.upload + self.downsample + self.project + self.filter + self.render + self.readback
    }

    /// Adds `s ×` each stage of `other` (sums and means over frames);
    /// `overlapped` if either is.
    pub fn add_scaled(&mut self, other: &StageTimings, s: f64) {
        self.overlapped |= other.overlapped;
        for (a, b) in [
            (&mut self.decode, other.decode),
            (&mut self.wait, other.wait),
            (&mut self.upload, other.upload),
            (&mut self.downsample, other.downsample),
            (&mut self.project, other.project),
            (&mut self.filter, other.filter),
            (&mut self.render, other.render),
            (&mut self.readback, other.readback),
            (&mut self.gpu_downsample, other.gpu_downsample),
            (&mut self.gpu_project, other.gpu_project),
            (&mut self.gpu_render, other.gpu_render),
        ] {
            *a += s * b;
        }
    }

    /// `(name, ms)` of the GPU timestamps (the latest measured frames;
    /// they lag the wall-clock stages by a frame or two), for display.
    pub fn gpu_stages(&self) -> [(&'static str, f64); 3] {
        [("GPU downsample", self.gpu_downsample), ("GPU project", self.gpu_project), ("GPU render", self.gpu_render)]
    }

    /// `(name, ms)` pairs in pipeline order, for display.
    pub fn stages(&self) -> [(&'static str, f64); 8] {
        [
            ("decode", self.decode),
            ("wait", self.wait),
            ("upload", self.upload),
            ("downsample", self.downsample),
            ("project", self.project),
            ("filter", self.filter),
            ("render", self.render),
            ("readback", self.readback),
        ]
    }
}

/// How often each part was rebuilt by setting changes (for tests and the
/// viewer's status line).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Rebuilds {
    /// Projector (order, downsampling, backend, scheduling, upload format).
    pub projector: u32,
    /// Temporal filter.
    pub filter: u32,
    /// Renderer (transfer, size).
    pub renderer: u32,
}

/// What [`LivePipeline::step`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// The pacer's tick.
    pub tick: Tick,
    /// Whether a new frame was lit (decoded, projected, filtered).
    pub lit: bool,
    /// Whether the scene was drawn.
    pub rendered: bool,
}

/// The CPU backend: [`ProjectionStage`] (mask, area-exact downsampling,
/// the fastest projector), timed in its two halves.
struct CpuProjection(ProjectionStage);

impl CpuProjection {
    fn new(config: ProjectorConfig) -> Result<Self, LiveError> {
        Ok(CpuProjection(config.cpu_stage()?))
    }

    /// (coefficients, downsample ms, project ms)
    fn project(&mut self, image: &HdrImage) -> Result<(RadianceSh, f64, f64), LiveError> {
        let t0 = Instant::now();
        let prepared = self.0.prepare(image)?;
        let t1 = Instant::now();
        let sh = prepared.project()?.clone();
        Ok((sh, ms(t1 - t0), ms(t1.elapsed())))
    }
}

enum Projection {
    Gpu(Box<GpuProjector>),
    Cpu(Box<CpuProjection>),
}

/// A frame handed to the projection: its coefficients are ready (CPU,
/// serial) or being computed in its GPU slot.
struct InFlight {
    index: usize,
    image: Arc<HdrImage>,
    slot: usize,
    timings: StageTimings,
    ready: Option<RadianceSh>,
}

/// The frame lit now, and the projector slot holding its texture.
struct Current {
    index: usize,
    image: Arc<HdrImage>,
    slot: usize,
}

/// The live pipeline (module docs).
pub struct LivePipeline {
    ctx: Arc<GpuContext>,
    scenes: Vec<PrtScene>,
    source: LiveSource,
    pacer: Pacer,
    spec: MappingSpec,
    probe_frame: Frame,
    settings: LiveSettings,
    projection: Projection,
    filter: Box<dyn TemporalFilter>,
    renderer: Renderer,
    size: (u32, u32, u32),
    current: Option<Current>,
    inflight: Option<InFlight>,
    lighting: RadianceSh,
    timings: StageTimings,
    rebuilds: Rebuilds,
    /// The lighting must be recomputed for the current frame.
    relight: bool,
    /// The current frame must be drawn again.
    redraw: bool,
    last_camera: Option<Camera>,
    epoch: Instant,
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

impl LivePipeline {
    /// Builds the pipeline: `scenes` are the switchable transfers (at least
    /// one; [`LiveSettings::transfer`] picks), `spec`/`probe_frame` the probe's
    /// mapping, the render target `width × height` supersampled by
    /// `supersample` per axis.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        ctx: Arc<GpuContext>,
        scenes: Vec<PrtScene>,
        source: LiveSource,
        spec: MappingSpec,
        probe_frame: Frame,
        settings: LiveSettings,
        pacing: Pacing,
        (width, height, supersample): (u32, u32, u32),
    ) -> Result<Self, LiveError> {
        if scenes.is_empty() {
            return Err(LiveError::BadSetting("the live pipeline needs at least one baked scene".into()));
        }
        check(&settings, scenes.len())?;
        let (w, h) = source.size();
        // validate the mapping against the frame size with the CPU's rules
        spec.build(w, h, &probe_frame)?;
        let epoch = Instant::now();
        let pacer = Pacer::new(source.fps(), source.len(), pacing, Duration::ZERO);
        let projection = build_projection(&ctx, &settings, spec, probe_frame, (w, h))?;
        let filter = settings.filter.streaming()?;
        let renderer = build_renderer(&ctx, &scenes[settings.transfer], &settings, (width, height, supersample))?;
        Ok(LivePipeline {
            lighting: RadianceSh::zeros(settings.order),
            ctx,
            scenes,
            source,
            pacer,
            spec,
            probe_frame,
            settings,
            projection,
            filter,
            renderer,
            size: (width, height, supersample),
            current: None,
            inflight: None,
            timings: StageTimings::default(),
            rebuilds: Rebuilds::default(),
            relight: false,
            redraw: true,
            last_camera: None,
            epoch,
        })
    }

    /// The wall clock the pipeline paces itself by (time since it was built).
    pub fn now(&self) -> Duration {
        self.epoch.elapsed()
    }

    /// The GPU context.
    pub fn context(&self) -> &Arc<GpuContext> {
        &self.ctx
    }

    /// The switchable scenes.
    pub fn scenes(&self) -> &[PrtScene] {
        &self.scenes
    }

    /// The source.
    pub fn source(&self) -> &LiveSource {
        &self.source
    }

    /// The pacer (play, pause, seek, loop).
    pub fn pacer_mut(&mut self) -> &mut Pacer {
        &mut self.pacer
    }

    /// The pacer.
    pub fn pacer(&self) -> &Pacer {
        &self.pacer
    }

    /// The applied settings.
    pub fn settings(&self) -> &LiveSettings {
        &self.settings
    }

    /// Timings of the last processed frame.
    pub fn timings(&self) -> &StageTimings {
        &self.timings
    }

    /// Rebuild counters.
    pub fn rebuilds(&self) -> Rebuilds {
        self.rebuilds
    }

    /// The lighting of the current frame (windowed, filtered).
    pub fn lighting(&self) -> &RadianceSh {
        &self.lighting
    }

    /// The index of the frame currently lit.
    pub fn current_index(&self) -> Option<usize> {
        self.current.as_ref().map(|c| c.index)
    }

    /// The frame being projected ahead of the current one (overlapped
    /// scheduling), if any.
    pub fn prepared_index(&self) -> Option<usize> {
        self.inflight.as_ref().map(|f| f.index)
    }

    /// The renderer (its target texture is the rendered frame).
    pub fn renderer(&self) -> &Renderer {
        &self.renderer
    }

    /// The camera `spec` gives for the current scene and output size.
    pub fn camera(&self, spec: &CameraSpec) -> Camera {
        self.renderer.camera(spec)
    }

    /// Applies new settings, rebuilding only what depends on the change
    /// (module docs); the current frame is re-lit or redrawn on the next
    /// step.
    pub fn set_settings(&mut self, new: LiveSettings) -> Result<(), LiveError> {
        check(&new, self.scenes.len())?;
        let old = self.settings.clone();
        let projector_key = |s: &LiveSettings| (s.order, s.downsample, s.backend, s.scheduling, s.upload);
        if projector_key(&new) != projector_key(&old) {
            self.projection = build_projection(&self.ctx, &new, self.spec, self.probe_frame, self.source.size())?;
            self.rebuilds.projector += 1;
            // its slots went with the old projector; the renderer must not
            // keep their textures alive either
            self.inflight = None;
            self.renderer.forget_probe_views();
            self.relight = true;
        }
        if new.filter != old.filter {
            self.filter = new.filter.streaming()?;
            self.rebuilds.filter += 1;
            self.relight = true;
        }
        if new.window != old.window {
            self.relight = true;
        }
        if new.transfer != old.transfer {
            self.renderer = build_renderer(&self.ctx, &self.scenes[new.transfer], &new, self.size)?;
            self.rebuilds.renderer += 1;
            self.restore_renderer()?;
        }
        self.renderer.set_specular(new.specular)?;
        self.renderer.set_backdrop(new.backdrop);
        if new.gpu_timing != old.gpu_timing {
            self.renderer.set_timing(&self.ctx, new.gpu_timing);
            if let Projection::Gpu(p) = &mut self.projection {
                p.set_timing(&self.ctx, new.gpu_timing);
            }
        }
        if new != old {
            self.redraw = true;
        }
        self.settings = new;
        Ok(())
    }

    /// Changes the render size (a viewer's window was resized).
    pub fn set_render_size(&mut self, width: u32, height: u32, supersample: u32) -> Result<(), LiveError> {
        if (width, height, supersample) != self.size {
            self.size = (width, height, supersample);
            self.renderer = build_renderer(&self.ctx, &self.scenes[self.settings.transfer], &self.settings, self.size)?;
            self.rebuilds.renderer += 1;
            self.restore_renderer()?;
            self.redraw = true;
        }
        Ok(())
    }

    /// Gives a new renderer the current lighting and probe.
    fn restore_renderer(&mut self) -> Result<(), LiveError> {
        self.renderer.set_lighting(&self.lighting);
        if let Some(c) = &self.current {
            match &self.projection {
                Projection::Gpu(p) if c.slot < p.slots() => self.renderer.set_probe_view(p.frame_view(c.slot), p.mapping_uniform()),
                // the projector was rebuilt too: re-lit before the next draw
                Projection::Gpu(_) => self.relight = true,
                Projection::Cpu(_) => self.renderer.set_probe_frame(&c.image, &self.spec, &self.probe_frame)?,
            }
        }
        Ok(())
    }

    /// One iteration at wall time `now` ([`now`](Self::now)): asks the pacer
    /// which frame is due, lights it if it is new (or the lighting settings
    /// changed), draws the scene with `camera` if anything changed, and
    /// (overlapped) starts the next frame. The image stays in
    /// [`Renderer::target`]; [`read_back`](Self::read_back) copies it.
    pub fn step(&mut self, now: Duration, camera: &Camera) -> Result<StepOutcome, LiveError> {
        let tick = self.pacer.tick(now);
        let mut lit = false;
        if self.current.as_ref().map(|c| c.index) != Some(tick.index) {
            let frame = match self.inflight.take() {
                Some(f) if f.index == tick.index => f,
                stale => {
                    if let Some(f) = stale {
                        self.discard(f)?;
                    }
                    let looping = self.pacer.looping();
                    let frame = self.source.fetch(tick.index, looping)?;
                    let slot = self.free_slot();
                    self.start(frame, slot)?
                }
            };
            self.finish(frame)?;
            lit = true;
        } else if self.relight {
            if let Some(c) = self.current.take() {
                let slot = match &self.projection {
                    Projection::Gpu(p) => c.slot.min(p.slots() - 1),
                    Projection::Cpu(_) => 0,
                };
                let frame = SourceFrame { index: c.index, name: String::new(), image: c.image, stats: Default::default(), decode_ms: 0.0, wait_ms: 0.0 };
                let f = self.start(frame, slot)?;
                self.finish(f)?;
                lit = true;
            }
        }
        self.relight = false;
        let rendered = lit || self.redraw || self.last_camera.as_ref() != Some(camera);
        if rendered {
            let t = Instant::now();
            self.renderer.render_to_texture(camera);
            if !self.overlapped() {
                self.ctx.wait_idle()?;
            }
            self.timings.render = ms(t.elapsed());
            self.last_camera = Some(*camera);
        }
        self.redraw = false;
        if self.overlapped() && self.inflight.is_none() {
            self.prepare_next()?;
        }
        self.collect_gpu_times()?;
        Ok(StepOutcome { tick, lit, rendered })
    }

    /// Copies the last rendered image to the CPU (linear RGB + coverage).
    pub fn read_back(&mut self) -> Result<probelight_render::RgbaImage, LiveError> {
        let t = Instant::now();
        let img = self.renderer.read_back_rgba_f32()?;
        self.timings.readback = ms(t.elapsed());
        Ok(img)
    }

    /// The latest GPU timestamps (without waiting).
    fn collect_gpu_times(&mut self) -> Result<(), LiveError> {
        if let Projection::Gpu(p) = &mut self.projection {
            let (d, pr) = p.gpu_times(&self.ctx)?;
            self.timings.gpu_downsample = if self.settings.downsample > 1 { d.unwrap_or(0.0) } else { 0.0 };
            self.timings.gpu_project = pr.unwrap_or(0.0);
        }
        self.timings.gpu_render = self.renderer.gpu_render_ms(&self.ctx)?.unwrap_or(0.0);
        Ok(())
    }

    fn overlapped(&self) -> bool {
        self.settings.scheduling == Scheduling::Overlapped && matches!(self.projection, Projection::Gpu(_))
    }

    /// A projector slot not holding the current frame.
    fn free_slot(&self) -> usize {
        match (&self.projection, &self.current) {
            (Projection::Gpu(p), Some(c)) => (c.slot + 1) % p.slots(),
            _ => 0,
        }
    }

    /// Starts the frame the pacer will most likely ask for next, if the
    /// source has it (blocking only when every frame is processed).
    fn prepare_next(&mut self) -> Result<(), LiveError> {
        let Some(next) = self.pacer.next_index() else { return Ok(()) };
        let looping = self.pacer.looping();
        let frame = match self.pacer.pacing() {
            // a bad or missing frame is reported when it is due, not ahead
            Pacing::EveryFrame => self.source.fetch(next, looping).ok(),
            Pacing::RealTime => self.source.try_fetch(next, looping).and_then(Result::ok),
        };
        if let Some(frame) = frame {
            if (frame.image.width, frame.image.height) != self.source.size() {
                // reported by `start` when the frame is due, not ahead
                return Ok(());
            }
            let slot = self.free_slot();
            self.inflight = Some(self.start(frame, slot)?);
        }
        Ok(())
    }

    /// Drops a frame the pacer skipped (collecting its coefficients so
    /// that its slot is free again).
    fn discard(&mut self, f: InFlight) -> Result<(), LiveError> {
        if let (Projection::Gpu(p), None) = (&mut self.projection, &f.ready) {
            p.read_coefficients(&self.ctx, f.slot)?;
        }
        Ok(())
    }

    /// Hands `frame` to the projection in `slot`: overlapped, uploaded and
    /// submitted; otherwise projected at once.
    fn start(&mut self, frame: SourceFrame, slot: usize) -> Result<InFlight, LiveError> {
        let (got, expected) = ((frame.image.width, frame.image.height), self.source.size());
        if got != expected {
            return Err(LiveError::FrameSize { name: frame.name, got, expected });
        }
        let overlapped = self.overlapped();
        let mut t = StageTimings { overlapped, decode: frame.decode_ms, wait: frame.wait_ms, ..StageTimings::default() };
        let image = frame.image;
        let ready = match &mut self.projection {
            Projection::Gpu(p) if overlapped => {
                let t0 = Instant::now();
                p.upload(&self.ctx, slot, &image)?;
                p.submit(&self.ctx, slot)?;
                t.upload = ms(t0.elapsed());
                None
            }
            Projection::Gpu(p) => {
                let (sh, st) = p.project_timed(&self.ctx, slot, &image)?;
                t.upload = st.upload_ms;
                t.downsample = st.downsample_ms;
                t.project = st.project_ms + st.readback_ms;
                Some(sh)
            }
            Projection::Cpu(p) => {
                let (sh, d, pr) = p.project(&image)?;
                t.downsample = d;
                t.project = pr;
                Some(sh)
            }
        };
        Ok(InFlight { index: frame.index, image, slot, timings: t, ready })
    }

    /// Lights a started frame: its coefficients (waiting for its own
    /// projection only), window, filter, lighting and probe to the renderer.
    fn finish(&mut self, f: InFlight) -> Result<(), LiveError> {
        let mut t = f.timings;
        let sh = match (f.ready, &mut self.projection) {
            (Some(sh), _) => sh,
            (None, Projection::Gpu(p)) => {
                let t0 = Instant::now();
                let sh = p.read_coefficients(&self.ctx, f.slot)?;
                t.project = ms(t0.elapsed());
                sh
            }
            (None, Projection::Cpu(_)) => unreachable!("the CPU projection finishes in start"),
        };
        let t0 = Instant::now();
        let windowed = self.settings.window.apply(&sh);
        let time = f.index as f64 / self.source.fps();
        let filtered = RadianceSh::from_vec(self.filter.push(time, windowed.coeffs()).to_vec())?;
        t.filter = ms(t0.elapsed());
        let t1 = Instant::now();
        self.renderer.set_lighting(&filtered);
        match &self.projection {
            Projection::Gpu(p) => self.renderer.set_probe_view(p.frame_view(f.slot), p.mapping_uniform()),
            Projection::Cpu(_) => {
                self.renderer.set_probe_frame(&f.image, &self.spec, &self.probe_frame)?;
                self.ctx.wait_idle()?;
                t.upload += ms(t1.elapsed());
            }
        }
        self.lighting = filtered;
        self.current = Some(Current { index: f.index, image: f.image, slot: f.slot });
        self.timings = t;
        Ok(())
    }
}

fn check(s: &LiveSettings, scenes: usize) -> Result<(), LiveError> {
    if !(1..=probelight_gpu::project::MAX_GPU_ORDER).contains(&s.order) {
        return Err(LiveError::BadSetting(format!("SH order {} is out of range 1 ..= 8", s.order)));
    }
    if s.downsample == 0 {
        return Err(LiveError::BadSetting("the downsampling factor must be at least 1".into()));
    }
    if s.transfer >= scenes {
        return Err(LiveError::BadSetting(format!("transfer {} does not exist ({scenes} loaded)", s.transfer)));
    }
    if !(s.specular.is_finite() && s.specular >= 0.0) {
        return Err(LiveError::BadSetting(format!("k_s = {} must be a finite number >= 0", s.specular)));
    }
    if !s.exposure.is_finite() {
        return Err(LiveError::BadSetting("the exposure must be a finite number of stops".into()));
    }
    if !s.filter.is_streaming() {
        return Err(LiveError::BadSetting(format!("the {} filter needs the whole sequence: it cannot run live", s.filter)));
    }
    Ok(())
}

fn build_projection(
    ctx: &GpuContext,
    s: &LiveSettings,
    spec: MappingSpec,
    frame: Frame,
    (w, h): (usize, usize),
) -> Result<Projection, LiveError> {
    let slots = if s.scheduling == Scheduling::Overlapped { 2 } else { 1 };
    let config = ProjectorConfig { spec, frame, width: w, height: h, order: s.order, downsample: s.downsample, upload: s.upload, slots };
    if config.projected_size().0 < 2 || config.projected_size().1 < 1 {
        return Err(LiveError::BadSetting(format!("downsampling a {w}x{h} probe by {} leaves nothing to project", s.downsample)));
    }
    Ok(match s.backend {
        ProjectionBackend::Gpu => {
            let mut p = GpuProjector::new(ctx, config)?;
            p.set_timing(ctx, s.gpu_timing);
            Projection::Gpu(Box::new(p))
        }
        ProjectionBackend::Cpu => Projection::Cpu(Box::new(CpuProjection::new(config)?)),
    })
}

fn build_renderer(ctx: &GpuContext, scene: &PrtScene, s: &LiveSettings, (width, height, supersample): (u32, u32, u32)) -> Result<Renderer, LiveError> {
    let settings = RenderSettings { width, height, supersample, specular: s.specular, backdrop: s.backdrop };
    let mut r = Renderer::new(ctx, scene, settings)?;
    r.set_timing(ctx, s.gpu_timing);
    Ok(r)
}
