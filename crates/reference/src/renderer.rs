//! [`ReferenceRenderer`]: one scene, one probe frame after another, an
//! image with its per-pixel variance per frame.
//!
//! # Pixels
//!
//! Pixel `(x, y)` is the mean of `spp` camera samples at
//! `(x + ξ₁, y + ξ₂)` — uniform in the pixel for [`PixelFilter::Box`], the
//! box filter the renderer's supersampling converges to; `(x + ½, y + ½)`
//! for [`PixelFilter::Point`], the renderer's sample point without
//! supersampling, so that each camera ray is exactly the renderer's. Every
//! sample draws its random numbers from its own counter-based stream
//! ([`crate::rng`]) keyed by `(seed, frame, pixel, sample)`.
//!
//! The variance image is the variance of each pixel's *mean*, the unbiased
//! sample variance over `spp`: `s² / spp`, `s² = Σ (x_k − x̄)² / (spp − 1)`
//! (Welford's update in `f64`), per channel including alpha; with one
//! sample it is unknown (`+∞`).
//!
//! # Tracing
//!
//! A tile's samples (pixel after pixel, each pixel's samples in order) go
//! through the wavefront integrator ([`crate::wavefront`]) in batches of
//! [`WAVEFRONT`]; [`Tracing::Scalar`] traces them one at a time
//! ([`FrameContext::sample`]), the reference the wavefront is tested
//! against: with the obvhs caster both give the same bytes. Either way each
//! pixel's Welford update sees its samples in the same order.
//!
//! # Threads
//!
//! Tiles of 16 × 16 pixels are rendered on rayon's pool (`RAYON_NUM_THREADS`
//! sizes it); a pixel depends on nothing but its own samples, so the image
//! is the same bytes for any number of threads. Progress is reported per
//! finished tile, cancellation checked per tile.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use probelight_probe::mapping::{MappingSpec, ProbeAxes};
use probelight_probe::HdrImage;
use probelight_render::cpu::MAX_TARGET_SIDE;
use probelight_render::glossy::PreparedSurface;
use probelight_render::scene::PreparedScene;
use probelight_render::{check_specular, Backdrop, Camera, CameraSpec, RgbaImage};
use probelight_transfer::trace::{Backend, RayCaster};
use probelight_transfer::{PrtScene, Surface};
use rayon::prelude::*;

use crate::environment::{Environment, EnvironmentConfig, ProbeGeometry};
use crate::integrator::FrameContext;
use crate::rng::SampleRng;
use crate::wavefront::{CameraSample, WavefrontBuffers, WAVEFRONT};
use crate::ReferenceError;

/// Most samples per pixel accepted (2²⁰).
pub const MAX_SPP: u32 = 1 << 20;
/// Most indirect bounces accepted.
pub const MAX_BOUNCES: u32 = 64;
/// Tile side, pixels.
pub const TILE: usize = 16;

/// A pixel's mean and the variance of that mean, RGBA.
type PixelStats = ([f32; 4], [f32; 4]);

/// How a frame's samples are traced (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Tracing {
    /// In batches, each ray kind cast together ([`crate::wavefront`]).
    #[default]
    Wavefront,
    /// One sample at a time, one ray at a time: the reference.
    Scalar,
}

/// Welford's running mean and sum of squared deviations, RGBA, in `f64`.
#[derive(Debug, Clone, Copy, Default)]
struct Welford {
    n: u32,
    mean: [f64; 4],
    m2: [f64; 4],
}

impl Welford {
    fn push(&mut self, v: [f32; 4]) {
        self.n += 1;
        let n = self.n as f64;
        for ((&v, mean), m2) in v.iter().zip(&mut self.mean).zip(&mut self.m2) {
            // a non-finite sample is a bug upstream: counted as 0, never poisoning the pixel
            let x = if v.is_finite() { v as f64 } else { 0.0 };
            let d = x - *mean;
            *mean += d / n;
            *m2 += d * (x - *mean);
        }
    }

    /// The mean and the variance of the mean (module docs).
    fn stats(&self, backdrop: Backdrop) -> PixelStats {
        let n = self.n as f64;
        let var = self.m2.map(|q| if self.n > 1 { (q / (n - 1.0) / n) as f32 } else { f32::INFINITY });
        let mut m = self.mean.map(|q| q as f32);
        if backdrop == Backdrop::Transparent {
            m[3] = m[3].clamp(0.0, 1.0);
        }
        (m, var)
    }
}

/// Where in a pixel the camera samples lie (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PixelFilter {
    /// Uniform over the pixel: the box filter.
    #[default]
    Box,
    /// The pixel centre only: the renderer's rays, one per pixel.
    Point,
}

