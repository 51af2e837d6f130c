//! Procedural meshes for demos and tests: a torus knot and a UV sphere,
//! tessellated finely enough for smooth per-vertex PRT shading, with
//! **exact** vertex normals (not averaged from faces) and an optional
//! per-vertex colour (used as albedo by [`Scene::build`](crate::Scene::build)).
//!
//! Both surfaces are closed and share vertices across their seams (no
//! duplicated seam vertices, so the baked transfer is continuous there).
//! Triangles are counter-clockwise seen from outside, as the loaders produce.

use probelight_sh::linalg::{cross, normalize};

use crate::mesh::Mesh;

/// A `(p, q)` torus knot tube (the curve winds `p` times around the torus'
/// axis and `q` times through its hole; `p`, `q` coprime gives a knot, e.g.
/// `(2, 3)` the trefoil), the torus' axis along **+Y**.
///
/// Centre line, for `t ∈ [0, 2π)`:
///
/// ```text
/// c(t) = ( (R + r cos qt) cos pt,  −r sin qt,  (R + r cos qt) sin pt )
/// ```
///
/// with `R = major_radius`, `r = minor_radius` (the torus the curve lies
/// on). The tube of radius `tube_radius` around it is swept with the
/// Frenet frame `(N, B)` of `c` (torus knots have non-vanishing curvature,
/// and the frame is periodic, so the tube closes without a twist seam):
///
/// ```text
/// x(t, s) = c(t) + ρ (cos s · N(t) + sin s · B(t)),   n(t, s) = cos s · N(t) + sin s · B(t)
/// ```
///
/// `n` is the exact unit normal of a constant-radius tube (a canal surface)
/// wherever the tube does not intersect itself. `segments` samples along
/// the curve, `sides` around the tube: `segments · sides` vertices,
/// `2 · segments · sides` triangles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorusKnot {
    /// Windings around the axis.
    pub p: u32,
    /// Windings through the hole.
    pub q: u32,
    /// `R`, scene units.
    pub major_radius: f64,
    /// `r`, scene units.
    pub minor_radius: f64,
    /// `ρ`, the tube radius, scene units.
    pub tube_radius: f64,
    /// Samples along the curve (≥ 3).
    pub segments: u32,
    /// Samples around the tube (≥ 3).
    pub sides: u32,
}

impl Default for TorusKnot {
    /// A trefoil `(2, 3)` of overall radius ~1.5, 384 × 32 vertices.
    fn default() -> Self {
        TorusKnot { p: 2, q: 3, major_radius: 1.0, minor_radius: 0.4, tube_radius: 0.22, segments: 384, sides: 32 }
    }
}

impl TorusKnot {
    /// The centre line `c(t)`.
    pub fn centre(&self, t: f64) -> [f64; 3] {
        let (p, q) = (self.p as f64, self.q as f64);
        let ring = self.major_radius + self.minor_radius * (q * t).cos();
        [ring * (p * t).cos(), -self.minor_radius * (q * t).sin(), ring * (p * t).sin()]
    }

    /// Analytic first and second derivatives of [`centre`](Self::centre).
    fn derivatives(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let (p, q) = (self.p as f64, self.q as f64);
        let (r0, r1) = (self.major_radius, self.minor_radius);
        let (sp, cp) = (p * t).sin_cos();
        let (sq, cq) = (q * t).sin_cos();
        let ring = r0 + r1 * cq;
        let dring = -r1 * q * sq;
        let ddring = -r1 * q * q * cq;
        let d1 = [dring * cp - ring * p * sp, -r1 * q * cq, dring * sp + ring * p * cp];
        let d2 = [
            ddring * cp - 2.0 * dring * p * sp - ring * p * p * cp,
            r1 * q * q * sq,
            ddring * sp + 2.0 * dring * p * cp - ring * p * p * sp,
        ];
        (d1, d2)
    }

    /// The Frenet normal and binormal `(N, B)` at `t`:
    /// `T = c'/|c'|`, `B = (c' × c'')/|c' × c''|`, `N = B × T`.
    pub fn frame(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let (d1, d2) = self.derivatives(t);
        let tangent = normalize(d1);
        let b = normalize(cross(d1, d2));
        (cross(b, tangent), b)
    }

