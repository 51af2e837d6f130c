//! The synthetic HDR light-probe sequence: an analytic, time-varying
//! environment `L(ω, t)` (the built-in default input of `probelight
//! project` / `demo`), rendered into any [`Mapping`], with reference SH
//! coefficients computed independently of any image.
//!
//! # The scene
//!
//! Directions use the world frame (+Y up, −Z forward). Azimuth `a` turns from
//! −Z toward +X about +Y, elevation `e` is above the horizon:
//! `dir(a, e) = (cos e sin a, sin e, −cos e cos a)`.
//!
//! * **Sky and ground** ([`Sky`]): with `y = ω_y`,
//!   `sky(y) = horizon + (zenith − horizon)·max(y, 0)`, modulated by
//!   `(1 + tilt·ω_x)` (a brighter +X half, so not every coefficient with
//!   `m ≠ 0` vanishes), blended into a constant `ground` below the horizon
//!   by a quintic smoothstep over `y ∈ [−w, w]`.
//! * **Sun** ([`Disc`]): a disc of angular radius `inner` at full radiance
//!   (≈ 1e3 × the sky), with a raised-cosine edge out to `outer`
//!   (`f(γ) = ½(1 + cos(π(γ − inner)/(outer − inner)))`), so its SH
//!   coefficients decay fast. It moves along an arc: azimuth 40° → 160°,
//!   elevation `10° + 50° sin(πτ)`, `τ = t/duration`.
//! * **Lamp**: a larger, softer warm-orange disc low above the horizon,
//!   moving from azimuth −120° to −40°, switched **on** for
//!   `τ ∈ [0.15, 0.45) ∪ [0.6, 0.85)` and off otherwise (abrupt, like the
//!   lights of Hajisharif's (2012) laboratory sequence: a test for temporal filters).
//!
//! # Reference coefficients
//!
//! [`SynthParams::reference_coefficients`] is computed from the analytic
//! model, not from an image:
//!
//! * discs by Funk–Hecke: a function of `ω·s` only has
//!   `L_lm = λ_l · Y_lm(s)`, `λ_l = 2π ∫_0^π f(γ) P_l(cos γ) sin γ dγ`,
//!   the 1-D integral by Gauss–Legendre split at `inner` and `outer` (the
//!   profile is smooth on each piece: exponential convergence);
//! * the sky by Gauss–Legendre in the polar angle `θ` (split where the
//!   horizon blend starts and ends; `sin θ` and the blend are smooth there)
//!   × the trapezoid rule in azimuth (exact for the trigonometric degree
//!   `≤ order` of the integrand once it has more than `2·order + 2` points).
//!
//! Both are accurate to ~1e-12 relative (tested against independent 2-D
//! quadratures in the `synth_reference` test).

use std::f64::consts::PI;

use probelight_sh::{eval_basis, linalg::dot, num_coeffs, RadianceSh};
use rayon::prelude::*;

use crate::mapping::quadrature::gauss_legendre_on;
use crate::mapping::Mapping;
use crate::HdrImage;

/// A soft disc light: `colour · f(γ)` with `γ` the angle to `centre`,
/// `f = 1` inside `inner`, a raised cosine down to 0 at `outer` (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Unit direction of the disc centre (world).
    pub centre: [f64; 3],
    /// Radius of the flat top, radians.
    pub inner: f64,
    /// Outer radius where the radiance reaches 0, radians (`> inner`).
    pub outer: f64,
    /// Radiance at the centre, RGB.
    pub colour: [f64; 3],
}

impl Disc {
    /// The profile `f(γ)`.
    #[inline]
    pub fn profile(&self, gamma: f64) -> f64 {
        if gamma <= self.inner {
            1.0
        } else if gamma >= self.outer {
            0.0
        } else {
            0.5 * (1.0 + (PI * (gamma - self.inner) / (self.outer - self.inner)).cos())
        }
    }

