//! Streaming (causal) filters: [`Passthrough`], [`Linear`], [`Ema`], [`OneEuro`].

use std::f64::consts::PI;

use crate::TemporalError;

/// A causal filter over a stream of coefficient vectors with timestamps.
///
/// * `t` is in seconds and should increase from frame to frame; the interval
///   may vary. A timestamp that does not increase (`t <= t_prev`, a seek
///   backwards, or NaN) restarts the filter at this frame, as does a vector
///   whose length differs from the previous one — user input never panics.
/// * The first frame after construction or [`reset`](Self::reset) is passed
///   through unchanged.
/// * The returned slice has the length of `x` and stays valid until the next
///   call. Buffers are allocated on the first frame only (and when the
///   length changes), never per frame.
pub trait TemporalFilter: Send {
    /// Feeds frame `x` taken at time `t` (s); returns the filtered frame.
    fn push(&mut self, t: f64, x: &[[f64; 3]]) -> &[[f64; 3]];
    /// Forgets all history (the next frame passes through).
    fn reset(&mut self);
}

/// Time and output state shared by the filters.
#[derive(Debug, Clone, Default)]
struct Track {
    t: Option<f64>,
    y: Vec<[f64; 3]>,
}

impl Track {
    /// `Some(dt > 0)` when the stream continues; otherwise restarts the track
    /// at `(t, x)` (output = `x`) and returns `None`.
    fn advance(&mut self, t: f64, x: &[[f64; 3]]) -> Option<f64> {
        let cont = match self.t {
            Some(tp) if t > tp && x.len() == self.y.len() => Some(t - tp),
            _ => None,
        };
        if cont.is_none() {
            self.y.clear();
            self.y.extend_from_slice(x);
        }
        self.t = if t.is_nan() { None } else { Some(t) };
        cont
    }
    fn reset(&mut self) {
        self.t = None;
        self.y.clear();
    }
}

/// `y += α (x − y)` element-wise. When `y == x` the result is exactly `x`,
/// so a constant input never drifts.
#[inline]
fn blend(y: &mut [[f64; 3]], x: &[[f64; 3]], alpha: f64) {
    for (yi, xi) in y.iter_mut().zip(x) {
        for k in 0..3 {
            yi[k] += alpha * (xi[k] - yi[k]);
        }
    }
}

/// No filtering: output = input.
#[derive(Debug, Clone, Default)]
pub struct Passthrough {
    y: Vec<[f64; 3]>,
}

impl Passthrough {
    /// A passthrough filter.
    pub fn new() -> Self {
        Self::default()
    }
}

impl TemporalFilter for Passthrough {
    fn push(&mut self, _t: f64, x: &[[f64; 3]]) -> &[[f64; 3]] {
        self.y.clear();
        self.y.extend_from_slice(x);
        &self.y
    }
    fn reset(&mut self) {
        self.y.clear();
    }
}

/// Hajisharif's (2012) linear interpolation between successive lighting estimates.
///
/// ```text
/// y_0 = x_0,    y_k = ½ (x_{k−1} + x_k)
/// ```
///
/// i.e. the piecewise-linear interpolant of the estimates evaluated half way
/// between frames `k−1` and `k`: a two-tap box FIR filter. Its frequency
/// response is `cos(π f Δt)` (zero at the Nyquist frequency, so frame-to-frame
/// flicker `+a, −a, +a, …` is removed exactly) and its delay is half a frame
/// interval. It is the smallest smoothing there is; for more use [`Ema`] or
/// [`OneEuro`].
#[derive(Debug, Clone, Default)]
pub struct Linear {
    track: Track,
    prev: Vec<[f64; 3]>,
}

impl Linear {
    /// A linear (two-frame mean) filter.
    pub fn new() -> Self {
        Self::default()
    }
}

impl TemporalFilter for Linear {
    fn push(&mut self, t: f64, x: &[[f64; 3]]) -> &[[f64; 3]] {
        if self.track.advance(t, x).is_some() {
            for ((yi, pi), xi) in self.track.y.iter_mut().zip(&self.prev).zip(x) {
                for k in 0..3 {
                    yi[k] = 0.5 * (pi[k] + xi[k]);
                }
            }
        }
        self.prev.clear();
        self.prev.extend_from_slice(x);
        &self.track.y
    }
    fn reset(&mut self) {
        self.track.reset();
        self.prev.clear();
    }
}