    /// The tessellated tube (module docs), uniform colour `color` if given.
    pub fn mesh(&self, color: Option<[f32; 3]>) -> Mesh {
        let (ns, nv) = (self.segments.max(3), self.sides.max(3));
        let mut positions = Vec::with_capacity((ns * nv) as usize);
        let mut normals = Vec::with_capacity((ns * nv) as usize);
        for i in 0..ns {
            let t = std::f64::consts::TAU * i as f64 / ns as f64;
            let c = self.centre(t);
            let (n, b) = self.frame(t);
            for j in 0..nv {
                let s = std::f64::consts::TAU * j as f64 / nv as f64;
                let (ss, cs) = s.sin_cos();
                let dir = [cs * n[0] + ss * b[0], cs * n[1] + ss * b[1], cs * n[2] + ss * b[2]];
                positions.push([0, 1, 2].map(|k| (c[k] + self.tube_radius * dir[k]) as f32));
                normals.push(dir.map(|v| v as f32));
            }
        }
        let mut triangles = Vec::with_capacity((2 * ns * nv) as usize);
        for i in 0..ns {
            let i1 = (i + 1) % ns;
            for j in 0..nv {
                let j1 = (j + 1) % nv;
                let (a, b, c, d) = (i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1);
                // (T, N·cos s + B·sin s) frame: ∂x/∂t ≈ +T, ∂x/∂s = ρ(−sin s N + cos s B),
                // and T × ∂x/∂s points along −n, so (a, d, b) winds outward.
                triangles.push([a, d, b]);
                triangles.push([b, d, c]);
            }
        }
        let colors = color.map(|c| vec![c; positions.len()]);
        Mesh { positions, normals: Some(normals), colors, triangles }
    }
}

/// A UV sphere of `radius` about `centre`: `stacks` bands of latitude
/// (≥ 2) and `slices` of longitude (≥ 3), one vertex at each pole:
/// `(stacks − 1) · slices + 2` vertices, `2 · (stacks − 1) · slices`
/// triangles. Normals are exact, `(x − centre) / radius`.
pub fn uv_sphere(centre: [f64; 3], radius: f64, stacks: u32, slices: u32, color: Option<[f32; 3]>) -> Mesh {
    let (stacks, slices) = (stacks.max(2), slices.max(3));
    let mut normals: Vec<[f64; 3]> = vec![[0.0, 1.0, 0.0]];
    for i in 1..stacks {
        let theta = std::f64::consts::PI * i as f64 / stacks as f64;
        let (st, ct) = theta.sin_cos();
        for j in 0..slices {
            let phi = std::f64::consts::TAU * j as f64 / slices as f64;
            let (sp, cp) = phi.sin_cos();
            normals.push([st * sp, ct, st * cp]);
        }
    }
    normals.push([0.0, -1.0, 0.0]);
    let positions = normals.iter().map(|n| [0, 1, 2].map(|k| (centre[k] + radius * n[k]) as f32)).collect::<Vec<_>>();
    let south = (normals.len() - 1) as u32;
    let ring = |i: u32, j: u32| 1 + (i - 1) * slices + (j % slices);
    let mut triangles = Vec::with_capacity((2 * (stacks - 1) * slices) as usize);
    for j in 0..slices {
        // ∂x/∂θ (southwards) × ∂x/∂φ (φ from +Z towards +X) points outwards,
        // so (θ step, then φ step) is counter-clockwise seen from outside.
        triangles.push([0, ring(1, j), ring(1, j + 1)]);
        for i in 1..stacks - 1 {
            let (a, b, c, d) = (ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j));
            triangles.push([a, d, c]);
            triangles.push([a, c, b]);
        }
        triangles.push([south, ring(stacks - 1, j + 1), ring(stacks - 1, j)]);
    }
    let colors = color.map(|c| vec![c; positions.len()]);
    Mesh { positions, normals: Some(normals.iter().map(|n| n.map(|v| v as f32)).collect()), colors, triangles }
}

#[cfg(test)]
mod tests {
    use super::*;
    use probelight_sh::linalg::length;

    fn face_normal(m: &Mesh, t: [u32; 3]) -> ([f64; 3], f64) {
        let p = t.map(|i| m.positions[i as usize].map(|c| c as f64));
        let e1 = [0, 1, 2].map(|k| p[1][k] - p[0][k]);
        let e2 = [0, 1, 2].map(|k| p[2][k] - p[0][k]);
        let n = cross(e1, e2);
        let area2 = length(n);
        (n.map(|v| v / area2), area2 / 2.0)
    }

