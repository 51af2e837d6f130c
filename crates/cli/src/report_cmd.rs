//! `probelight report`: how far the real-time path is from the truth.
//! Frames of a probe sequence are rendered under a grid of settings (SH
//! order, window, transfer, downsampling: [`probelight_report::settings`],
//! `--settings`) through the same path as `render` (the lighting stage,
//! then the GPU renderer, or the CPU renderer without an adapter) and path
//! traced as by `reference` (same camera, size, specular weight, backdrop,
//! pixel filter); the result is one self-contained HTML page (`-o`) and a
//! JSON of every number beside it (`--json`, default the page's name with
//! `.json`). See [`probelight_report`] for the metrics and the formats.
//!
//! Every frame of `--frames` is projected for the coefficient tracks;
//! `--compare N` of them, spread evenly (the first and the last
//! included), are rendered and compared. Without a scene, the demo scene
//! of `probelight demo` is used (its three transfers, baked at order 8
//! once and cached) with its camera. Both files are written at the end,
//! atomically; an error or Ctrl-C leaves neither.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{bail, ensure, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use probelight_lighting::Backend as ProjectionBackend;
use probelight_reference::{ReferenceError, MAX_BOUNCES, MAX_SPP};
use probelight_render::{Backdrop, CameraSpec, DisplayTransform, ToneCurve};
use probelight_report::{Descriptions, NamedScene, ReportConfig, ReportError, ReportSession, SettingsGrid, TransferInfo};
use probelight_transfer::bake::TransferKind;
use probelight_transfer::{Backend, PrtScene};

use crate::args::{named, ProbeArgs};
use crate::reference_cmd::FrameRange;
use crate::render_cmd::BackdropArg;
use crate::util::{MappingArgs, Size};

/// Arguments of `probelight report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// Baked scenes (`probelight bake`): one geometry, one transfer per file (e.g. its unshadowed,
    /// shadowed and interreflected bakes). Default: the demo scene's three transfers at order 8.
    pub scenes: Vec<PathBuf>,
    #[command(flatten)]
    pub probe: ProbeArgs,
    #[command(flatten)]
    pub map: MappingArgs,
    /// Frames of the sequence: A..B (from A to B-1), A.. (to the end) or N; all are projected for the
    /// coefficient tracks.
    #[arg(long, default_value = "0..")]
    pub frames: FrameRange,
    /// How many of those frames are rendered and compared, spread evenly (first and last included).
    #[arg(long, default_value_t = 3)]
    pub compare: usize,
    /// Settings to compare: "default" (orders 2-8, each window, each transfer, downsampling 1, 2, 4,
    /// 8, one axis at a time), or SPEC[;SPEC…] with SPEC = KEY=V|V…[,KEY=V|V…] for KEY in order
    /// (N or A-B), window, transfer (index or kind), downsample; e.g. "order=2-8;window=none|lanczos".
    #[arg(long, default_value = "default")]
    pub settings: String,
    /// Reference samples per pixel.
    #[arg(long, default_value_t = 64)]
    pub spp: u32,
    /// Reference bounces after the first surface (default: the most any scene's transfer was baked with).
    #[arg(long)]
    pub bounces: Option<u32>,
    /// Seed of the reference's random streams.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Image size WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "320x180")]
    pub size: Size,
    /// Camera, as for `render`: AZ,EL[,DIST] or eye=X,Y,Z:target=X,Y,Z[:up=X,Y,Z], with :fov=DEGREES
    /// (default: render's, or the demo's camera for the demo scene).
    #[arg(long)]
    pub camera: Option<String>,
    /// Supersampling of the real-time renderer per axis; the reference box-filters the pixel (1: both
    /// sample the pixel centre).
    #[arg(long, default_value_t = 2)]
    pub supersample: u32,
    /// Specular reflection weight k_s (both renderers).
    #[arg(long, default_value_t = 0.0)]
    pub specular: f32,
    /// Backdrop behind the scene: env or none (no plates in a report).
    #[arg(long, value_enum, default_value_t = BackdropArg::Env)]
    pub backdrop: BackdropArg,
    /// Exposure in stops of the page's images (as render's PNGs).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub exposure: f32,
    /// Tone curve of the page's images: clamp or filmic (ACES fit).
    #[arg(long, default_value = "clamp")]
    pub tonemap: String,
    /// Where the real-time path projects: auto, cpu or gpu (as render's --projection).
    #[arg(long, default_value = "auto", value_parser = named(&ProjectionBackend::ALL, ProjectionBackend::name))]
    pub projection: ProjectionBackend,
    /// The reference's ray-casting backend (default: embree when Embree 3 loads, else obvhs).
    #[arg(long, value_parser = named(&Backend::ALL, Backend::name))]
    pub backend: Option<Backend>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// The demo scene's cache directory (default: $XDG_CACHE_HOME/probelight or ~/.cache/probelight).
    #[arg(long)]
    pub cache_dir: Option<PathBuf>,
    /// The report page (.html).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The JSON of every number (default: the page's name with .json).
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