/// Settings of a [`ReferenceRenderer`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceSettings {
    /// Output width, pixels.
    pub width: u32,
    /// Output height, pixels.
    pub height: u32,
    /// Samples per pixel, `1 ..= MAX_SPP`.
    pub spp: u32,
    /// Indirect bounces after the first surface (0: direct light only).
    pub bounces: u32,
    /// Seed of the random streams.
    pub seed: u64,
    /// Specular (mirror) weight `k_s` of the objects, as the renderer's.
    pub specular: f32,
    /// The backdrop, as the renderer's.
    pub backdrop: Backdrop,
    /// Pixel filter.
    pub filter: PixelFilter,
    /// MIS compensation of the environment's density.
    pub compensation: bool,
    /// The ray caster.
    pub backend: Backend,
}

impl Default for ReferenceSettings {
    fn default() -> Self {
        Self {
            width: 640,
            height: 480,
            spp: 64,
            bounces: 0,
            seed: 0,
            specular: 0.0,
            backdrop: Backdrop::Environment,
            filter: PixelFilter::Box,
            compensation: true,
            backend: Backend::Obvhs,
        }
    }
}

/// A rendered frame: the image and the variance of each of its pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceImage {
    /// Linear RGB + coverage, the renderer's layout and meaning.
    pub color: RgbaImage,
    /// Variance of each pixel's mean, per channel (module docs).
    pub variance: RgbaImage,
}

/// The path tracer of one `.prt` scene (crate docs).
pub struct ReferenceRenderer {
    settings: ReferenceSettings,
    scene: PreparedScene,
    caster: Box<dyn RayCaster>,
    epsilon: f32,
    geometry: Option<Arc<ProbeGeometry>>,
    env: Option<Environment>,
    ground_eu: Vec<[f32; 3]>,
    l00: [f32; 3],
    plate: Option<Arc<HdrImage>>,
    materials: Option<PreparedSurface>,
}

impl ReferenceRenderer {
    /// Validates `scene` (as the renderer does) and `settings`, and builds
    /// the ray caster.
    pub fn new(scene: &PrtScene, settings: ReferenceSettings) -> Result<Self, ReferenceError> {
        check_settings(&settings)?;
        let scene = PreparedScene::new(scene)?;
        let caster = settings.backend.build(&scene.positions, &scene.triangles)?;
        let epsilon = 2e-4 * scene.extent_sphere.radius;
        Ok(Self {
            settings,
            scene,
            caster,
            epsilon,
            geometry: None,
            env: None,
            ground_eu: Vec::new(),
            l00: [0.0; 3],
            plate: None,
            materials: None,
        })
    }

    /// Shades the objects with the scene's materials (`surface`, as a
    /// version-2 `.prt` file holds them, [`probelight_transfer::PrtFile`]):
    /// each object vertex is its glTF metallic-roughness material
    /// ([`crate::bsdf::MetallicRoughness`], read as the renderer's glossy
    /// path reads it) and `k_s` no longer applies to it; `None` returns to
    /// the albedo + `k_s` mirror shading (what a scene without materials
    /// always gets). A surface that does not fit the scene is an error and
    /// changes nothing.
    pub fn set_materials(&mut self, surface: Option<&Surface>) -> Result<(), ReferenceError> {
        self.materials = match surface {
            Some(s) => Some(PreparedSurface::new(s, self.scene.num_vertices(), &self.scene.triangles)?),
            None => None,
        };
        Ok(())
    }

    /// The settings.
    pub fn settings(&self) -> &ReferenceSettings {
        &self.settings
    }

    /// The prepared scene.
    pub fn scene(&self) -> &PreparedScene {
        &self.scene
    }

    /// Changes the seed (the next frames' streams).
    pub fn set_seed(&mut self, seed: u64) {
        self.settings.seed = seed;
    }

    /// The camera `spec` gives for this scene at the output's aspect (as
    /// [`CpuRenderer::camera`](probelight_render::CpuRenderer::camera)).
    pub fn camera(&self, spec: &CameraSpec) -> Camera {
        let aspect = self.settings.width as f32 / self.settings.height as f32;
        spec.camera(self.scene.object_sphere, self.scene.extent_sphere, aspect)
    }

    /// Camera samples of one frame: `width · height · spp`.
    pub fn samples_per_frame(&self) -> u64 {
        self.settings.width as u64 * self.settings.height as u64 * self.settings.spp as u64
    }

