//! Offline (whole-sequence) filtering: the zero-phase Gaussian, and any
//! streaming filter run over a stored sequence.

use crate::spec::FilterSpec;
use crate::TemporalError;

/// The Gaussian window is truncated at this many standard deviations
/// (weights beyond are below `exp(−8) ≈ 3.4·10⁻⁴` of the centre weight).
pub const GAUSSIAN_TRUNCATION_SIGMAS: f64 = 4.0;

fn check_sequence<F: AsRef<[[f64; 3]]>>(times: &[f64], frames: &[F]) -> Result<(), TemporalError> {
    if times.len() != frames.len() {
        return Err(TemporalError::ShapeMismatch(format!("{} timestamps for {} frames", times.len(), frames.len())));
    }
    if let Some(first) = frames.first() {
        let n = first.as_ref().len();
        if let Some((i, f)) = frames.iter().enumerate().find(|(_, f)| f.as_ref().len() != n) {
            return Err(TemporalError::ShapeMismatch(format!("frame {i} has {} coefficients, frame 0 has {n}", f.as_ref().len())));
        }
    }
    for i in 1..times.len() {
        if times[i].is_nan() || times[i] <= times[i - 1] {
            return Err(TemporalError::TimesNotIncreasing { index: i, t: times[i], prev: times[i - 1] });
        }
    }
    Ok(())
}

/// Filters a whole sequence with `spec`: the Gaussian zero-phase
/// ([`gaussian_offline`]), every other spec by running its streaming filter
/// over the frames in order (so `filter_offline` agrees with streaming).
///
/// `times` (s) must increase strictly and match `frames` in length; all
/// frames must have the same length.
pub fn filter_offline<F: AsRef<[[f64; 3]]>>(spec: &FilterSpec, times: &[f64], frames: &[F]) -> Result<Vec<Vec<[f64; 3]>>, TemporalError> {
    check_sequence(times, frames)?;
    if let FilterSpec::Gaussian { sigma } = *spec {
        return gaussian_offline(sigma, times, frames);
    }
    let mut f = spec.streaming()?;
    Ok(times.iter().zip(frames).map(|(&t, x)| f.push(t, x.as_ref()).to_vec()).collect())
}

