//! `probelight render`: the real-time pipeline, headless. For each probe
//! frame (files given with `--probe`, or the built-in synthetic sequence of
//! `probelight_probe::synth` as a lat-long when `--probe` is omitted): read,
//! sanitise, project onto SH (the CPU
//! [`ProjectionStage`], the
//! scene's order), render the `.prt` scene on the GPU (crate
//! `probelight_render`), write the frame.
//!
//! Output by extension: `.exr` holds linear radiance and alpha (object
//! coverage; no exposure, no tone curve), `.png` 8-bit sRGB after
//! `--exposure` and `--tonemap`. A `%d` / `%0Nd` in the output name is
//! replaced by the frame number (from 0); without one, only a single
//! frame may be rendered. Files are written atomically.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context};
use clap::{Args, ValueEnum};
use probelight_probe::mapping::{guess, Frame, MappingSpec};
use probelight_probe::source::{FrameSource, SourceSpec};
use probelight_probe::synth::SynthParams;
use probelight_project::stage::{DownsampleMode, ProjectionStage};
use probelight_render::output::{write_exr_rgba, write_png};
use probelight_render::{Backdrop, CameraSpec, DisplayTransform, RenderSettings, Renderer, ToneCurve};
use probelight_transfer::PrtScene;

use crate::util::Size;

/// Backdrop on the command line.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum BackdropArg {
    /// The probe seen through the camera.
    Env,
    /// The `--plate` image(s).
    Plate,
    /// Transparent (alpha 0; the ground shadow as a black matte).
    None,
}

/// Arguments of `probelight render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The baked scene (`probelight bake`).
    pub scene: PathBuf,
    /// Probe frames (EXR, Radiance .hdr, PFM), in order; all of one size. One frame is rendered
    /// per file. Without it, the synthetic sequence (moving sun, switching lamp) is rendered.
    #[arg(long, num_args = 1..)]
    pub probe: Vec<PathBuf>,
    /// Without --probe: number of synthetic frames (30 fps; the sequence lasts 120 frames).
    #[arg(long, default_value_t = 120)]
    pub frames: usize,
    /// Without --probe: size of the synthetic lat-long probe, WIDTHxHEIGHT (width = 2·height).
    #[arg(long, default_value = "256x128")]
    pub synth_size: Size,
    /// Probe mapping: mirror-ball, angular, equirect (latlong), cube-cross, cube-strip.
    /// Default: guessed from the first frame's aspect (2:1 equirect, 4:3 cube cross, 1:6 strip,
    /// 1:1 mirror ball).
    #[arg(long)]
    pub mapping: Option<String>,
    /// Probe frame: default, pbrt, openexr or rotate-y:DEGREES.
    #[arg(long, default_value = "default")]
    pub probe_frame: String,
    /// Output size WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "640x480")]
    pub size: Size,
    /// Camera: AZ,EL[,DIST] orbiting the scene's bounding sphere (degrees; default 30,15 at the
    /// framing distance), or eye=X,Y,Z:target=X,Y,Z[:up=X,Y,Z]; either may end in :fov=DEGREES.
    #[arg(long)]
    pub camera: Option<String>,
    /// Exposure in stops for PNG output (EXR is never exposed).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub exposure: f32,
    /// Tone curve for PNG output: clamp or filmic (ACES fit).
    #[arg(long, default_value = "clamp")]
    pub tonemap: String,
    /// Specular reflection weight k_s (C = C_diffuse + k_s C_reflection).
    #[arg(long, default_value_t = 0.0)]
    pub specular: f32,
    /// Backdrop behind the scene.
    #[arg(long, value_enum, default_value_t = BackdropArg::Env)]
    pub backdrop: BackdropArg,
    /// Background plate: one image for all frames, or one per probe frame (implies
    /// --backdrop plate).
    #[arg(long, num_args = 1..)]
    pub plate: Vec<PathBuf>,
    /// Supersampling factor per axis (anti-aliasing and fractional coverage).
    #[arg(long, default_value_t = 2)]
    pub supersample: u32,
    /// Output file (.exr or .png); %d or %04d is replaced by the frame number.
    #[arg(short, long)]
    pub output: PathBuf,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The output path of frame `i`: the first `%d` / `%0Nd` replaced.
pub fn frame_path(pattern: &Path, i: usize) -> PathBuf {
    let s = pattern.to_string_lossy();
    if let Some(start) = s.find('%') {
        let rest = &s[start + 1..];
        let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
        if rest[digits.len()..].starts_with('d') {
            let width: usize = digits.parse().unwrap_or(0);
            let end = start + 1 + digits.len() + 1;
            return PathBuf::from(format!("{}{:0width$}{}", &s[..start], i, &s[end..]));
        }
    }
    pattern.to_path_buf()
}

fn has_pattern(p: &Path) -> bool {
    frame_path(p, 0) != frame_path(p, 1)
}

#[derive(Clone, Copy, PartialEq)]
enum OutKind {
    Exr,
    Png,
}

