//! Windowing (per-band attenuation) of SH expansions against ringing.
//!
//! Truncating a sharp signal (a sun, a window) to `n` bands gives the Gibbs
//! phenomenon: oscillations around the feature and negative radiance
//! elsewhere. A window multiplies band `l` by a factor `w_l`, `1 = w_0 >=
//! w_1 >= … >= 0`; since it is the same for every `m`, it is a convolution
//! with a zonal kernel (see [`crate::convolve`]) and commutes with rotation.
//!
//! | window | `w_l` (`l = 0 .. n-1`, `n` = order) | source |
//! |---|---|---|
//! | [`Window::None`] | `1` | |
//! | [`Window::Hanning`] | `(1 + cos(π l / n)) / 2` | Sloan, *Stupid Spherical Harmonics (SH) Tricks*, GDC 2008, §"Windowing" (width `w` = the order) |
//! | [`Window::Lanczos`] | `sinc(π l / n) = sin(π l / n) / (π l / n)` | Lanczos σ-factors; Sloan 2008, same section |
//! | [`Window::Gaussian`] | `exp(−σ² l(l+1) / 2)` | heat kernel on the sphere |
//! | [`Window::Deringing`] | Gaussian with the smallest `σ` that makes the reconstruction non-negative | after Sloan, *Deringing Spherical Harmonics*, SIGGRAPH Asia 2017 Technical Briefs |
//!
//! *Width convention.* Hanning and Lanczos use width `n` = the order (the
//! number of bands), so the first *dropped* band `l = n` would get `w = 0`
//! and the last kept band `l = n-1` keeps a small non-zero weight
//! (`(1 + cos(π (n-1)/n))/2`, 0.25 for `n = 3`, 0.038 for `n = 9`).
//!
//! *Why the heat kernel for the Gaussian?* `Y_lm` are eigenfunctions of the
//! Laplace–Beltrami operator with eigenvalue `−l(l+1)`, so `exp(−t l(l+1))`
//! is diffusion for time `t` — the sphere's Gaussian blur; for small angles it
//! is a Gaussian of standard deviation `σ = sqrt(2t)` radians per tangent
//! axis. The heat kernel is **strictly positive**, so blurring a non-negative
//! function keeps it non-negative; that is what makes [`Window::Deringing`]
//! well posed (below).
//!
//! # Deringing
//!
//! Sloan (2017) chooses, for a given signal, the weakest member of a window
//! family that makes the reconstruction non-negative. We use the heat-kernel
//! family `w_l(σ) = exp(−σ² l(l+1)/2)`, one `σ` for all three channels:
//!
//! * *Monotone, so bisection is exact.* With `f_σ` the windowed
//!   reconstruction, `f_σ2 = H_{(σ2²−σ1²)/2} f_σ1` for `σ2 > σ1`, and the heat
//!   operator `H` maps non-negative functions to non-negative functions. So
//!   `{σ : f_σ >= 0}` is an interval `[σ*, ∞)` and bisection finds `σ*`.
//!   (Hanning/Lanczos families with a variable width have no such guarantee.)
//! * *Existence.* As `σ → ∞`, `f_σ → L00 Y00`, so every channel with a
//!   positive mean (`L00 > 0`) reaches non-negativity at a finite `σ`. A
//!   channel with `L00 <= 0` and non-zero higher bands cannot be made
//!   non-negative by any window; it is ignored when choosing `σ` and
//!   reported in [`Dering::unfixable`].
//! * *One σ for RGB.* Per-channel σ would blur the channels differently and
//!   shift the hue around sharp lights; the maximum of the per-channel σ*
//!   keeps every channel non-negative (monotonicity) with one filter.
//! * *The check.* `f_σ >= 0` is tested on a Gauss–Legendre grid of
//!   `(4n + 8) × (8n + 16)` directions, then every grid-local minimum is
//!   polished by a pattern search on the sphere (step down to `1e-7` rad) and
//!   added to the check set, and the bisection is repeated until the
//!   polished minima are `>= −1e-9 · L00 Y00`. Limits: a negative dip
//!   narrower than the grid spacing (`~π/(4n)`) with no grid-local minimum
//!   near it could be missed; band-limited functions of order `n` vary on a
//!   scale of `π/n`, so this needs pathological coefficients.

