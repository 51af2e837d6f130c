//! Rotation of SH coefficients of any order by the Ivanic–Ruedenberg
//! recursion.
//!
//! # What a rotation does
//!
//! [`ShRotation::new(order, r)`](ShRotation::new) takes a row-major 3×3
//! rotation matrix `r` acting on directions, `v' = r · v`. Applying it to the
//! coefficients of a function `f` gives the coefficients of the **rotated
//! function**
//!
//! ```text
//! g(ω) = f(rᵀ ω)
//! ```
//!
//! i.e. whatever `f` had in direction `v` (a light, a lobe) `g` has in
//! direction `r·v`. (To express `f` in a frame whose axes are the rows of
//! `r` — a change of basis, `world_from_local` inverse — use `rᵀ`.)
//!
//! # Math
//!
//! Each band `l` transforms by an orthogonal `(2l+1)×(2l+1)` matrix `R^l`,
//! `c'_l = R^l c_l`, with `Y_lm(r v) = Σ_m' R^l_{mm'} Y_lm'(v)`. Band 0 is
//! `R^0 = [1]`. Band 1 is `r` itself in the order of the basis,
//! `(Y1-1, Y10, Y11) ∝ (y, z, x)`:
//!
//! ```text
//! R^1_{mm'} = r[p(m)][p(m')],   p(-1) = 1 (y), p(0) = 2 (z), p(1) = 0 (x)
//! ```
//!
//! Higher bands follow from `R^1` and `R^{l-1}` (Ivanic & Ruedenberg,
//! *Rotation Matrices for Real Spherical Harmonics. Direct Determination by
//! Recursion*, J. Phys. Chem. 100(15):6342–6347, 1996, Table 2, eq. 8.1–8.4;
//! with the correction of *Additions and Corrections*, J. Phys. Chem. A
//! 102(45):9099–9100, 1998):
//!
//! ```text
//! R^l_{mn} = u_mn U_mn + v_mn V_mn + w_mn W_mn
//!
//! d = δ_{m0},  D = (l+n)(l-n) if |n| < l, else 2l(2l-1)
//! u = sqrt((l+m)(l-m) / D)
//! v = ½ sqrt((1+d)(l+|m|-1)(l+|m|) / D) (1-2d)
//! w = -½ sqrt((l-|m|-1)(l-|m|) / D) (1-d)
//!
//! P(i,a,b) = R1[i][0] R'[a][b]                               |b| < l
//!          = R1[i][1] R'[a][l-1]  - R1[i][-1] R'[a][-l+1]     b =  l
//!          = R1[i][1] R'[a][-l+1] + R1[i][-1] R'[a][l-1]      b = -l
//!   (R1 = R^1, R' = R^{l-1}, indices centred: -l..l)
//!
//! U = P(0, m, n)
//! V = P(1, 1, n) + P(-1, -1, n)                                          m = 0
//!   = P(1, m-1, n) sqrt(1+δ_{m1}) - P(-1, -m+1, n) (1-δ_{m1})            m > 0
//!   = P(1, m+1, n) (1-δ_{m,-1})  + P(-1, -m-1, n) sqrt(1+δ_{m,-1})       m < 0
//! W = P(1, m+1, n) + P(-1, -m-1, n)                                      m > 0
//!   = P(1, m-1, n) - P(-1, -m+1, n)                                      m < 0
//! ```
//!
//! The `m < 0` line of `V` is the erratum (the 1996 paper has the `sqrt`
//! and `(1-δ)` factors on the wrong terms).
//!
//! *Convention.* Ivanic–Ruedenberg's real harmonics are the ones of this
//! crate's [conventions](crate#conventions): orthonormal, no Condon–Shortley
//! phase, `m < 0` ↔ `sin`, ordered `(y, z, x)` in band 1. Implementations that
//! use the Condon–Shortley phase (google/spherical-harmonics,
//! `sh/spherical_harmonics.cc`, `Rotation::Create`) negate the odd-`m` rows
//! and columns of `R^1`; we use the unsigned permutation above. The tests
//! check every band against re-projection of the rotated function by exact
//! quadrature, so a sign slip in any band would fail them.
//!
//! Cost: building is `O(order³)` (`Σ (2l+1)²` entries, O(1) each); applying
//! is `Σ (2l+1)²` multiply-adds per channel.