    /// Radiance towards the unit direction `dir`.
    #[inline]
    pub fn radiance(&self, dir: [f64; 3]) -> [f64; 3] {
        let c = dot(dir, self.centre);
        if c <= self.outer.cos() || self.colour == [0.0; 3] {
            return [0.0; 3];
        }
        let f = self.profile(c.clamp(-1.0, 1.0).acos());
        self.colour.map(|v| v * f)
    }

    /// Funk–Hecke eigenvalues `λ_l = 2π ∫_0^π f(γ) P_l(cos γ) sin γ dγ`,
    /// `l < order`, by Gauss–Legendre (48 nodes on `[0, inner]`, 48 on
    /// `[inner, outer]`, where `f` is smooth).
    pub fn zonal(&self, order: usize) -> Vec<f64> {
        let mut lam = vec![0.0; order];
        let mut p = vec![0.0; order.max(2)];
        for (a, b) in [(0.0, self.inner), (self.inner, self.outer)] {
            if b <= a {
                continue;
            }
            for (g, w) in gauss_legendre_on(48, a, b) {
                legendre(g.cos(), &mut p);
                let f = self.profile(g) * g.sin() * w;
                for (l, lv) in lam.iter_mut().enumerate() {
                    *lv += 2.0 * PI * f * p[l];
                }
            }
        }
        lam
    }

    /// `L_lm = λ_l · colour · Y_lm(centre)` (Funk–Hecke).
    pub fn coefficients(&self, order: usize) -> RadianceSh {
        let lam = self.zonal(order);
        let mut y = vec![0.0; num_coeffs(order)];
        eval_basis(order, self.centre, &mut y);
        let mut sh = RadianceSh::zeros(order);
        for (i, c) in sh.coeffs_mut().iter_mut().enumerate() {
            let l = (i as f64).sqrt() as usize;
            *c = self.colour.map(|v| v * lam[l] * y[i]);
        }
        sh
    }
}

/// Legendre polynomials `P_0 … P_{n-1}` at `x` (Bonnet's recurrence).
fn legendre(x: f64, p: &mut [f64]) {
    p[0] = 1.0;
    if p.len() > 1 {
        p[1] = x;
    }
    for l in 2..p.len() {
        p[l] = ((2 * l - 1) as f64 * x * p[l - 1] - (l - 1) as f64 * p[l - 2]) / l as f64;
    }
}

/// Sky over ground (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sky {
    /// Radiance at the zenith, RGB.
    pub zenith: [f64; 3],
    /// Radiance at the horizon, RGB.
    pub horizon: [f64; 3],
    /// Radiance of the ground, RGB.
    pub ground: [f64; 3],
    /// Relative brightening toward +X: factor `1 + tilt·ω_x` on the sky.
    pub tilt: f64,
    /// Half-width `w` of the horizon blend in `y = sin(elevation)`.
    pub blend: f64,
}

impl Sky {
    /// Radiance towards the unit direction `dir`.
    #[inline]
    pub fn radiance(&self, dir: [f64; 3]) -> [f64; 3] {
        let y = dir[1];
        let s = smootherstep((y + self.blend) / (2.0 * self.blend));
        let k = 1.0 + self.tilt * dir[0];
        let yp = y.max(0.0);
        [0, 1, 2].map(|c| {
            let sky = (self.horizon[c] + (self.zenith[c] - self.horizon[c]) * yp) * k;
            self.ground[c] + (sky - self.ground[c]) * s
        })
    }