    /// Sets the probe frame (mapping `spec`, probe frame `frame`; the
    /// mapping's rules decide whether the size fits): rebuilds the
    /// environment's sampling distribution and the ground's unoccluded
    /// irradiance, `O(pixels)`; the mapping's tables are kept while the
    /// size, mapping and frame stay the same.
    pub fn set_probe_frame(&mut self, image: Arc<HdrImage>, spec: &MappingSpec, frame: &ProbeAxes) -> Result<(), ReferenceError> {
        if image.width == 0 || image.height == 0 || image.pixels.len() != image.width * image.height {
            return Err(ReferenceError::BadOption(format!(
                "probe image is {}x{} with {} pixels",
                image.width,
                image.height,
                image.pixels.len()
            )));
        }
        let size = (image.width, image.height);
        let geometry = match &self.geometry {
            Some(g) if g.fits(spec, frame, size) => Arc::clone(g),
            _ => Arc::new(ProbeGeometry::new(spec, frame, size.0, size.1)?),
        };
        self.geometry = Some(Arc::clone(&geometry));
        let env = Environment::new(geometry, image, EnvironmentConfig { compensation: self.settings.compensation });
        // E_u per ground vertex, once per distinct normal
        let start = self.scene.ground_start as usize;
        let mut seen: Vec<([f32; 3], [f32; 3])> = Vec::new();
        self.ground_eu = self.scene.normals[start..]
            .iter()
            .map(|n| match seen.iter().find(|(m, _)| m == n) {
                Some((_, e)) => *e,
                None => {
                    let u = probelight_sh::linalg::normalize(n.map(|c| c as f64));
                    let e = env.irradiance(u).map(|x| x as f32);
                    seen.push((*n, e));
                    e
                }
            })
            .collect();
        // L_00 = Y_00 Σ_p L_p Ω_p, Y_00 = 1/(2√π) (the renderer's threshold of "no light")
        let y00 = 0.5 / std::f64::consts::PI.sqrt();
        self.l00 = env.integral().map(|x| (x * y00) as f32);
        self.env = Some(env);
        Ok(())
    }

    /// The background plate (used with [`Backdrop::Plate`]), kept without a copy.
    pub fn set_plate(&mut self, plate: Arc<HdrImage>) -> Result<(), ReferenceError> {
        if plate.width == 0 || plate.height == 0 || plate.pixels.len() != plate.width * plate.height {
            return Err(ReferenceError::BadOption(format!(
                "plate image is {}x{} with {} pixels",
                plate.width,
                plate.height,
                plate.pixels.len()
            )));
        }
        self.plate = Some(plate);
        Ok(())
    }

    /// Renders frame number `frame` (a key of the random streams) seen by
    /// `camera`: `progress(samples)` after each tile; a set `cancel` stops
    /// at the next tile with [`ReferenceError::Cancelled`]. Traced as a
    /// wavefront ([`Tracing::Wavefront`]).
    pub fn render(
        &self,
        camera: &Camera,
        frame: u64,
        progress: &(dyn Fn(u64) + Sync),
        cancel: Option<&AtomicBool>,
    ) -> Result<ReferenceImage, ReferenceError> {
        self.render_with(Tracing::Wavefront, camera, frame, progress, cancel)
    }

