//! The probe frame as a light: its radiance in every direction, importance
//! sampling of it, and its exact unoccluded irradiance.
//!
//! # Radiance
//!
//! The environment emits `L(ω) = image[pixel(ω)]`: the probe's own pixel
//! in its own mapping ([`Mapping::pixel`]), constant over the pixel's
//! solid angle — the function the SH projection integrates
//! (`L_lm = Σ_p L_p Y_lm(ω_p) Ω_p`, [`probelight_probe::mapping`]), at full
//! resolution. Camera rays that miss the scene, and rays reaching the
//! environment through mirror bounces only, see the renderer's bilinear
//! lookup instead ([`ProbeView::lookup`]), so that the backdrop and its
//! mirror images are the renderer's own pixels (module docs of
//! [`crate::integrator`]).
//!
//! # Sampling: a piecewise-constant density in solid angle
//!
//! Directions are drawn from a grid of lat-long cells (rows of constant
//! polar angle, the [`Equirect`] convention), each cell with a weight
//! `w_c = lum(L_c) · Ω_c` (Rec. 709 luminance × the cell's exact solid
//! angle): the cell from a [`Distribution2D`], then a direction uniform in
//! solid angle within it — uniform in azimuth and in `cos φ` between the
//! row's bounds, which is the `sin φ` factor of a lat-long (pbrt-v4's
//! `ImageInfiniteLight`, Mitsuba 3's `envmap`). Its density is constant per
//! cell:
//!
//! ```text
//! pdf(ω) = P(c) / Ω_c = w_c / (Ω_c Σ w)        (per steradian)
//! ```
//!
//! * A **lat-long probe** is its own grid (cells = pixels, in the probe's
//!   frame): the density is exactly proportional to `lum(L(ω))`.
//! * **Other mappings** (mirror ball, angular map, cube) keep their own
//!   pixels for `L(ω)`; their energy `lum(L_p)·Ω_p` (exact pixel solid
//!   angles) is accumulated into the cell holding each pixel's direction,
//!   on a world-frame lat-long grid with about a quarter as many cells as
//!   the probe has mapped pixels, and `L_c = energy_c / Ω_c`. The density is then a
//!   close, not exact, proportion of `lum(L)` (a pixel straddling two cells
//!   puts its energy in one); being a sampling density only, it leaves the
//!   estimate unbiased (below).
//!
//! Building is `O(pixels)` per frame; the mapping, its solid angles and the
//! pixel → cell table are made once per probe size ([`ProbeGeometry`]).
//!
//! # MIS compensation
//!
//! Combined with BSDF sampling by multiple importance sampling, the light
//! strategy need not cover the directions where BSDF sampling already does
//! well: Karlík, Šik, Vévoda, Skřivan & Křivánek, *MIS Compensation:
//! Optimizing Sampling Techniques in Multiple Importance Sampling*, ACM TOG
//! 38(6), 2019, replace the density's target by `max(0, L − L̄)`, with `L̄`
//! the mean radiance, as pbrt-v4 does (`compensatedDistribution`):
//!
//! ```text
//! L̄ = Σ_c L_c Ω_c / 4π,        w_c = max(0, lum(L_c) − L̄) · Ω_c
//! ```
//!
//! (all weights zero — a constant environment — gives `w_c = Ω_c`, uniform
//! on the sphere). Directions of zero density are then reached by BSDF
//! sampling alone, whose MIS weight is 1 there, so the sum of the two
//! strategies stays unbiased; the integrator only ever uses the light
//! density together with a BSDF that covers the hemisphere.
//!
//! # Unoccluded irradiance
//!
//! The shadow catcher divides by `E_u(n) = ∫ L(ω) max(0, n·ω) dω`,
//! computed here by the pixel quadrature `Σ_p L_p max(0, n·ω_p) Ω_p`
//! (exact for `L` constant per pixel but for the pixels the horizon cuts).

use std::sync::Arc;

use probelight_probe::analyze::LUMINANCE;
use probelight_probe::mapping::{Equirect, MappingError, MappingKind, MappingSpec, ProbeAxes, IDENTITY};
use probelight_probe::{HdrImage, Mapping};
use probelight_render::reference::ProbeView;
use rayon::prelude::*;

