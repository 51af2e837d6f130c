//! Offline rendering of a whole sequence through the live pipeline: every
//! frame once, in order ([`Pacing::EveryFrame`](crate::Pacing)), each read
//! back and written as PNG (exposed, tone-mapped sRGB) and optionally EXR
//! (linear radiance + coverage alpha).

use std::path::{Path, PathBuf};

use probelight_render::output::{write_exr_rgba, write_png};
use probelight_render::{Backdrop, CameraSpec, DisplayTransform, RgbaImage, ToneCurve};

use crate::pipeline::{LivePipeline, StageTimings};
use crate::LiveError;

/// What to write.
#[derive(Debug, Clone)]
pub struct OutputSpec {
    /// Directory (created if missing).
    pub dir: PathBuf,
    /// File stem; frame `k` goes to `<stem>_<kkkk>.png` (and `.exr`).
    pub stem: String,
    /// Also write linear EXR files.
    pub exr: bool,
    /// Tone curve of the PNG files.
    pub tone: ToneCurve,
}

/// A summary of an offline render.
#[derive(Debug, Clone, Default)]
pub struct RenderSummary {
    /// The files written, in frame order.
    pub files: Vec<PathBuf>,
    /// Mean per-stage timings over the frames.
    pub mean: StageTimings,
    /// Frames rendered.
    pub frames: usize,
}

/// The path of frame `k`: `<dir>/<stem>_<kkkk>.<ext>`.
pub fn frame_file(out: &OutputSpec, k: usize, ext: &str) -> PathBuf {
    out.dir.join(format!("{}_{k:04}.{ext}", out.stem))
}

/// Renders `frames` frames (at most the source's length) with `camera`,
/// calling `on_frame(k, &image)` after each (progress, checks).
pub fn render_sequence(
    pipeline: &mut LivePipeline,
    camera: &CameraSpec,
    frames: usize,
    out: &OutputSpec,
    on_frame: &mut dyn FnMut(usize, &RgbaImage),
) -> Result<RenderSummary, LiveError> {
    std::fs::create_dir_all(&out.dir).map_err(|e| LiveError::Io { path: out.dir.clone(), source: e })?;
    let n = pipeline.source().len().map_or(frames, |l| l.min(frames));
    let camera = pipeline.camera(camera);
    let display = DisplayTransform { exposure: pipeline.settings().exposure, curve: out.tone };
    let transparent = pipeline.settings().backdrop == Backdrop::Transparent;
    let mut summary = RenderSummary::default();
    let mut sum = StageTimings::default();
    for k in 0..n {
        let now = pipeline.now();
        let step = pipeline.step(now, &camera)?;
        debug_assert_eq!(step.tick.index, k);
        let image = pipeline.read_back()?;
        sum.add_scaled(pipeline.timings(), 1.0);
        let png = frame_file(out, k, "png");
        write_png(&png, &image, &display, transparent)?;
        summary.files.push(png);
        if out.exr {
            let exr = frame_file(out, k, "exr");
            write_exr_rgba(&exr, &image)?;
            summary.files.push(exr);
        }
        on_frame(k, &image);
        summary.frames += 1;
    }
    summary.mean.add_scaled(&sum, 1.0 / summary.frames.max(1) as f64);
    Ok(summary)
}

/// Fraction of pixels with coverage alpha > 0.5 (the object, not the
/// backdrop or the shadow-catcher ground).
pub fn coverage(image: &RgbaImage) -> f64 {
    image.pixels.iter().filter(|p| p[3] > 0.5).count() as f64 / image.pixels.len().max(1) as f64
}

/// Whether `dir` is writable by creating and removing a probe file.
pub fn check_writable(dir: &Path) -> Result<(), LiveError> {
    std::fs::create_dir_all(dir).map_err(|e| LiveError::Io { path: dir.to_path_buf(), source: e })?;
    let probe = dir.join(format!(".probelight-write-test-{}", std::process::id()));
    std::fs::write(&probe, b"").map_err(|e| LiveError::Io { path: dir.to_path_buf(), source: e })?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}