    /// [`ReferenceRenderer::render`], traced as `tracing` says.
    pub fn render_with(
        &self,
        tracing: Tracing,
        camera: &Camera,
        frame: u64,
        progress: &(dyn Fn(u64) + Sync),
        cancel: Option<&AtomicBool>,
    ) -> Result<ReferenceImage, ReferenceError> {
        let env = self.env.as_ref().ok_or(ReferenceError::NoProbe)?;
        let s = &self.settings;
        let (w, h) = (s.width as usize, s.height as usize);
        let ctx = FrameContext {
            scene: &self.scene,
            caster: self.caster.as_ref(),
            epsilon: self.epsilon,
            env,
            ground_eu: &self.ground_eu,
            l00: self.l00,
            backdrop: s.backdrop,
            plate: self.plate.as_deref(),
            specular: s.specular,
            materials: self.materials.as_ref(),
            bounces: s.bounces,
            camera,
            size: (s.width, s.height),
        };
        let (tx, ty) = (w.div_ceil(TILE), h.div_ceil(TILE));
        let tiles: Vec<Option<Vec<PixelStats>>> = (0..tx * ty)
            .into_par_iter()
            .map_init(TileBuffers::default, |buf, t| {
                if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return None;
                }
                let (x0, y0) = ((t % tx) * TILE, (t / tx) * TILE);
                let (x1, y1) = ((x0 + TILE).min(w), (y0 + TILE).min(h));
                let out = match tracing {
                    Tracing::Wavefront => self.tile_wavefront(&ctx, (x0, y0, x1, y1), frame, buf),
                    Tracing::Scalar => {
                        (y0..y1).flat_map(|y| (x0..x1).map(move |x| (x, y))).map(|(x, y)| self.pixel(&ctx, x, y, frame)).collect()
                    }
                };
                progress((out.len() as u64) * s.spp as u64);
                Some(out)
            })
            .collect();
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) || tiles.iter().any(Option::is_none) {
            return Err(ReferenceError::Cancelled);
        }
        let mut color = RgbaImage::new(w, h);
        let mut variance = RgbaImage::new(w, h);
        for (t, tile) in tiles.into_iter().enumerate() {
            let (x0, y0) = ((t % tx) * TILE, (t / tx) * TILE);
            let x1 = (x0 + TILE).min(w);
            for (k, (m, v)) in tile.expect("checked").into_iter().enumerate() {
                let (x, y) = (x0 + k % (x1 - x0), y0 + k / (x1 - x0));
                color.pixels[y * w + x] = m;
                variance.pixels[y * w + x] = v;
            }
        }
        Ok(ReferenceImage { color, variance })
    }

    /// The random stream of sample `k` of pixel `index` and its sample point
    /// in pixel `(x, y)` (module docs).
    fn camera_sample(&self, x: usize, y: usize, index: u64, k: u32, frame: u64) -> CameraSample {
        let s = &self.settings;
        let mut rng = SampleRng::new(s.seed, frame, index, k as u64);
        let (jx, jy) = match s.filter {
            PixelFilter::Box => (rng.uniform(), rng.uniform()),
            PixelFilter::Point => (0.5, 0.5),
        };
        CameraSample { px: x as f32 + jx, py: y as f32 + jy, rng }
    }

    /// Mean and variance of the mean of pixel `(x, y)`, one sample at a
    /// time (module docs).
    fn pixel(&self, ctx: &FrameContext<'_>, x: usize, y: usize, frame: u64) -> PixelStats {
        let s = &self.settings;
        let index = (y * s.width as usize + x) as u64;
        let mut acc = Welford::default();
        for k in 0..s.spp {
            let mut c = self.camera_sample(x, y, index, k, frame);
            acc.push(ctx.sample(c.px, c.py, &mut c.rng));
        }
        acc.stats(s.backdrop)
    }

    /// The pixels of tile `[x0, x1) × [y0, y1)` (row-major), their samples
    /// traced in wavefront batches (module docs).
    fn tile_wavefront(
        &self,
        ctx: &FrameContext<'_>,
        (x0, y0, x1, y1): (usize, usize, usize, usize),
        frame: u64,
        buf: &mut TileBuffers,
    ) -> Vec<PixelStats> {
        let s = &self.settings;
        let tw = x1 - x0;
        let mut acc = vec![Welford::default(); tw * (y1 - y0)];
        buf.batch.clear();
        buf.owner.clear();
        let flush = |buf: &mut TileBuffers, acc: &mut [Welford]| {
            ctx.trace_wavefront(&buf.batch, &mut buf.out, &mut buf.wavefront);
            for (&o, &v) in buf.owner.iter().zip(&buf.out) {
                acc[o].push(v);
            }
            buf.batch.clear();
            buf.owner.clear();
        };
        for (p, (x, y)) in (y0..y1).flat_map(|y| (x0..x1).map(move |x| (x, y))).enumerate() {
            let index = (y * s.width as usize + x) as u64;
            for k in 0..s.spp {
                buf.batch.push(self.camera_sample(x, y, index, k, frame));
                buf.owner.push(p);
                if buf.batch.len() == WAVEFRONT {
                    flush(buf, &mut acc);
                }
            }
        }
        if !buf.batch.is_empty() {
            flush(buf, &mut acc);
        }
        acc.iter().map(|a| a.stats(s.backdrop)).collect()
    }
}

/// A worker's buffers for [`ReferenceRenderer::tile_wavefront`].
#[derive(Default)]
struct TileBuffers {
    batch: Vec<CameraSample>,
    owner: Vec<usize>,
    out: Vec<[f32; 4]>,
    wavefront: WavefrontBuffers,
}

fn check_settings(s: &ReferenceSettings) -> Result<(), ReferenceError> {
    let bad = |m: String| Err(ReferenceError::BadOption(m));
    if s.width == 0 || s.height == 0 || s.width > MAX_TARGET_SIDE || s.height > MAX_TARGET_SIDE {
        return bad(format!("image size {}x{}: each side must be 1 ..= {MAX_TARGET_SIDE}", s.width, s.height));
    }
    if !(1..=MAX_SPP).contains(&s.spp) {
        return bad(format!("{} samples per pixel: must be 1 ..= {MAX_SPP}", s.spp));
    }
    if s.bounces > MAX_BOUNCES {
        return bad(format!("{} bounces: at most {MAX_BOUNCES}", s.bounces));
    }
    check_specular(s.specular)?;
    Ok(())
}