use crate::distribution::{CellSample, Distribution2D};
use crate::latlong::LatLongGrid;

/// What does not change from frame to frame of one probe sequence: the
/// mapping, its pixel solid angles, the sampling grid and which cell each
/// probe pixel falls in (module docs).
pub struct ProbeGeometry {
    spec: MappingSpec,
    frame: ProbeAxes,
    size: (usize, usize),
    mapping: Box<dyn Mapping>,
    /// The sampling grid.
    grid: Equirect,
    /// Its fast maps.
    fast: LatLongGrid,
    /// Whether the grid is the probe's own lat-long (cell = pixel).
    own_grid: bool,
    /// Other mappings: per probe pixel, its solid angle (sr) and its cell
    /// (`u32::MAX`: no solid angle). Empty for a lat-long probe.
    pixel_cells: Vec<(f64, u32)>,
}

impl ProbeGeometry {
    /// The geometry of `width × height` frames in mapping `spec`, probe
    /// frame `frame` (the mapping's rules decide which sizes fit).
    pub fn new(spec: &MappingSpec, frame: &ProbeAxes, width: usize, height: usize) -> Result<Self, MappingError> {
        let mapping = spec.build(width, height, frame)?;
        if spec.kind == MappingKind::Equirect {
            let grid = Equirect::new(width, height, frame.world_from_probe()?)?;
            let fast = LatLongGrid::new(&grid);
            return Ok(Self {
                spec: *spec,
                frame: *frame,
                size: (width, height),
                mapping,
                grid,
                fast,
                own_grid: true,
                pixel_cells: Vec::new(),
            });
        }
        let solid = mapping.solid_angles();
        let mapped = solid.iter().filter(|&&o| o > 0.0).count();
        // about four pixels per cell, so few cells are left without one
        let gh = (((mapped as f64) / 8.0).sqrt().round() as usize).max(8);
        let grid = Equirect::new(2 * gh, gh, IDENTITY)?;
        let pixel_cells = solid
            .par_iter()
            .enumerate()
            .map(|(k, &o)| match mapping.pixel_direction(k % width, k / width) {
                Some(d) if o > 0.0 => {
                    let (i, j) = grid.pixel(d);
                    (o, (j * 2 * gh + i) as u32)
                }
                _ => (0.0, u32::MAX),
            })
            .collect();
        let fast = LatLongGrid::new(&grid);
        Ok(Self { spec: *spec, frame: *frame, size: (width, height), mapping, grid, fast, own_grid: false, pixel_cells })
    }

    /// Whether this geometry is the one of frames of `size` in `spec`, `frame`.
    pub fn fits(&self, spec: &MappingSpec, frame: &ProbeAxes, size: (usize, usize)) -> bool {
        self.spec == *spec && self.frame == *frame && self.size == size
    }

    /// The probe's mapping.
    pub fn mapping(&self) -> &dyn Mapping {
        self.mapping.as_ref()
    }

    /// The sampling grid's size `(width, height)` in cells.
    pub fn grid_size(&self) -> (usize, usize) {
        self.grid.size()
    }
}

/// One environment sample towards the light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    /// Unit world direction.
    pub dir: [f32; 3],
    /// `L(dir)`.
    pub radiance: [f32; 3],
    /// Density of `dir` per steradian.
    pub pdf: f32,
}

/// Options of [`Environment::new`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnvironmentConfig {
    /// Sample `max(0, L − L̄)` instead of `L` (MIS compensation, module docs).
    pub compensation: bool,
}

impl Default for EnvironmentConfig {
    fn default() -> Self {
        Self { compensation: true }
    }
}

/// One probe frame as a light (module docs).
pub struct Environment {
    geometry: Arc<ProbeGeometry>,
    image: Arc<HdrImage>,
    /// `None` when the frame is black (nothing to sample).
    distribution: Option<Distribution2D>,
    /// Per grid cell, `[L_c (rgb), pdf]`: the cell's radiance (the probe
    /// pixel when the grid is the probe's own, else unused) and the
    /// density per steradian, `f32` — what a direction's light and MIS
    /// weight need, in one read ([`eval`](Environment::eval)).
    cells: Vec<[f32; 4]>,
}

