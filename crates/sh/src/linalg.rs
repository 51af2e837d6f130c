//! The workspace's one small vector/matrix module: 3-vectors as `[f64; 3]`
//! (and `[f32; 3]` in [`linalg::f32`](mod@f32) for the renderer), 3×3 matrices as [`Mat3`].
//!
//! # Majorness
//!
//! [`Mat3`] is **row-major**: `m[r][c]` is the entry in row `r`, column `c`,
//! and matrices act on **column vectors** from the left:
//!
//! ```text
//! mul_vec(m, v)[r] = Σ_c m[r][c] · v[c]          (v' = M·v)
//! mat_mul(a, b)[r][c] = Σ_k a[r][k] · b[k][c]     (apply b first, then a)
//! ```
//!
//! A transform is named destination-from-source (`world_from_probe`, pbrt-v4's
//! `renderFromLight`), so `mat_mul(&world_from_probe, &probe_from_local)` is
//! `world_from_local`. The columns of `world_from_probe` are the probe axes
//! written in world coordinates ([`from_cols`]); its rows are the world axes
//! in probe coordinates ([`from_rows`]).
//!
//! # Why row-major?
//!
//! A nested Rust array literal `[[a, b, c], [d, e, f], [g, h, i]]` then reads
//! as the matrix is written on paper, and every caller in the workspace
//! (rotations of SH coefficients, probe frames, the projectors) writes its
//! matrices that way. WGSL's `mat3x3<f32>` is **column-major** and pads each
//! column to a `vec4`; the GPU crate converts at the edge with
//! [`to_cols_f32_padded`] (for a `mat3x3`) or [`to_rows_f32_padded`] (for an
//! `array<vec4<f32>, 3>` of rows, which is what `mapping.wgsl` uses), never by
//! reinterpreting the array.

/// A 3×3 matrix, **row-major**: `m[row][col]`, applied to column vectors
/// (`v' = M·v`, see [`mul_vec`]). See the [module docs](self) for why.
pub type Mat3 = [[f64; 3]; 3];

/// The identity matrix.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

