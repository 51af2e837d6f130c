//! A `.prt` scene prepared for shading, and the per-vertex shading formulas
//! (the CPU specification of `shaders/render.wgsl`'s vertex stage).
//!
//! # Diffuse PRT
//!
//! Exit radiance of vertex `v`, channel `c` (Sloan, Kautz & Snyder 2002,
//! eq. 6; Hajisharif's (2012) eq. 2.7), with radiance coefficients `L_j` (index
//! `j = l(l+1)+m`, [probelight_sh#conventions]) and transfer `T[v][c'][j]`
//! (`c' = c` for 3-channel interreflected transfer, else 0):
//!
//! ```text
//! B[v][c] = albedo[v][c] / π · Σ_{j < n²} L_j[c] · T[v][c'][j]
//! ```
//!
//! # Shadow catcher (differential rendering)
//!
//! The ground plane is not drawn; it darkens what lies behind it by the
//! ratio of the irradiance it receives with the object present to the
//! irradiance without it (Debevec, *Rendering Synthetic Objects into Real
//! Scenes*, SIGGRAPH 1998, §5, reduced to a diffuse floor whose albedo
//! cancels in the ratio):
//!
//! ```text
//! E_s[v][c] = Σ_j L_j[c] · T[v][c'][j]          (stored, shadowed transfer)
//! E_u[v]    = Σ_j L_j[c] · U[v][j]              (unshadowed, analytic)
//! U[v][j]   = sqrt(4π/(2l+1)) · z_l · Y_j(n_v)   (clamped cosine rotated to the normal)
//! ratio     = E_s / E_u     (1 where E_u ≤ 1e-6 · |L_00|: no light to shadow)
//! ```
//!
//! `U` is [`probelight_transfer::unshadowed_transfer`], the closed form the
//! bake also uses for unshadowed transfer: exact, so an unoccluded floor vertex with an exact shadowed transfer has
//! ratio 1 up to the bake's sampling noise. Both sums are interpolated
//! across triangles and divided per pixel. A scene baked with `unshadowed`
//! transfer has no shadows: its ground ratio is exactly 1.

use probelight_sh::{num_coeffs, RadianceSh};
use probelight_transfer::{unshadowed_transfer, PrtScene, TransferKind};

use crate::camera::BoundingSphere;
use crate::RenderError;

/// Radiance coefficients packed for the GPU: `order² × 3` f32, `[j][c]`.
pub fn pack_lighting(sh: &RadianceSh, order: usize) -> Vec<f32> {
    let mut out = vec![0.0f32; num_coeffs(order) * 3];
    for (j, c) in sh.coeffs().iter().take(num_coeffs(order)).enumerate() {
        for k in 0..3 {
            out[j * 3 + k] = c[k] as f32;
        }
    }
    out
}

/// Below this fraction of `|L_00|` the unshadowed ground irradiance counts
/// as zero and the shadow ratio is 1 (nothing to shadow; avoids 0/0).
pub const RATIO_EPSILON: f32 = 1e-6;

/// A [`PrtScene`] validated and laid out for shading.
#[derive(Debug, Clone)]
pub struct PreparedScene {
    /// SH order `n` of the transfer.
    pub order: usize,
    /// Transfer channels (1 or 3).
    pub channels: usize,
    /// Positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals.
    pub normals: Vec<[f32; 3]>,
    /// Linear albedo.
    pub albedo: Vec<[f32; 3]>,
    /// Triangles.
    pub triangles: Vec<[u32; 3]>,
    /// Transfer `T[v][c][j]`, `V · channels · n²` values.
    pub transfer: Vec<f32>,
    /// First ground vertex (`V` when the scene has no ground plane).
    pub ground_start: u32,
    /// Unshadowed ground transfer `U[v − ground_start][j]` (module docs).
    pub ground_unshadowed: Vec<f32>,
    /// Whether the ground transfer is shadowed (kind ≠ unshadowed): when
    /// false the ratio is 1.
    pub ground_shadows: bool,
    /// Bounding sphere of the non-ground vertices (the camera frames it).
    pub object_sphere: BoundingSphere,
    /// Bounding sphere of all vertices (clip planes).
    pub extent_sphere: BoundingSphere,
}