/// Rec. 709 luminance, clamped at 0.
fn luminance(c: [f32; 3]) -> f64 {
    (LUMINANCE[0] as f64 * c[0] as f64 + LUMINANCE[1] as f64 * c[1] as f64 + LUMINANCE[2] as f64 * c[2] as f64).max(0.0)
}

impl Environment {
    /// The light of `image` (whose size must be the geometry's): builds the
    /// sampling distribution, `O(pixels)`.
    pub fn new(geometry: Arc<ProbeGeometry>, image: Arc<HdrImage>, config: EnvironmentConfig) -> Self {
        assert_eq!((image.width, image.height), geometry.size, "the frame's size is the geometry's");
        let (gw, gh) = geometry.grid.size();
        let grid = &geometry.grid;
        // per cell radiance lum(L_c), and Ω_c
        let radiance: Vec<f64> = if geometry.own_grid {
            image.pixels.par_iter().map(|&p| luminance(p)).collect()
        } else {
            let mut energy = vec![0.0f64; gw * gh];
            for (&(o, cell), &p) in geometry.pixel_cells.iter().zip(image.pixels.iter()) {
                if cell != u32::MAX {
                    energy[cell as usize] += luminance(p) * o;
                }
            }
            energy.iter().enumerate().map(|(c, e)| e / grid.row_solid_angle(c / gw)).collect()
        };
        let omega = |c: usize| grid.row_solid_angle(c / gw);
        let total: f64 = radiance.iter().enumerate().map(|(c, r)| r * omega(c)).sum();
        let distribution = (total > 0.0)
            .then(|| {
                let mean = total / (4.0 * std::f64::consts::PI);
                let weights: Vec<f64> = if config.compensation {
                    let w: Vec<f64> = radiance.iter().enumerate().map(|(c, r)| (r - mean).max(0.0) * omega(c)).collect();
                    if w.iter().any(|&x| x > 0.0) {
                        w
                    } else {
                        (0..gw * gh).map(omega).collect()
                    }
                } else {
                    radiance.iter().enumerate().map(|(c, r)| r * omega(c)).collect()
                };
                Distribution2D::new(gw, gh, weights)
            })
            .flatten();
        let cells = (0..gw * gh)
            .into_par_iter()
            .map(|c| {
                let l = if geometry.own_grid { image.pixels[c] } else { [0.0; 3] };
                let pdf = distribution.as_ref().map_or(0.0, |d| d.probability(c % gw, c / gw) / omega(c)) as f32;
                [l[0], l[1], l[2], pdf]
            })
            .collect();
        Self { geometry, image, distribution, cells }
    }

    /// The frame.
    pub fn image(&self) -> &HdrImage {
        &self.image
    }

    /// The geometry.
    pub fn geometry(&self) -> &Arc<ProbeGeometry> {
        &self.geometry
    }