use crate::{num_coeffs, order_from_len, ShError, MAX_ORDER};

/// Largest `|rᵀr - I|` entry accepted by [`ShRotation::try_new`]. Loose
/// enough for matrices computed in f32 (`~1e-7` rounding per entry),
/// tight enough that the SH rotation stays orthogonal to `~1e-5`.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-5;

/// Per-band rotation matrices of SH coefficients (see the
/// [module docs](self) for the meaning and the math).
#[derive(Debug, Clone, PartialEq)]
pub struct ShRotation {
    order: usize,
    /// `bands[l]`: row-major `(2l+1)²` matrix `R^l`, index `(m+l, n+l)`.
    bands: Vec<Vec<f64>>,
}

/// Centred view of a band matrix: `at(m, n)` with `-l <= m, n <= l`.
struct Band<'a> {
    l: i64,
    m: &'a [f64],
}

impl Band<'_> {
    #[inline]
    fn at(&self, i: i64, j: i64) -> f64 {
        let w = 2 * self.l + 1;
        self.m[((i + self.l) * w + (j + self.l)) as usize]
    }
}

impl ShRotation {
    /// Builds the rotation of an order-`order` expansion for the rotation
    /// matrix `r` (row-major, `v' = r·v`), which must be orthonormal with
    /// determinant +1 (see [`ORTHONORMAL_TOLERANCE`]).
    pub fn try_new(order: usize, r: [[f64; 3]; 3]) -> Result<Self, ShError> {
        if order == 0 || order > MAX_ORDER {
            return Err(ShError::OrderOutOfRange(order));
        }
        if r.iter().flatten().any(|v| !v.is_finite()) {
            return Err(ShError::NotRotation { max_error: f64::INFINITY, det: f64::NAN });
        }
        let mut max_error = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                let dot: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                let e = if i == j { 1.0 } else { 0.0 };
                max_error = max_error.max((dot - e).abs());
            }
        }
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        if max_error > ORTHONORMAL_TOLERANCE || det < 0.0 {
            return Err(ShError::NotRotation { max_error, det });
        }
        Ok(Self::build(order, r))
    }

    /// [`try_new`](Self::try_new) for matrices known to be rotations.
    /// Panics if `r` is not a rotation or `order` is out of range; use
    /// `try_new` for user-supplied matrices.
    pub fn new(order: usize, r: [[f64; 3]; 3]) -> Self {
        match Self::try_new(order, r) {
            Ok(s) => s,
            Err(e) => panic!("ShRotation::new: {e}"),
        }
    }

    fn build(order: usize, r: [[f64; 3]; 3]) -> Self {
        let mut bands = Vec::with_capacity(order);
        bands.push(vec![1.0]);
        if order > 1 {
            // p(m): axis of band-1 function m (y, z, x)
            let p = [1usize, 2, 0];
            let mut b1 = vec![0.0; 9];
            for i in 0..3 {
                for j in 0..3 {
                    b1[i * 3 + j] = r[p[i]][p[j]];
                }
            }
            bands.push(b1);
        }
        for l in 2..order {
            let next = band_from_previous(l as i64, &bands[1], &bands[l - 1]);
            bands.push(next);
        }
        Self { order, bands }
    }

    /// Order (number of bands) this rotation handles.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The matrix `R^l` of band `l` (row-major, `(2l+1)²` entries, entry
    /// `(m+l, n+l)`).
    pub fn band_matrix(&self, l: usize) -> &[f64] {
        &self.bands[l]
    }

    /// Rotates RGB coefficients in place: coefficients of `f` become those
    /// of `g(ω) = f(rᵀ ω)`. `coeffs.len()` must be `k²` with `k <= order`
    /// (panics otherwise: a caller bug).
    pub fn apply(&self, coeffs: &mut [[f64; 3]]) {
        let k = self.bands_of(coeffs.len());
        let mut tmp = [[0.0f64; 3]; 2 * MAX_ORDER - 1];
        for l in 1..k {
            let w = 2 * l + 1;
            let off = l * l;
            let m = &self.bands[l];
            for (i, t) in tmp[..w].iter_mut().enumerate() {
                let mut acc = [0.0; 3];
                for j in 0..w {
                    let a = m[i * w + j];
                    let c = coeffs[off + j];
                    acc[0] += a * c[0];
                    acc[1] += a * c[1];
                    acc[2] += a * c[2];
                }
                *t = acc;
            }
            coeffs[off..off + w].copy_from_slice(&tmp[..w]);
        }
    }

    /// Rotates one channel of coefficients in place (see [`apply`](Self::apply)).
    pub fn apply_scalar(&self, c: &mut [f64]) {
        let k = self.bands_of(c.len());
        let mut tmp = [0.0f64; 2 * MAX_ORDER - 1];
        for l in 1..k {
            let w = 2 * l + 1;
            let off = l * l;
            let m = &self.bands[l];
            for (i, t) in tmp[..w].iter_mut().enumerate() {
                *t = m[i * w..(i + 1) * w].iter().zip(&c[off..off + w]).map(|(a, b)| a * b).sum();
            }
            c[off..off + w].copy_from_slice(&tmp[..w]);
        }
    }

    /// Rotated copy of radiance coefficients (`g(ω) = f(rᵀ ω)`). Bands
    /// beyond this rotation's order are not allowed: panics if
    /// `sh.order() > self.order()`.
    pub fn rotate(&self, sh: &crate::RadianceSh) -> crate::RadianceSh {
        let mut out = sh.clone();
        self.apply(out.coeffs_mut());
        out
    }

    fn bands_of(&self, len: usize) -> usize {
        let k = order_from_len(len).unwrap_or_else(|e| panic!("ShRotation::apply: {e}"));
        assert!(k <= self.order, "ShRotation of order {} cannot rotate {} coefficients", self.order, num_coeffs(k));
        k
    }
}