fn is_ext(p: &Path, ext: &str) -> bool {
    p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case(ext))
}

/// `count` frame numbers spread evenly over `start ..< end` (the first and
/// the last included; fewer when the range is shorter).
pub fn spread(start: usize, end: usize, count: usize) -> Vec<usize> {
    let n = end.saturating_sub(start);
    if n == 0 || count == 0 {
        return Vec::new();
    }
    if count == 1 || n == 1 {
        return vec![start];
    }
    let mut v: Vec<usize> =
        (0..count.min(n)).map(|j| start + ((j * (n - 1)) as f64 / (count.min(n) - 1) as f64).round() as usize).collect();
    v.dedup();
    v
}

/// The demo scene for the report: the demo's geometry and bake at order 8.
fn demo_scenes(cache: Option<&PathBuf>) -> Result<Vec<NamedScene>> {
    let demo = crate::demo_scene::DemoScene { order: 8, ..crate::demo_scene::DemoScene::preview() };
    let dir = match cache.cloned().or_else(crate::demo_scene::cache_dir) {
        Some(d) => d,
        None => bail!("no cache directory for the demo scene: set XDG_CACHE_HOME or HOME, or pass --cache-dir"),
    };
    [TransferKind::Interreflected, TransferKind::Shadowed, TransferKind::Unshadowed]
        .into_iter()
        .map(|k| Ok(NamedScene { name: "demo scene".into(), scene: crate::demo_cmd::load(&demo, k, &dir)?.scene }))
        .collect()
}