    /// Reference coefficients: Gauss–Legendre in `θ` (64 nodes on each of
    /// `[0, θ_a]`, `[θ_a, π/2]`, `[π/2, θ_b]`, `[θ_b, π]`, `cos θ_a = w`,
    /// `cos θ_b = −w`; `max(y, 0)` has its kink at `π/2`) × trapezoid in `φ`
    /// with `2·order + 8` points.
    pub fn coefficients(&self, order: usize) -> RadianceSh {
        let n = num_coeffs(order);
        let mut acc = vec![[0.0f64; 3]; n];
        let mut y = vec![0.0; n];
        let (ta, tb) = (self.blend.acos(), (-self.blend).acos());
        let nphi = 2 * order + 8;
        for (a, b) in [(0.0, ta), (ta, 0.5 * PI), (0.5 * PI, tb), (tb, PI)] {
            for (th, wt) in gauss_legendre_on(64, a, b) {
                let (st, ct) = th.sin_cos();
                for k in 0..nphi {
                    let ph = 2.0 * PI * k as f64 / nphi as f64;
                    let d = [st * ph.cos(), ct, st * ph.sin()];
                    let l = self.radiance(d);
                    eval_basis(order, d, &mut y);
                    let w = wt * st * 2.0 * PI / nphi as f64;
                    for (a, &yi) in acc.iter_mut().zip(&y) {
                        for c in 0..3 {
                            a[c] += w * l[c] * yi;
                        }
                    }
                }
            }
        }
        RadianceSh::from_vec(acc).expect("order² coefficients")
    }
}

/// `6x⁵ − 15x⁴ + 10x³` on `[0, 1]`, clamped (C² at both ends).
#[inline]
fn smootherstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * x * (x * (6.0 * x - 15.0) + 10.0)
}

/// World direction at azimuth `a` (from −Z toward +X) and elevation `e`,
/// degrees.
pub fn azimuth_elevation(a_deg: f64, e_deg: f64) -> [f64; 3] {
    let (sa, ca) = a_deg.to_radians().sin_cos();
    let (se, ce) = e_deg.to_radians().sin_cos();
    [ce * sa, se, -ce * ca]
}

/// The environment at one instant: sky, sun and lamp (the lamp's colour is
/// zero while it is off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scene {
    /// Sky and ground.
    pub sky: Sky,
    /// The sun.
    pub sun: Disc,
    /// The lamp.
    pub lamp: Disc,
}

impl Scene {
    /// `L(ω)`.
    #[inline]
    pub fn radiance(&self, dir: [f64; 3]) -> [f64; 3] {
        let (a, b, c) = (self.sky.radiance(dir), self.sun.radiance(dir), self.lamp.radiance(dir));
        [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]]
    }

    /// Reference coefficients (see the module docs).
    pub fn coefficients(&self, order: usize) -> RadianceSh {
        let mut sh = self.sky.coefficients(order);
        for part in [self.sun.coefficients(order), self.lamp.coefficients(order)] {
            for (a, b) in sh.coeffs_mut().iter_mut().zip(part.coeffs()) {
                for c in 0..3 {
                    a[c] += b[c];
                }
            }
        }
        sh
    }
}

/// Parameters of the synthetic sequence. `Default`: 120 frames at 30 fps,
/// sun 2.5° + 1.5° edge at 1000× a sky of ~1, lamp 8° + 10° edge at 20×.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthParams {
    /// Number of frames.
    pub frames: usize,
    /// Frames per second (frame `k` is at `t = k / fps`).
    pub fps: f64,
    /// Sky and ground.
    pub sky: Sky,
    /// Sun flat-top radius, degrees.
    pub sun_radius_deg: f64,
    /// Sun raised-cosine edge width, degrees.
    pub sun_edge_deg: f64,
    /// Sun radiance, RGB.
    pub sun_radiance: [f64; 3],
    /// Lamp flat-top radius, degrees.
    pub lamp_radius_deg: f64,
    /// Lamp edge width, degrees.
    pub lamp_edge_deg: f64,
    /// Lamp radiance while on, RGB.
    pub lamp_radiance: [f64; 3],
    /// Sub-samples per pixel side in [`SynthParams::render`] (`n × n`).
    pub supersample: usize,
}

impl Default for SynthParams {
    fn default() -> Self {
        Self {
            frames: 120,
            fps: 30.0,
            sky: Sky { zenith: [0.25, 0.45, 1.0], horizon: [0.9, 0.95, 1.1], ground: [0.3, 0.24, 0.18], tilt: 0.2, blend: 0.05 },
            sun_radius_deg: 2.5,
            sun_edge_deg: 1.5,
            sun_radiance: [1000.0, 950.0, 850.0],
            lamp_radius_deg: 8.0,
            lamp_edge_deg: 10.0,
            lamp_radiance: [20.0, 9.0, 2.0],
            supersample: 4,
        }
    }
}