macro_rules! vec_fns {
    ($t:ty) => {
        /// `a · b = Σ_i a_i b_i`.
        #[inline]
        pub fn dot(a: [$t; 3], b: [$t; 3]) -> $t {
            a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
        }

        /// `a × b` (right-handed: `x × y = z`).
        #[inline]
        pub fn cross(a: [$t; 3], b: [$t; 3]) -> [$t; 3] {
            [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        }

        /// `a + b`.
        #[inline]
        pub fn add(a: [$t; 3], b: [$t; 3]) -> [$t; 3] {
            [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
        }

        /// `a − b`.
        #[inline]
        pub fn sub(a: [$t; 3], b: [$t; 3]) -> [$t; 3] {
            [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
        }

        /// `s · a`.
        #[inline]
        pub fn scale(a: [$t; 3], s: $t) -> [$t; 3] {
            [a[0] * s, a[1] * s, a[2] * s]
        }

        /// Euclidean length `|a| = √(a · a)`.
        #[inline]
        pub fn length(a: [$t; 3]) -> $t {
            dot(a, a).sqrt()
        }

        /// `a / |a|`. A zero or non-finite `a` gives non-finite components
        /// (NaN/∞): use [`try_normalize`] where that can happen.
        #[inline]
        pub fn normalize(a: [$t; 3]) -> [$t; 3] {
            let l = length(a);
            [a[0] / l, a[1] / l, a[2] / l]
        }

        /// `a / |a|`, or `None` when `|a|` is zero or not finite.
        #[inline]
        pub fn try_normalize(a: [$t; 3]) -> Option<[$t; 3]> {
            let l = length(a);
            (l > 0.0 && l.is_finite()).then(|| [a[0] / l, a[1] / l, a[2] / l])
        }
    };
}

vec_fns!(f64);

/// The same vector functions on `[f32; 3]` (the renderer's vertex and pixel
/// math). Matrices stay `f64` ([`Mat3`]); convert at the edge.
pub mod f32 {
    vec_fns!(f32);
}

/// `M·v`: `Σ_c m[r][c] · v[c]` for each row `r`.
#[inline]
pub fn mul_vec(m: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

/// `Mᵀ·v`: `Σ_r m[r][c] · v[r]` for each column `c` (the inverse of an
/// orthonormal `M`, e.g. `probe_from_world · v` from `world_from_probe`).
#[inline]
pub fn mul_transpose_vec(m: &Mat3, v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// The product `a·b`: `(a·b)[r][c] = Σ_k a[r][k] · b[k][c]` (apply `b`
/// first, then `a`, to column vectors).
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|r| std::array::from_fn(|c| a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c]))
}

/// `Mᵀ`: `t[r][c] = m[c][r]`.
#[inline]
pub fn transpose(m: &Mat3) -> Mat3 {
    std::array::from_fn(|r| std::array::from_fn(|c| m[c][r]))
}

/// The determinant (cofactor expansion along row 0).
pub fn det(m: &Mat3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The matrix whose rows are `rows` (the identity function on the storage,
/// spelled out so call sites say which they mean).
#[inline]
pub fn from_rows(rows: [[f64; 3]; 3]) -> Mat3 {
    rows
}

/// The matrix whose columns are `cols`: `m[r][c] = cols[c][r]`. With the
/// columns the images of the basis vectors, `mul_vec(from_cols([a, b, c]),
/// e_x) = a`.
#[inline]
pub fn from_cols(cols: [[f64; 3]; 3]) -> Mat3 {
    transpose(&cols)
}

/// The columns of `m`: `to_cols(m)[c][r] = m[r][c]`.
#[inline]
pub fn to_cols(m: &Mat3) -> [[f64; 3]; 3] {
    transpose(m)
}

/// The rows of `m` as `f32`, each padded to a `vec4` with `w = 0`: the layout
/// of a WGSL `array<vec4<f32>, 3>` holding the rows (applied in the shader as
/// `vec3(dot(r[0].xyz, v), dot(r[1].xyz, v), dot(r[2].xyz, v))`).
pub fn to_rows_f32_padded(m: &Mat3) -> [[f32; 4]; 3] {
    m.map(|r| [r[0] as f32, r[1] as f32, r[2] as f32, 0.0])
}

/// The columns of `m` as `f32`, each padded to a `vec4` with `w = 0`: the
/// memory layout of a WGSL `mat3x3<f32>` (column-major, 16-byte column stride;
/// WGSL spec §"Alignment and Size"), so that the shader's `M * v` equals
/// [`mul_vec`].
pub fn to_cols_f32_padded(m: &Mat3) -> [[f32; 4]; 3] {
    to_rows_f32_padded(&to_cols(m))
}

/// Rotation (row-major, `v' = R·v`) by `angle` radians, right-handed, about
/// `axis` (any non-zero length; normalised here). Rodrigues' formula
/// `R = cos a·I + sin a·[k]ₓ + (1 − cos a)·k kᵀ`. `sin a` and `cos a` below
/// 1e-15 in magnitude are snapped to 0, so quarter turns about a coordinate
/// axis come out as exact permutations.
pub fn axis_angle(axis: [f64; 3], angle: f64) -> Mat3 {
    let [x, y, z] = normalize(axis);
    let (s, c) = angle.sin_cos();
    let snap = |v: f64| if v.abs() < 1e-15 { 0.0 } else { v };
    let (s, c) = (snap(s), snap(c));
    let t = 1.0 - c;
    [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ]
}

/// Unit vectors `[u, v]` with `(u, v, d)` a right-handed orthonormal frame
/// (`d` unit): `u = normalize(a × d)` for a helper axis `a` not close to `d`,
/// `v = d × u`.
pub fn tangent_frame(d: [f64; 3]) -> [[f64; 3]; 2] {
    let a = if d[2].abs() < 0.9 { [0.0, 0.0, 1.0] } else { [1.0, 0.0, 0.0] };
    let u = normalize(cross(a, d));
    [u, cross(d, u)]
}

#[cfg(test)]
mod tests {
    use super::*;

    // A rotation with no symmetry: 30° about a skew axis. Transposing it
    // gives the rotation by −30°, which moves e_x elsewhere.
    fn skew() -> Mat3 {
        axis_angle([1.0, 2.0, 3.0], 30f64.to_radians())
    }

    fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() <= tol)
    }

    #[test]
    fn axis_angle_matches_the_right_hand_rule() {
        // 90° about +Z takes +X to +Y and +Y to −X (right-handed), exactly.
        let r = axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2);
        assert_eq!(mul_vec(&r, [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
        assert_eq!(mul_vec(&r, [0.0, 1.0, 0.0]), [-1.0, 0.0, 0.0]);
        // About a skew axis: the axis is fixed, and a perpendicular vector
        // turns by the angle with sin given by the right-hand rule. 1e-15:
        // a few ulps of the O(1) entries.
        let r = skew();
        let k = normalize([1.0, 2.0, 3.0]);
        assert!(close(mul_vec(&r, k), k, 1e-15));
        let u = normalize(cross(k, [1.0, 0.0, 0.0]));
        let ru = mul_vec(&r, u);
        assert!((dot(ru, u) - 30f64.to_radians().cos()).abs() < 1e-15);
        assert!((dot(cross(u, ru), k) - 30f64.to_radians().sin()).abs() < 1e-15);
    }

    #[test]
    fn majorness_is_row_major_on_column_vectors() {
        // A non-symmetric matrix with distinct entries: row r, column c holds
        // 10r + c, so the product with e_c picks column c.
        let m: Mat3 = [[0.0, 1.0, 2.0], [10.0, 11.0, 12.0], [20.0, 21.0, 22.0]];
        assert_eq!(mul_vec(&m, [0.0, 1.0, 0.0]), [1.0, 11.0, 21.0]);
        assert_eq!(mul_transpose_vec(&m, [0.0, 1.0, 0.0]), [10.0, 11.0, 12.0]);
        assert_eq!(to_cols(&m)[1], [1.0, 11.0, 21.0]);
        assert_eq!(from_cols(to_cols(&m)), m);
        assert_eq!(from_rows(m), m);
        assert_eq!(to_rows_f32_padded(&m)[2], [20.0, 21.0, 22.0, 0.0]);
        assert_eq!(to_cols_f32_padded(&m)[2], [2.0, 12.0, 22.0, 0.0]);
        assert_eq!(det(&m), 0.0);
    }

    #[test]
    fn product_applies_the_right_factor_first() {
        // (A·B)·v = A·(B·v) for non-commuting rotations; AB ≠ BA here, so a
        // swapped product fails. 1e-15: rounding of O(1) sums of 3 terms.
        let a = skew();
        let b = axis_angle([0.0, 1.0, 0.0], 0.7);
        let v = [0.3, -0.5, 0.8];
        assert!(close(mul_vec(&mat_mul(&a, &b), v), mul_vec(&a, mul_vec(&b, v)), 1e-15));
        assert!(!close(mul_vec(&mat_mul(&b, &a), v), mul_vec(&a, mul_vec(&b, v)), 1e-3));
        // Rᵀ inverts R, both through transpose and mul_transpose_vec.
        assert!(close(mul_transpose_vec(&a, mul_vec(&a, v)), v, 1e-15));
        assert!(close(mul_vec(&transpose(&a), mul_vec(&a, v)), v, 1e-15));
        assert!((det(&a) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn vectors_and_frames() {
        assert_eq!(cross([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
        assert_eq!(add([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]), [2.0, 3.0, 4.0]);
        assert_eq!(sub([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]), [0.0, 1.0, 2.0]);
        assert_eq!(scale([1.0, 2.0, 3.0], 2.0), [2.0, 4.0, 6.0]);
        assert_eq!(length([3.0, 4.0, 0.0]), 5.0);
        assert_eq!(try_normalize([0.0; 3]), None);
        assert_eq!(try_normalize([f64::INFINITY, 0.0, 0.0]), None);
        assert_eq!(try_normalize([0.0, 0.0, 2.0]), Some([0.0, 0.0, 1.0]));
        assert_eq!(f32::normalize([0.0, 3.0, 4.0]), [0.0, 0.6, 0.8]);
        for d in [[0.0, 0.0, 1.0], normalize([0.3, -0.5, 0.7]), [1.0, 0.0, 0.0]] {
            let [u, v] = tangent_frame(d);
            // Orthonormal and right-handed (u × v = d), to rounding.
            assert!((dot(u, u) - 1.0).abs() < 1e-15 && (dot(v, v) - 1.0).abs() < 1e-15);
            assert!(dot(u, v).abs() < 1e-15 && dot(u, d).abs() < 1e-15);
            assert!(close(cross(u, v), d, 1e-15));
        }
    }
}
