//! [`LivePipeline`]: one probe frame in, one rendered frame out, at the
//! probe's pace.
//!
//! Per fresh frame (the [`Pacer`] says which):
//!
//! 1. **decode** — taken from the [`LiveSource`]'s decode-ahead thread;
//! 2. **upload / downsample / project** — on the GPU ([`GpuProjector`]:
//!    the frame uploaded once, area-exact downsampling by `K`, the compute
//!    projection, coefficients read back) or on the CPU (mask outside a
//!    disc mapping, [`probelight_probe::downsample::downsample`], the
//!    [`Projector`]); both compute `L_lm = Σ_p L_p Y_lm(ω_p) Ω_p` with the
//!    same exact solid angles (the GPU is tested against the CPU in
//!    `probelight_gpu`);
//! 3. **filter** — the SH window ([`Window`], against ringing) and the
//!    streaming temporal filter ([`probelight_temporal`]) at media time
//!    `t = k / fps`, so dropped frames are seen as a longer time step;
//! 4. **render** — the PRT renderer ([`Renderer`]): lighting and the probe
//!    image (reflections, backdrop) uploaded, the scene drawn; its
//!    **readback** (headless only) copies the image to the CPU.
//!
//! Repeated frames (pipeline ahead of the probe) skip 1–3 and only render
//! when the camera or a setting changed.
//!
//! # Live settings
//!
//! [`LivePipeline::set_settings`] compares the new [`LiveSettings`] with
//! the applied ones and rebuilds only what depends on the change
//! ([`Rebuilds`] counts it): the projector for order, downsampling factor or
//! backend; the temporal filter (its state reset) for the filter; the
//! renderer for `k_s`, backdrop or transfer (the renderer's settings are
//! fixed at construction); nothing for the window or exposure. The current
//! frame is then re-lit, so a change shows while paused.
//!
//! *Why read the coefficients back?* The temporal filter and the window run
//! on the CPU (`n² × 3` values, microseconds), and the renderer takes its
//! lighting in its own buffer layout; the read-back is 16 `n²` bytes.

use std::sync::Arc;
use std::time::{Duration, Instant};

use probelight_gpu::{GpuContext, GpuProjector, ProjectorConfig, UploadFormat};
use probelight_probe::downsample::downsample;
use probelight_probe::mapping::{Equirect, Frame, MappingKind, MappingSpec};
use probelight_probe::HdrImage;
use probelight_project::Projector;
use probelight_render::{Backdrop, Camera, CameraSpec, RenderSettings, Renderer};
use probelight_sh::{RadianceSh, Window};
use probelight_temporal::{FilterSpec, TemporalFilter};
use probelight_transfer::PrtScene;

use crate::pacer::{Pacer, Pacing, Tick};
use crate::source::{LiveSource, SourceFrame};
use crate::LiveError;

/// Where the SH projection runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ProjectionBackend {
    /// Compute shaders ([`GpuProjector`]).
    #[default]
    Gpu,
    /// The CPU projector ([`Projector`], SIMD, rayon).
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
        }
    }
}

/// Milliseconds of each stage of the last processed frame (wall clock, each
/// stage waited for, so they add up; `decode` ran on the decode thread,
/// overlapped with the previous frame, and `wait` is how long the pipeline
/// stalled for it).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimings {
    /// Decoding the frame (decode thread).
    pub decode: f64,
    /// Waiting for the decode thread.
    pub wait: f64,
    /// Frame to the GPU: the projector's texture (GPU backend) and the
    /// renderer's probe texture.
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
}

