//! `probelight view SCENE.prt [--alt B.prt …] [--probe INPUT…]`: the live
//! pipeline in a window ([`probelight_viewer`]), every setting changeable
//! while it plays.
//!
//! Transfer switching: each `.prt` holds one transfer kind, so the scenes to
//! switch between are given as `SCENE.prt` plus `--alt` files (e.g. the
//! same mesh baked unshadowed, shadowed and interreflected); the viewer
//! lists them by kind and file name. `probelight demo` bakes all three
//! kinds of its built-in scene and passes them this way.
//!
//! Frames: `--probe` takes files, a printf pattern (`frame_%04d.exr`), a
//! directory, or `-` for raw `f32` frames on stdin (`--raw-size`,
//! `--raw-format`); without it the built-in synthetic sequence plays.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{bail, Context, Result};
use clap::Args;
use probelight_live::render::{Backdrop, CameraSpec};
use probelight_live::{LivePipeline, LiveSettings, LiveSource, Pacing, ProjectionBackend, Scheduling, SourceSpec, UploadFormat};
use probelight_probe::io::raw::RawFormat;
use probelight_probe::mapping::{Frame, MappingKind, MappingSpec};
use probelight_probe::synth::SynthParams;
use probelight_sh::Window;
use probelight_temporal::FilterSpec;
use probelight_transfer::PrtScene;

use crate::util::{MappingArgs, Size};

/// Arguments of `probelight view`.
#[derive(Args, Debug)]
pub struct ViewArgs {
    /// The baked scene (`probelight bake`).
    pub scene: PathBuf,
    /// More baked versions of the same scene (other transfer kinds) to switch between live.
    #[arg(long, num_args = 1..)]
    pub alt: Vec<PathBuf>,
    /// Probe frames: files, a pattern (frame_%04d.exr), a directory, or - for raw frames on stdin.
    /// Default: the built-in synthetic sequence.
    #[arg(long, num_args = 1..)]
    pub probe: Vec<String>,
    #[command(flatten)]
    pub mapping: MappingArgs,
    /// Frame rate of the probe sequence.
    #[arg(long, default_value_t = 30.0)]
    pub fps: f64,
    /// Size of raw stdin frames, WIDTHxHEIGHT.
    #[arg(long)]
    pub raw_size: Option<Size>,
    /// Sample layout of raw stdin frames: rgbf32le or gbrpf32le.
    #[arg(long, default_value = "rgbf32le")]
    pub raw_format: RawFormat,
    /// Without --probe: size of the synthetic lat-long probe (width = 2·height).
    #[arg(long, default_value = "256x128")]
    pub synth_size: Size,
    /// SH order (bands) of the projection at start (changeable in the window).
    #[arg(long)]
    pub order: Option<usize>,
    /// Downsampling factor before projection at start.
    #[arg(long, default_value_t = 1)]
    pub downsample: usize,
    /// SH window: none, hanning, lanczos, gaussian[:SIGMA], dering.
    #[arg(long, default_value = "none")]
    pub window: Window,
    /// Temporal filter: none, linear, ema:SECONDS, one-euro[:MINCUTOFF[:BETA]].
    #[arg(long, default_value = "none")]
    pub filter: FilterSpec,
    /// Specular weight k_s.
    #[arg(long, default_value_t = 0.0)]
    pub specular: f32,
    /// Exposure in stops.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub exposure: f32,
    /// No backdrop (the object over a checkerboard).
    #[arg(long)]
    pub no_backdrop: bool,
    /// Project on the CPU instead of the GPU.
    #[arg(long)]
    pub cpu: bool,
    /// Texel format of the frame upload to the GPU: f32 (exact) or f16 (half the bytes per frame;
    /// 11 significant bits, clamped at 65504).
    #[arg(long, default_value = "f32", value_parser = parse_upload)]
    pub upload: UploadFormat,
    /// Run every stage in turn and wait for it (per-stage times add up) instead of uploading and
    /// projecting the next frame while the current one renders.
    #[arg(long)]
    pub serial: bool,
    /// Time each GPU pass with timestamp queries (shown beside the stage times; may serialise
    /// frames on some drivers).
    #[arg(long)]
    pub gpu_timing: bool,
    /// Window size WIDTHxHEIGHT (logical pixels).
    #[arg(long, default_value = "1280x720")]
    pub size: Size,
    /// Render resolution as a fraction of the window (0.1–1; lower is faster on software GPUs).
    #[arg(long, default_value_t = 0.5)]
    pub render_scale: f32,
    /// Start camera AZ,EL[,DIST] (orbit; drag to turn, wheel to zoom).
    #[arg(long)]
    pub camera: Option<String>,
    /// Close after this many displayed frames (for scripted runs).
    #[arg(long, hide = true)]
    pub exit_after: Option<u64>,
}

