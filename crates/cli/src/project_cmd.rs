//! `probelight project`: SH lighting coefficients of every frame of a probe
//! sequence (or of the built-in synthetic sequence when no input is given).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use probelight_coeffs::{CoeffsFile, Format, FrameCoeffs, RepairCounts};
use probelight_lighting::LightingStage;
use probelight_probe::mapping::MappingKind;
use probelight_sh::window::Window;
use probelight_temporal::FilterSpec;

use crate::args::{LightingArgs, ProbeArgs, ProjectionArg, Shard};
use crate::convention_args::ConventionArgs;
use crate::util::{progress_bar, set_threads, write_output};

#[derive(Args, Debug)]
pub struct ProjectArgs {
    /// Probe frames: image files (EXR, .hdr, PFM), a printf pattern
    /// (`frame_%04d.exr`), a directory (natural order), or `-` for raw float32
    /// frames on stdin (with --raw); the same as --probe. Without inputs: the
    /// built-in synthetic sequence (a sky with a moving sun and a switching
    /// coloured lamp).
    pub inputs: Vec<String>,
    #[command(flatten)]
    pub probe: ProbeArgs,
    #[command(flatten)]
    pub lighting: LightingArgs,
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
    /// Project only part I of N of the frames (1-based, contiguous):
    /// concatenating the N parts' outputs in order (`cat`) gives one run's
    /// file byte for byte, so each part writes a fragment of it (the header
    /// in part 1, the JSON trailer in part N). Frames before (and, for the
    /// offline Gaussian, after) the part are projected as warm-up of the
    /// temporal filter, exactly as far as the filter reaches: none 0,
    /// linear 1 frame, gaussian:SIGMA 4·SIGMA·fps frames on each side.
    /// EMA and One-Euro depend on every earlier frame and are refused, as is
    /// --skip-threshold.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<Shard>,
}

/// The frames a shard reads and the ones it writes.
struct ShardPlan {
    shard: Shard,
    /// Frames of the whole sequence.
    total: usize,
    /// The frames written (global indices).
    write: std::ops::Range<usize>,
    /// The frames projected: `write` plus the filter's warm-up.
    read: std::ops::Range<usize>,
}

impl ShardPlan {
    /// Plans part `shard` of `total` frames for `config`'s temporal filter.
    fn new(shard: Shard, total: usize, config: &probelight_lighting::LightingConfig, fps: f64) -> Result<Self> {
        if config.skip_threshold.is_some() {
            anyhow::bail!("--shard with --skip-threshold: a reused projection depends on every earlier frame, so no part can start exactly; drop one of them");
        }
        // frames each side the filter's output depends on
        let (before, after) = match config.filter {
            FilterSpec::None => (0, 0),
            // y_k = (x_{k-1} + x_k) / 2
            FilterSpec::Linear => (1, 0),
            // the window reaches 4σ (with the slack of probelight_temporal's
            // gaussian_offline); one frame more covers the rounding of t = k/fps
            FilterSpec::Gaussian { sigma } => {
                let reach = probelight_temporal::GAUSSIAN_TRUNCATION_SIGMAS * sigma * (1.0 + 1e-9) * fps;
                let w = reach.ceil() as usize + 1;
                (w, w)
            }
            FilterSpec::Ema { .. } | FilterSpec::OneEuro { .. } => anyhow::bail!(
                "--shard with --filter {}: this filter's state depends on every earlier frame, so no warm-up makes a part exact; use none, linear or gaussian:SIGMA, or run unsharded",
                filter_name(&config.filter)
            ),
        };
        anyhow::ensure!(total >= shard.count, "--shard {shard}: the sequence has only {total} frames");
        let write = shard.range(total);
        let read = write.start.saturating_sub(before)..(write.end + after).min(total);
        Ok(ShardPlan { shard, total, write, read })
    }
}