impl SynthParams {
    /// Length of the sequence in seconds, `frames / fps`.
    pub fn duration(&self) -> f64 {
        self.frames as f64 / self.fps
    }

    /// Time of frame `k`, seconds.
    pub fn frame_time(&self, k: usize) -> f64 {
        k as f64 / self.fps
    }

    /// Whether the lamp is on at time `t`.
    pub fn lamp_on(&self, t: f64) -> bool {
        let tau = self.tau(t);
        (0.15..0.45).contains(&tau) || (0.6..0.85).contains(&tau)
    }

    fn tau(&self, t: f64) -> f64 {
        let d = self.duration();
        if d > 0.0 {
            (t / d).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// The scene at time `t` (seconds).
    pub fn scene(&self, t: f64) -> Scene {
        let tau = self.tau(t);
        let sun = Disc {
            centre: azimuth_elevation(40.0 + 120.0 * tau, 10.0 + 50.0 * (PI * tau).sin()),
            inner: self.sun_radius_deg.to_radians(),
            outer: (self.sun_radius_deg + self.sun_edge_deg).to_radians(),
            colour: self.sun_radiance,
        };
        let lamp = Disc {
            centre: azimuth_elevation(-120.0 + 80.0 * tau, 15.0 + 10.0 * (3.0 * PI * tau).sin()),
            inner: self.lamp_radius_deg.to_radians(),
            outer: (self.lamp_radius_deg + self.lamp_edge_deg).to_radians(),
            colour: if self.lamp_on(t) { self.lamp_radiance } else { [0.0; 3] },
        };
        Scene { sky: self.sky, sun, lamp }
    }

    /// `L(dir, t)`: radiance towards the world direction `dir` at time `t`.
    pub fn radiance(&self, dir: [f64; 3], t: f64) -> [f64; 3] {
        self.scene(t).radiance(dir)
    }

    /// Renders the environment at time `t` into an image laid out by
    /// `mapping`. Each pixel is the mean of `L` over an `n × n` grid of
    /// sub-pixel points (`n = supersample`, at `(i + (a + ½)/n, j + (b + ½)/n)`):
    /// the pixel's **area** mean, which equals its solid-angle mean for the
    /// mirror ball (constant Jacobian) and differs by the Jacobian's
    /// variation across the pixel elsewhere. Sub-samples outside the mapped
    /// region are skipped; pixels with none inside are black.
    pub fn render(&self, mapping: &dyn Mapping, t: f64) -> HdrImage {
        let scene = self.scene(t);
        let (w, h) = mapping.size();
        let n = self.supersample.max(1);
        let mut img = HdrImage::new(w, h);
        img.pixels.par_chunks_mut(w.max(1)).enumerate().for_each(|(j, row)| {
            for (i, px) in row.iter_mut().enumerate() {
                let mut acc = [0.0f64; 3];
                let mut k = 0usize;
                for b in 0..n {
                    for a in 0..n {
                        let u = i as f64 + (a as f64 + 0.5) / n as f64;
                        let v = j as f64 + (b as f64 + 0.5) / n as f64;
                        if let Some(d) = mapping.direction(u, v) {
                            let l = scene.radiance(d);
                            acc.iter_mut().zip(l).for_each(|(s, l)| *s += l);
                            k += 1;
                        }
                    }
                }
                if k > 0 {
                    *px = acc.map(|s| (s / k as f64) as f32);
                }
            }
        });
        img
    }

    /// Renders frame `k` (at [`frame_time`](Self::frame_time)`(k)`).
    pub fn render_frame(&self, mapping: &dyn Mapping, k: usize) -> HdrImage {
        self.render(mapping, self.frame_time(k))
    }

    /// Reference radiance SH coefficients of the environment at time `t`,
    /// computed from the analytic model (see the module docs), to ~1e-12.
    pub fn reference_coefficients(&self, order: usize, t: f64) -> RadianceSh {
        self.scene(t).coefficients(order)
    }
}
