//! `probelight reference`: ground truth for `render` — the same `.prt`
//! scene, camera, size, specular weight and backdrop, path traced on the
//! CPU under the full-resolution probe frames ([`probelight_reference`]),
//! so that `render` minus `reference` is the real-time method's error.
//!
//! Frames come from `--probe` as for `render` (files, patterns,
//! directories, raw stdin, or the synthetic sequence), `--frames A..B`
//! choosing which (frame numbers from 0, `B` excluded). Each frame writes
//! the image (`.exr`: linear RGB + coverage alpha, as `render` writes it;
//! `.png`: after `--exposure` and `--tonemap`) and its per-pixel variance
//! (the variance of each pixel's mean, RGBA float EXR, `--variance`,
//! default the output's name with `.variance.exr`). A `%d` / `%0Nd` in
//! the names is replaced by the frame number. Every file is written
//! atomically; Ctrl-C stops with nothing written for the frame in hand.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::sync::Arc;

use anyhow::{bail, ensure, Context, Result};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use probelight_probe::sequence::FramePattern;
use probelight_reference::{PixelFilter, ReferenceError, ReferenceRenderer, ReferenceSettings, Tracing, MAX_BOUNCES, MAX_SPP};
use probelight_render::output::{write_exr_rgba, write_png};
use probelight_render::{Backdrop, CameraSpec, DisplayTransform, ToneCurve};
use probelight_transfer::{Backend, PrtFile};

use crate::args::{named, ProbeArgs, Shading};
use crate::render_cmd::BackdropArg;
use crate::util::{MappingArgs, Size};

/// Pixel filter on the command line.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum FilterArg {
    /// Samples uniform over each pixel (the box filter `render --supersample` converges to).
    Box,
    /// The pixel centre only (the rays of `render --supersample 1`).
    Point,
}

/// How the samples are traced, on the command line.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum TracingArg {
    /// In batches of samples, each kind of ray cast together (the default).
    Wavefront,
    /// One sample at a time, one ray at a time: the reference, for comparisons (same image with obvhs).
    Scalar,
}

/// `--frames A..B`: frame numbers `A ..< B` (`A..` to the end, `N` one frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameRange {
    /// First frame.
    pub start: usize,
    /// One past the last (`None`: to the end).
    pub end: Option<usize>,
}

impl std::str::FromStr for FrameRange {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || format!("expected A..B (frames A to B-1), A.. or N, got {s:?}");
        let num = |t: &str| t.trim().parse::<usize>().map_err(|_| bad());
        let r = match s.split_once("..") {
            None => {
                let n = num(s)?;
                FrameRange { start: n, end: Some(n + 1) }
            }
            Some((a, b)) => FrameRange {
                start: if a.trim().is_empty() { 0 } else { num(a)? },
                end: if b.trim().is_empty() { None } else { Some(num(b)?) },
            },
        };
        if r.end.is_some_and(|e| e <= r.start) {
            return Err(format!("{s:?} holds no frame (the end is excluded)"));
        }
        Ok(r)
    }
}