pub fn run(mut args: ProjectArgs) -> Result<()> {
    set_threads(args.threads)?;
    args.probe.probe.splice(0..0, std::mem::take(&mut args.inputs));
    let format = match &args.output {
        Some(p) => Format::from_path(p)?,
        None => Format::Json,
    };
    let fps = args.probe.fps;
    let synth = args.probe.synthetic();
    let config = args.lighting.config(4, synth.then_some(MappingKind::Equirect))?;
    let mut source = crate::source::open(&args.probe, config.mapping, &config.frame, (512, 256), 120)?;
    // the synthetic sequence's analytic coefficients, for the summary
    let synth_params =
        synth.then(|| probelight_probe::synth::SynthParams { frames: args.probe.synth_frames.unwrap_or(120), fps, ..Default::default() });
    // `auto` projects on the CPU here: opening an adapter costs ~0.2 s per
    // run, and an offline sequence is bound by decoding, not projection
    let gpu = match args.lighting.projection {
        ProjectionArg::Gpu => {
            Some(crate::gpu_choice::headless_gpu("projecting", args.quiet).context("--projection gpu needs a GPU adapter")?)
        }
        ProjectionArg::Cpu | ProjectionArg::Auto => None,
    };
    let plan = match args.shard {
        Some(shard) => {
            let total = source.len().context("--shard needs a sequence of known length (files, a pattern, a directory)")?;
            Some(ShardPlan::new(shard, total, &config, fps)?)
        }
        None => None,
    };
    let (w, h) = source.size();
    let mut stage = LightingStage::new(config.clone(), (w, h), gpu).with_context(|| format!("probe {}", source.description()))?;

    let bar = progress_bar(plan.as_ref().map_or(source.len(), |p| Some(p.read.len())), args.quiet, "projecting");
    let started = Instant::now();
    let mut frames: Vec<FrameCoeffs> = Vec::new();
    let mut repaired = RepairCounts::default();
    let mut reused = 0usize;
    let mut synth_error: f64 = 0.0;
    let check_synth = matches!(config.window, Window::None) && matches!(config.filter, FilterSpec::None) && config.downsample == 1;
    let first = plan.as_ref().map_or(0, |p| p.read.start);
    loop {
        // a shard reads its frames (warm-up included) by index; a whole run in order
        let f = match &plan {
            Some(p) if first + frames.len() >= p.read.end => None,
            Some(_) => Some(source.fetch(first + frames.len(), false)),
            None => source.next_frame(),
        };
        let Some(f) = f else { break };
        let f = f.map_err(anyhow::Error::new)?;
        let index = first + frames.len();
        let t = index as f64 / fps;
        let out = stage.process(&f.image, t).with_context(|| format!("projecting frame {index} ({})", f.name))?;
        let counts = RepairCounts { nan: f.stats.nan, inf: f.stats.inf, negative: f.stats.negative };
        repaired.nan += counts.nan;
        repaired.inf += counts.inf;
        repaired.negative += counts.negative;
        reused += out.reused as usize;
        if let (Some(params), true) = (&synth_params, check_synth) {
            let reference = params.reference_coefficients(config.order, params.frame_time(f.index));
            let l00 = reference.coeffs()[0].iter().cloned().fold(0.0f64, f64::max);
            for (a, b) in out.lighting.coeffs().iter().zip(reference.coeffs()) {
                for c in 0..3 {
                    synth_error = synth_error.max((a[c] - b[c]).abs() / l00);
                }
            }
        }
        frames.push(FrameCoeffs {
            index,
            source: f.name.clone(),
            time: t,
            coefficients: out.lighting.into_vec(),
            repaired: counts,
            reused: out.reused,
        });
        bar.inc(1);
        // decode the next frames into this memory (no fresh pages per frame)
        source.recycle(f);
    }
    bar.finish_and_clear();
    anyhow::ensure!(!frames.is_empty(), "the probe sequence holds no frames");

    if !config.filter.is_streaming() {
        let times: Vec<f64> = frames.iter().map(|f| f.time).collect();
        let data: Vec<Vec<[f64; 3]>> = frames.iter().map(|f| f.coefficients.clone()).collect();
        let out = probelight_temporal::filter_offline(&config.filter, &times, &data)?;
        for (f, c) in frames.iter_mut().zip(out) {
            f.coefficients = c;
        }
    }
    if let Some(p) = &plan {
        // drop the warm-up frames: they belong to the neighbouring parts
        frames.retain(|f| p.write.contains(&f.index));
    }
    let elapsed = started.elapsed().as_secs_f64();
    let n = frames.len();
    let mut file = CoeffsFile {
        order: config.order,
        convention: Default::default(),
        kind: Default::default(),
        mapping: stage.mapping().kind.to_string(),
        window: window_name(&config.window),
        filter: filter_name(&config.filter),
        fps,
        frames,
    };
    args.conv.apply(&mut file, format, args.quiet)?;
    let bytes = match &plan {
        Some(p) => file.part_bytes(format, p.write.start, p.total)?,
        None => file.to_bytes(format)?,
    };
    write_output(args.output.as_deref(), &bytes)?;

    if !args.quiet {
        eprintln!(
            "probelight project: {n} frames in {elapsed:.2} s ({:.1} frames/s), order {} ({} coefficients), mapping {}, window {}, filter {}",
            n as f64 / elapsed,
            config.order,
            config.order * config.order,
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
        if let Some(p) = &plan {
            eprintln!(
                "  part {} of the {} frames: frames {}..{} written, {}..{} projected (warm-up of the filter)",
                p.shard, p.total, p.write.start, p.write.end, p.read.start, p.read.end
            );
        }
        if let Some(p) = &args.output {
            eprintln!("  wrote {}", p.display());
        }
    }
    Ok(())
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