/// `R^l` from `R^1` and `R^{l-1}` (module docs, Ivanic & Ruedenberg 1996/98).
fn band_from_previous(l: i64, r1: &[f64], prev: &[f64]) -> Vec<f64> {
    let r1 = Band { l: 1, m: r1 };
    let rp = Band { l: l - 1, m: prev };
    let p = |i: i64, a: i64, b: i64| -> f64 {
        if b == l {
            r1.at(i, 1) * rp.at(a, l - 1) - r1.at(i, -1) * rp.at(a, -l + 1)
        } else if b == -l {
            r1.at(i, 1) * rp.at(a, -l + 1) + r1.at(i, -1) * rp.at(a, l - 1)
        } else {
            r1.at(i, 0) * rp.at(a, b)
        }
    };
    let w = (2 * l + 1) as usize;
    let mut out = vec![0.0; w * w];
    for m in -l..=l {
        for n in -l..=l {
            let d = if m == 0 { 1.0 } else { 0.0 };
            let denom = if n.abs() == l { (2 * l * (2 * l - 1)) as f64 } else { ((l + n) * (l - n)) as f64 };
            let am = m.abs();
            let u = (((l + m) * (l - m)) as f64 / denom).sqrt();
            let v = 0.5 * ((1.0 + d) * ((l + am - 1) * (l + am)) as f64 / denom).sqrt() * (1.0 - 2.0 * d);
            let wc = -0.5 * (((l - am - 1) * (l - am)) as f64 / denom).sqrt() * (1.0 - d);
            let mut val = 0.0;
            if u != 0.0 {
                val += u * p(0, m, n);
            }
            if v != 0.0 {
                let big_v = if m == 0 {
                    p(1, 1, n) + p(-1, -1, n)
                } else if m > 0 {
                    let d1: f64 = if m == 1 { 1.0 } else { 0.0 };
                    p(1, m - 1, n) * (1.0 + d1).sqrt() - p(-1, -m + 1, n) * (1.0 - d1)
                } else {
                    let d1: f64 = if m == -1 { 1.0 } else { 0.0 };
                    p(1, m + 1, n) * (1.0 - d1) + p(-1, -m - 1, n) * (1.0 + d1).sqrt()
                };
                val += v * big_v;
            }
            if wc != 0.0 {
                let big_w = if m > 0 { p(1, m + 1, n) + p(-1, -m - 1, n) } else { p(1, m - 1, n) - p(-1, -m + 1, n) };
                val += wc * big_w;
            }
            out[((m + l) as usize) * w + (n + l) as usize] = val;
        }
    }
    out
}

/// Row-major `a · b` of 3×3 matrices: [`linalg::mat_mul`](crate::linalg::mat_mul).
pub fn mat3_mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    crate::linalg::mat_mul(&a, &b)
}

