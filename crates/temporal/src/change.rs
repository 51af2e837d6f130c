//! Skipping re-projection when a frame barely changed.

use crate::TemporalError;

/// Decides from a small thumbnail of each frame whether the frame must be
/// projected again, or the previous coefficients can be reused.
///
/// # Statistic
///
/// The detector keeps the thumbnail `R` of the last *projected* frame (not of
/// the previous frame, so slow drifts accumulate and are caught). For the
/// current thumbnail `T`, with `Ω_c` the exact solid angle of thumbnail cell
/// `c` (given by the caller from the probe mapping at thumbnail size), per
/// channel `k`:
///
/// ```text
/// D_k = Σ_c Ω_c |T_ck − R_ck|        (solid-angle L1 norm of the change, radiance·sr)
/// S   = max_k Σ_c Ω_c |R_ck|          (L1 norm of the reference)
/// r   = max_k D_k / S                 (relative change, reported)
/// ```
///
/// and the frame is re-projected when `r > threshold` (or when
/// `max_skip` frames in a row have been skipped).
///
/// # Error bound of a skip
///
/// Let `ΔL = T − R` be the radiance change as seen at thumbnail resolution
/// and `ΔL_lm = Σ_c Ω_c ΔL_c Y_lm(ω_c)` its projection. By the addition
/// theorem `Σ_m Y_lm(ω)² = (2l+1)/(4π)` for every `ω`, so
/// `|Y_lm(ω)| ≤ √((2l+1)/(4π))` and, with Cauchy–Schwarz over `m`,
///
/// ```text
/// |ΔL_lm,k| ≤ ( Σ_m ΔL_lm,k² )^½ ≤ D_k · √((2l+1)/(4π)) ≤ threshold · S · √((2l+1)/(4π))
/// ```
///
/// For non-negative radiance `S = 2√π · max_k L00,k`, so the reused
/// coefficients are off by at most `threshold · √(2l+1) · max_k L00,k` per
/// coefficient and per band (L2 over `m`), `threshold · L00` for `l = 0`.
/// [`ChangeDetector::band_bound`] returns this number. The bound is tight:
/// a change in one small cell at a pole reaches it for the zonal `Y_l0`.
///
/// **What a thumbnail cannot see.** The full-resolution change differs from
/// the thumbnail's by `Σ_p Ω_p ΔL_p (Y(ω_p) − Y(ω_c(p)))`: changes that
/// cancel inside one cell (a small light moving by less than a cell, of
/// angular size `δ`) escape `D`; for a light of power `P` moving within a
/// cell this term is at most `P · δ · max|∇Y_lm|`. Changes of one sign
/// inside a cell (lights dimming, appearing, exposure) are measured exactly,
/// since box-averaging preserves their L1 norm. Use thumbnails of at least
/// `4·order` cells across, or set `max_skip` to bound staleness.
#[derive(Debug, Clone)]
pub struct ChangeDetector {
    threshold: f64,
    solid_angles: Vec<f64>,
    reference: Vec<[f32; 3]>,
    reference_l1: f64,
    has_reference: bool,
    max_skip: Option<usize>,
    skipped: usize,
}

/// The detector's verdict on one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChangeDecision {
    /// Whether the frame must be projected (its thumbnail became the new reference).
    pub reproject: bool,
    /// `r = max_k D_k / S` against the reference (`+∞` for a change from a black reference).
    pub relative_change: f64,
    /// Frames skipped in a row, including this one when it was skipped.
    pub skipped: usize,
}

impl ChangeDetector {
    /// A detector with relative `threshold` (≥ 0, e.g. `0.01` = 1 %) for
    /// thumbnails whose cells have solid angles `solid_angles` (sr, ≥ 0;
    /// cells outside the mapped region have 0).
    pub fn new(threshold: f64, solid_angles: Vec<f64>) -> Result<Self, TemporalError> {
        if !(threshold.is_finite() && threshold >= 0.0) {
            return Err(TemporalError::BadDetector(format!("threshold must be finite and >= 0, got {threshold}")));
        }
        if solid_angles.is_empty() || solid_angles.iter().any(|w| !(w.is_finite() && *w >= 0.0)) {
            return Err(TemporalError::BadDetector("solid angles must be a non-empty list of finite values >= 0".into()));
        }
        let n = solid_angles.len();
        Ok(Self {
            threshold,
            solid_angles,
            reference: vec![[0.0; 3]; n],
            reference_l1: 0.0,
            has_reference: false,
            max_skip: None,
            skipped: 0,
        })
    }