    /// Every triangle is counter-clockwise seen from outside: its face
    /// normal agrees with the exact vertex normals: cos > 0.75 at these
    /// tessellations (neighbouring normals differ by ≤ 2π/32 ≈ 11° around a
    /// tube or sphere; the knot's Frenet frame also turns by its torsion
    /// between rings, which skews the quads: measured minimum 0.88).
    fn check_orientation(m: &Mesh) {
        m.validate().expect("valid mesh");
        let normals = m.normals.as_ref().expect("normals");
        for &t in &m.triangles {
            let (fnorm, area) = face_normal(m, t);
            assert!(area > 0.0, "degenerate triangle {t:?}");
            for i in t {
                let n = normals[i as usize];
                let c: f64 = (0..3).map(|k| fnorm[k] * n[k] as f64).sum();
                assert!(c > 0.75, "triangle {t:?} faces away from the normal of vertex {i} (cos {c})");
            }
        }
    }

    /// Closed surface: every edge is shared by exactly two triangles,
    /// in opposite directions (consistent orientation, no seam cracks).
    fn check_closed(m: &Mesh) {
        let mut edges = std::collections::HashMap::new();
        for t in &m.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1, "directed edge {a}->{b} used {n} times");
            assert!(edges.contains_key(&(b, a)), "edge {a}->{b} has no twin: surface not closed");
        }
    }

    /// Divergence theorem: `V = ⅓ Σ (p₀ · n) A` over the faces.
    fn volume(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|&t| {
                let (n, a) = face_normal(m, t);
                let p = m.positions[t[0] as usize];
                (0..3).map(|k| p[k] as f64 * n[k]).sum::<f64>() * a / 3.0
            })
            .sum()
    }

    #[test]
    fn sphere_is_closed_oriented_and_has_the_right_volume() {
        let m = uv_sphere([0.5, 1.0, -2.0], 0.75, 48, 96, Some([0.8, 0.1, 0.1]));
        assert_eq!(m.positions.len(), 47 * 96 + 2);
        assert_eq!(m.triangles.len(), 2 * 47 * 96);
        check_orientation(&m);
        check_closed(&m);
        // the inscribed polyhedron's volume is below 4/3 π r³ by O(h²):
        // with 48 stacks, 96 slices, ~0.2 % low (measured 0.18 %)
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.75f64.powi(3);
        let v = volume(&m);
        assert!(v < exact && v > exact * 0.996, "volume {v} vs {exact}");
        for (p, n) in m.positions.iter().zip(m.normals.as_ref().unwrap()) {
            let r = [p[0] - 0.5, p[1] - 1.0, p[2] + 2.0];
            for k in 0..3 {
                assert!((r[k] / 0.75 - n[k]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn torus_knot_is_closed_oriented_with_tube_volume() {
        let k = TorusKnot::default();
        let m = k.mesh(None);
        assert_eq!(m.positions.len(), (k.segments * k.sides) as usize);
        check_orientation(&m);
        check_closed(&m);
        // Pappus: a tube of radius ρ about a curve of length ℓ has volume πρ²ℓ
        // (exact for a non-self-intersecting canal surface); the length is
        // integrated with 20 000 midpoint steps (relative error ~1e-9).
        let n = 20_000;
        let len: f64 = (0..n)
            .map(|i| {
                let t = std::f64::consts::TAU * (i as f64 + 0.5) / n as f64;
                let (d1, _) = k.derivatives(t);
                (d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]).sqrt() * std::f64::consts::TAU / n as f64
            })
            .sum();
        let exact = std::f64::consts::PI * k.tube_radius * k.tube_radius * len;
        let v = volume(&m);
        // polygonal cross-section with 32 sides loses 1 − sin(2π/32)/(2π/32) ≈ 0.64 %,
        // the 384 segments O(1e-4) more
        assert!((v / exact - 1.0).abs() < 0.01, "volume {v} vs Pappus {exact}");
    }

    /// The analytic derivatives equal central differences of the centre line.
    #[test]
    fn knot_derivatives_match_finite_differences() {
        let k = TorusKnot { p: 3, q: 5, ..TorusKnot::default() };
        let h = 1e-5;
        for i in 0..17 {
            let t = 0.37 * i as f64;
            let (d1, d2) = k.derivatives(t);
            let (a, b, c) = (k.centre(t - h), k.centre(t), k.centre(t + h));
            for j in 0..3 {
                assert!(((c[j] - a[j]) / (2.0 * h) - d1[j]).abs() < 1e-6);
                assert!(((c[j] - 2.0 * b[j] + a[j]) / (h * h) - d2[j]).abs() < 1e-3);
            }
        }
    }
}