/// Frame-rate independent exponential smoothing with time constant `τ` (s).
///
/// ```text
/// y_k = y_{k−1} + α_k (x_k − y_{k−1}),    α_k = 1 − exp(−(t_k − t_{k−1}) / τ)
/// ```
///
/// This is the exact solution of the first-order low-pass
/// `τ dy/dt = x − y` when the input holds the value `x_k` over
/// `(t_{k−1}, t_k]`, so the response depends only on elapsed time, not on
/// the frame rate: after a step, the output covers `1 − e^{−T/τ}` of it after
/// `T` seconds at any fps (cut-off frequency `1/(2πτ)` Hz). A fixed `α`
/// per frame, by contrast, would smooth twice as hard at 60 fps as at 30.
#[derive(Debug, Clone)]
pub struct Ema {
    tau: f64,
    track: Track,
}

impl Ema {
    /// An EMA with time constant `tau` seconds (finite, > 0).
    pub fn new(tau: f64) -> Result<Self, TemporalError> {
        if !(tau.is_finite() && tau > 0.0) {
            return Err(TemporalError::BadParameter { filter: "ema", why: format!("time constant must be finite and > 0 s, got {tau}") });
        }
        Ok(Self { tau, track: Track::default() })
    }
    /// The time constant (s).
    pub fn tau(&self) -> f64 {
        self.tau
    }
}

impl TemporalFilter for Ema {
    fn push(&mut self, t: f64, x: &[[f64; 3]]) -> &[[f64; 3]] {
        if let Some(dt) = self.track.advance(t, x) {
            let alpha = -(-dt / self.tau).exp_m1();
            blend(&mut self.track.y, x, alpha);
        }
        &self.track.y
    }
    fn reset(&mut self) {
        self.track.reset();
    }
}

/// The One-Euro filter (Casiez, Roussel & Vogel, *1€ Filter: A Simple
/// Speed-based Low-pass Filter for Noisy Input in Interactive Systems*,
/// CHI 2012): an exponential smoother whose cut-off rises with the speed of
/// the signal — smooth when the lighting is still, little lag when it moves.
///
/// Per frame, with `dt = t_k − t_{k−1}` and `a(f) = 1 − exp(−2π f dt)`:
///
/// ```text
/// d_k   = (x_k − y_{k−1}) / dt                  derivative (vector)
/// ḋ_k   = ḋ_{k−1} + a(d_cutoff) (d_k − ḋ_{k−1})  smoothed derivative
/// s_k   = ‖ḋ_k‖₂ / ‖y_{k−1}‖₂                   relative speed (1/s)
/// f_c   = min_cutoff + β s_k                    cut-off (Hz)
/// y_k   = y_{k−1} + a(f_c) (x_k − y_{k−1})
/// ```
///
/// Choices, and why:
/// * **One cut-off for the whole vector**, driven by the speed of the whole
///   coefficient vector (all coefficients and channels in one L2 norm — by
///   Parseval this is the L2 norm over the sphere of `∂L/∂t`). Per-coefficient
///   cut-offs would let the coefficients of one moving light lag by different
///   amounts, distorting its shape while it moves.
/// * **Relative speed** (`‖ḋ‖ / ‖y‖`, in 1/s): exposure-independent, so
///   `β` means the same for a dim interior and a sunny sky. `β = 1`: the
///   cut-off rises by 1 Hz per 100 %/s of change.
/// * **`a(f) = 1 − exp(−2π f dt)`** instead of the paper's
///   `1 / (1 + 1/(2π f dt))`: both agree to first order in `f dt`; the
///   exponential form is exact for a held input (see [`Ema`]), so with
///   `β = 0` this filter *is* the EMA with `τ = 1/(2π min_cutoff)` at any
///   frame rate.
#[derive(Debug, Clone)]
pub struct OneEuro {
    min_cutoff: f64,
    beta: f64,
    d_cutoff: f64,
    track: Track,
    deriv: Vec<[f64; 3]>,
}

impl OneEuro {
    /// A One-Euro filter: `min_cutoff` (Hz, > 0), `beta` (≥ 0), `d_cutoff`
    /// (Hz, > 0, the paper's default 1 Hz).
    pub fn new(min_cutoff: f64, beta: f64, d_cutoff: f64) -> Result<Self, TemporalError> {
        let bad = |why: String| Err(TemporalError::BadParameter { filter: "one-euro", why });
        if !(min_cutoff.is_finite() && min_cutoff > 0.0) {
            return bad(format!("MINCUTOFF must be finite and > 0 Hz, got {min_cutoff}"));
        }
        if !(beta.is_finite() && beta >= 0.0) {
            return bad(format!("BETA must be finite and >= 0, got {beta}"));
        }
        if !(d_cutoff.is_finite() && d_cutoff > 0.0) {
            return bad(format!("derivative cut-off must be finite and > 0 Hz, got {d_cutoff}"));
        }
        Ok(Self { min_cutoff, beta, d_cutoff, track: Track::default(), deriv: Vec::new() })
    }