    /// Forces a re-projection after `n` skipped frames in a row.
    pub fn with_max_skip(mut self, n: usize) -> Self {
        self.max_skip = Some(n);
        self
    }

    /// The relative threshold.
    pub fn threshold(&self) -> f64 {
        self.threshold
    }

    /// Forgets the reference: the next frame is projected.
    pub fn reset(&mut self) {
        self.has_reference = false;
        self.skipped = 0;
    }

    /// Upper bound on the error of any reused coefficient of band `l` (and
    /// on the L2 norm over `m` of the band) while frames are skipped:
    /// `threshold · S · √((2l+1)/(4π))`, with `S` of the current reference.
    pub fn band_bound(&self, l: usize) -> f64 {
        self.threshold * self.reference_l1 * ((2 * l + 1) as f64 / (4.0 * std::f64::consts::PI)).sqrt()
    }

    /// Per-channel `D_k = Σ_c Ω_c |T_ck − R_ck|` of `thumb` against the reference.
    pub fn change_l1(&self, thumb: &[[f32; 3]]) -> [f64; 3] {
        let mut d = [0.0f64; 3];
        for ((t, r), w) in thumb.iter().zip(&self.reference).zip(&self.solid_angles) {
            for k in 0..3 {
                d[k] += w * (t[k] as f64 - r[k] as f64).abs();
            }
        }
        d
    }

