//! `probelight project`: SH lighting coefficients of every frame of a probe
//! sequence (or of the built-in synthetic sequence when no input is given).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use probelight_lighting::LightingStage;
use probelight_probe::mapping::MappingKind;
use probelight_probe::source::{FrameSource, SourceFrame, SourceSpec};
use probelight_probe::synth::SynthParams;
use probelight_sh::window::Window;
use probelight_temporal::FilterSpec;

use crate::args::{LightingArgs, ProbeArgs, ProjectionArg};
use crate::coeffs_out::{CoeffsFile, Format, FrameCoeffs, RepairCounts, CONVENTION};
use crate::util::{progress_bar, set_threads, write_output, Size};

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

pub fn run(mut args: ProjectArgs) -> Result<()> {
    set_threads(args.threads)?;
    args.probe.probe.splice(0..0, std::mem::take(&mut args.inputs));
    args.probe.check()?;
    let format = match &args.output {
        Some(p) => Format::from_path(p)?,
        None => Format::Json,
    };
    let fps = args.probe.fps;
    let synth = args.probe.synthetic();
    let config = args.lighting.config(4, synth.then_some(MappingKind::Equirect))?;
    let source = if synth {
        let Size(w, h) = args.probe.synth_size.unwrap_or(Size(512, 256));
        let spec = config.mapping.expect("synthetic default mapping");
        let mapping = spec.build(w, h, &config.frame).context("the synthetic probe's mapping")?;
        let params = SynthParams { frames: args.probe.synth_frames.unwrap_or(120), fps, ..SynthParams::default() };
        Source::Synth { params, mapping }
    } else {
        let raw = args.probe.raw.map(|Size(w, h)| (w, h, args.probe.raw_format));
        let sources = args
            .probe
            .probe
            .iter()
            .map(|i| FrameSource::open(i, raw).with_context(|| format!("opening probe input {i:?}")))
            .collect::<Result<Vec<_>>>()?;
        Source::Files(sources)
    };
    // the GPU only where it is asked for or a hardware adapter exists
    let gpu = match args.lighting.projection {
        ProjectionArg::Cpu => None,
        ProjectionArg::Gpu => Some(crate::gpu_choice::headless_gpu("projecting", args.quiet).context("--projection gpu needs a GPU adapter")?),
        ProjectionArg::Auto => probelight_gpu::GpuContext::new_headless()
            .ok()
            .filter(|c| !probelight_lighting::is_software(c))
            .map(std::sync::Arc::new),
    };
    let mut stage: Option<LightingStage> = None;

    let bar = progress_bar(source.len(), args.quiet, "projecting");
    let started = Instant::now();
    let mut frames: Vec<FrameCoeffs> = Vec::new();
    let mut repaired = RepairCounts::default();
    let mut reused = 0usize;
    let mut synth_error: f64 = 0.0;

    let mut handle = |f: &SourceFrame, frames: &mut Vec<FrameCoeffs>| -> Result<()> {
        let index = frames.len();
        let t = index as f64 / fps;
        let st = match &mut stage {
            Some(s) => s,
            None => stage.insert(
                LightingStage::new(config.clone(), (f.image.width, f.image.height), gpu.clone())
                    .with_context(|| format!("probe {}", f.source))?,
            ),
        };
        let out = st.process(&f.image, t).with_context(|| format!("projecting frame {index} ({})", f.source))?;
        let counts = RepairCounts { nan: f.stats.nan, inf: f.stats.inf, negative: f.stats.negative };
        repaired.nan += counts.nan;
        repaired.inf += counts.inf;
        repaired.negative += counts.negative;
        reused += out.reused as usize;
        frames.push(FrameCoeffs {
            index,
            source: f.name.clone(),
            time: t,
            coefficients: out.lighting.into_vec(),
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
                if matches!(config.window, Window::None) && matches!(config.filter, FilterSpec::None) && config.downsample == 1 {
                    let reference = params.reference_coefficients(config.order, params.frame_time(k));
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
        // decode the next frames into this memory (no page faults per frame)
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
    let elapsed = started.elapsed().as_secs_f64();
    let n = frames.len();
    let file = CoeffsFile {
        order: config.order,
        convention: CONVENTION.into(),
        mapping: stage.as_ref().map(|s| s.mapping().kind.to_string()).unwrap_or_default(),
        window: window_name(&config.window),
        filter: filter_name(&config.filter),
        fps,
        frames,
    };
    write_output(args.output.as_deref(), &file.to_bytes(format))?;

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
