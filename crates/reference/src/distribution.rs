//! Piecewise-constant distributions over a grid of cells: the discrete
//! part of the environment's importance sampling.
//!
//! A `W × H` grid of non-negative weights `w_ij` is sampled as a marginal
//! over rows and a conditional within the chosen row (pbrt-v4's
//! `PiecewiseConstant2D`, Pharr, Jakob & Humphreys, *Physically Based
//! Rendering*, 4th ed., §A.5; Mitsuba 3's `DiscreteDistribution2D` is the
//! same construction):
//!
//! ```text
//! p(j)     = Σ_i w_ij / Σ w               (row)
//! p(i | j) = w_ij / Σ_i w_ij              (cell in the row)
//! P(i, j)  = p(j) · p(i | j) = w_ij / Σ w
//! ```
//!
//! Two samplers draw from it, each in `O(1)` memory per draw beyond the
//! tables built in one pass (`O(W·H)`):
//!
//! * [`Distribution2D::sample`], the fast path: Walker's **alias method**
//!   (Walker, *An Efficient Method for Generating Discrete Random Variables
//!   with General Distributions*, ACM TOMS 3(3), 1977; built by Vose's
//!   algorithm, *A Linear Algorithm for Generating Random Numbers with a
//!   Given Distribution*, IEEE TSE 17(9), 1991; pbrt-v4's `AliasTable`)
//!   over all `N = W·H` cells at once: `u₀·N = k + f` picks bucket `k`,
//!   which holds cell `k` with probability `q_k` and its alias `a_k`
//!   otherwise, so
//!
//!   ```text
//!   P(c) = (q_c + Σ_{k: a_k = c} (1 − q_k)) / N = w_c / Σ w
//!   ```
//!
//!   one table read per draw, where a search reads `log₂ H + log₂ W`
//!   scattered entries.
//! * [`Distribution2D::sample_by_inversion`], the slow reference: the
//!   marginal and conditional inverted by binary searches in their
//!   cumulative sums (`f64`).
//!
//! Both return the uniform numbers left over by the choice, rescaled to
//! `[0, 1)`, as the position inside the cell, so one 2-D uniform point gives
//! cell and offset (pbrt's `remapped` `u`: for the alias method `f / q_k`
//! or `(f − q_k) / (1 − q_k)` and `u₁`, for the inversion the two
//! searches' remainders). The two map the same `u` to different cells; they
//! draw from the same distribution. What a cell means (which directions,
//! how they are sampled inside it) is the caller's business
//! ([`crate::environment`]).

/// A piecewise-constant distribution over a `width × height` grid (module docs).
#[derive(Debug, Clone)]
pub struct Distribution2D {
    width: usize,
    height: usize,
    /// `width · height` weights, row-major.
    weights: Vec<f64>,
    /// Row cumulative sums `C_j = Σ_{j' < j} rowsum`, `height + 1` values.
    row_cdf: Vec<f64>,
    /// Per row, the cumulative sums within the row, `width + 1` values each.
    cell_cdf: Vec<f64>,
    /// The alias table, one bucket per cell (module docs).
    alias: Vec<AliasBucket>,
}

/// One bucket of the alias table: its own cell with probability `q`, else `alias`.
#[derive(Debug, Clone, Copy)]
struct AliasBucket {
    q: f64,
    alias: u32,
}

/// A cell drawn from a [`Distribution2D`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellSample {
    /// Column.
    pub i: usize,
    /// Row.
    pub j: usize,
    /// Its probability `P(i, j)`.
    pub probability: f64,
    /// Where in the cell, `[0, 1)²` (the rescaled uniform numbers).
    pub offset: [f64; 2],
}

impl Distribution2D {
    /// The distribution of `weights` (row-major, `width · height`, finite
    /// and ≥ 0; anything else counts as 0). `None` when the weights sum to
    /// zero (nothing to sample).
    pub fn new(width: usize, height: usize, weights: Vec<f64>) -> Option<Self> {
        assert_eq!(weights.len(), width * height, "one weight per cell");
        let weights: Vec<f64> = weights.into_iter().map(|w| if w.is_finite() && w > 0.0 { w } else { 0.0 }).collect();
        let mut cell_cdf = Vec::with_capacity((width + 1) * height);
        let mut row_cdf = Vec::with_capacity(height + 1);
        let mut total = 0.0f64;
        row_cdf.push(0.0);
        for row in weights.chunks(width.max(1)) {
            let mut acc = 0.0f64;
            cell_cdf.push(0.0);
            for &w in row {
                acc += w;
                cell_cdf.push(acc);
            }
            total += acc;
            row_cdf.push(total);
        }
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        let alias = alias_table(&weights, total);
        Some(Self { width, height, weights, row_cdf, cell_cdf, alias })
    }

    /// Grid size `(width, height)`.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// `Σ w`.
    pub fn total(&self) -> f64 {
        self.row_cdf[self.height]
    }