/// Parses `--upload f32|f16`.
pub fn parse_upload(s: &str) -> Result<UploadFormat, String> {
    match s.to_ascii_lowercase().as_str() {
        "f32" | "float" => Ok(UploadFormat::F32),
        "f16" | "half" => Ok(UploadFormat::F16),
        _ => Err(format!("{s:?}: expected f32 or f16")),
    }
}

/// Where `view` gets its frames, resolved from the arguments.
pub fn source_spec(a: &ViewArgs) -> Result<(SourceSpec, Option<MappingSpec>, Frame)> {
    let frame = a.mapping.frame;
    if a.probe.is_empty() {
        let Size(w, h) = a.synth_size;
        let params = SynthParams { fps: a.fps, ..SynthParams::default() };
        return Ok((SourceSpec::synthetic_latlong(params, w, h), Some(MappingSpec::new(MappingKind::Equirect)), Frame::Default));
    }
    let spec = a.mapping.spec(None)?;
    if a.probe.len() == 1 && a.probe[0] == "-" {
        let Some(Size(w, h)) = a.raw_size else { bail!("--probe - (raw frames on stdin) needs --raw-size WIDTHxHEIGHT") };
        let s = SourceSpec::Stream { reader: Box::new(std::io::stdin()), name: "stdin".into(), width: w, height: h, format: a.raw_format, fps: a.fps };
        return Ok((s, spec, frame));
    }
    Ok((SourceSpec::Inputs { inputs: a.probe.clone(), raw: None, fps: a.fps }, spec, frame))
}

/// Reads the scene and its alternatives; names them `kind (file)`.
pub fn load_scenes(a: &ViewArgs) -> Result<(Vec<PrtScene>, Vec<String>)> {
    let mut scenes = Vec::new();
    let mut names = Vec::new();
    for p in std::iter::once(&a.scene).chain(&a.alt) {
        let s = PrtScene::read(p).with_context(|| format!("reading scene {}", p.display()))?;
        names.push(format!("{} ({})", s.transfer.kind.name(), p.file_name().map_or_else(|| p.display().to_string(), |f| f.to_string_lossy().into_owned())));
        scenes.push(s);
    }
    Ok((scenes, names))
}

/// Runs `probelight view`.
pub fn view(a: ViewArgs) -> Result<()> {
    // fail early and clearly without a display, before reading anything large
    probelight_viewer::display_available()?;
    let (scenes, names) = load_scenes(&a)?;
    let (source_spec, spec, frame) = source_spec(&a)?;
    let order = a.order.unwrap_or(scenes[0].transfer.order);
    let settings = LiveSettings {
        order,
        downsample: a.downsample,
        window: a.window,
        filter: a.filter,
        specular: a.specular,
        exposure: a.exposure,
        backdrop: if a.no_backdrop { Backdrop::Transparent } else { Backdrop::Environment },
        backend: if a.cpu { ProjectionBackend::Cpu } else { ProjectionBackend::Gpu },
        transfer: 0,
        scheduling: if a.serial { Scheduling::Serial } else { Scheduling::Overlapped },
        upload: a.upload,
        gpu_timing: a.gpu_timing,
    };
    let camera: CameraSpec = match &a.camera {
        Some(c) => c.parse().context("--camera")?,
        None => CameraSpec::default(),
    };
    let orbit = probelight_viewer::Orbit::from_spec(&camera).context("--camera: the viewer orbits, give AZ,EL[,DIST]")?;
    let source = LiveSource::open(source_spec).context("opening the probe frames")?;
    for (pattern, n) in source.skipped() {
        eprintln!("warning: {n} files after a gap in the numbering of {pattern} are not played");
    }
    let options = probelight_viewer::ViewerOptions {
        title: format!("probelight view — {}", a.scene.display()),
        size: (a.size.0 as u32, a.size.1 as u32),
        transfer_names: names,
        orbit,
        render_scale: a.render_scale,
        exit_after_frames: a.exit_after,
        ..Default::default()
    };
    run_viewer(options, scenes, source, spec, frame, settings)
}

/// Opens the viewer on `scenes` lit by `source` (shared with `probelight demo`).
pub fn run_viewer(
    options: probelight_viewer::ViewerOptions,
    scenes: Vec<PrtScene>,
    source: LiveSource,
    spec: Option<MappingSpec>,
    frame: Frame,
    settings: LiveSettings,
) -> Result<()> {
    let (w, h) = source.size();
    let spec = match spec.or(source.mapping()) {
        Some(s) => s,
        None => MappingSpec::new(
            probelight_probe::mapping::guess(w, h).with_context(|| format!("cannot guess the mapping of a {w}x{h} probe: pass --mapping"))?,
        ),
    };
    let looping = options.looping;
    let build: probelight_viewer::PipelineBuilder = Box::new(move |ctx: Arc<probelight_live::gpu::GpuContext>, (rw, rh)| {
        let mut p = LivePipeline::new(ctx, scenes, source, spec, frame, settings, Pacing::RealTime, (rw, rh, 1))?;
        p.pacer_mut().set_looping(looping);
        Ok(p)
    });
    probelight_viewer::run(options, build)?;
    Ok(())
}
