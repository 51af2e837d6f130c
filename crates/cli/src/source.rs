//! Opening the probe frames a command's [`ProbeArgs`] name: the one frame
//! source of the probe crate, for every command.

use anyhow::{bail, Context, Result};
use probelight_live::{LiveSource, SourceSpec};
use probelight_probe::mapping::{MappingKind, MappingSpec};
use probelight_probe::synth::SynthParams;

use crate::args::ProbeArgs;
use crate::util::Size;

/// Opens the frames: files, patterns, directories or `-` (raw stdin), or
/// the synthetic sequence (`synth_size` and `synth_frames` unless given)
/// as a lat-long when no input is given.
pub fn open(a: &ProbeArgs, mapping: Option<MappingSpec>, synth_size: (usize, usize), synth_frames: usize) -> Result<LiveSource> {
    a.check()?;
    if a.synthetic() {
        if let Some(m) = mapping.filter(|m| m.kind != MappingKind::Equirect) {
            bail!("the built-in synthetic sequence is a lat-long (equirect) probe; --mapping {} needs --probe files", m.kind);
        }
        let Size(w, h) = a.synth_size.unwrap_or(Size(synth_size.0, synth_size.1));
        let params = SynthParams { frames: a.synth_frames.unwrap_or(synth_frames), fps: a.fps, ..SynthParams::default() };
        return LiveSource::open(SourceSpec::Synthetic { params, width: w, height: h }).context("the synthetic probe sequence");
    }
    if a.probe.len() == 1 && a.probe[0] == "-" {
        let Some(Size(w, h)) = a.raw else { bail!("--probe - (raw frames on stdin) needs --raw WIDTHxHEIGHT") };
        let spec = SourceSpec::Stream { reader: Box::new(std::io::stdin()), name: "stdin".into(), width: w, height: h, format: a.raw_format, fps: a.fps };
        return LiveSource::open(spec).context("raw frames on stdin");
    }
    let mut paths = Vec::new();
    for input in &a.probe {
        let src = probelight_probe::sequence::FrameSource::open(input, None).with_context(|| format!("--probe {input}"))?;
        if src.skipped() > 0 {
            eprintln!("warning: {} files after a gap in the numbering of {input} are not read", src.skipped());
        }
        match src.paths() {
            Some(p) => paths.extend_from_slice(p),
            None => bail!("--probe {input}: raw stdin (`-`) cannot be combined with other inputs"),
        }
    }
    LiveSource::open(SourceSpec::Files { paths, fps: a.fps }).context("opening the probe frames")
}