impl StageTimings {
    /// Sum of the stages on the pipeline's thread (all but `decode`).
    pub fn total(&self) -> f64 {
        self.wait + self.upload + self.downsample + self.project + self.filter + self.render + self.readback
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
    /// Projector (order, downsampling, backend).
    pub projector: u32,
    /// Temporal filter.
    pub filter: u32,
    /// Renderer (`k_s`, backdrop, transfer, size).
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

struct CpuProjection {
    config: ProjectorConfig,
    /// Pixels outside a disc mapping, zeroed before downsampling.
    outside: Vec<usize>,
    projector: Projector,
    coeffs: RadianceSh,
    scratch: HdrImage,
}

impl CpuProjection {
    fn new(config: ProjectorConfig) -> Result<Self, LiveError> {
        let (w, h) = (config.width, config.height);
        let bits = probelight_gpu::project::inside_mask(&config)?;
        let outside: Vec<usize> = (0..w * h).filter(|&k| bits[k / 32] & (1 << (k % 32)) == 0).collect();
        let (pw, ph) = config.projected_size();
        let projector = if config.spec.kind == MappingKind::Equirect {
            Projector::equirect(&Equirect::new(pw, ph, config.frame.world_from_probe()?)?, config.order)?
        } else {
            Projector::new(config.projected_spec().build(pw, ph, &config.frame)?.as_ref(), config.order)?
        };
        Ok(CpuProjection { coeffs: RadianceSh::zeros(config.order), config, outside, projector, scratch: HdrImage::new(0, 0) })
    }

    /// (downsample ms, project ms)
    fn project(&mut self, image: &HdrImage) -> Result<(RadianceSh, f64, f64), LiveError> {
        let t0 = Instant::now();
        let k = self.config.downsample;
        let small = if k == 1 {
            None
        } else if self.outside.is_empty() {
            Some(downsample(image, k)?)
        } else {
            self.scratch.clone_from(image);
            for &i in &self.outside {
                self.scratch.pixels[i] = [0.0; 3];
            }
            Some(downsample(&self.scratch, k)?)
        };
        let t1 = Instant::now();
        self.projector.project_into(small.as_ref().unwrap_or(image), &mut self.coeffs)?;
        Ok((self.coeffs.clone(), ms(t1 - t0), ms(t1.elapsed())))
    }
}

enum Projection {
    Gpu(Box<GpuProjector>),
    Cpu(Box<CpuProjection>),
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
    current: Option<(usize, HdrImage)>,
    lighting: RadianceSh,
    timings: StageTimings,
    rebuilds: Rebuilds,
    dirty: bool,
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
            timings: StageTimings::default(),
            rebuilds: Rebuilds::default(),
            dirty: true,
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
        self.current.as_ref().map(|c| c.0)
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
    /// (module docs); the current frame is re-lit on the next step.
    pub fn set_settings(&mut self, new: LiveSettings) -> Result<(), LiveError> {
        check(&new, self.scenes.len())?;
        let old = &self.settings;
        if (new.order, new.downsample, new.backend) != (old.order, old.downsample, old.backend) {
            self.projection = build_projection(&self.ctx, &new, self.spec, self.probe_frame, self.source.size())?;
            self.rebuilds.projector += 1;
        }
        if new.filter != old.filter {
            self.filter = new.filter.streaming()?;
            self.rebuilds.filter += 1;
        }
        if (new.transfer, new.specular, new.backdrop) != (old.transfer, old.specular, old.backdrop) {
            self.renderer = build_renderer(&self.ctx, &self.scenes[new.transfer], &new, self.size)?;
            self.rebuilds.renderer += 1;
            if let Some((_, img)) = &self.current {
                self.renderer.set_probe_frame(img, &self.spec, &self.probe_frame)?;
            }
        }
        if new != self.settings {
            self.dirty = true;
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
            if let Some((_, img)) = &self.current {
                self.renderer.set_probe_frame(img, &self.spec, &self.probe_frame)?;
            }
            self.dirty = true;
        }
        Ok(())
    }

    /// One iteration at wall time `now` ([`now`](Self::now)): asks the pacer
    /// which frame is due, lights it if it is new (or a setting changed) and
    /// draws the scene with `camera` if anything changed. The image stays
    /// in [`Renderer::target`]; [`read_back`](Self::read_back) copies it.
    pub fn step(&mut self, now: Duration, camera: &Camera) -> Result<StepOutcome, LiveError> {
        let tick = self.pacer.tick(now);
        let mut lit = false;
        let due = self.current.as_ref().map(|c| c.0) != Some(tick.index);
        if due {
            let looping = self.pacer.looping();
            let frame = self.source.fetch(tick.index, looping)?;
            self.light(frame)?;
            lit = true;
        } else if self.dirty {
            if let Some((index, image)) = self.current.take() {
                let frame = SourceFrame { index, name: String::new(), image, decode_ms: 0.0, wait_ms: 0.0 };
                self.light(frame)?;
                lit = true;
            }
        }
        let rendered = lit || self.dirty || self.last_camera.as_ref() != Some(camera);
        if rendered {
            let t = Instant::now();
            self.renderer.render_to_texture(camera);
            self.ctx.wait_idle()?;
            self.timings.render = ms(t.elapsed());
            self.last_camera = Some(*camera);
        }
        self.dirty = false;
        Ok(StepOutcome { tick, lit, rendered })
    }

    /// Copies the last rendered image to the CPU (linear RGB + coverage).
    pub fn read_back(&mut self) -> Result<probelight_render::RgbaImage, LiveError> {
        let t = Instant::now();
        let img = self.renderer.read_back_rgba_f32()?;
        self.timings.readback = ms(t.elapsed());
        Ok(img)
    }

    /// Lights one frame: project, window, filter, upload to the renderer.
    fn light(&mut self, frame: SourceFrame) -> Result<(), LiveError> {
        let mut t = StageTimings { decode: frame.decode_ms, wait: frame.wait_ms, ..StageTimings::default() };
        let image = frame.image;
        let sh = match &mut self.projection {
            Projection::Gpu(p) => {
                let (sh, st) = p.project_timed(&self.ctx, 0, &image)?;
                t.upload = st.upload_ms;
                t.downsample = st.downsample_ms;
                t.project = st.project_ms + st.readback_ms;
                sh
            }
            Projection::Cpu(p) => {
                let (sh, d, pr) = p.project(&image)?;
                t.downsample = d;
                t.project = pr;
                sh
            }
        };
        let t0 = Instant::now();
        let windowed = self.settings.window.apply(&sh);
        let time = frame.index as f64 / self.source.fps();
        let filtered = RadianceSh::from_vec(self.filter.push(time, windowed.coeffs()).to_vec())?;
        t.filter = ms(t0.elapsed());
        let t1 = Instant::now();
        self.renderer.set_lighting(&filtered);
        self.renderer.set_probe_frame(&image, &self.spec, &self.probe_frame)?;
        self.ctx.wait_idle()?;
        t.upload += ms(t1.elapsed());
        self.lighting = filtered;
        self.current = Some((frame.index, image));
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
    let config = ProjectorConfig { spec, frame, width: w, height: h, order: s.order, downsample: s.downsample, upload: UploadFormat::F32, slots: 1 };
    if config.projected_size().0 < 2 || config.projected_size().1 < 1 {
        return Err(LiveError::BadSetting(format!("downsampling a {w}x{h} probe by {} leaves nothing to project", s.downsample)));
    }
    Ok(match s.backend {
        ProjectionBackend::Gpu => Projection::Gpu(Box::new(GpuProjector::new(ctx, config)?)),
        ProjectionBackend::Cpu => Projection::Cpu(Box::new(CpuProjection::new(config)?)),
    })
}

fn build_renderer(ctx: &GpuContext, scene: &PrtScene, s: &LiveSettings, (width, height, supersample): (u32, u32, u32)) -> Result<Renderer, LiveError> {
    let settings = RenderSettings { width, height, supersample, specular: s.specular, backdrop: s.backdrop };
    Ok(Renderer::new(ctx, scene, settings)?)
}
