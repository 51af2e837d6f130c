//! The per-frame lighting pipeline shared by `project` and `render`:
//! frame → (mask outside the mapped region) → downsample → project onto SH →
//! window → temporal filter, with the optional skip of re-projection when a
//! frame barely changed.
//!
//! Everything that depends on the frame size (mapping, projector weights,
//! change-detector thumbnail) is built on the first frame and reused; a
//! frame of another size mid-sequence is an error (the sequence reader
//! already rejects it for files).

use anyhow::{Context, Result};
use probelight_probe::downsample::{downsample, output_size};
use probelight_probe::mapping::{Frame, MappingKind, MappingSpec};
use probelight_probe::HdrImage;
use probelight_project::stage::{self, resampled_mapping, ProjectionStage};
use probelight_sh::window::Window;
use probelight_sh::RadianceSh;
use probelight_temporal::{ChangeDetector, FilterSpec, TemporalFilter};

/// Downsampling algorithm (see [`probelight_probe::downsample`]): the
/// command-line spelling of [`stage::DownsampleMode`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum DownsampleMode {
    /// Area-exact reduction by any integer factor, in one step.
    #[default]
    Area,
    /// The thesis' iterated 2×2 box (factor must be a power of two).
    Pyramid,
}

impl From<DownsampleMode> for stage::DownsampleMode {
    fn from(m: DownsampleMode) -> Self {
        match m {
            DownsampleMode::Area => stage::DownsampleMode::Area,
            DownsampleMode::Pyramid => stage::DownsampleMode::Pyramid,
        }
    }
}

/// What the pipeline does to every frame.
#[derive(Debug, Clone)]
pub struct LightingSettings {
    /// The probe's mapping; `None` guesses it from the first frame's aspect.
    pub mapping: Option<MappingSpec>,
    /// The probe's frame (axis remap).
    pub frame: Frame,
    /// SH order (bands).
    pub order: usize,
    /// Integer downsampling factor before projection (1 = none).
    pub downsample: usize,
    /// How to downsample.
    pub downsample_mode: DownsampleMode,
    /// Window against ringing.
    pub window: Window,
    /// Temporal filter.
    pub filter: FilterSpec,
    /// Relative change below which a frame is not re-projected (see
    /// [`ChangeDetector`]); `None` projects every frame.
    pub skip_threshold: Option<f64>,
}

/// The result of one frame.
#[derive(Debug, Clone)]
pub struct FrameLighting {
    /// Windowed coefficients after the streaming temporal filter (unfiltered
    /// for offline filters, which run at the end over the whole sequence).
    pub filtered: RadianceSh,
    /// Whether re-projection was skipped (the previous frame's coefficients reused).
    pub reused: bool,
}

struct SizeState {
    /// Mask, downsample, project.
    stage: ProjectionStage,
    /// The change detector and its thumbnail's factor relative to the
    /// projected image.
    detector: Option<(ChangeDetector, usize)>,
}

/// The pipeline; see the module docs.
pub struct LightingPipeline {
    settings: LightingSettings,
    state: Option<SizeState>,
    filter: Option<Box<dyn TemporalFilter>>,
    last_windowed: Option<RadianceSh>,
}

impl LightingPipeline {
    /// Validates the settings.
    pub fn new(settings: LightingSettings) -> Result<Self> {
        probelight_sh::check_order(settings.order)?;
        stage::DownsampleMode::from(settings.downsample_mode).check_factor(settings.downsample).context("--downsample")?;
        let filter = if settings.filter.is_streaming() { Some(settings.filter.streaming()?) } else { None };
        Ok(Self { settings, state: None, filter, last_windowed: None })
    }

    /// The mapping in use (known after the first frame).
    pub fn mapping_kind(&self) -> Option<MappingKind> {
        self.state.as_ref().map(|s| s.stage.spec().kind)
    }

    /// Processes one frame taken at time `t` seconds.
    pub fn process(&mut self, image: &HdrImage, t: f64) -> Result<FrameLighting> {
        if self.state.is_none() {
            self.state = Some(self.build(image.width, image.height)?);
        }
        let st = self.state.as_mut().expect("built above");
        let prepared = st.stage.prepare(image).context("all frames of a sequence must share one size")?;
        let mut reuse = false;
        if let Some((det, tk)) = st.detector.as_mut() {
            let small = prepared.image();
            let thumb = if *tk == 1 { small.pixels.clone() } else { downsample(small, *tk)?.pixels };
            reuse = !det.observe(&thumb)?.reproject && self.last_windowed.is_some();
        }
        let windowed = if reuse {
            self.last_windowed.clone().expect("checked above")
        } else {
            let w = self.settings.window.apply(prepared.project()?);
            self.last_windowed = Some(w.clone());
            w
        };
        let filtered = match self.filter.as_mut() {
            Some(f) => RadianceSh::from_vec(f.push(t, windowed.coeffs()).to_vec())?,
            None => windowed,
        };
        Ok(FrameLighting { filtered, reused: reuse })
    }

    fn build(&self, w: usize, h: usize) -> Result<SizeState> {
        let s = &self.settings;
        let spec = match s.mapping {
            Some(m) => m,
            None => MappingSpec::new(probelight_probe::mapping::guess(w, h).with_context(|| {
                format!("cannot guess the mapping of a {w}x{h} probe: pass --mapping")
            })?),
        };
        let stage = ProjectionStage::new(spec, &s.frame, w, h, s.order, s.downsample, s.downsample_mode.into())?;
        let detector = match s.skip_threshold {
            None => None,
            Some(th) => {
                // thumbnail of about 8 cells per band across: fine enough that
                // the detector's bound (probelight_temporal::ChangeDetector) is tight
                let (sw, sh) = stage.projected_size();
                let target = (8 * s.order).max(16);
                let tk = (sw / target).max(1);
                let (tw, thh) = output_size(sw, sh, tk);
                let tm = resampled_mapping(spec, &s.frame, (w, h), (tw, thh))?;
                Some((ChangeDetector::new(th, tm.solid_angles())?, tk))
            }
        };
        Ok(SizeState { stage, detector })
    }
}