/// Zero-phase Gaussian smoothing of a whole sequence (σ in seconds).
///
/// ```text
/// w_kj = exp(−(t_j − t_k)² / (2σ²))      for |t_j − t_k| ≤ 4σ, else 0
/// y_k  = Σ_j w_kj x_j / Σ_j w_kj
///      = x_k + Σ_j w_kj (x_j − x_k) / Σ_j w_kj     (the form computed)
/// ```
///
/// The kernel is a function of time differences, so irregular frame times
/// are handled (this is the Nadaraya–Watson kernel smoother); being
/// symmetric it has no phase delay — a symmetric pulse stays centred and a
/// linear ramp is reproduced exactly away from the ends on a uniform grid.
/// **Edges**: the window is truncated at the ends of the sequence and the
/// weights renormalised (Σ w = 1), so the output stays an average of real
/// frames; near the ends the window is one-sided and a ramp is biased
/// towards the interior by up to `σ·√(2/π)·slope` at the very first/last frame.
/// The second form makes a constant sequence come out exactly constant.
/// Cost `O(N · window)`.
pub fn gaussian_offline<F: AsRef<[[f64; 3]]>>(sigma: f64, times: &[f64], frames: &[F]) -> Result<Vec<Vec<[f64; 3]>>, TemporalError> {
    if !(sigma.is_finite() && sigma > 0.0) {
        return Err(TemporalError::BadParameter { filter: "gaussian", why: format!("SIGMA must be finite and > 0 s, got {sigma}") });
    }
    check_sequence(times, frames)?;
    // slack so that frames at exactly ±4σ are taken on both sides despite rounding of t
    let reach = GAUSSIAN_TRUNCATION_SIGMAS * sigma * (1.0 + 1e-9);
    let inv2s2 = 1.0 / (2.0 * sigma * sigma);
    let mut out = Vec::with_capacity(frames.len());
    let mut lo = 0usize;
    for (k, &tk) in times.iter().enumerate() {
        while times[lo] < tk - reach {
            lo += 1;
        }
        let xk = frames[k].as_ref();
        let mut acc = vec![[0.0f64; 3]; xk.len()];
        let mut wsum = 0.0;
        for j in lo..times.len() {
            let d = times[j] - tk;
            if d > reach {
                break;
            }
            let w = (-d * d * inv2s2).exp();
            wsum += w;
            if j != k {
                for ((a, xj), xk) in acc.iter_mut().zip(frames[j].as_ref()).zip(xk) {
                    for c in 0..3 {
                        a[c] += w * (xj[c] - xk[c]);
                    }
                }
            }
        }
        for (a, xk) in acc.iter_mut().zip(xk) {
            for c in 0..3 {
                a[c] = xk[c] + a[c] / wsum;
            }
        }
        out.push(acc);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scalar(v: &[Vec<[f64; 3]>]) -> Vec<f64> {
        v.iter().map(|f| f[0][0]).collect()
    }

    #[test]
    fn symmetric_pulse_stays_centred() {
        // Triangle pulse centred at t = 2 s on a 30 fps grid; its centroid and
        // peak must stay at 2 s (zero phase). A causal EMA moves it later.
        let times: Vec<f64> = (0..121).map(|k| k as f64 / 30.0).collect();
        let frames: Vec<Vec<[f64; 3]>> = times.iter().map(|t| vec![[(1.0 - (t - 2.0).abs() / 0.3).max(0.0); 3]]).collect();
        let centroid = |y: &[f64]| y.iter().zip(&times).map(|(v, t)| v * t).sum::<f64>() / y.iter().sum::<f64>();
        let g = scalar(&gaussian_offline(0.2, &times, &frames).unwrap());
        assert!((centroid(&g) - 2.0).abs() < 1e-9, "centroid {}", centroid(&g));
        let peak = g.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap().0;
        assert_eq!(peak, 60);
        for i in 0..=60 {
            assert!((g[60 - i] - g[60 + i]).abs() < 1e-12, "asymmetric at ±{i}");
        }
        let e = scalar(&filter_offline(&FilterSpec::Ema { tau: 0.2 }, &times, &frames).unwrap());
        assert!(centroid(&e) > 2.15, "the causal EMA delays by ~τ: centroid {}", centroid(&e));
    }

    #[test]
    fn interior_ramp_is_exact_and_constant_is_exact() {
        let times: Vec<f64> = (0..200).map(|k| k as f64 / 25.0).collect();
        let ramp: Vec<Vec<[f64; 3]>> = times.iter().map(|t| vec![[3.0 * t - 1.0, 0.5, *t]]).collect();
        let y = gaussian_offline(0.1, &times, &ramp).unwrap();
        let reach = (GAUSSIAN_TRUNCATION_SIGMAS * 0.1 * 25.0).ceil() as usize;
        for k in reach..times.len() - reach {
            for c in 0..3 {
                assert!((y[k][0][c] - ramp[k][0][c]).abs() < 1e-12, "k {k}");
            }
        }
        // edge bias towards the interior, bounded by σ√(2/π)·slope
        assert!(y[0][0][0] > ramp[0][0][0] && y[0][0][0] - ramp[0][0][0] <= 0.1 * (2.0 / std::f64::consts::PI).sqrt() * 3.0);
        let c = vec![vec![[0.1 + 0.2, 7.0, -3.3]]; 500];
        let t: Vec<f64> = (0..500).map(|k| k as f64 * 0.04 + if k % 7 == 0 { 0.01 } else { 0.0 }).collect();
        assert_eq!(gaussian_offline(0.3, &t, &c).unwrap(), c);
    }

    #[test]
    fn offline_streaming_specs_match_streaming_and_errors_are_typed() {
        let times = [0.0, 0.1, 0.25];
        let frames = [vec![[1.0; 3]], vec![[2.0; 3]], vec![[4.0; 3]]];
        let y = filter_offline(&FilterSpec::Linear, &times, &frames).unwrap();
        assert_eq!(scalar(&y), vec![1.0, 1.5, 3.0]);
        assert!(matches!(
            filter_offline(&FilterSpec::None, &[0.0, 0.0], &frames[..2]),
            Err(TemporalError::TimesNotIncreasing { index: 1, .. })
        ));
        assert!(matches!(filter_offline(&FilterSpec::None, &[0.0], &frames[..2]), Err(TemporalError::ShapeMismatch(_))));
        let ragged = [vec![[1.0; 3]], vec![[1.0; 3]; 2]];
        assert!(matches!(gaussian_offline(1.0, &[0.0, 1.0], &ragged), Err(TemporalError::ShapeMismatch(_))));
        assert!(gaussian_offline(0.0, &times, &frames).is_err());
    }
}