/// Runs `probelight render`.
pub fn render(a: RenderArgs) -> anyhow::Result<()> {
    let out_kind = match a.output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("exr") => OutKind::Exr,
        Some("png") => OutKind::Png,
        _ => bail!("output {}: the extension must be .exr (linear HDR + alpha) or .png (tone-mapped sRGB)", a.output.display()),
    };
    let synthetic = a.probe.is_empty();
    let source_spec = if synthetic {
        let Size(w, h) = a.synth_size;
        if a.frames == 0 {
            bail!("--frames must be at least 1");
        }
        SourceSpec::synthetic_latlong(SynthParams { frames: a.frames, ..SynthParams::default() }, w, h)
    } else {
        SourceSpec::Files { paths: a.probe.clone(), fps: 30.0 }
    };
    let mut source = FrameSource::open(source_spec).context("opening the probe frames")?;
    let n_frames = source.len().expect("files and the synthetic sequence have a length");
    if n_frames > 1 && !has_pattern(&a.output) {
        bail!("{n_frames} probe frames but the output name {} has no %d or %04d for the frame number", a.output.display());
    }
    if !a.plate.is_empty() && a.plate.len() != 1 && a.plate.len() != n_frames {
        bail!("{} plates for {n_frames} probe frames: give one plate, or one per frame", a.plate.len());
    }
    let backdrop = match (a.backdrop, a.plate.is_empty()) {
        (BackdropArg::Plate, true) => bail!("--backdrop plate needs --plate IMAGE"),
        (BackdropArg::Env, false) | (BackdropArg::Plate, false) => Backdrop::Plate,
        (BackdropArg::Env, true) => Backdrop::Environment,
        (BackdropArg::None, _) => Backdrop::Transparent,
    };
    let (width, height) = a.size.to_u32();
    let camera_spec: CameraSpec = match &a.camera {
        Some(c) => c.parse()?,
        None => CameraSpec::default(),
    };
    let display = DisplayTransform { exposure: a.exposure, curve: a.tonemap.parse::<ToneCurve>()? };
    if !a.exposure.is_finite() {
        bail!("--exposure must be a finite number of stops");
    }
    let frame: Frame = if synthetic { Frame::Default } else { a.probe_frame.parse().with_context(|| "--probe-frame")? };

    let scene = PrtScene::read(&a.scene).with_context(|| format!("reading scene {}", a.scene.display()))?;
    let order = scene.transfer.order;

    let (pw, ph) = source.size();
    let spec: MappingSpec = match (&a.mapping, source.mapping()) {
        (_, Some(m)) => m,
        (Some(m), None) => m.parse()?,
        (None, None) => MappingSpec::new(guess(pw, ph).with_context(|| {
            format!("cannot guess the mapping of a {pw}x{ph} probe ({}): pass --mapping", source.description())
        })?),
    };
    // the CPU lighting stage at full resolution (the separable path for a lat-long)
    let mut projection = ProjectionStage::new(spec, &frame, pw, ph, order, 1, DownsampleMode::Area)
        .with_context(|| format!("probe {} as {}", source.description(), spec.kind))?;

    let ctx = probelight_gpu::GpuContext::new_headless().context("the renderer needs a GPU adapter")?;
    let settings = RenderSettings { width, height, supersample: a.supersample, specular: a.specular, backdrop };
    let mut renderer = Renderer::new(&ctx, &scene, settings).with_context(|| format!("preparing {}", a.scene.display()))?;
    let camera = renderer.camera(&camera_spec);

    let bar = if a.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(n_frames as u64) };
    bar.set_style(
        indicatif::ProgressStyle::with_template("render [{bar:30}] {pos}/{len} frames  {per_sec}  ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let mut plate_loaded = None;
    for i in 0..n_frames {
        let f = source.fetch(i, false).context("all frames must share one size")?;
        let probe = &*f.image;
        let sh = projection.project(probe).with_context(|| format!("projecting {}", f.name))?;
        renderer.set_lighting(sh);
        renderer.set_probe_frame(probe, &spec, &frame)?;
        if !a.plate.is_empty() {
            let k = if a.plate.len() == 1 { 0 } else { i };
            if plate_loaded != Some(k) {
                let p = &a.plate[k];
                let plate = probelight_probe::io::read_image(p).with_context(|| format!("reading plate {}", p.display()))?;
                renderer.set_plate(&plate)?;
                plate_loaded = Some(k);
            }
        }
        let image = renderer.render(&camera)?;
        let out = frame_path(&a.output, i);
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        match out_kind {
            OutKind::Exr => write_exr_rgba(&out, &image),
            OutKind::Png => write_png(&out, &image, &display, backdrop == Backdrop::Transparent),
        }
        .with_context(|| format!("writing {}", out.display()))?;
        bar.inc(1);
        source.recycle(f);
    }
    bar.finish_and_clear();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_patterns() {
        assert_eq!(frame_path(Path::new("out/f_%04d.exr"), 7), PathBuf::from("out/f_0007.exr"));
        assert_eq!(frame_path(Path::new("f%d.png"), 12), PathBuf::from("f12.png"));
        assert_eq!(frame_path(Path::new("single.exr"), 3), PathBuf::from("single.exr"));
        assert!(!has_pattern(Path::new("100%.png")));
        assert!(has_pattern(Path::new("a_%3d.png")));
    }
}
