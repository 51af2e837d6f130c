//! Offline rendering of a whole sequence through the live pipeline: every
//! frame once, in order ([`Pacing::EveryFrame`](crate::Pacing)), each read
//! back and written as PNG (exposed, tone-mapped sRGB) and/or EXR (linear
//! radiance + coverage alpha), atomically. `probelight render` and the
//! headless `probelight demo` are both this function.

use std::path::{Path, PathBuf};

use probelight_render::output::{write_exr_rgba, write_png};
use probelight_render::{Backdrop, CameraSpec, DisplayTransform, RgbaImage, ToneCurve};

use crate::pipeline::{LivePipeline, StageTimings};
use crate::LiveError;

/// What to write for each frame.
#[derive(Debug, Clone)]
pub struct OutputSpec {
    /// The output path with the frame number as `%d` or `%0Nd`
    /// ([`frame_path`]); without one, only a single frame may be rendered.
    pub pattern: PathBuf,
    /// Write PNG files (exposed, tone-mapped): the pattern with `.png`.
    pub png: bool,
    /// Write linear EXR files (radiance + coverage alpha): the pattern with `.exr`.
    pub exr: bool,
    /// Tone curve of the PNG files.
    pub tone: ToneCurve,
}

impl OutputSpec {
    /// Frames `dir/<stem>_0000.png, …` (and `.exr` with `exr`).
    pub fn in_dir(dir: &Path, stem: &str, exr: bool, tone: ToneCurve) -> Self {
        OutputSpec { pattern: dir.join(format!("{stem}_%04d.png")), png: true, exr, tone }
    }

    /// Frame `k`'s file with extension `ext`.
    pub fn file(&self, k: usize, ext: &str) -> PathBuf {
        frame_path(&self.pattern, k).with_extension(ext)
    }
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

/// The path of frame `i`: the first `%d` / `%0Nd` of `pattern` replaced by
/// `i` (zero-padded to `N` digits); `pattern` itself when it has none.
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

/// Whether `pattern` numbers its frames (`%d` / `%0Nd`).
pub fn has_frame_number(pattern: &Path) -> bool {
    frame_path(pattern, 0) != frame_path(pattern, 1)
}

/// Background plates for [`Backdrop::Plate`]: one image for every frame, or
/// one per frame (read when due, atomically swapped into the renderer).
#[derive(Debug, Clone, Default)]
pub struct Plates(pub Vec<PathBuf>);

/// Renders `frames` frames (at most the source's length) with `camera`,
/// calling `on_frame(k, &image)` after each (progress, checks).
pub fn render_sequence(
    pipeline: &mut LivePipeline,
    camera: &CameraSpec,
    frames: usize,
    out: &OutputSpec,
    plates: &Plates,
    on_frame: &mut dyn FnMut(usize, &RgbaImage),
) -> Result<RenderSummary, LiveError> {
    let n = pipeline.source().len().map_or(frames, |l| l.min(frames));
    if n > 1 && !has_frame_number(&out.pattern) {
        return Err(LiveError::BadSetting(format!(
            "{n} frames but the output name {} has no %d or %04d for the frame number",
            out.pattern.display()
        )));
    }
    if !plates.0.is_empty() && plates.0.len() != 1 && plates.0.len() < n {
        return Err(LiveError::BadSetting(format!("{} plates for {n} frames: give one plate, or one per frame", plates.0.len())));
    }
    for k in [0, n.saturating_sub(1)] {
        if let Some(dir) = out.file(k, "png").parent().filter(|d| !d.as_os_str().is_empty()) {
            check_writable(dir)?;
        }
    }
    let camera = pipeline.camera(camera);
    let display = DisplayTransform { exposure: pipeline.settings().exposure, curve: out.tone };
    let transparent = pipeline.settings().backdrop == Backdrop::Transparent;
    let mut summary = RenderSummary::default();
    let mut sum = StageTimings::default();
    let mut plate_loaded = None;
    for k in 0..n {
        if !plates.0.is_empty() {
            let i = if plates.0.len() == 1 { 0 } else { k };
            if plate_loaded != Some(i) {
                let plate = probelight_probe::io::read_image(&plates.0[i])?;
                pipeline.set_plate(&plate)?;
                plate_loaded = Some(i);
            }
        }
        let now = pipeline.now();
        let step = pipeline.step(now, &camera)?;
        debug_assert_eq!(step.tick.index, k);
        let image = pipeline.read_back()?;
        sum.add_scaled(pipeline.timings(), 1.0);
        if let Some(dir) = out.file(k, "png").parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| LiveError::Io { path: dir.to_path_buf(), source: e })?;
        }
        if out.png {
            let png = out.file(k, "png");
            write_png(&png, &image, &display, transparent)?;
            summary.files.push(png);
        }
        if out.exr {
            let exr = out.file(k, "exr");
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_patterns() {
        assert_eq!(frame_path(Path::new("out/f_%04d.exr"), 7), PathBuf::from("out/f_0007.exr"));
        assert_eq!(frame_path(Path::new("f%d.png"), 12), PathBuf::from("f12.png"));
        assert_eq!(frame_path(Path::new("single.exr"), 3), PathBuf::from("single.exr"));
        assert!(!has_frame_number(Path::new("100%.png")));
        assert!(has_frame_number(Path::new("a_%3d.png")));
        let out = OutputSpec::in_dir(Path::new("d"), "frame", true, ToneCurve::Filmic);
        assert_eq!(out.file(3, "exr"), PathBuf::from("d/frame_0003.exr"));
    }
}