/// Arguments of `probelight reference` (`--shading` as `render`'s:
/// materials where the scene has more than plain diffuse ones).
#[derive(Args, Debug)]
pub struct ReferenceArgs {
    /// The baked scene (`probelight bake`): its meshes, albedo and ground plane.
    pub scene: PathBuf,
    #[command(flatten)]
    pub probe: ProbeArgs,
    #[command(flatten)]
    pub map: MappingArgs,
    /// Frames to render: A..B (from A to B-1), A.. (to the end) or N (frame numbers from 0).
    #[arg(long, default_value = "0..")]
    pub frames: FrameRange,
    /// Samples per pixel.
    #[arg(long, default_value_t = 64)]
    pub spp: u32,
    /// Indirect bounces after the first surface (0: direct light with shadows). Default: the
    /// bounces the scene's transfer was baked with.
    #[arg(long)]
    pub bounces: Option<u32>,
    /// Seed of the random streams (same seed, same bytes, whatever the thread count).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output size WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "640x480")]
    pub size: Size,
    /// Camera, as for `render`: AZ,EL[,DIST] or eye=X,Y,Z:target=X,Y,Z[:up=X,Y,Z], with :fov=DEGREES.
    #[arg(long)]
    pub camera: Option<String>,
    /// materials: a scene baked with materials (a version-2 .prt) has each object shaded with its
    /// glTF metallic-roughness material (GGX specular with the glTF reference BRDF's diffuse;
    /// --specular does not apply to them); diffuse: albedo and the --specular mirror only, as a
    /// version-1 file always is; auto: materials unless every material is plain diffuse (as for
    /// `render`).
    #[arg(long, value_enum, default_value_t = Shading::Auto)]
    pub shading: Shading,
    /// Specular reflection weight k_s of the objects (a mirror of that weight, as `render`'s).
    #[arg(long, default_value_t = 0.0)]
    pub specular: f32,
    /// Backdrop behind the scene.
    #[arg(long, value_enum, default_value_t = BackdropArg::Env)]
    pub backdrop: BackdropArg,
    /// Background plate: one image for all frames, or one per frame (implies --backdrop plate).
    #[arg(long, num_args = 1..)]
    pub plate: Vec<PathBuf>,
    /// Pixel filter: box (uniform over the pixel) or point (the pixel centre: render's rays without
    /// supersampling).
    #[arg(long, value_enum, default_value_t = FilterArg::Box)]
    pub pixel_filter: FilterArg,
    /// Sample the environment in proportion to its radiance, without MIS compensation.
    #[arg(long)]
    pub no_compensation: bool,
    /// Ray-casting backend (default: embree when the Embree 3 library loads, else obvhs).
    #[arg(long, value_parser = named(&Backend::ALL, Backend::name))]
    pub backend: Option<Backend>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// How the samples are traced: wavefront (batches) or scalar (one at a time, the reference).
    #[arg(long, value_enum, default_value_t = TracingArg::Wavefront)]
    pub tracing: TracingArg,
    /// Exposure in stops for PNG output (EXR is never exposed).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub exposure: f32,
    /// Tone curve for PNG output: clamp or filmic (ACES fit).
    #[arg(long, default_value = "clamp")]
    pub tonemap: String,
    /// Output image (.exr or .png); %d or %04d is replaced by the frame number.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Per-pixel variance (.exr); default: the output's name with .variance.exr.
    #[arg(long)]
    pub variance: Option<PathBuf>,
    /// No progress bar, and no per-frame line of render time.
    #[arg(long, short)]
    pub quiet: bool,
}

/// The default variance name: `ref.exr` → `ref.variance.exr`.
fn variance_name(output: &Path) -> PathBuf {
    output.with_extension("variance.exr")
}

fn is_ext(p: &Path, ext: &str) -> bool {
    p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case(ext))
}

