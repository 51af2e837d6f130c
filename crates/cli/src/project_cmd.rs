//! `probelight project`: SH lighting coefficients of every frame of a probe
//! sequence (or of the built-in synthetic sequence when no input is given).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use probelight_probe::io::raw::RawFormat;
use probelight_probe::mapping::MappingKind;
use probelight_probe::sequence::{Frame as ProbeFrame, FrameSource};
use probelight_probe::synth::SynthParams;
use probelight_probe::ProbeError;
use probelight_sh::window::Window;
use probelight_temporal::FilterSpec;

use probelight_coeffs::{CoeffsFile, Format, FrameCoeffs, RepairCounts};

use crate::convention_args::ConventionArgs;
use crate::lighting::{DownsampleMode, LightingPipeline, LightingSettings};
use crate::util::{progress_bar, set_threads, write_output, MappingArgs, Size};

#[derive(Args, Debug)]
pub struct ProjectArgs {
    /// Probe frames: image files (EXR, .hdr, PFM), a printf pattern
    /// (`frame_%04d.exr`), a directory (natural order), or `-` for raw float32
    /// frames on stdin (with --raw). Without inputs: the built-in synthetic
    /// sequence (a sky with a moving sun and a switching coloured lamp).
    pub inputs: Vec<String>,
    #[command(flatten)]
    pub map: MappingArgs,
    /// SH order = number of bands (order 4 = 16 coefficients).
    #[arg(long, short = 'n', default_value_t = 4)]
    pub order: usize,
    /// Downsample each frame by this integer factor before projecting.
    #[arg(long, short = 'd', default_value_t = 1)]
    pub downsample: usize,
    /// Downsampling algorithm: area (exact, any factor) or pyramid (the
    /// thesis' iterated 2x2 box, power-of-two factors).
    #[arg(long, value_enum, default_value = "area")]
    pub downsample_mode: DownsampleMode,
    /// Window against ringing: none, hanning, lanczos, gaussian[:SIGMA], dering.
    #[arg(long, default_value = "none")]
    pub window: Window,
    /// Temporal filter: none, linear, ema:SECONDS, one-euro[:MINCUTOFF[:BETA]],
    /// gaussian:SIGMA_SECONDS (offline, zero-phase).
    #[arg(long, default_value = "none")]
    pub filter: FilterSpec,
    /// Frame rate of the sequence (time stamps for the temporal filter).
    #[arg(long, default_value_t = 30.0)]
    pub fps: f64,
    /// Skip re-projection when a frame changed by less than this relative
    /// amount (e.g. 0.002); the previous coefficients are reused.
    #[arg(long, value_name = "REL")]
    pub skip_threshold: Option<f64>,
    /// Raw frame size WxH for `-` (stdin).
    #[arg(long, value_name = "WxH")]
    pub raw: Option<Size>,
    /// Raw pixel layout: rgbf32le (interleaved) or gbrpf32le (ffmpeg planar).
    #[arg(long, default_value = "rgbf32le")]
    pub raw_format: RawFormat,
    /// Synthetic sequence only: frame count.
    #[arg(long, default_value_t = 120)]
    pub synth_frames: usize,
    /// Synthetic sequence only: image size (mapping from --mapping, default equirect).
    #[arg(long, value_name = "WxH", default_value = "512x256")]
    pub synth_size: Size,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    #[command(flatten)]
    pub conv: ConventionArgs,
    /// Output file (.json, .csv or .npy). Default: JSON on stdout.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
    /// No progress bar or summary.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// Where the frames come from.
enum Source {
    Files(Vec<FrameSource>),
    Synth { params: SynthParams, mapping: Box<dyn probelight_probe::Mapping> },
}

pub fn run(args: ProjectArgs) -> Result<()> {
    set_threads(args.threads)?;
    anyhow::ensure!(args.fps.is_finite() && args.fps > 0.0, "--fps must be a positive number, got {}", args.fps);
    let format = match &args.output {
        Some(p) => Format::from_path(p)?,
        None => Format::Json,
    };
    if args.raw.is_some() && !args.inputs.iter().any(|i| i == "-") {
        anyhow::bail!("--raw only applies to `-` (raw frames on stdin)");
    }

    let synth = args.inputs.is_empty();
    let spec = args.map.spec(synth.then_some(MappingKind::Equirect))?;
    let source = if synth {
        let Size(w, h) = args.synth_size;
        let spec = spec.expect("synthetic default mapping");
        let mapping = spec.build(w, h, &args.map.frame).context("the synthetic probe's mapping")?;
        let params = SynthParams { frames: args.synth_frames, fps: args.fps, ..SynthParams::default() };
        anyhow::ensure!(params.frames > 0, "--synth-frames must be at least 1");
        Source::Synth { params, mapping }
    } else {
        let raw = args.raw.map(|Size(w, h)| (w, h, args.raw_format));
        let sources = args
            .inputs
            .iter()
            .map(|i| FrameSource::open(i, raw).with_context(|| format!("opening probe input {i:?}")))
            .collect::<Result<Vec<_>>>()?;
        Source::Files(sources)
    };

    let settings = LightingSettings {
        mapping: spec,
        frame: args.map.frame,
        order: args.order,
        downsample: args.downsample,
        downsample_mode: args.downsample_mode,
        window: args.window,
        filter: args.filter,
        skip_threshold: args.skip_threshold,
    };
    let mut pipeline = LightingPipeline::new(settings)?;

    let total = match &source {
        Source::Synth { params, .. } => Some(params.frames),
        Source::Files(s) => s.iter().map(|s| s.len()).sum::<Option<usize>>(),
    };
    let bar = progress_bar(total, args.quiet, "projecting");
    let started = Instant::now();
    let mut frames: Vec<FrameCoeffs> = Vec::new();
    let mut repaired = RepairCounts::default();
    let mut reused = 0usize;
    let mut synth_error: f64 = 0.0;

    let mut handle = |f: &ProbeFrame, frames: &mut Vec<FrameCoeffs>| -> Result<()> {
        let index = frames.len();
        let t = index as f64 / args.fps;
        let out = pipeline
            .process(&f.image, t)
            .with_context(|| format!("projecting frame {index} ({})", f.source))?;
        let counts = RepairCounts { nan: f.stats.nan, inf: f.stats.inf, negative: f.stats.negative };
        repaired.nan += counts.nan;
        repaired.inf += counts.inf;
        repaired.negative += counts.negative;
        reused += out.reused as usize;
        frames.push(FrameCoeffs {
            index,
            source: f.source.clone(),
            time: t,
            coefficients: out.filtered.into_vec(),
            repaired: counts,
            reused: out.reused,
        });
        bar.inc(1);
        Ok(())
    };

    match source {
        Source::Synth { params, mapping } => {
            for k in 0..params.frames {
                let image = params.render_frame(mapping.as_ref(), k);
                let f = ProbeFrame { index: k, source: format!("synth#{k}"), image, stats: Default::default() };
                handle(&f, &mut frames)?;
                if matches!(args.window, Window::None) && matches!(args.filter, FilterSpec::None) && args.downsample == 1 {
                    let reference = params.reference_coefficients(args.order, params.frame_time(k));
                    let got = &frames.last().expect("pushed").coefficients;
                    let l00 = reference.coeffs()[0].iter().cloned().fold(0.0f64, f64::max);
                    for (a, b) in got.iter().zip(reference.coeffs()) {
                        for c in 0..3 {
                            synth_error = synth_error.max((a[c] - b[c]).abs() / l00);
                        }
                    }
                }
            }
        }
        Source::Files(sources) => {
            for s in sources {
                if s.skipped() > 0 && !args.quiet {
                    bar.suspend(|| {
                        eprintln!(
                            "warning: {}: {} files after the first gap in the numbering are not read",
                            s.description(),
                            s.skipped()
                        )
                    });
                }
                let mut frames_in = s.prefetch(2);
                while let Some(f) = frames_in.next() {
                    let f = f.map_err(anyhow_probe)?;
                    handle(&f, &mut frames)?;
                    // decode the next frames into this memory (no page faults per frame)
                    frames_in.recycle(f.image);
                }
            }
        }
    }
    bar.finish_and_clear();
    anyhow::ensure!(!frames.is_empty(), "the probe sequence holds no frames");

    if !args.filter.is_streaming() {
        let times: Vec<f64> = frames.iter().map(|f| f.time).collect();
        let data: Vec<Vec<[f64; 3]>> = frames.iter().map(|f| f.coefficients.clone()).collect();
        let out = probelight_temporal::filter_offline(&args.filter, &times, &data)?;
        for (f, c) in frames.iter_mut().zip(out) {
            f.coefficients = c;
        }
    }
    let elapsed = started.elapsed().as_secs_f64();
    let n = frames.len();
    let mut file = CoeffsFile {
        order: args.order,
        convention: Default::default(),
        kind: Default::default(),
        mapping: pipeline.mapping_kind().map(|k| k.to_string()).unwrap_or_default(),
        window: window_name(&args.window),
        filter: filter_name(&args.filter),
        fps: args.fps,
        frames,
    };
    args.conv.apply(&mut file, format, args.quiet)?;
    write_output(args.output.as_deref(), &file.to_bytes(format))?;

    if !args.quiet {
        eprintln!(
            "probelight project: {n} frames in {elapsed:.2} s ({:.1} frames/s), order {} ({} coefficients), mapping {}, window {}, filter {}",
            n as f64 / elapsed,
            args.order,
            args.order * args.order,
            file.mapping,
            file.window,
            file.filter
        );
        eprintln!(
            "  repaired samples (channel values): {} NaN, {} Inf, {} negative; re-projection skipped on {reused} frames",
            repaired.nan, repaired.inf, repaired.negative
        );
        if synth && synth_error > 0.0 {
            eprintln!("  synthetic sequence: max |L_lm - reference| / L00 = {synth_error:.2e}");
        }
        if let Some(p) = &args.output {
            eprintln!("  wrote {}", p.display());
        }
    }
    Ok(())
}

fn anyhow_probe(e: ProbeError) -> anyhow::Error {
    anyhow::Error::new(e)
}

pub fn window_name(w: &Window) -> String {
    format!("{w:?}").to_lowercase()
}

pub fn filter_name(f: &FilterSpec) -> String {
    match f {
        FilterSpec::None => "none".into(),
        FilterSpec::Linear => "linear".into(),
        FilterSpec::Ema { tau } => format!("ema:{tau}"),
        FilterSpec::OneEuro { min_cutoff, beta, .. } => format!("one-euro:{min_cutoff}:{beta}"),
        FilterSpec::Gaussian { sigma } => format!("gaussian:{sigma}"),
    }
}