use std::f64::consts::PI;
use std::str::FromStr;

use crate::convolve::scale_bands;
use crate::linalg::{dot, normalize, tangent_frame};
use crate::quadrature::gauss_legendre;
use crate::{eval_basis, num_coeffs, RadianceSh, ShError};

/// Default `σ` (radians, ≈ 14.3°) of `gaussian` without a value.
pub const DEFAULT_GAUSSIAN_SIGMA: f64 = 0.25;

/// A per-band window (see the [module docs](self) for each formula).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Window {
    /// No windowing: `w_l = 1`.
    None,
    /// `w_l = (1 + cos(π l / n)) / 2`, `n` = order.
    Hanning,
    /// `w_l = sinc(π l / n)`, `n` = order.
    Lanczos,
    /// Heat kernel `w_l = exp(−σ² l(l+1) / 2)`; `sigma` in radians, finite
    /// and `>= 0` (the [`FromStr`] parser checks this).
    Gaussian {
        /// Angular standard deviation in radians.
        sigma: f64,
    },
    /// The weakest Gaussian that makes the reconstruction non-negative
    /// ([`dering`]); depends on the coefficients.
    Deringing,
}

impl Window {
    /// Per-band factors `w_0 .. w_{order-1}` of the fixed windows; `None` for
    /// [`Window::Deringing`], whose factors depend on the signal (use
    /// [`factors_for`](Self::factors_for)).
    pub fn factors(&self, order: usize) -> Option<Vec<f64>> {
        let n = order as f64;
        let f: Vec<f64> = match *self {
            Window::None => vec![1.0; order],
            Window::Hanning => (0..order).map(|l| 0.5 * (1.0 + (PI * l as f64 / n).cos())).collect(),
            Window::Lanczos => (0..order).map(|l| sinc(PI * l as f64 / n)).collect(),
            Window::Gaussian { sigma } => gaussian_factors(order, sigma),
            Window::Deringing => return None,
        };
        Some(f)
    }

    /// Per-band factors for the signal `sh` (all windows).
    pub fn factors_for(&self, sh: &RadianceSh) -> Vec<f64> {
        match self.factors(sh.order()) {
            Some(f) => f,
            None => gaussian_factors(sh.order(), dering(sh).sigma),
        }
    }

    /// The windowed coefficients `w_l · L_lm`.
    pub fn apply(&self, sh: &RadianceSh) -> RadianceSh {
        let w = self.factors_for(sh);
        RadianceSh::from_vec(scale_bands(sh.coeffs(), |l| w[l])).expect("same length as the input")
    }
}

/// Parses the CLI names `none`, `hanning` (or `hann`), `lanczos`,
/// `gaussian` / `gaussian:S` (`S` = σ in radians, default
/// [`DEFAULT_GAUSSIAN_SIGMA`]) and `dering` (or `deringing`), case-insensitive.
impl FromStr for Window {
    type Err = ShError;
    fn from_str(s: &str) -> Result<Self, ShError> {
        let lower = s.trim().to_ascii_lowercase();
        let (name, arg) = match lower.split_once(':') {
            Some((n, a)) => (n, Some(a)),
            None => (lower.as_str(), None),
        };
        let no_arg = |w: Window| match arg {
            None => Ok(w),
            Some(_) => Err(ShError::UnknownWindow(s.to_string())),
        };
        match name {
            "none" => no_arg(Window::None),
            "hanning" | "hann" => no_arg(Window::Hanning),
            "lanczos" => no_arg(Window::Lanczos),
            "dering" | "deringing" => no_arg(Window::Deringing),
            "gaussian" => {
                let sigma = match arg {
                    None => DEFAULT_GAUSSIAN_SIGMA,
                    Some(a) => a.parse::<f64>().map_err(|_| ShError::InvalidWindowParameter(s.to_string()))?,
                };
                if !(sigma.is_finite() && sigma >= 0.0) {
                    return Err(ShError::InvalidWindowParameter(s.to_string()));
                }
                Ok(Window::Gaussian { sigma })
            }
            _ => Err(ShError::UnknownWindow(s.to_string())),
        }
    }
}