/// Runs `probelight reference`.
pub fn reference(a: ReferenceArgs) -> Result<()> {
    let png = match (is_ext(&a.output, "exr"), is_ext(&a.output, "png")) {
        (true, _) => false,
        (_, true) => true,
        _ => bail!("output {}: the extension must be .exr (linear HDR + alpha) or .png (tone-mapped sRGB)", a.output.display()),
    };
    let variance = a.variance.clone().unwrap_or_else(|| variance_name(&a.output));
    ensure!(is_ext(&variance, "exr"), "--variance {}: the variance is written as .exr", variance.display());
    a.probe.check()?;
    ensure!((1..=MAX_SPP).contains(&a.spp), "--spp must be 1 ..= {MAX_SPP}, got {}", a.spp);
    if let Some(b) = a.bounces {
        ensure!(b <= MAX_BOUNCES, "--bounces must be at most {MAX_BOUNCES}, got {b}");
    }
    ensure!(a.exposure.is_finite(), "--exposure must be a finite number of stops");
    let backdrop = a.backdrop.resolve(!a.plate.is_empty())?;
    let camera: CameraSpec = match &a.camera {
        Some(c) => c.parse()?,
        None => CameraSpec::default(),
    };
    let tone: ToneCurve = a.tonemap.parse()?;
    // the mapping options' own checks, before any work
    a.map.spec(None)?;
    {
        use crate::outputs::{check, Inputs, Output};
        let inputs = Inputs::new().files([&a.scene]).files(&a.plate).probe_inputs(&a.probe.probe);
        check(&inputs, &[Output::Pattern(&a.output), Output::Pattern(&variance)])?;
    }
    // the names every frame is written to: the one frame-pattern type of every reader and writer
    let pattern = |p: &Path| -> Result<FramePattern> {
        let text = p.to_str().with_context(|| format!("output \"{}\": the name is not UTF-8", p.display()))?;
        FramePattern::parse(text).with_context(|| format!("output pattern \"{}\"", p.display()))
    };
    let (out_pattern, var_pattern) = (pattern(&a.output)?, pattern(&variance)?);
    let frame_path = |p: &FramePattern, i: usize| PathBuf::from(p.format(i as u64));
    if frame_path(&out_pattern, 0) == frame_path(&var_pattern, 0) {
        bail!("--variance {} is the output itself", variance.display());
    }
    crate::util::set_threads(a.threads)?;
    let backend = a.backend.unwrap_or_else(Backend::best_available);

    let PrtFile { scene, surface } = PrtFile::read(&a.scene).with_context(|| format!("reading scene {}", a.scene.display()))?;
    let surface = surface.filter(|s| a.shading.uses_materials(!s.is_plain_diffuse()));
    let crate::source::FrameSpan { mut source, spec, frame, end } = crate::source::open_span(&a.probe, &a.map, a.frames)?;
    let count = end.saturating_sub(a.frames.start);
    if count > 1 && (!out_pattern.is_numbered() || !var_pattern.is_numbered()) {
        bail!("{count} frames but the output name {} has no %d or %04d for the frame number", a.output.display());
    }
    if !a.plate.is_empty() && a.plate.len() != 1 && a.plate.len() < end {
        bail!("{} plates for frames up to {end}: give one plate, or one per frame", a.plate.len());
    }
    let (width, height) = a.size.to_u32();
    let settings = ReferenceSettings {
        width,
        height,
        spp: a.spp,
        bounces: a.bounces.unwrap_or(scene.transfer.bounces.min(MAX_BOUNCES as usize) as u32),
        seed: a.seed,
        specular: a.specular,
        backdrop,
        filter: match a.pixel_filter {
            FilterArg::Box => PixelFilter::Box,
            FilterArg::Point => PixelFilter::Point,
        },
        compensation: !a.no_compensation,
        backend,
    };
    let mut r = ReferenceRenderer::new(&scene, settings).with_context(|| format!("preparing {}", a.scene.display()))?;
    r.set_materials(surface.as_ref()).with_context(|| format!("materials of {}", a.scene.display()))?;
    let cam = r.camera(&camera);
    let display = DisplayTransform { exposure: a.exposure, curve: tone };

    let bar = if end == usize::MAX { ProgressBar::no_length() } else { ProgressBar::new(count as u64 * r.samples_per_frame()) };
    if a.quiet {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:30}] {percent}%, {per_sec} samples, ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message("reference");
    let stop = crate::util::interrupt_flag();
    let mut plate_loaded = None;
    for k in a.frames.start..end {
        let f = match source.fetch(k, false) {
            Err(probelight_probe::ProbeError::EndOfStream { .. }) => break,
            r => r.with_context(|| format!("reading probe frame {k}"))?,
        };
        if f.index >= end {
            break;
        }
        if !a.plate.is_empty() {
            let i = if a.plate.len() == 1 { 0 } else { f.index };
            if plate_loaded != Some(i) {
                let p = probelight_probe::io::read_image(&a.plate[i]).with_context(|| format!("reading plate {}", a.plate[i].display()))?;
                r.set_plate(Arc::new(p))?;
                plate_loaded = Some(i);
            }
        }
        r.set_probe_frame(Arc::clone(&f.image), &spec, &frame).with_context(|| format!("probe frame {}", f.name))?;
        let started = std::time::Instant::now();
        let tracing = match a.tracing {
            TracingArg::Wavefront => Tracing::Wavefront,
            TracingArg::Scalar => Tracing::Scalar,
        };
        let image = match r.render_with(tracing, &cam, f.index as u64, &|n| bar.inc(n), Some(&stop)) {
            Err(ReferenceError::Cancelled) => bail!("interrupted: frame {} was not written", f.index),
            r => r?,
        };
        if !a.quiet {
            // the render alone (no reading, BVH, distribution or writing): the figure to compare with other renderers'
            let secs = started.elapsed().as_secs_f64();
            let samples = r.samples_per_frame();
            bar.suspend(|| {
                eprintln!("frame {}: {samples} samples rendered in {secs:.3} s ({:.3} Msamples/s)", f.index, samples as f64 / secs / 1e6)
            });
        }
        if stop.load(Ordering::Relaxed) {
            bail!("interrupted: frame {} was not written", f.index);
        }
        let (out, var) = (frame_path(&out_pattern, f.index), frame_path(&var_pattern, f.index));
        write_exr_rgba(&var, &image.variance).with_context(|| format!("writing {}", var.display()))?;
        if png { write_png(&out, &image.color, &display, backdrop == Backdrop::Transparent) } else { write_exr_rgba(&out, &image.color) }
            .with_context(|| format!("writing {}", out.display()))?;
        source.recycle(f);
    }
    bar.finish_and_clear();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_ranges() {
        assert_eq!("2..5".parse::<FrameRange>().unwrap(), FrameRange { start: 2, end: Some(5) });
        assert_eq!("3..".parse::<FrameRange>().unwrap(), FrameRange { start: 3, end: None });
        assert_eq!("..4".parse::<FrameRange>().unwrap(), FrameRange { start: 0, end: Some(4) });
        assert_eq!("7".parse::<FrameRange>().unwrap(), FrameRange { start: 7, end: Some(8) });
        for bad in ["5..5", "5..2", "a..b", "", "1..2..3", "-1"] {
            assert!(bad.parse::<FrameRange>().is_err(), "{bad}");
        }
        assert_eq!(variance_name(Path::new("out/ref_%04d.exr")), PathBuf::from("out/ref_%04d.variance.exr"));
    }
}