/// Rotation matrix (row-major, `v' = r·v`) of angle `angle` (radians,
/// right-handed) about `axis`: [`linalg::axis_angle`](crate::linalg::axis_angle) (Rodrigues' formula).
pub fn axis_angle(axis: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    crate::linalg::axis_angle(axis, angle)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quadrature::SphereQuadrature;
    use crate::test_util::{assert_close, project, Rng};
    use crate::RadianceSh;

    use crate::linalg::{mul_vec, transpose};

    #[test]
    fn rotation_equals_reprojection() {
        // g(ω) = f(rᵀω) is band-limited to the same order, so projecting it
        // with the rule exact for degree 2(order-1) gives its coefficients
        // to rounding; 1e-9 leaves ample room for the rounding accumulated
        // by the recursion up to band 7 and by the quadrature sums.
        let mut rng = Rng::new(7);
        for order in [1, 2, 3, 5, 8] {
            let q = SphereQuadrature::for_degree(2 * (order - 1));
            let n = num_coeffs(order);
            for _ in 0..4 {
                let r = rng.rotation();
                let f: Vec<[f64; 3]> = (0..n).map(|_| [rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5]).collect();
                let f = RadianceSh::from_vec(f).unwrap();
                let rot = ShRotation::new(order, r);
                let g = rot.rotate(&f);
                let rt = transpose(&r);
                let proj = project(order, &q, |d| f.eval(mul_vec(&rt, d)));
                assert_close(&proj, g.coeffs(), 1e-9, &format!("order {order}"));
            }
        }
    }

    #[test]
    fn band1_moves_a_lobe_to_r_times_its_axis() {
        // f = Y1 lobe along d: coefficients (d_y, d_z, d_x) in index order.
        // Rotating by 90° about +Z moves +X to +Y.
        let r = axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2);
        let mut c = [0.0, 0.0, 0.0, 1.0]; // lobe along +X
        ShRotation::new(2, r).apply_scalar(&mut c);
        let expect = [0.0, 1.0, 0.0, 0.0]; // lobe along +Y
        for i in 0..4 {
            assert!((c[i] - expect[i]).abs() < 1e-15, "{c:?}");
        }
    }

    #[test]
    fn composition_and_identity() {
        // apply(r2) then apply(r1) == apply(r1·r2); identity leaves the
        // coefficients unchanged. Rounding only: 1e-12.
        let mut rng = Rng::new(11);
        let order = 10;
        let n = num_coeffs(order);
        let c: Vec<f64> = (0..n).map(|_| rng.next() - 0.5).collect();
        let (r1, r2) = (rng.rotation(), rng.rotation());
        let mut a = c.clone();
        ShRotation::new(order, r2).apply_scalar(&mut a);
        ShRotation::new(order, r1).apply_scalar(&mut a);
        let mut b = c.clone();
        ShRotation::new(order, mat3_mul(r1, r2)).apply_scalar(&mut b);
        let mut id = c.clone();
        ShRotation::new(order, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).apply_scalar(&mut id);
        for i in 0..n {
            assert!((a[i] - b[i]).abs() < 1e-12, "coeff {i}: {} vs {}", a[i], b[i]);
            assert!((id[i] - c[i]).abs() < 1e-15);
        }
        // a rotation preserves the per-band energy (orthogonal R^l)
        let mut shorter = c[..num_coeffs(4)].to_vec();
        ShRotation::new(order, r1).apply_scalar(&mut shorter);
        for l in 0..4 {
            let e0: f64 = c[l * l..(l + 1) * (l + 1)].iter().map(|v| v * v).sum();
            let e1: f64 = shorter[l * l..(l + 1) * (l + 1)].iter().map(|v| v * v).sum();
            assert!((e0 - e1).abs() < 1e-13);
        }
    }

    #[test]
    fn invalid_matrices_rejected() {
        let scaled = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(matches!(ShRotation::try_new(3, scaled), Err(ShError::NotRotation { .. })));
        let mirror = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(matches!(ShRotation::try_new(3, mirror), Err(ShError::NotRotation { det, .. }) if det < 0.0));
        let nan = [[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(ShRotation::try_new(3, nan).is_err());
        let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(ShRotation::try_new(0, id), Err(ShError::OrderOutOfRange(0)));
        assert!(ShRotation::try_new(3, id).is_ok());
    }
}