/// `sin(x)/x`, 1 at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        1.0
    } else {
        x.sin() / x
    }
}

/// Heat-kernel factors `exp(−σ² l(l+1)/2)`, `l = 0 .. order`.
pub fn gaussian_factors(order: usize, sigma: f64) -> Vec<f64> {
    (0..order).map(|l| (-0.5 * sigma * sigma * (l * (l + 1)) as f64).exp()).collect()
}

/// Result of [`dering`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dering {
    /// Smallest heat-kernel `σ` (radians) making every fixable channel
    /// non-negative; 0 when the input already is.
    pub sigma: f64,
    /// Channels with `L00 <= 0` that are not non-negative: no window can
    /// fix them, so they did not influence `sigma`.
    pub unfixable: [bool; 3],
}

/// Finds the weakest heat-kernel window that makes the reconstruction of
/// `sh` non-negative (module docs, "Deringing").
pub fn dering(sh: &RadianceSh) -> Dering {
    let order = sh.order();
    let mut out = Dering { sigma: 0.0, unfixable: [false; 3] };
    if order <= 1 {
        out.unfixable = [0, 1, 2].map(|k| sh.coeffs()[0][k] < 0.0);
        return out;
    }
    let grid = grid_band_sums(sh);
    for ch in 0..3 {
        let s = ChannelSearch { sh, ch, grid: &grid };
        let floor = -1e-9 * sh.coeffs()[0][ch].abs() * Y00;
        match s.min_t(floor) {
            Some(t) => out.sigma = out.sigma.max((2.0 * t).sqrt()),
            None => out.unfixable[ch] = true,
        }
    }
    out
}

const Y00: f64 = 0.282_094_791_773_878_14;

/// Per-direction band sums `S_l(p) = Σ_m c_lm Y_lm(p)` on the check grid:
/// `f_t(p) = Σ_l exp(−t l(l+1)) S_l(p)`.
struct BandSums {
    n_theta: usize,
    n_phi: usize,
    order: usize,
    dirs: Vec<[f64; 3]>,
    /// `sums[(p·3 + ch)·order + l]`
    sums: Vec<f64>,
}

fn band_sums_at(sh: &RadianceSh, d: [f64; 3], out: &mut [f64], y: &mut [f64]) {
    let order = sh.order();
    eval_basis(order, d, y);
    for ch in 0..3 {
        for l in 0..order {
            let r = l * l..(l + 1) * (l + 1);
            out[ch * order + l] = sh.coeffs()[r.clone()].iter().zip(&y[r]).map(|(c, y)| c[ch] * y).sum();
        }
    }
}

fn grid_band_sums(sh: &RadianceSh) -> BandSums {
    let order = sh.order();
    let n_theta = 4 * order + 8;
    let n_phi = 2 * n_theta;
    let (zs, _) = gauss_legendre(n_theta);
    let mut dirs = Vec::with_capacity(n_theta * n_phi);
    for z in &zs {
        let r = (1.0 - z * z).sqrt();
        for j in 0..n_phi {
            let (s, c) = ((j as f64 + 0.5) * 2.0 * PI / n_phi as f64).sin_cos();
            dirs.push([r * c, r * s, *z]);
        }
    }
    let mut sums = vec![0.0; dirs.len() * 3 * order];
    let mut y = vec![0.0; num_coeffs(order)];
    for (p, d) in dirs.iter().enumerate() {
        band_sums_at(sh, *d, &mut sums[p * 3 * order..(p + 1) * 3 * order], &mut y);
    }
    BandSums { n_theta, n_phi, order, dirs, sums }
}