    /// `P(i, j) = w_ij / Σ w`.
    pub fn probability(&self, i: usize, j: usize) -> f64 {
        self.weights[j * self.width + i] / self.total()
    }

    /// The cell of the uniform point `u ∈ [0, 1)²` by the alias table
    /// (`u[0]` picks the cell and its offset along the row, `u[1]` is the
    /// offset across it), never one of weight 0.
    #[inline]
    pub fn sample(&self, u: [f64; 2]) -> CellSample {
        let k = self.bucket(u[0]);
        let (cell, offset) = self.resolve(k, self.alias[k], u);
        let w = self.width.max(1);
        let (i, j) = (cell % w, cell / w);
        CellSample { i, j, probability: self.probability(i, j), offset }
    }

    /// [`sample`](Self::sample)'s row-major cell index and offset for each
    /// of `u` into `out` (same length, at most 64 per call): the same
    /// arithmetic, with every bucket read first in a loop of its own, so
    /// that the (cache-missing) reads of a batch overlap instead of
    /// waiting one after another.
    #[inline]
    pub fn sample_cells(&self, u: &[[f64; 2]], out: &mut [(usize, [f64; 2])]) {
        let mut buckets = [AliasBucket { q: 0.0, alias: 0 }; 64];
        let n = u.len().min(64);
        for (b, u) in buckets.iter_mut().zip(&u[..n]) {
            *b = self.alias[self.bucket(u[0])];
        }
        for ((o, b), u) in out.iter_mut().zip(&buckets[..n]).zip(&u[..n]) {
            *o = self.resolve(self.bucket(u[0]), *b, *u);
        }
    }

    /// The alias table's bucket of `u₀`.
    #[inline]
    fn bucket(&self, u0: f64) -> usize {
        let n = self.alias.len();
        ((u0 * n as f64) as usize).min(n - 1)
    }

    /// The cell (row-major) and offset of `u` in bucket `k` holding `b`.
    #[inline]
    fn resolve(&self, k: usize, b: AliasBucket, u: [f64; 2]) -> (usize, [f64; 2]) {
        let f = (u[0] * self.alias.len() as f64 - k as f64).clamp(0.0, 1.0 - f64::EPSILON);
        let (cell, fu) = if f < b.q { (k, f / b.q) } else { (b.alias as usize, (f - b.q) / (1.0 - b.q)) };
        (cell, [fu, u[1]].map(|o| o.clamp(0.0, 1.0 - f64::EPSILON)))
    }

    /// The cell of the uniform point `u ∈ [0, 1)²` by inverting the
    /// cumulative sums (`u[0]` picks the column, `u[1]` the row), never one
    /// of weight 0: the slow reference of [`sample`](Self::sample).
    pub fn sample_by_inversion(&self, u: [f64; 2]) -> CellSample {
        let (j, fv) = invert(&self.row_cdf, u[1]);
        let row = &self.cell_cdf[j * (self.width + 1)..][..self.width + 1];
        let (i, fu) = invert(row, u[0]);
        CellSample { i, j, probability: self.probability(i, j), offset: [fu, fv] }
    }
}

/// Vose's construction of the alias table of `weights` (sum `total > 0`):
/// buckets under their share `1/N` are topped up by one over it, which
/// gives up that much; buckets left at the end hold exactly their share
/// (`q = 1`) up to rounding. A zero weight never keeps its bucket.
fn alias_table(weights: &[f64], total: f64) -> Vec<AliasBucket> {
    let n = weights.len();
    let mut scaled: Vec<f64> = weights.iter().map(|&w| w * n as f64 / total).collect();
    let (mut small, mut large): (Vec<usize>, Vec<usize>) = (0..n).partition(|&k| scaled[k] < 1.0);
    let mut table = vec![AliasBucket { q: 1.0, alias: 0 }; n];
    while let (Some(&s), Some(&l)) = (small.last(), large.last()) {
        small.pop();
        table[s] = AliasBucket { q: scaled[s], alias: l as u32 };
        scaled[l] = (scaled[l] + scaled[s]) - 1.0;
        if scaled[l] < 1.0 {
            large.pop();
            small.push(l);
        }
    }
    // left over (rounding): their own cell whole, unless it weighs nothing
    let heaviest = (0..n).max_by(|&a, &b| weights[a].total_cmp(&weights[b])).unwrap_or(0);
    for k in small.into_iter().chain(large) {
        table[k] = if weights[k] > 0.0 { AliasBucket { q: 1.0, alias: k as u32 } } else { AliasBucket { q: 0.0, alias: heaviest as u32 } };
    }
    table
}

/// The interval `k` of the cumulative sums `cdf` (`cdf[0] = 0`, non-decreasing)
/// holding `u · cdf[n]` and the position within it in `[0, 1)`; an
/// interval of zero width is never chosen.
fn invert(cdf: &[f64], u: f64) -> (usize, f64) {
    let n = cdf.len() - 1;
    let x = u * cdf[n];
    // the first k with cdf[k + 1] > x
    let k = cdf[1..].partition_point(|&c| c <= x).min(n - 1);
    let (lo, hi) = (cdf[k], cdf[k + 1]);
    let f = if hi > lo { ((x - lo) / (hi - lo)).clamp(0.0, 1.0 - f64::EPSILON) } else { 0.0 };
    (k, f)
}