    /// The renderer's view of the probe (bilinear lookups).
    pub fn probe_view(&self) -> ProbeView<'_> {
        ProbeView { image: &self.image, mapping: self.geometry.mapping.as_ref() }
    }

    /// `L(dir)`: the probe pixel seen along unit world direction `dir`.
    #[inline]
    pub fn radiance(&self, dir: [f32; 3]) -> [f32; 3] {
        let (i, j) = self.geometry.mapping.pixel(dir.map(|c| c as f64));
        self.image.get(i, j)
    }

    /// Whether any direction can be sampled (the frame is not black).
    pub fn can_sample(&self) -> bool {
        self.distribution.is_some()
    }

    /// A direction from the uniform point `u` (module docs); `None` for a
    /// black frame. The fast path: the cell by the alias table, the
    /// direction by [`LatLongGrid::direction`], `L` and the density from
    /// the cell's entry (`L` by the mapping for a grid other than the
    /// probe's own).
    #[inline]
    pub fn sample(&self, u: [f64; 2]) -> Option<LightSample> {
        let c = self.distribution.as_ref()?.sample(u);
        let g = &self.geometry;
        let dir = g.fast.direction(c.i, c.j, c.offset);
        let [r, gr, b, pdf] = self.cells[c.j * g.fast.size().0 + c.i];
        let radiance = if g.own_grid { [r, gr, b] } else { self.radiance(dir) };
        Some(LightSample { dir, radiance, pdf })
    }

    /// [`sample`](Self::sample) of each of `u` into `out` (resized to
    /// `u.len()`), the same values: the batch goes through the alias
    /// table, then the cell entries, then the directions, each step a loop
    /// of its own so that a batch's scattered table reads overlap
    /// ([`Distribution2D::sample_cells`]).
    pub fn sample_batch(&self, u: &[[f64; 2]], out: &mut Vec<Option<LightSample>>) {
        out.clear();
        let Some(d) = self.distribution.as_ref() else {
            out.resize(u.len(), None);
            return;
        };
        let g = &self.geometry;
        let w = g.fast.size().0;
        let mut cells = [(0usize, [0.0f64; 2]); 64];
        let mut entries = [[0.0f32; 4]; 64];
        for u in u.chunks(64) {
            let cells = &mut cells[..u.len()];
            d.sample_cells(u, cells);
            for (e, &(c, _)) in entries.iter_mut().zip(cells.iter()) {
                *e = self.cells[c];
            }
            out.extend(cells.iter().zip(&entries).map(|(&(c, o), &[r, gr, b, pdf])| {
                let dir = g.fast.direction(c % w, c / w, o);
                let radiance = if g.own_grid { [r, gr, b] } else { self.radiance(dir) };
                Some(LightSample { dir, radiance, pdf })
            }));
        }
    }

    /// [`sample`](Self::sample)'s slow reference: the cell by inverting
    /// the cumulative sums, the direction by the grid's own
    /// [`Mapping::direction`] in `f64`, `L` and the density by
    /// [`radiance`](Self::radiance) and the distribution. It maps `u` to
    /// other directions than `sample` but draws from the same density.
    pub fn sample_by_inversion(&self, u: [f64; 2]) -> Option<LightSample> {
        let c = self.distribution.as_ref()?.sample_by_inversion(u);
        self.reference_direction(&c)
    }

    fn reference_direction(&self, c: &CellSample) -> Option<LightSample> {
        let grid = &self.geometry.grid;
        let h = grid.size().1 as f64;
        let pi = std::f64::consts::PI;
        let (c0, c1) = ((pi * c.j as f64 / h).cos(), (pi * (c.j + 1) as f64 / h).cos());
        let cos_phi = (c0 + c.offset[1] * (c1 - c0)).clamp(-1.0, 1.0);
        let v = h * cos_phi.acos() / pi;
        let dir = grid.direction(c.i as f64 + c.offset[0], v)?.map(|x| x as f32);
        let pdf = c.probability / grid.row_solid_angle(c.j);
        Some(LightSample { dir, radiance: self.radiance(dir), pdf: pdf as f32 })
    }

    /// The density [`sample`](Self::sample) draws `dir` with, per
    /// steradian: the slow reference of [`eval`](Self::eval)'s.
    pub fn pdf(&self, dir: [f32; 3]) -> f32 {
        let Some(d) = self.distribution.as_ref() else { return 0.0 };
        let (i, j) = self.geometry.grid.pixel(dir.map(|c| c as f64));
        (d.probability(i, j) / self.geometry.grid.row_solid_angle(j)) as f32
    }

    /// `(L(dir), pdf(dir))` by one `f32` cell lookup
    /// ([`LatLongGrid::cell`]): the fast path of
    /// [`radiance`](Self::radiance) and [`pdf`](Self::pdf) together (`L` by
    /// the mapping for a grid other than the probe's own).
    #[inline]
    pub fn eval(&self, dir: [f32; 3]) -> ([f32; 3], f32) {
        let g = &self.geometry;
        let [r, gr, b, pdf] = self.cells[g.fast.index(dir)];
        (if g.own_grid { [r, gr, b] } else { self.radiance(dir) }, pdf)
    }

    /// [`eval`](Self::eval) of each of `dirs` into `out` (resized to
    /// `dirs.len()`), the same values: a batch's cell indices first, then
    /// their (scattered) reads in a loop of their own, so that they overlap.
    pub fn eval_batch(&self, dirs: &[[f32; 3]], out: &mut Vec<([f32; 3], f32)>) {
        out.clear();
        let g = &self.geometry;
        let mut index = [0usize; 64];
        for dirs in dirs.chunks(64) {
            for (k, d) in index.iter_mut().zip(dirs) {
                *k = g.fast.index(*d);
            }
            out.extend(index.iter().zip(dirs).map(|(&k, &d)| {
                let [r, gr, b, pdf] = self.cells[k];
                (if g.own_grid { [r, gr, b] } else { self.radiance(d) }, pdf)
            }));
        }
    }

    /// `E_u(n) = Σ_p L_p max(0, n·ω_p) Ω_p` per channel (module docs), `n` unit.
    pub fn irradiance(&self, n: [f64; 3]) -> [f64; 3] {
        self.quadrature(|d| n[0] * d[0] + n[1] * d[1] + n[2] * d[2])
    }

    /// `∫ L dω = Σ_p L_p Ω_p` per channel.
    pub fn integral(&self) -> [f64; 3] {
        self.quadrature(|_| 1.0)
    }

    /// `Σ_p L_p max(0, g(ω_p)) Ω_p` per channel.
    fn quadrature(&self, g: impl Fn([f64; 3]) -> f64 + Sync) -> [f64; 3] {
        let (w, h) = self.geometry.size;
        let m = self.geometry.mapping.as_ref();
        let geo = &self.geometry;
        (0..h)
            .into_par_iter()
            .map(|j| {
                let mut acc = [0.0f64; 3];
                for i in 0..w {
                    let o = if geo.own_grid { geo.grid.row_solid_angle(j) } else { geo.pixel_cells[j * w + i].0 };
                    if o <= 0.0 {
                        continue;
                    }
                    let Some(d) = m.pixel_direction(i, j) else { continue };
                    let c = g(d);
                    if c > 0.0 {
                        let p = self.image.get(i, j);
                        (0..3).for_each(|k| acc[k] += p[k] as f64 * c * o);
                    }
                }
                acc
            })
            .reduce(|| [0.0; 3], |a, b| [a[0] + b[0], a[1] + b[1], a[2] + b[2]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SampleRng;

    /// A lat-long sky: dim blue above, brown below, a bright patch.
    fn sky(w: usize) -> HdrImage {
        let h = w / 2;
        let mut im = HdrImage::new(w, h);
        for j in 0..h {
            for i in 0..w {
                let (u, v) = ((i as f32 + 0.5) / w as f32, (j as f32 + 0.5) / h as f32);
                let mut c = if v < 0.5 { [0.4, 0.6, 1.0] } else { [0.3, 0.25, 0.2] };
                if (u - 0.3).abs() < 0.05 && (v - 0.25).abs() < 0.06 {
                    c = [30.0, 25.0, 20.0];
                }
                *im.get_mut(i, j) = c;
            }
        }
        im
    }

    fn env(image: HdrImage, kind: MappingKind, compensation: bool) -> Environment {
        let spec = MappingSpec::new(kind);
        let g = Arc::new(ProbeGeometry::new(&spec, &ProbeAxes::Default, image.width, image.height).unwrap());
        Environment::new(g, Arc::new(image), EnvironmentConfig { compensation })
    }

    /// The sampled density is the stated one: `E[g(ω)/pdf(ω)] = ∫ g dω`
    /// for `g = 1` (4π) and `g = L` (the pixel quadrature), within 5
    /// standard errors, without and with compensation (where `g/pdf` is
    /// only summed over directions of positive density, so `∫ g` is taken
    /// over them too: for `g = 1` it is checked without compensation only).
    /// The returned pdf equals [`Environment::pdf`] of the direction, and
    /// `L` its [`Environment::radiance`]. Both samplers (the fast path and
    /// its reference).
    #[test]
    fn estimator_of_the_sphere_integral() {
        let n = 200_000usize;
        type Sampler = fn(&Environment, [f64; 2]) -> Option<LightSample>;
        let samplers: [Sampler; 2] = [Environment::sample, Environment::sample_by_inversion];
        for (compensation, sample) in [false, true].into_iter().flat_map(|c| samplers.map(|s| (c, s))) {
            let e = env(sky(64), MappingKind::Equirect, compensation);
            let exact: f64 =
                (0..32).map(|j| (0..64).map(|i| luminance(e.image.get(i, j))).sum::<f64>() * e.geometry.grid.row_solid_angle(j)).sum();
            let (mut s1, mut s1s, mut sl, mut sls) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
            for k in 0..n {
                let mut r = SampleRng::new(1, 0, k as u64, 0);
                let s = sample(&e, [r.uniform_f64(), r.uniform_f64()]).unwrap();
                assert!((s.pdf - e.pdf(s.dir)).abs() <= 1e-3 * s.pdf, "{} vs {}", s.pdf, e.pdf(s.dir));
                assert_eq!(s.radiance, e.radiance(s.dir));
                let (a, b) = (1.0 / s.pdf as f64, luminance(s.radiance) / s.pdf as f64);
                s1 += a;
                s1s += a * a;
                sl += b;
                sls += b * b;
            }
            let se = |s: f64, s2: f64| ((s2 / n as f64 - (s / n as f64).powi(2)).max(0.0) / n as f64).sqrt();
            if !compensation {
                let four_pi = 4.0 * std::f64::consts::PI;
                assert!((s1 / n as f64 - four_pi).abs() < 5.0 * se(s1, s1s), "{} vs 4π", s1 / n as f64);
                // pdf ∝ lum(L): the luminance estimator has no variance at all
                assert!(se(sl, sls) < 1e-6 * exact, "{}", se(sl, sls));
            }
            // compensation drops the sky below the mean: the patch remains
            let covered: f64 = if compensation {
                (0..32)
                    .map(|j| {
                        (0..64)
                            .filter(|&i| e.pdf(e.geometry.grid.direction(i as f64 + 0.5, j as f64 + 0.5).unwrap().map(|c| c as f32)) > 0.0)
                            .map(|i| luminance(e.image.get(i, j)))
                            .sum::<f64>()
                            * e.geometry.grid.row_solid_angle(j)
                    })
                    .sum()
            } else {
                exact
            };
            assert!(
                (sl / n as f64 - covered).abs() <= 5.0 * se(sl, sls) + 1e-6 * covered,
                "{compensation}: {} vs {covered}",
                sl / n as f64
            );
        }
    }

    /// [`Environment::eval`] (one `f32` cell lookup) against its slow
    /// references [`Environment::radiance`] and [`Environment::pdf`] at
    /// 10⁵ random directions, for a lat-long (its own grid) and a mirror
    /// ball (a splatted grid), with and without compensation: equal but
    /// where the two lookups pick neighbouring cells of a direction on an
    /// edge (at most 0.1 % of the directions, checked by their being
    /// within 10⁻⁴ of a cell edge).
    #[test]
    fn eval_is_radiance_and_pdf() {
        let s = sky(128);
        let lat = MappingSpec::new(MappingKind::Equirect).build(128, 64, &ProbeAxes::Default).unwrap();
        let ballmap = MappingSpec::new(MappingKind::MirrorBall).build(96, 96, &ProbeAxes::Default).unwrap();
        let ball = probelight_testkit::fixtures::resample_nearest(&s, lat.as_ref(), ballmap.as_ref());
        for (image, kind) in [(s, MappingKind::Equirect), (ball, MappingKind::MirrorBall)] {
            for compensation in [false, true] {
                let e = env(image.clone(), kind, compensation);
                let mut differ = 0;
                for k in 0..100_000u64 {
                    let mut r = SampleRng::new(8, 0, k, 0);
                    let z = 2.0 * r.uniform_f64() - 1.0;
                    let a = 2.0 * std::f64::consts::PI * r.uniform_f64();
                    let d = [(1.0 - z * z).sqrt() * a.cos(), z, (1.0 - z * z).sqrt() * a.sin()].map(|c| c as f32);
                    if e.eval(d) != (e.radiance(d), e.pdf(d)) {
                        let (u, v) = e.geometry.grid.coords(d.map(|c| c as f64));
                        let (pu, pv) = e.geometry.mapping.coords(d.map(|c| c as f64));
                        let near = |x: f64| (x - x.round()).abs() < 1e-4;
                        assert!(near(u) || near(v) || near(pu) || near(pv), "{kind:?}: {d:?}");
                        differ += 1;
                    }
                }
                assert!(differ <= 100, "{kind:?}: {differ}");
            }
        }
    }

    /// A mirror ball of the same sky: its splatted grid samples with a
    /// density whose `1/pdf` integrates to the solid angle of the cells
    /// holding light (within 5 standard errors), which is nearly the whole
    /// sphere (97 %: the grid's smallest cells at its poles may hold no
    /// pixel); and the unoccluded irradiance of the ball equals the
    /// lat-long's (two quadratures of nearly the same function: 2 %).
    #[test]
    fn mirror_ball_grid() {
        let s = sky(256);
        let lat = MappingSpec::new(MappingKind::Equirect).build(256, 128, &ProbeAxes::Default).unwrap();
        let n = 128;
        let ballmap = MappingSpec::new(MappingKind::MirrorBall).build(n, n, &ProbeAxes::Default).unwrap();
        let ball = probelight_testkit::fixtures::resample_nearest(&s, lat.as_ref(), ballmap.as_ref());
        let eb = env(ball, MappingKind::MirrorBall, false);
        let el = env(s, MappingKind::Equirect, false);
        for nrm in [[0.0, 1.0, 0.0], [0.6, 0.0, 0.8], [0.0, -1.0, 0.0]] {
            let (a, b) = (eb.irradiance(nrm), el.irradiance(nrm));
            for c in 0..3 {
                assert!((a[c] - b[c]).abs() < 0.02 * b[c], "{nrm:?}: {a:?} vs {b:?}");
            }
        }
        let d = eb.distribution.as_ref().unwrap();
        let (gw, gh) = d.size();
        let covered: f64 =
            (0..gw * gh).filter(|&c| d.probability(c % gw, c / gw) > 0.0).map(|c| eb.geometry.grid.row_solid_angle(c / gw)).sum();
        let four_pi = 4.0 * std::f64::consts::PI;
        assert!(covered > 0.97 * four_pi, "{}", covered / four_pi);
        let m = 100_000;
        let (mut s1, mut s2) = (0.0, 0.0);
        for k in 0..m {
            let mut r = SampleRng::new(2, 0, k as u64, 0);
            let ls = eb.sample([r.uniform_f64(), r.uniform_f64()]).unwrap();
            assert!(ls.pdf > 0.0 && (ls.pdf - eb.pdf(ls.dir)).abs() <= 1e-3 * ls.pdf);
            s1 += 1.0 / ls.pdf as f64;
            s2 += 1.0 / (ls.pdf as f64).powi(2);
        }
        let se = ((s2 / m as f64 - (s1 / m as f64).powi(2)) / m as f64).sqrt();
        assert!((s1 / m as f64 - covered).abs() < 5.0 * se, "{} vs {covered}", s1 / m as f64);
    }

    /// White furnace of the quadrature: a constant frame of radiance 1 has
    /// `E_u = π` for every normal (lat-long and mirror ball, 1e-3: the
    /// horizon pixels are cut by the cosine's kink).
    #[test]
    fn constant_irradiance_is_pi() {
        for (kind, w, h) in [(MappingKind::Equirect, 512, 256), (MappingKind::MirrorBall, 256, 256)] {
            let mut im = HdrImage::new(w, h);
            im.pixels.iter_mut().for_each(|p| *p = [1.0; 3]);
            let e = env(im, kind, true);
            for n in [[0.0, 1.0, 0.0], [0.48, 0.6, 0.64], [0.0, 0.0, -1.0]] {
                let ir = e.irradiance(n);
                assert!((ir[1] - std::f64::consts::PI).abs() < 1e-3 * std::f64::consts::PI, "{kind:?} {n:?}: {ir:?}");
            }
            // compensation of a constant lat-long: uniform on the sphere (the
            // ball's splatted cells hold unequal shares of its pixels)
            if kind == MappingKind::Equirect {
                let d = e.sample([0.3, 0.7]).unwrap();
                assert!((d.pdf as f64 - 0.25 / std::f64::consts::PI).abs() < 1e-3 / std::f64::consts::PI, "{}", d.pdf);
            }
        }
    }

    #[test]
    fn black_frame_has_nothing_to_sample() {
        let e = env(HdrImage::new(16, 8), MappingKind::Equirect, true);
        assert!(!e.can_sample() && e.sample([0.5, 0.5]).is_none() && e.pdf([0.0, 1.0, 0.0]) == 0.0);
    }
}