    /// Looks at the thumbnail of a new frame; when it returns
    /// `reproject: true` the caller must project this frame (and the
    /// thumbnail becomes the reference). Errors if the thumbnail has the
    /// wrong number of cells.
    pub fn observe(&mut self, thumb: &[[f32; 3]]) -> Result<ChangeDecision, TemporalError> {
        if thumb.len() != self.solid_angles.len() {
            return Err(TemporalError::BadDetector(format!(
                "thumbnail has {} cells, the detector was built for {}",
                thumb.len(),
                self.solid_angles.len()
            )));
        }
        let relative_change = if self.has_reference {
            let d = self.change_l1(thumb).into_iter().fold(0.0f64, f64::max);
            if d == 0.0 {
                0.0
            } else {
                d / self.reference_l1
            }
        } else {
            f64::INFINITY
        };
        let forced = self.max_skip.is_some_and(|n| self.skipped >= n);
        // NaN (from NaN pixels) counts as a change
        let reproject = relative_change.is_nan() || relative_change > self.threshold || forced;
        if reproject {
            self.reference.copy_from_slice(thumb);
            let mut s = [0.0f64; 3];
            for (t, w) in thumb.iter().zip(&self.solid_angles) {
                for k in 0..3 {
                    s[k] += w * (t[k] as f64).abs();
                }
            }
            self.reference_l1 = s.into_iter().fold(0.0, f64::max);
            self.has_reference = true;
            self.skipped = 0;
        } else {
            self.skipped += 1;
        }
        Ok(ChangeDecision { reproject, relative_change, skipped: self.skipped })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const W: usize = 32;
    const H: usize = 16;
    const ORDER: usize = 5;

    /// Lat-long thumbnail cells: centre directions and exact solid angles
    /// `Δλ (cos φ0 − cos φ1)` (zonal axis +Z here; any frame works for the bound).
    fn grid() -> (Vec<[f64; 3]>, Vec<f64>) {
        let mut dirs = Vec::new();
        let mut om = Vec::new();
        for j in 0..H {
            let (p0, p1) = (PI * j as f64 / H as f64, PI * (j + 1) as f64 / H as f64);
            let pc = 0.5 * (p0 + p1);
            for i in 0..W {
                let lam = 2.0 * PI * (i as f64 + 0.5) / W as f64;
                dirs.push([pc.sin() * lam.cos(), pc.sin() * lam.sin(), pc.cos()]);
                om.push(2.0 * PI / W as f64 * (p0.cos() - p1.cos()));
            }
        }
        (dirs, om)
    }

    fn project(dirs: &[[f64; 3]], om: &[f64], img: &[[f32; 3]]) -> Vec<[f64; 3]> {
        let mut out = vec![[0.0; 3]; ORDER * ORDER];
        let mut y = vec![0.0; ORDER * ORDER];
        for ((d, w), p) in dirs.iter().zip(om).zip(img) {
            probelight_sh::eval_basis(ORDER, *d, &mut y);
            for (o, yi) in out.iter_mut().zip(&y) {
                for k in 0..3 {
                    o[k] += p[k] as f64 * yi * w;
                }
            }
        }
        out
    }

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((self.0 >> 40) as f32) / (1u64 << 24) as f32
        }
    }

    #[test]
    fn skipped_frames_respect_the_stated_bound_and_it_is_tight() {
        let (dirs, om) = grid();
        let mut rng = Rng(7);
        let base: Vec<[f32; 3]> = (0..W * H).map(|_| [rng.next() + 0.5, rng.next() + 0.2, rng.next()]).collect();
        let l_ref = project(&dirs, &om, &base);
        let threshold = 0.02;
        let mut det = ChangeDetector::new(threshold, om.clone()).unwrap();
        assert!(det.observe(&base).unwrap().reproject);
        let (mut skips, mut worst) = (0, 0.0f64);
        for trial in 0..200 {
            // random perturbations of random sparsity and size around the threshold
            let amp = 0.002 * (1 + trial % 40) as f32;
            let mut cur = base.clone();
            for (c, p) in cur.iter_mut().enumerate() {
                if (c + trial) % (1 + trial % 9) == 0 {
                    for v in p.iter_mut() {
                        *v = (*v + amp * (rng.next() - 0.5) * 8.0).max(0.0);
                    }
                }
            }
            let mut probe = det.clone();
            let dec = probe.observe(&cur).unwrap();
            let d = det.change_l1(&cur);
            let l_cur = project(&dirs, &om, &cur);
            for l in 0..ORDER {
                let g = ((2 * l + 1) as f64 / (4.0 * PI)).sqrt();
                for k in 0..3 {
                    let band: f64 = (l * l..(l + 1) * (l + 1)).map(|i| (l_cur[i][k] - l_ref[i][k]).powi(2)).sum::<f64>().sqrt();
                    // bound with the measured D_k (always); relative rounding 1e-9
                    assert!(band <= d[k] * g * (1.0 + 1e-9) + 1e-12, "trial {trial} l {l}: {band} > {}", d[k] * g);
                    if !dec.reproject {
                        assert!(band <= det.band_bound(l) * (1.0 + 1e-9), "skipped frame exceeds band_bound");
                        worst = worst.max(band / det.band_bound(l));
                    }
                }
            }
            skips += usize::from(!dec.reproject);
        }
        assert!(skips > 20 && skips < 180, "thresholds exercised both ways: {skips} skips");
        assert!(worst > 0.0);
        // Tightness: a change confined to one polar-cap cell gives |ΔL_l0|
        // within 10 % of D·√((2l+1)/4π) (cell centre at 1/32 of π from the pole).
        let mut cur = base.clone();
        cur[3][0] += 5.0;
        let d = det.change_l1(&cur)[0];
        let l_cur = project(&dirs, &om, &cur);
        for l in 0..ORDER {
            let i = l * (l + 1);
            let ratio = (l_cur[i][0] - l_ref[i][0]).abs() / (d * ((2 * l + 1) as f64 / (4.0 * PI)).sqrt());
            assert!(ratio > 0.9 && ratio <= 1.0 + 1e-9, "l {l}: ratio {ratio}");
        }
    }

    #[test]
    fn compares_against_last_projected_frame_and_honours_max_skip() {
        let (_, om) = grid();
        let mut det = ChangeDetector::new(0.05, om).unwrap().with_max_skip(100);
        let mut frame = vec![[1.0f32; 3]; W * H];
        assert!(det.observe(&frame).unwrap().reproject);
        // a slow drift of 1 %/frame: skipped until the accumulated change passes 5 %
        let mut projected_at = Vec::new();
        for k in 1..=20 {
            for p in frame.iter_mut() {
                *p = [1.0 + 0.01 * k as f32; 3];
            }
            if det.observe(&frame).unwrap().reproject {
                projected_at.push(k);
            }
        }
        assert_eq!(projected_at, vec![6, 12, 18]);
        // frames 19 and 20 were skipped: with max_skip 2 the next one is forced
        let mut det = det.with_max_skip(2);
        let d: Vec<bool> = (0..6).map(|_| det.observe(&frame).unwrap().reproject).collect();
        assert_eq!(d, vec![true, false, false, true, false, false]);
        assert!(det.observe(&frame[1..]).is_err());
        assert!(ChangeDetector::new(-1.0, vec![1.0]).is_err());
        assert!(ChangeDetector::new(0.1, vec![f64::NAN]).is_err());
    }
}