    /// The cut-off (Hz) used for the last frame's update given relative speed `s`.
    fn cutoff(&self, speed: f64) -> f64 {
        if self.beta == 0.0 {
            self.min_cutoff
        } else {
            self.min_cutoff + self.beta * speed
        }
    }
}

#[inline]
fn smoothing(cutoff_hz: f64, dt: f64) -> f64 {
    -(-2.0 * PI * cutoff_hz * dt).exp_m1()
}

impl TemporalFilter for OneEuro {
    fn push(&mut self, t: f64, x: &[[f64; 3]]) -> &[[f64; 3]] {
        let Some(dt) = self.track.advance(t, x) else {
            self.deriv.clear();
            self.deriv.resize(x.len(), [0.0; 3]);
            return &self.track.y;
        };
        let ad = smoothing(self.d_cutoff, dt);
        let (mut dn2, mut yn2) = (0.0f64, 0.0f64);
        for ((di, yi), xi) in self.deriv.iter_mut().zip(&self.track.y).zip(x) {
            for k in 0..3 {
                let d = (xi[k] - yi[k]) / dt;
                di[k] += ad * (d - di[k]);
                dn2 += di[k] * di[k];
                yn2 += yi[k] * yi[k];
            }
        }
        let speed = if dn2 == 0.0 { 0.0 } else { (dn2 / yn2).sqrt() }; // +inf when y = 0: follow at once
        let alpha = smoothing(self.cutoff(speed), dt);
        blend(&mut self.track.y, x, alpha);
        &self.track.y
    }
    fn reset(&mut self) {
        self.track.reset();
        self.deriv.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs `f` on a scalar signal sampled at `times`, returning outputs.
    pub(crate) fn run(f: &mut dyn TemporalFilter, times: &[f64], x: impl Fn(f64) -> f64) -> Vec<f64> {
        times.iter().map(|&t| f.push(t, &[[x(t); 3]])[0][0]).collect()
    }

    fn frames(fps: f64, seconds: f64) -> Vec<f64> {
        (0..=(fps * seconds).round() as usize).map(|k| k as f64 / fps).collect()
    }

    #[test]
    fn ema_step_reaches_one_minus_inv_e_after_tau_at_any_fps() {
        // Step from 0 (frame 0) to 1 (frames >= 1). With the held-input
        // model the output is 1 − exp(−t/τ) exactly; τ = 0.2 s is a whole
        // number of frames at 25, 30 and 60 fps. Tolerance: rounding of a
        // few dozen multiply-adds.
        let tau = 0.2;
        for fps in [25.0, 30.0, 60.0] {
            let times = frames(fps, 1.0);
            let mut f = Ema::new(tau).unwrap();
            let y = run(&mut f, &times, |t| if t > 0.0 { 1.0 } else { 0.0 });
            let k = (tau * fps).round() as usize;
            assert!((y[k] - (1.0 - (-1.0f64).exp())).abs() < 1e-12, "fps {fps}: y(τ) = {}", y[k]);
            for (t, yk) in times.iter().zip(&y) {
                assert!((yk - (1.0 - (-t / tau).exp())).abs() < 1e-12, "fps {fps}, t {t}");
            }
        }
    }

    #[test]
    fn ema_is_frame_rate_independent_with_jittered_intervals() {
        // A smooth input sampled at irregular times vs at 240 fps: the
        // outputs agree at common times to O(dt) of the input's change
        // (the held-input model is first-order in the sample interval).
        let tau = 0.3;
        let x = |t: f64| (3.0 * t).sin() + 2.0;
        let fine = frames(240.0, 2.0);
        let mut jitter = vec![0.0];
        let mut s = 12345u64;
        while *jitter.last().unwrap() < 2.0 {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let u = (s >> 11) as f64 / (1u64 << 53) as f64;
            jitter.push(jitter.last().unwrap() + 1.0 / 240.0 * (1.0 + (u * 4.0).floor()));
        }
        let yf = run(&mut Ema::new(tau).unwrap(), &fine, x);
        let yj = run(&mut Ema::new(tau).unwrap(), &jitter, x);
        for (tj, y) in jitter.iter().zip(&yj) {
            let k = (tj * 240.0).round() as usize;
            if k < yf.len() {
                assert!((y - yf[k]).abs() < 0.02, "t {tj}: {y} vs {}", yf[k]);
            }
        }
    }

    #[test]
    fn constant_input_never_drifts() {
        let c = [[1.234567890123, -0.5, 1e-3], [42.0, 0.0, 7.7]];
        let filters: Vec<Box<dyn TemporalFilter>> = vec![
            Box::new(Passthrough::new()),
            Box::new(Linear::new()),
            Box::new(Ema::new(0.37).unwrap()),
            Box::new(OneEuro::new(1.0, 1.0, 1.0).unwrap()),
        ];
        for mut f in filters {
            for k in 0..5000 {
                let t = k as f64 / 29.97 + if k % 3 == 0 { 1e-3 } else { 0.0 };
                assert_eq!(f.push(t, &c), &c[..], "frame {k}");
            }
        }
    }

    #[test]
    fn linear_is_two_frame_mean_and_kills_nyquist_flicker() {
        let times = frames(30.0, 1.0);
        let y = run(&mut Linear::new(), &times, |t| {
            let k = (t * 30.0).round() as i64;
            5.0 + if k % 2 == 0 { 1.0 } else { -1.0 }
        });
        assert_eq!(y[0], 6.0);
        for v in &y[1..] {
            assert_eq!(*v, 5.0);
        }
    }

    #[test]
    fn one_euro_with_zero_beta_is_the_ema() {
        let fc = 1.5;
        let times = frames(60.0, 1.0);
        let x = |t: f64| if t > 0.3 { 4.0 } else { 1.0 } + (17.0 * t).sin();
        let a = run(&mut OneEuro::new(fc, 0.0, 1.0).unwrap(), &times, x);
        let b = run(&mut Ema::new(1.0 / (2.0 * PI * fc)).unwrap(), &times, x);
        for (p, q) in a.iter().zip(&b) {
            assert!((p - q).abs() < 1e-12);
        }
    }

    /// Steady-state lag (s) of a filter on a ramp `1 + r t`: (x − y)/r at the end.
    fn ramp_lag(f: &mut dyn TemporalFilter, r: f64) -> f64 {
        let times = frames(30.0, 4.0);
        let y = run(f, &times, |t| 1.0 + r * t);
        let t = *times.last().unwrap();
        (1.0 + r * t - y.last().unwrap()) / r
    }

    /// Standard deviation of the output for a constant plus white noise.
    fn noise_std(f: &mut dyn TemporalFilter) -> f64 {
        let times = frames(30.0, 20.0);
        let mut s = 99u64;
        let mut noise = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let y: Vec<f64> = times.iter().map(|&t| f.push(t, &[[1.0 + 0.02 * noise(); 3]])[0][0]).collect();
        let tail = &y[60..];
        let m = tail.iter().sum::<f64>() / tail.len() as f64;
        (tail.iter().map(|v| (v - m).powi(2)).sum::<f64>() / tail.len() as f64).sqrt()
    }

    #[test]
    fn one_euro_lags_less_on_ramps_and_smooths_more_when_still() {
        // The EMA with the One-Euro's still-state cut-off has the same noise
        // but lags τ = 1/(2π f_min) on a ramp; One-Euro must lag much less.
        let (fmin, beta) = (0.5, 2.0);
        let tau_same_still = 1.0 / (2.0 * PI * fmin);
        let lag_ema = ramp_lag(&mut Ema::new(tau_same_still).unwrap(), 2.0);
        let lag_1e = ramp_lag(&mut OneEuro::new(fmin, beta, 1.0).unwrap(), 2.0);
        assert!((lag_ema - tau_same_still).abs() < 0.02, "EMA ramp lag {lag_ema} vs τ {tau_same_still}");
        assert!(lag_1e < 0.5 * lag_ema, "One-Euro lag {lag_1e} vs EMA {lag_ema}");
        // An EMA tuned to One-Euro's ramp lag (τ = lag) is noisier when still.
        let sd_ema_fast = noise_std(&mut Ema::new(lag_1e).unwrap());
        let sd_1e = noise_std(&mut OneEuro::new(fmin, beta, 1.0).unwrap());
        assert!(sd_1e < 0.8 * sd_ema_fast, "still noise: One-Euro {sd_1e} vs EMA(τ = {lag_1e}) {sd_ema_fast}");
    }

    #[test]
    fn restarts_on_time_going_back_or_length_change() {
        let mut f = Ema::new(1.0).unwrap();
        f.push(0.0, &[[0.0; 3]]);
        assert!(f.push(0.1, &[[1.0; 3]])[0][0] < 0.2);
        assert_eq!(f.push(0.05, &[[1.0; 3]]), &[[1.0; 3]]); // time went back: restart
        assert_eq!(f.push(0.1, &[[2.0; 3], [3.0; 3]]), &[[2.0; 3], [3.0; 3]]); // new length
        assert_eq!(f.push(f64::NAN, &[[5.0; 3], [5.0; 3]]), &[[5.0; 3], [5.0; 3]]);
        f.reset();
        assert_eq!(f.push(9.0, &[[7.0; 3]]), &[[7.0; 3]]);
    }
}