/// Runs `probelight report`.
pub fn report(a: ReportArgs) -> Result<()> {
    ensure!(is_ext(&a.output, "html"), "output {}: the report is written as .html", a.output.display());
    let json = a.json.clone().unwrap_or_else(|| a.output.with_extension("json"));
    ensure!(json != a.output, "--json {} is the page itself", json.display());
    ensure!(is_ext(&json, "json"), "--json {}: the numbers are written as .json", json.display());
    a.probe.check()?;
    ensure!((1..=MAX_SPP).contains(&a.spp), "--spp must be 1 ..= {MAX_SPP}, got {}", a.spp);
    if let Some(b) = a.bounces {
        ensure!(b <= MAX_BOUNCES, "--bounces must be at most {MAX_BOUNCES}, got {b}");
    }
    ensure!(a.compare >= 1, "--compare must be at least 1");
    ensure!((1..=8).contains(&a.supersample), "--supersample must be 1 ..= 8");
    ensure!(a.exposure.is_finite(), "--exposure must be a finite number of stops");
    ensure!(a.specular.is_finite() && a.specular >= 0.0, "--specular must be a finite number >= 0");
    let backdrop = match a.backdrop {
        BackdropArg::Env => Backdrop::Environment,
        BackdropArg::None => Backdrop::Transparent,
        BackdropArg::Plate => bail!("--backdrop plate: a report takes no plate (use env or none)"),
    };
    let tone: ToneCurve = a.tonemap.parse()?;
    let demo = a.scenes.is_empty();
    let camera: CameraSpec = match &a.camera {
        Some(c) => c.parse()?,
        None if demo => crate::demo_scene::DemoScene::preview().camera(),
        None => CameraSpec::default(),
    };
    // the mapping options' own checks, before any work
    a.map.spec(None)?;
    {
        use crate::outputs::{check, Inputs, Output};
        let inputs = Inputs::new().files(&a.scenes).probe_inputs(&a.probe.probe);
        check(&inputs, &[Output::File(&a.output), Output::File(&json)])?;
    }
    crate::util::set_threads(a.threads)?;
    let rays = a.backend.unwrap_or_else(Backend::best_available);

    let scenes: Vec<NamedScene> = if demo {
        demo_scenes(a.cache_dir.as_ref())?
    } else {
        a.scenes
            .iter()
            .map(|p| {
                let scene = PrtScene::read(p).with_context(|| format!("reading scene {}", p.display()))?;
                Ok(NamedScene { name: p.display().to_string(), scene })
            })
            .collect::<Result<_>>()?
    };
    let transfers: Vec<TransferInfo> =
        scenes.iter().map(|s| TransferInfo { kind: s.scene.transfer.kind, order: s.scene.transfer.order }).collect();
    let grid = SettingsGrid::parse(&a.settings, &transfers)?;

    let crate::source::FrameSpan { mut source, spec, frame, end } = crate::source::open_span(&a.probe, &a.map, a.frames)?;
    let (w, h) = source.size();
    // an endless stream: the first frames are compared
    let chosen =
        if end == usize::MAX { (a.frames.start..a.frames.start + a.compare).collect() } else { spread(a.frames.start, end, a.compare) };

    let gpu = crate::gpu_choice::headless_gpu("rendering", a.quiet);
    let (width, height) = a.size.to_u32();
    let config = ReportConfig {
        width,
        height,
        supersample: a.supersample,
        spp: a.spp,
        bounces: a.bounces,
        seed: a.seed,
        specular: a.specular,
        backdrop,
        camera,
        display: DisplayTransform { exposure: a.exposure, curve: tone },
        mapping: spec,
        frame,
        probe_size: (w, h),
        grid,
        projection: a.projection,
        rays,
    };
    let settings = config.grid.settings.len();
    let mut session = ReportSession::new(config, scenes, gpu).context("preparing the report")?;

    let per_frame = session.samples_per_frame() + settings as u64 * width as u64 * height as u64;
    let bar = ProgressBar::new(chosen.len() as u64 * per_frame);
    if a.quiet {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar.set_style(ProgressStyle::with_template("{msg} [{bar:30}] {percent}%, ETA {eta}").expect("valid template").progress_chars("=> "));
    bar.set_message(format!("report: {} frames × {settings} settings", chosen.len()));
    let stop = crate::util::interrupt_flag();
    let mut k = a.frames.start;
    while k < end {
        let f = match source.fetch(k, false) {
            Err(probelight_probe::ProbeError::EndOfStream { .. }) => break,
            r => r.with_context(|| format!("reading probe frame {k}"))?,
        };
        if f.index >= end {
            break;
        }
        let t = f.index as f64 / source.fps();
        session.track(f.index, &f.image, t).with_context(|| format!("probe frame {}", f.name))?;
        if chosen.contains(&f.index) {
            match session.compare(f.index, Arc::clone(&f.image), t, &|n| bar.inc(n), Some(&stop)) {
                Err(ReportError::Reference(ReferenceError::Cancelled)) => bail!("interrupted: no report written"),
                r => r.with_context(|| format!("probe frame {}", f.name))?,
            }
        }
        if stop.load(std::sync::atomic::Ordering::Relaxed) {
            bail!("interrupted: no report written");
        }
        k = f.index + 1;
        source.recycle(f);
    }
    bar.finish_and_clear();
    ensure!(session.compared() > 0, "no frame of --frames {}.. was read: nothing to compare", a.frames.start);
    let text = Descriptions {
        probe: if a.probe.synthetic() { "the built-in synthetic sequence".into() } else { source.description().to_string() },
        camera: a.camera.clone().unwrap_or_else(|| if demo { "the demo's".into() } else { "default".into() }),
        tone_curve: format!("{tone:?}").to_lowercase(),
    };
    let report = session.finish(&text)?;
    report.write(&a.output, &json)?;
    if !a.quiet {
        eprintln!("wrote {} and {}", a.output.display(), json.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_spread_over_the_range() {
        assert_eq!(spread(0, 120, 3), [0, 60, 119]);
        assert_eq!(spread(10, 12, 5), [10, 11]);
        assert_eq!(spread(4, 100, 1), [4]);
        assert_eq!(spread(0, 0, 3), Vec::<usize>::new());
        assert_eq!(spread(0, 5, 5), [0, 1, 2, 3, 4]);
    }
}
