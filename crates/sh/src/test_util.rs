//! Helpers shared by this crate's tests.

use crate::quadrature::SphereQuadrature;
use crate::rotation::axis_angle;
use crate::{eval_basis, num_coeffs};

/// Panics unless `a` and `b` agree entry-wise within `tol`.
pub fn assert_close(a: &[[f64; 3]], b: &[[f64; 3]], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths differ");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        let err = (0..3).map(|k| (x[k] - y[k]).abs()).fold(0.0, f64::max);
        assert!(err <= tol, "{what}, coefficient {i}: {x:?} vs {y:?} (error {err:e} > {tol:e})");
    }
}

/// `∫ f(ω) Y_i(ω) dω` for all `order²` basis functions, by the rule `q`.
pub fn project(order: usize, q: &SphereQuadrature, mut f: impl FnMut([f64; 3]) -> [f64; 3]) -> Vec<[f64; 3]> {
    let n = num_coeffs(order);
    let mut y = vec![0.0; n];
    let mut out = vec![[0.0; 3]; n];
    for (d, w) in q.iter() {
        let v = f(d);
        eval_basis(order, d, &mut y);
        for (o, yi) in out.iter_mut().zip(&y) {
            for k in 0..3 {
                o[k] += w * v[k] * yi;
            }
        }
    }
    out
}

/// Deterministic pseudo-random numbers in [0, 1) ([`SplitMix64`](crate::SplitMix64)).
pub struct Rng(crate::SplitMix64);
impl Rng {
    /// Generator with the given seed.
    pub fn new(seed: u64) -> Self {
        Self(crate::SplitMix64::new(seed))
    }
    /// Next value in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0.next_f64()
    }
    /// A rotation about a random axis by a uniform random angle in (-π, π).
    pub fn rotation(&mut self) -> [[f64; 3]; 3] {
        let axis = [self.next() - 0.5, self.next() - 0.5, self.next() - 0.5];
        axis_angle(axis, (self.next() * 2.0 - 1.0) * std::f64::consts::PI)
    }
}

/// `n` nearly uniform unit directions on a Fibonacci spiral.
pub fn fibonacci_sphere(n: usize) -> Vec<[f64; 3]> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let (s, c) = (golden * i as f64).sin_cos();
            [r * c, r * s, z]
        })
        .collect()
}
