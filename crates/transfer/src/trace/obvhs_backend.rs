//! Pure-Rust backend: an `obvhs` CWBVH (8-wide compressed BVH, Ylitie,
//! Karras & Laine 2017) built by PLOC (Meister & Bittner 2018), single-ray
//! traversal. Occlusion rays stop at the first hit (`ray_traverse_miss`).

use std::time::Duration;

use glam::Vec3A;
use obvhs::{
    cwbvh::{builder::build_cwbvh_from_tris, CwBvh},
    ray::{Ray, RayHit},
    triangle::Triangle,
    BvhBuildParams,
};

use probelight_sh::linalg::{dot, sub};

use super::{Hit, RayCaster, RaySegment};

/// The obvhs backend (see the [module docs](super)).
pub struct ObvhsCaster {
    bvh: CwBvh,
    /// Triangles in BVH leaf order (`bvh.primitive_indices`), so leaves read
    /// contiguous memory; `original[i]` is the scene index of `tris[i]`.
    tris: Vec<Triangle>,
    original: Vec<u32>,
}

fn v3(p: [f32; 3]) -> Vec3A {
    Vec3A::new(p[0], p[1], p[2])
}

impl ObvhsCaster {
    /// Builds the BVH (PLOC, `medium_build` preset).
    pub fn new(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Self {
        let tris: Vec<Triangle> = triangles
            .iter()
            .map(|t| Triangle { v0: v3(positions[t[0] as usize]), v1: v3(positions[t[1] as usize]), v2: v3(positions[t[2] as usize]) })
            .collect();
        let bvh = build_cwbvh_from_tris(&tris, BvhBuildParams::medium_build(), &mut Duration::default());
        let original = bvh.primitive_indices.clone();
        let tris = original.iter().map(|&i| tris[i as usize]).collect();
        ObvhsCaster { bvh, tris, original }
    }

    /// Barycentrics `(u, v)` of the point `q` in triangle `tri` (Embree
    /// convention), by the normal equations of `q − p0 = u·e1 + v·e2`,
    /// clamped into the triangle.
    ///
    /// In `f64`: the products of squared edge lengths overflow `f32` for
    /// edges past ~4·10⁹ (a triangle of a scene spanning 10¹² units made
    /// `a·c − b²` = `inf − inf` = NaN, and `clamp` panic on the NaN bound).
    /// A degenerate or non-finite system gives `(0, 0)` (the first vertex).
    fn barycentrics(tri: &Triangle, q: Vec3A) -> (f32, f32) {
        let f = |v: Vec3A| [v.x as f64, v.y as f64, v.z as f64];
        let (p0, q) = (f(tri.v0), f(q));
        let (e1, e2, w) = (sub(f(tri.v1), p0), sub(f(tri.v2), p0), sub(q, p0));
        let (a, b, c) = (dot(e1, e1), dot(e1, e2), dot(e2, e2));
        let (d, e) = (dot(w, e1), dot(w, e2));
        let den = a * c - b * b;
        let (u, v) = ((c * d - b * e) / den, (a * e - b * d) / den);
        if !(den != 0.0 && u.is_finite() && v.is_finite()) {
            return (0.0, 0.0);
        }
        let u = u.clamp(0.0, 1.0);
        (u as f32, v.clamp(0.0, 1.0 - u) as f32)
    }
}

impl ObvhsCaster {
    /// Whether one ray hits anything (stops at the first hit).
    #[inline]
    fn occluded1(&self, origin: [f32; 3], dir: [f32; 3], tnear: f32) -> bool {
        let ray = Ray::new(v3(origin), v3(dir), tnear, f32::INFINITY);
        !self.bvh.ray_traverse_miss(ray, |ray, id| self.tris[id].intersect(ray))
    }

    /// The closest hit of one ray.
    #[inline]
    fn intersect1(&self, origin: [f32; 3], dir: [f32; 3], tnear: f32) -> Option<Hit> {
        let (o, d) = (v3(origin), v3(dir));
        let ray = Ray::new(o, d, tnear, f32::INFINITY);
        let mut hit = RayHit::none();
        self.bvh.ray_traverse(ray, &mut hit, |ray, id| self.tris[id].intersect(ray)).then(|| {
            let id = hit.primitive_id as usize;
            let (u, v) = Self::barycentrics(&self.tris[id], o + d * hit.t);
            Hit { triangle: self.original[id], t: hit.t, u, v }
        })
    }
}

impl RayCaster for ObvhsCaster {
    fn name(&self) -> &'static str {
        "obvhs"
    }

    fn occluded(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [bool]) {
        for (d, r) in dirs.iter().zip(out.iter_mut()) {
            *r = self.occluded1(origin, *d, tnear);
        }
    }

    fn intersect(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [Option<Hit>]) {
        for (d, r) in dirs.iter().zip(out.iter_mut()) {
            *r = self.intersect1(origin, *d, tnear);
        }
    }

    // the same single-ray kernels, without a trait call per ray
    fn occluded_segments(&self, rays: &[RaySegment], out: &mut [bool]) {
        for (s, r) in rays.iter().zip(out.iter_mut()) {
            *r = self.occluded1(s.origin, s.dir, s.tnear);
        }
    }

    fn intersect_segments(&self, rays: &[RaySegment], out: &mut [Option<Hit>]) {
        for (s, r) in rays.iter().zip(out.iter_mut()) {
            *r = self.intersect1(s.origin, s.dir, s.tnear);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The barycentrics of points of a huge triangle (edges 3·10¹², whose
    /// squared-length products overflow `f32`) against the exact values;
    /// a degenerate triangle gives the first vertex.
    #[test]
    fn barycentrics_of_huge_and_degenerate_triangles() {
        let s = 3e12f32;
        let tri = Triangle { v0: Vec3A::new(-s, 0.0, -s), v1: Vec3A::new(s, 0.0, -s), v2: Vec3A::new(-s, 0.0, s) };
        for (u, v) in [(0.25f32, 0.5f32), (0.0, 0.0), (0.1, 0.9), (0.6, 0.3)] {
            let q = tri.v0 + (tri.v1 - tri.v0) * u + (tri.v2 - tri.v0) * v;
            let (bu, bv) = ObvhsCaster::barycentrics(&tri, q);
            assert!((bu - u).abs() < 1e-6 && (bv - v).abs() < 1e-6, "({u}, {v}) -> ({bu}, {bv})");
        }
        let flat = Triangle { v0: Vec3A::ZERO, v1: Vec3A::X, v2: Vec3A::X * 2.0 };
        assert_eq!(ObvhsCaster::barycentrics(&flat, Vec3A::X), (0.0, 0.0));
    }
}