/// Search of the smallest diffusion time `t = σ²/2` for one channel.
struct ChannelSearch<'a> {
    sh: &'a RadianceSh,
    ch: usize,
    grid: &'a BandSums,
}

/// Heat-kernel factors `exp(−t l(l+1))` for diffusion time `t`.
fn heat(order: usize, t: f64) -> Vec<f64> {
    (0..order).map(|l| (-t * (l * (l + 1)) as f64).exp()).collect()
}

impl ChannelSearch<'_> {
    /// `f_t` from the band sums of one direction (all channels) and `w = heat(t)`.
    fn eval_sums(&self, sums: &[f64], w: &[f64]) -> f64 {
        let o = self.grid.order;
        sums[self.ch * o..(self.ch + 1) * o].iter().zip(w).map(|(s, w)| s * w).sum()
    }

    /// `f_t` at every grid direction.
    fn grid_values(&self, w: &[f64]) -> Vec<f64> {
        self.grid.sums.chunks_exact(3 * self.grid.order).map(|s| self.eval_sums(s, w)).collect()
    }

    fn eval_dir(&self, d: [f64; 3], w: &[f64], scratch: &mut Scratch) -> f64 {
        band_sums_at(self.sh, d, &mut scratch.sums, &mut scratch.y);
        self.eval_sums(&scratch.sums, w)
    }

    /// Whether `f_t >= 0` on the grid and at the extra (polished) points.
    fn non_negative(&self, t: f64, extra: &[Vec<f64>]) -> bool {
        let w = heat(self.grid.order, t);
        self.grid_values(&w).iter().all(|v| *v >= 0.0) && extra.iter().all(|s| self.eval_sums(s, &w) >= 0.0)
    }

    /// Smallest `t` with `f_t >= 0` on the grid and `>= floor` at the
    /// polished minima; `None` if the channel cannot be made non-negative.
    fn min_t(&self, floor: f64) -> Option<f64> {
        let mut extra: Vec<Vec<f64>> = Vec::new(); // band sums at polished minima
        if self.non_negative(0.0, &extra) && self.polish(0.0, floor, &mut extra) {
            return Some(0.0);
        }
        if self.sh.coeffs()[0][self.ch] <= 0.0 {
            return None;
        }
        let mut lo = 0.0f64;
        let mut hi = 0.0f64;
        for _round in 0..8 {
            // bracket: f_lo < 0 somewhere, f_hi >= 0 on the check set
            hi = (2.0 * lo).max(hi).max(1e-4);
            while !self.non_negative(hi, &extra) {
                lo = hi;
                hi *= 2.0;
                if hi > 1e3 {
                    // exp(−2000) removes every band l >= 1: f = L00 Y00 > 0
                    return Some(hi);
                }
            }
            while hi - lo > 1e-12 * hi {
                let mid = 0.5 * (lo + hi);
                if self.non_negative(mid, &extra) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            if self.polish(hi, floor, &mut extra) {
                return Some(hi);
            }
            lo = hi; // new points are negative at hi: the answer is above it
        }
        // not settled after 8 rounds (not seen in tests): `hi` is
        // non-negative at every point found so far
        Some(hi)
    }

    /// Polishes every grid-local minimum of `f_t` by a pattern search; points
    /// whose polished value is below `floor` are added to `extra`. Returns
    /// whether all polished minima are `>= floor`.
    fn polish(&self, t: f64, floor: f64, extra: &mut Vec<Vec<f64>>) -> bool {
        let (nt, np) = (self.grid.n_theta, self.grid.n_phi);
        let w = heat(self.grid.order, t);
        let vals = self.grid_values(&w);
        let v = |i: usize, j: usize| vals[i * np + j];
        let mut scratch = Scratch::new(self.grid.order);
        let mut found: Vec<([f64; 3], f64)> = Vec::new(); // polished minima below `floor`
        for i in 0..nt {
            for j in 0..np {
                let c = v(i, j);
                let is_min =
                    (i.saturating_sub(1)..=(i + 1).min(nt - 1)).all(|ii| [np - 1, 0, 1].iter().all(|dj| v(ii, (j + dj) % np) >= c));
                if !is_min {
                    continue;
                }
                let (d, val) = self.pattern_search(self.grid.dirs[i * np + j], &w, PI / nt as f64, &mut scratch);
                // symmetric signals have many grid minima converging to one point
                if val < floor && found.iter().all(|(e, _)| dot(*e, d) < (1e-3f64).cos()) {
                    found.push((d, val));
                }
            }
        }
        // the most negative first; a ring of minima adds at most MAX_NEW points per round
        const MAX_NEW: usize = 32;
        found.sort_by(|a, b| a.1.total_cmp(&b.1));
        for (d, _) in found.iter().take(MAX_NEW) {
            band_sums_at(self.sh, *d, &mut scratch.sums, &mut scratch.y);
            extra.push(scratch.sums.clone());
        }
        found.is_empty()
    }

    /// Local minimisation of `f_t` on the sphere from `d` (compass search in
    /// the tangent plane, step halved on failure, stop below 1e-7 rad). A
    /// move must gain more than `1e-13 · |L00 Y00|`, so that rounding noise
    /// along a ring of equal minima (a light on the pole) cannot keep it
    /// walking.
    fn pattern_search(&self, mut d: [f64; 3], w: &[f64], mut step: f64, scratch: &mut Scratch) -> ([f64; 3], f64) {
        let mut best = self.eval_dir(d, w, scratch);
        let gain = 1e-13 * (self.sh.coeffs()[0][self.ch] * Y00).abs();
        while step > 1e-7 {
            let [u, v] = tangent_frame(d);
            let mut moved = false;
            for (a, b) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0), (0.7, 0.7), (-0.7, 0.7), (0.7, -0.7), (-0.7, -0.7)] {
                let c = normalize([0, 1, 2].map(|k| d[k] + step * (a * u[k] + b * v[k])));
                let val = self.eval_dir(c, w, scratch);
                if val < best - gain {
                    best = val;
                    d = c;
                    moved = true;
                    break;
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        (d, best)
    }
}

/// Reusable buffers for evaluating band sums at one direction.
struct Scratch {
    sums: Vec<f64>,
    y: Vec<f64>,
}

impl Scratch {
    fn new(order: usize) -> Self {
        Self { sums: vec![0.0; 3 * order], y: vec![0.0; num_coeffs(order)] }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convolve::zonal_rotated;
    use crate::linalg::normalize;
    use crate::quadrature::gauss_legendre;
    use crate::test_util::fibonacci_sphere;

    const FIXED: [Window; 5] =
        [Window::None, Window::Hanning, Window::Lanczos, Window::Gaussian { sigma: 0.25 }, Window::Gaussian { sigma: 1.0 }];

    /// Minimum of each channel of `sh` over a 20 000-point Fibonacci sphere
    /// (spacing ≈ 0.025 rad), independent of the grid `dering` uses.
    fn dense_min(sh: &RadianceSh) -> [f64; 3] {
        let mut m = [f64::INFINITY; 3];
        for d in fibonacci_sphere(20_000) {
            let v = sh.eval(d);
            for k in 0..3 {
                m[k] = m[k].min(v[k]);
            }
        }
        m
    }

    /// Unit "delta" light in direction `d`: `L_lm = Y_lm(d)` (so `∫ L = 1`).
    fn delta(order: usize, d: [f64; 3]) -> Vec<f64> {
        let mut y = vec![0.0; num_coeffs(order)];
        eval_basis(order, normalize(d), &mut y);
        y
    }

    /// Uniform disk light of angular radius `r` around `d`, radiance 1:
    /// zonal `z_l = 2π ∫_{cos r}^1 Y_l0(t) dt` (exact Gauss–Legendre).
    fn disk(order: usize, d: [f64; 3], r: f64) -> Vec<f64> {
        let (x, w) = gauss_legendre(order + 1);
        let lo = r.cos();
        let mut z = vec![0.0; order];
        let mut y = vec![0.0; num_coeffs(order)];
        for (x, w) in x.iter().zip(&w) {
            let t = lo + (x + 1.0) * 0.5 * (1.0 - lo);
            eval_basis(order, [(1.0 - t * t).sqrt(), 0.0, t], &mut y);
            for l in 0..order {
                z[l] += 2.0 * PI * w * 0.5 * (1.0 - lo) * y[l * (l + 1)];
            }
        }
        zonal_rotated(order, &z, normalize(d))
    }

    fn rgb(r: &[f64], g: &[f64], b: &[f64]) -> RadianceSh {
        RadianceSh::from_vec(r.iter().zip(g).zip(b).map(|((r, g), b)| [*r, *g, *b]).collect()).unwrap()
    }

    #[test]
    fn fixed_factors_start_at_one_and_decrease() {
        for w in FIXED {
            for order in 1..=12 {
                let f = w.factors(order).unwrap();
                assert_eq!(f.len(), order);
                assert!((f[0] - 1.0).abs() < 1e-15, "{w:?}: band 0 must be kept");
                assert!(f.windows(2).all(|p| p[1] <= p[0]), "{w:?} order {order}: {f:?}");
                assert!(f.iter().all(|v| (0.0..=1.0).contains(v)));
                if order > 1 && w != Window::None {
                    assert!(f[order - 1] < 1.0, "{w:?} must attenuate the top band");
                }
            }
        }
        // hand values: Hanning n = 3: (1 + cos(π/3))/2 = 0.75, (1 + cos(2π/3))/2 = 0.25;
        // Lanczos n = 2: sin(π/2)/(π/2) = 2/π; Gaussian σ = 1, l = 1: exp(−1)
        assert_eq!(Window::Hanning.factors(3).unwrap().iter().map(|v| (v * 1e12).round() / 1e12).collect::<Vec<_>>(), [1.0, 0.75, 0.25]);
        assert!((Window::Lanczos.factors(2).unwrap()[1] - 2.0 / PI).abs() < 1e-15);
        assert!((Window::Gaussian { sigma: 1.0 }.factors(2).unwrap()[1] - (-1.0f64).exp()).abs() < 1e-15);
        assert_eq!(Window::Deringing.factors(3), None);
    }

    #[test]
    fn constant_is_unchanged_by_every_window() {
        let mut c = RadianceSh::zeros(5);
        c.coeffs_mut()[0] = [1.0, 2.0, 3.0];
        for w in FIXED.iter().chain([&Window::Deringing]) {
            assert_eq!(w.apply(&c), c, "{w:?}");
        }
    }

    #[test]
    fn parse_names() {
        assert_eq!("none".parse(), Ok(Window::None));
        assert_eq!("Hanning".parse(), Ok(Window::Hanning));
        assert_eq!("hann".parse(), Ok(Window::Hanning));
        assert_eq!("lanczos".parse(), Ok(Window::Lanczos));
        assert_eq!("dering".parse(), Ok(Window::Deringing));
        assert_eq!("gaussian".parse(), Ok(Window::Gaussian { sigma: DEFAULT_GAUSSIAN_SIGMA }));
        assert_eq!("gaussian:0.1".parse(), Ok(Window::Gaussian { sigma: 0.1 }));
        assert!(matches!("gaussian:-1".parse::<Window>(), Err(ShError::InvalidWindowParameter(_))));
        assert!(matches!("gaussian:nan".parse::<Window>(), Err(ShError::InvalidWindowParameter(_))));
        assert!(matches!("gaussian:x".parse::<Window>(), Err(ShError::InvalidWindowParameter(_))));
        assert!(matches!("hanning:3".parse::<Window>(), Err(ShError::UnknownWindow(_))));
        assert!(matches!("box".parse::<Window>(), Err(ShError::UnknownWindow(_))));
    }

    #[test]
    fn dering_makes_sharp_lights_non_negative_and_is_minimal() {
        // Each channel a different sharp light; after deringing every
        // channel is >= −1e-6 on an independent dense grid (dering itself
        // guarantees >= −1e-9 · mean at polished minima, mean = 1/(4π) for
        // the delta). Minimality: 0.95 σ* must leave a visible negative lobe.
        for order in [3, 5, 9] {
            let sh = rgb(&delta(order, [0.0, 0.0, 1.0]), &delta(order, [0.3, -0.8, 0.2]), &disk(order, [1.0, 1.0, 0.0], 0.15));
            let before = dense_min(&sh);
            assert!(before.iter().all(|v| *v < -1e-3), "order {order}: the test lights must ring: {before:?}");
            let d = dering(&sh);
            assert_eq!(d.unfixable, [false; 3]);
            let after = dense_min(&Window::Deringing.apply(&sh));
            assert!(after.iter().all(|v| *v >= -1e-6), "order {order}: {after:?}");
            let weaker = Window::Gaussian { sigma: 0.95 * d.sigma }.apply(&sh);
            assert!(dense_min(&weaker).iter().any(|v| *v < 0.0), "order {order}: σ* = {} is not minimal", d.sigma);
        }
    }

    #[test]
    fn dering_order_2_delta_matches_hand_value() {
        // Order 2 delta along +Z, windowed: f(γ) = (1 + 3 w_1 cos γ)/(4π),
        // non-negative iff w_1 <= 1/3, so the weakest window has
        // w_1 = exp(−σ²) = 1/3 exactly. Bisection stops at 1e-12 relative
        // in t and polishing at 1e-9 · mean: 1e-8.
        let sh = rgb(&delta(2, [0.0, 0.0, 1.0]), &delta(2, [0.0, 0.0, 1.0]), &delta(2, [0.0, 0.0, 1.0]));
        let w = Window::Deringing.factors_for(&sh);
        assert!((w[1] - 1.0 / 3.0).abs() < 1e-8, "w_1 = {}", w[1]);
    }

    #[test]
    fn dering_is_weaker_than_hanning_when_hanning_is_not_needed() {
        // A delta on an ambient term that almost cancels its negative ring:
        // a tiny window suffices, so dering must attenuate every band less
        // than Hanning; an already non-negative signal is left unchanged.
        let order = 5;
        let light = delta(order, [0.0, 0.6, 0.8]);
        let ring = dense_min(&rgb(&light, &light, &light))[0];
        assert!(ring < 0.0);
        let mut mild = light.clone();
        mild[0] += -0.97 * ring / Y00; // ambient lifts the ring to 3 % of its depth
        let mut fine = light.clone();
        fine[0] += -1.05 * ring / Y00; // ambient lifts the ring above 0
        let sh = rgb(&mild, &mild, &fine);
        let d = dering(&sh);
        assert!(d.sigma > 0.0);
        let w = Window::Deringing.factors_for(&sh);
        let h = Window::Hanning.factors(order).unwrap();
        for l in 1..order {
            assert!(w[l] > h[l], "band {l}: dering {} vs Hanning {}", w[l], h[l]);
        }
        assert!(dense_min(&Window::Deringing.apply(&sh)).iter().all(|v| *v >= -1e-6));
        let ok = rgb(&fine, &fine, &fine);
        assert_eq!(dering(&ok).sigma, 0.0);
        assert_eq!(Window::Deringing.apply(&ok), ok);
    }

    #[test]
    fn negative_mean_channel_is_reported_not_fixed() {
        let order = 4;
        let light = delta(order, [1.0, 0.0, 0.0]);
        let neg: Vec<f64> = light.iter().map(|v| -v).collect();
        let sh = rgb(&light, &neg, &light);
        let d = dering(&sh);
        assert_eq!(d.unfixable, [false, true, false]);
        let after = dense_min(&Window::Deringing.apply(&sh));
        assert!(after[0] >= -1e-6 && after[2] >= -1e-6);
    }
}