impl PreparedScene {
    /// Validates `scene` (non-empty, transfer length, finite data, unit
    /// normals) and computes the ground plane's unshadowed transfer.
    pub fn new(scene: &PrtScene) -> Result<Self, RenderError> {
        let t = &scene.transfer;
        let v = scene.positions.len();
        let invalid = |why: String| RenderError::InvalidScene(why);
        if v == 0 || scene.triangles.is_empty() {
            return Err(invalid(format!("the scene has {v} vertices and {} triangles: nothing to draw", scene.triangles.len())));
        }
        if scene.normals.len() != v || scene.albedo.len() != v {
            return Err(invalid(format!("{v} positions but {} normals and {} albedos", scene.normals.len(), scene.albedo.len())));
        }
        let nc = num_coeffs(t.order);
        if t.data.len() != v * t.channels * nc {
            return Err(invalid(format!(
                "transfer holds {} values, expected {v} vertices × {} channels × {nc} coefficients",
                t.data.len(),
                t.channels
            )));
        }
        if let Some(i) = t.data.iter().position(|x| !x.is_finite()) {
            return Err(invalid(format!("transfer value {i} (vertex {}) is not finite", i / (t.channels * nc))));
        }
        let all_finite = |a: &[[f32; 3]]| a.iter().position(|p| p.iter().any(|c| !c.is_finite()));
        for (name, a) in [("position", &scene.positions), ("normal", &scene.normals), ("albedo", &scene.albedo)] {
            if let Some(i) = all_finite(a) {
                return Err(invalid(format!("{name} of vertex {i} is not finite")));
            }
        }
        if let Some((i, t)) = scene.triangles.iter().enumerate().find(|(_, t)| t.iter().any(|&k| k as usize >= v)) {
            return Err(invalid(format!("triangle {i} {t:?} indexes past {v} vertices")));
        }
        let ground_start = scene.ground_start.map_or(v, |g| g as usize).min(v);
        let mut ground_unshadowed = Vec::with_capacity((v - ground_start) * nc);
        for n in &scene.normals[ground_start..] {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() as f64;
            if len.is_nan() || len <= 0.5 {
                return Err(invalid(format!("a ground-plane normal {n:?} is not unit length")));
            }
            let axis = [n[0] as f64 / len, n[1] as f64 / len, n[2] as f64 / len];
            ground_unshadowed.extend(unshadowed_transfer(t.order, axis).iter().map(|&x| x as f32));
        }
        let object_sphere = BoundingSphere::of_points(&scene.positions[..ground_start.max(1)]).expect("non-empty");
        let extent_sphere = BoundingSphere::of_points(&scene.positions).expect("non-empty");
        Ok(Self {
            order: t.order,
            channels: t.channels,
            positions: scene.positions.clone(),
            normals: scene.normals.clone(),
            albedo: scene.albedo.clone(),
            triangles: scene.triangles.clone(),
            transfer: t.data.clone(),
            ground_start: ground_start as u32,
            ground_unshadowed,
            ground_shadows: t.kind != TransferKind::Unshadowed,
            object_sphere,
            extent_sphere,
        })
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.positions.len()
    }

    /// Whether vertex `v` belongs to the ground plane.
    pub fn is_ground(&self, v: usize) -> bool {
        v >= self.ground_start as usize
    }

    /// `Σ_j L_j[c] · T[v][c'][j]` for the three channels (`lighting` from
    /// [`pack_lighting`] at this scene's order).
    pub fn transfer_dot(&self, lighting: &[f32], v: usize) -> [f32; 3] {
        let nc = num_coeffs(self.order);
        let mut out = [0.0f32; 3];
        for (c, o) in out.iter_mut().enumerate() {
            let cc = if self.channels == 3 { c } else { 0 };
            let t = &self.transfer[(v * self.channels + cc) * nc..][..nc];
            *o = t.iter().enumerate().map(|(j, tj)| lighting[j * 3 + c] * tj).sum();
        }
        out
    }

    /// Diffuse exit radiance `albedo/π · Σ L T` of vertex `v` (module docs).
    pub fn vertex_diffuse(&self, lighting: &[f32], v: usize) -> [f32; 3] {
        let e = self.transfer_dot(lighting, v);
        let a = self.albedo[v];
        [0, 1, 2].map(|c| a[c] * std::f32::consts::FRAC_1_PI * e[c])
    }