#[cfg(test)]
mod tests {
    use super::*;

    type Sampler = fn(&Distribution2D, [f64; 2]) -> CellSample;

    /// The two samplers of one distribution.
    fn samplers() -> [(&'static str, Sampler); 2] {
        [("alias", Distribution2D::sample), ("inversion", Distribution2D::sample_by_inversion)]
    }

    /// Counts of 4·10⁵ draws in each cell against `N·P`: every cell within
    /// 5 binomial standard deviations, zero-weight cells never drawn; for
    /// both samplers.
    #[test]
    fn draws_follow_the_weights() {
        let (w, h) = (5, 4);
        let weights: Vec<f64> = (0..w * h).map(|k| if k % 7 == 3 { 0.0 } else { 1.0 + (k * k % 11) as f64 }).collect();
        let d = Distribution2D::new(w, h, weights.clone()).unwrap();
        let total: f64 = weights.iter().sum();
        for (name, sample) in samplers() {
            let n = 400_000usize;
            let mut counts = vec![0usize; w * h];
            let mut rng = crate::rng::SampleRng::new(3, 0, 0, 0);
            for _ in 0..n {
                let s = sample(&d, [rng.uniform_f64(), rng.uniform_f64()]);
                assert!((0.0..1.0).contains(&s.offset[0]) && (0.0..1.0).contains(&s.offset[1]));
                assert_eq!(s.probability, d.probability(s.i, s.j));
                counts[s.j * w + s.i] += 1;
            }
            for (k, &c) in counts.iter().enumerate() {
                let p = weights[k] / total;
                let sd = (n as f64 * p * (1.0 - p)).sqrt();
                assert!((c as f64 - n as f64 * p).abs() <= 5.0 * sd + 1e-9, "{name}, cell {k}: {c} vs {}", n as f64 * p);
            }
        }
    }

    /// The alias table's probabilities, summed from its buckets, are the
    /// weights' `w_c / Σ w` to rounding (relative 1e-9), over weights
    /// spanning 12 decades with zeros among them: exact, not statistical.
    #[test]
    fn alias_table_is_exact() {
        let n = 4096;
        let mut rng = crate::rng::SampleRng::new(11, 0, 0, 0);
        let weights: Vec<f64> = (0..n).map(|k| if k % 13 == 0 { 0.0 } else { 10f64.powf(12.0 * rng.uniform_f64() - 6.0) }).collect();
        let d = Distribution2D::new(64, 64, weights.clone()).unwrap();
        let mut p = vec![0.0f64; n];
        for (k, b) in d.alias.iter().enumerate() {
            p[k] += b.q / n as f64;
            p[b.alias as usize] += (1.0 - b.q) / n as f64;
        }
        let total: f64 = weights.iter().sum();
        for k in 0..n {
            let want = weights[k] / total;
            assert!((p[k] - want).abs() <= 1e-9 * want + 1e-15 / n as f64, "cell {k}: {} vs {want}", p[k]);
            if weights[k] == 0.0 {
                assert_eq!(p[k], 0.0, "cell {k} weighs nothing");
            }
        }
    }

    /// The offsets inside a cell are uniform: the mean offset of the draws
    /// of one cell is ½ within 5 standard errors, for both samplers.
    #[test]
    fn offsets_are_uniform() {
        let d = Distribution2D::new(2, 2, vec![1.0, 3.0, 0.5, 2.0]).unwrap();
        for (name, sample) in samplers() {
            let mut rng = crate::rng::SampleRng::new(9, 0, 0, 0);
            let (mut s, mut n) = ([0.0f64; 2], 0usize);
            for _ in 0..100_000 {
                let c = sample(&d, [rng.uniform_f64(), rng.uniform_f64()]);
                if (c.i, c.j) == (1, 0) {
                    s[0] += c.offset[0];
                    s[1] += c.offset[1];
                    n += 1;
                }
            }
            for v in s {
                assert!((v / n as f64 - 0.5).abs() < 5.0 * 0.2887 / (n as f64).sqrt(), "{name}");
            }
        }
    }

    #[test]
    fn nothing_to_sample() {
        assert!(Distribution2D::new(3, 2, vec![0.0; 6]).is_none());
        assert!(Distribution2D::new(2, 1, vec![f64::NAN, -1.0]).is_none());
        let d = Distribution2D::new(2, 1, vec![f64::INFINITY, 2.0]).unwrap();
        for (name, sample) in samplers() {
            assert_eq!(sample(&d, [0.0, 0.0]).i, 1, "{name}");
            // the ends of [0, 1) stay inside the grid
            assert_eq!((sample(&d, [1.0 - 1e-17, 1.0 - 1e-17]).i, sample(&d, [0.999_999, 0.5]).j), (1, 0), "{name}");
        }
    }
}