    /// `(E_s, E_u)` of ground vertex `v` (module docs): shadowed per
    /// channel, unshadowed per channel. `E_s = E_u` when the scene has no
    /// shadowed transfer.
    pub fn ground_irradiance(&self, lighting: &[f32], v: usize) -> ([f32; 3], [f32; 3]) {
        let nc = num_coeffs(self.order);
        let u = &self.ground_unshadowed[(v - self.ground_start as usize) * nc..][..nc];
        let eu = [0, 1, 2].map(|c| u.iter().enumerate().map(|(j, uj)| lighting[j * 3 + c] * uj).sum::<f32>());
        let es = if self.ground_shadows { self.transfer_dot(lighting, v) } else { eu };
        (es, eu)
    }
}

/// The per-pixel shadow ratio from interpolated `E_s`, `E_u` (module docs),
/// clamped at 0 from below. `l00` is the lighting's `L_00` per channel.
pub fn shadow_ratio(es: [f32; 3], eu: [f32; 3], l00: [f32; 3]) -> [f32; 3] {
    [0, 1, 2].map(|c| if eu[c] > RATIO_EPSILON * l00[c].abs() && eu[c] > 0.0 { (es[c] / eu[c]).max(0.0) } else { 1.0 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use probelight_transfer::{SamplePattern, Transfer};

    /// A quad on y = 0 (two triangles) as a ground plane under one object
    /// triangle, `order` bands, transfer `f(v, c, j)`.
    fn scene(order: usize, channels: usize, kind: TransferKind, f: impl Fn(usize, usize, usize) -> f32) -> PrtScene {
        let positions =
            vec![[0.0, 0.5, 0.0], [1.0, 0.5, 0.0], [0.0, 1.5, 0.0], [-2.0, 0.0, -2.0], [2.0, 0.0, -2.0], [2.0, 0.0, 2.0], [-2.0, 0.0, 2.0]];
        let nv = positions.len();
        let nc = order * order;
        let data = (0..nv * channels * nc).map(|i| f(i / (channels * nc), (i / nc) % channels, i % nc)).collect();
        PrtScene {
            positions,
            normals: vec![
                [0.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
                [0.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            albedo: vec![[0.8, 0.5, 0.25]; nv],
            triangles: vec![[0, 1, 2], [3, 4, 5], [3, 5, 6]],
            ground_start: Some(3),
            transfer: Transfer { order, kind, channels, samples: 1, pattern: SamplePattern::Hammersley, seed: 0, bounces: 0, data },
            metadata: String::new(),
        }
    }

    fn lighting(order: usize) -> RadianceSh {
        // deterministic, non-trivial coefficients
        let c = (0..order * order).map(|j| [1.0 + 0.3 * j as f64, 0.5 - 0.1 * j as f64, 0.2 * (j as f64).sin()]).collect();
        RadianceSh::from_vec(c).unwrap()
    }

    /// The analytic unshadowed ground transfer against the SH crate's
    /// independent irradiance route `E(n) = Σ A_l L_lm Y_lm(n)` (R&H 2001):
    /// both are exact, so they agree to f32 rounding (1e-5 relative).
    #[test]
    fn unshadowed_ground_is_irradiance() {
        for order in [1, 2, 3, 5, 8] {
            let p = PreparedScene::new(&scene(order, 1, TransferKind::Shadowed, |_, _, _| 0.0)).unwrap();
            let sh = lighting(order);
            let l = pack_lighting(&sh, order);
            let e = probelight_sh::irradiance(&sh).eval([0.0, 1.0, 0.0]);
            for v in 3..7 {
                let (_, eu) = p.ground_irradiance(&l, v);
                for c in 0..3 {
                    assert!((eu[c] as f64 - e[c]).abs() <= 1e-5 * e[c].abs().max(1.0), "order {order} v {v} c {c}: {} vs {}", eu[c], e[c]);
                }
            }
        }
    }

    /// Hand-computed dot products, 1- and 3-channel transfer.
    #[test]
    fn transfer_dot_by_hand() {
        let f = |v: usize, c: usize, j: usize| (v * 100 + c * 10 + j) as f32;
        let p3 = PreparedScene::new(&scene(2, 3, TransferKind::Interreflected, f)).unwrap();
        let p1 = PreparedScene::new(&scene(2, 1, TransferKind::Shadowed, f)).unwrap();
        let l = pack_lighting(&lighting(2), 2);
        for v in 0..7 {
            for c in 0..3 {
                let e3: f32 = (0..4).map(|j| l[j * 3 + c] * f(v, c, j)).sum();
                let e1: f32 = (0..4).map(|j| l[j * 3 + c] * f(v, 0, j)).sum();
                assert_eq!(p3.transfer_dot(&l, v)[c], e3);
                assert_eq!(p1.transfer_dot(&l, v)[c], e1);
            }
        }
        let d = p1.vertex_diffuse(&l, 1);
        assert!((d[1] - 0.5 / std::f32::consts::PI * p1.transfer_dot(&l, 1)[1]).abs() < 1e-4);
    }

    /// White furnace at the vertex: unshadowed transfer of a unit normal
    /// (the clamped cosine, analytic) under constant radiance `c` gives
    /// exit radiance `ρ·c` (`∫ c max(0, n·ω) dω = πc`, times `ρ/π`).
    #[test]
    fn vertex_white_furnace() {
        let order = 3;
        let t: Vec<f32> = unshadowed_transfer(order, [0.0, 0.0, 1.0]).iter().map(|&x| x as f32).collect();
        let p = PreparedScene::new(&scene(order, 1, TransferKind::Unshadowed, |_, _, j| t[j])).unwrap();
        let c = 1.7;
        let mut sh = RadianceSh::zeros(order);
        sh.coeffs_mut()[0] = [2.0 * std::f64::consts::PI.sqrt() * c; 3];
        let l = pack_lighting(&sh, order);
        let d = p.vertex_diffuse(&l, 0);
        for (k, a) in [0.8f32, 0.5, 0.25].iter().enumerate() {
            assert!((d[k] - a * c as f32).abs() < 1e-5, "{d:?}");
        }
        // unshadowed kind: the ground ratio is exactly 1
        let (es, eu) = p.ground_irradiance(&l, 4);
        assert_eq!(shadow_ratio(es, eu, [l[0], l[1], l[2]]), [1.0; 3]);
    }

    #[test]
    fn ratio_guards() {
        assert_eq!(shadow_ratio([1.0, 0.0, -1.0], [2.0, 2.0, 2.0], [1.0; 3]), [0.5, 0.0, 0.0]);
        assert_eq!(shadow_ratio([1.0; 3], [0.0, 1e-9, -1.0], [1.0; 3]), [1.0; 3]);
    }

    #[test]
    fn invalid_scenes_are_rejected() {
        let mut s = scene(2, 1, TransferKind::Shadowed, |_, _, _| 1.0);
        s.transfer.data.pop();
        assert!(matches!(PreparedScene::new(&s), Err(RenderError::InvalidScene(m)) if m.contains("transfer holds")));
        let mut s = scene(2, 1, TransferKind::Shadowed, |_, _, _| 1.0);
        s.transfer.data[9] = f32::NAN;
        assert!(matches!(PreparedScene::new(&s), Err(RenderError::InvalidScene(m)) if m.contains("vertex 2")));
        let mut s = scene(2, 1, TransferKind::Shadowed, |_, _, _| 1.0);
        s.triangles.clear();
        assert!(PreparedScene::new(&s).is_err());
        let mut s = scene(2, 1, TransferKind::Shadowed, |_, _, _| 1.0);
        s.triangles[0][2] = 99;
        assert!(PreparedScene::new(&s).is_err());
    }

    #[test]
    fn bounding_spheres_split_ground() {
        let p = PreparedScene::new(&scene(2, 1, TransferKind::Shadowed, |_, _, _| 1.0)).unwrap();
        // the object triangle only: AABB centre (0.5, 1.0, 0)
        assert_eq!(p.object_sphere.center, [0.5, 1.0, 0.0]);
        assert!(p.extent_sphere.radius > 2.8);
    }
}
