//! Ray casting behind one small trait, [`RayCaster`], with three backends:
//!
//! * [`BruteForceCaster`]: every ray against every triangle in `f64`
//!   (Möller & Trumbore 1997). The slow reference the others are tested
//!   against; only for small scenes.
//! * [`ObvhsCaster`]: pure Rust, the `obvhs` compressed wide BVH (CWBVH,
//!   Ylitie et al. 2017). The default, so a plain `cargo build` works anywhere.
//! * [`EmbreeCaster`]: the system Embree 3, loaded at run time when
//!   installed (no build-time dependency: [`embree_ffi`]), through its
//!   16-wide packet API (`rtcOccluded16` / `rtcIntersect16`).
//!
//! All of them answer for **batches of rays from one origin** (a vertex
//! casts all its sample rays from the same point): the packet backends use
//! that for coherence, and the trait cost is paid once per batch. Batches
//! of rays with **an origin each** ([`RaySegment`]: a wavefront of camera or
//! shadow rays of many samples) go through
//! [`RayCaster::occluded_segments`] / [`RayCaster::intersect_segments`],
//! whose provided methods (one single-origin call per ray) are the slow
//! reference the backends' overrides (Embree: 16-wide packets with
//! per-lane origins) are tested against.
//!
//! Rays are segments `origin + t·dir`, `t ∈ [tnear, ∞)`; triangles are
//! two-sided (no back-face culling: an occluder blocks light whichever way
//! it faces).

mod embree_backend;
pub mod embree_ffi;
mod obvhs_backend;

pub use embree_backend::EmbreeCaster;
pub use obvhs_backend::ObvhsCaster;

/// A ray–triangle hit. The hit point is `(1−u−v)·p0 + u·p1 + v·p2` of the
/// triangle's vertices `p0, p1, p2` (Embree's convention).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Triangle index in the scene.
    pub triangle: u32,
    /// Distance along the (unit) direction.
    pub t: f32,
    /// Barycentric weight of the triangle's second vertex.
    pub u: f32,
    /// Barycentric weight of the triangle's third vertex.
    pub v: f32,
}

/// One ray of a batch whose rays have origins of their own: the segment
/// `origin + t·dir`, `t ∈ [tnear, ∞)`, `dir` a unit vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RaySegment {
    /// Origin.
    pub origin: [f32; 3],
    /// Unit direction.
    pub dir: [f32; 3],
    /// Start of the segment along `dir`.
    pub tnear: f32,
}

/// Visibility queries against a fixed triangle scene.
pub trait RayCaster: Send + Sync {
    /// Short backend name (`"obvhs"`, `"embree"`, `"brute-force"`).
    fn name(&self) -> &'static str;
    /// `out[i]` = whether the ray `origin + t·dirs[i]`, `t ≥ tnear`, hits
    /// any triangle. `dirs` are unit vectors; `out.len() == dirs.len()`.
    fn occluded(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [bool]);
    /// `out[i]` = the closest hit of ray `i`, if any.
    fn intersect(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [Option<Hit>]);
    /// `out[i]` = whether segment `rays[i]` hits any triangle;
    /// `out.len() == rays.len()`. Provided: one [`RayCaster::occluded`]
    /// call per ray (the reference of the overrides).
    fn occluded_segments(&self, rays: &[RaySegment], out: &mut [bool]) {
        for (r, o) in rays.iter().zip(out.iter_mut()) {
            let mut one = [false];
            self.occluded(r.origin, &[r.dir], r.tnear, &mut one);
            *o = one[0];
        }
    }
    /// `out[i]` = the closest hit of segment `rays[i]`, if any. Provided:
    /// one [`RayCaster::intersect`] call per ray (the reference of the
    /// overrides).
    fn intersect_segments(&self, rays: &[RaySegment], out: &mut [Option<Hit>]) {
        for (r, o) in rays.iter().zip(out.iter_mut()) {
            let mut one = [None];
            self.intersect(r.origin, &[r.dir], r.tnear, &mut one);
            *o = one[0];
        }
    }
}

/// Which fast backend to build.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// Pure Rust (`obvhs`).
    Obvhs,
    /// System Embree 3, loaded at run time ([`embree_ffi`]; Debian/Ubuntu
    /// `libembree3-3`).
    Embree,
}

impl Backend {
    /// Every backend, in declaration order.
    pub const ALL: [Self; 2] = [Self::Obvhs, Self::Embree];

    /// The backend's name on command lines (`obvhs`, `embree`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Obvhs => "obvhs",
            Self::Embree => "embree",
        }
    }

    /// The fastest backend usable here: Embree when the library loads,
    /// else obvhs.
    pub fn best_available() -> Backend {
        if Backend::Embree.available().is_ok() {
            Backend::Embree
        } else {
            Backend::Obvhs
        }
    }

    /// Whether [`Backend::build`] can work here: `Err` carries the one-line
    /// reason (for Embree: the library is missing, and what to install).
    pub fn available(self) -> Result<(), crate::BakeError> {
        match self {
            Backend::Obvhs => Ok(()),
            Backend::Embree => EmbreeCaster::available(),
        }
    }

    /// Builds the acceleration structure for `positions`/`triangles`. A
    /// panic inside the builder (a dependency's bug) is caught and returned
    /// as [`BakeError::Panicked`](crate::BakeError::Panicked).
    pub fn build(self, positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Result<Box<dyn RayCaster>, crate::BakeError> {
        let build = || -> Result<Box<dyn RayCaster>, crate::BakeError> {
            match self {
                Backend::Obvhs => Ok(Box::new(ObvhsCaster::new(positions, triangles))),
                Backend::Embree => Ok(Box::new(EmbreeCaster::new(positions, triangles)?)),
            }
        };
        std::panic::catch_unwind(build).map_err(|p| crate::BakeError::from_panic("ray-caster build", p))?
    }
}

/// Möller–Trumbore ray–triangle test in `f64`: `Some((t, u, v))` for a hit
/// with `t ≥ tnear`, two-sided. Reference for the backends' own kernels.
pub fn intersect_triangle(o: [f64; 3], d: [f64; 3], p: [[f64; 3]; 3], tnear: f64) -> Option<(f64, f64, f64)> {
    use probelight_sh::linalg::{cross, dot};
    let e1 = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
    let e2 = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
    let pv = cross(d, e2);
    let det = dot(e1, pv);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let s = [o[0] - p[0][0], o[1] - p[0][1], o[2] - p[0][2]];
    let u = dot(s, pv) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = cross(s, e1);
    let v = dot(d, q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = dot(e2, q) * inv;
    (t >= tnear).then_some((t, u, v))
}

/// Every ray against every triangle (`O(rays × triangles)`), in `f64`.
pub struct BruteForceCaster {
    tris: Vec<[[f64; 3]; 3]>,
}

impl BruteForceCaster {
    /// Copies the triangles.
    pub fn new(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Self {
        let tris = triangles.iter().map(|t| t.map(|i| positions[i as usize].map(|c| c as f64))).collect();
        BruteForceCaster { tris }
    }

    fn closest(&self, o: [f32; 3], d: [f32; 3], tnear: f32) -> Option<Hit> {
        let (o, d) = (o.map(|c| c as f64), d.map(|c| c as f64));
        let mut best: Option<Hit> = None;
        for (i, p) in self.tris.iter().enumerate() {
            if let Some((t, u, v)) = intersect_triangle(o, d, *p, tnear as f64) {
                if best.is_none_or(|b| (t as f32) < b.t) {
                    best = Some(Hit { triangle: i as u32, t: t as f32, u: u as f32, v: v as f32 });
                }
            }
        }
        best
    }
}

impl RayCaster for BruteForceCaster {
    fn name(&self) -> &'static str {
        "brute-force"
    }
    fn occluded(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [bool]) {
        let o = origin.map(|c| c as f64);
        for (d, r) in dirs.iter().zip(out.iter_mut()) {
            let d = d.map(|c| c as f64);
            *r = self.tris.iter().any(|p| intersect_triangle(o, d, *p, tnear as f64).is_some());
        }
    }
    fn intersect(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [Option<Hit>]) {
        for (d, r) in dirs.iter().zip(out.iter_mut()) {
            *r = self.closest(origin, *d, tnear);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::{SamplePattern, SphereSamples};

    /// Two crossed quads and a small box: a scene with many grazing and
    /// edge-near rays.
    fn scene() -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
        let mut p = vec![
            [-1.0, 0.0, -1.0],
            [1.0, 0.0, -1.0],
            [1.0, 0.0, 1.0],
            [-1.0, 0.0, 1.0],
            [-0.5, -0.5, 0.3],
            [0.5, -0.5, 0.3],
            [0.5, 0.7, 0.3],
            [-0.5, 0.7, 0.3],
        ];
        let mut t = vec![[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7]];
        let b = p.len() as u32;
        for c in 0..8u32 {
            p.push([0.2 + 0.3 * (c & 1) as f32, 0.1 + 0.3 * ((c >> 1) & 1) as f32, -0.6 + 0.3 * (c >> 2) as f32]);
        }
        for f in [
            [0, 1, 3],
            [0, 3, 2],
            [4, 6, 7],
            [4, 7, 5],
            [0, 4, 5],
            [0, 5, 1],
            [2, 3, 7],
            [2, 7, 6],
            [0, 2, 6],
            [0, 6, 4],
            [1, 5, 7],
            [1, 7, 3],
        ] {
            t.push([b + f[0], b + f[1], b + f[2]]);
        }
        (p, t)
    }

    /// Fraction of disagreeing rays allowed between backends: rays that pass
    /// within float rounding of a shared edge may be decided either way by
    /// different (non-watertight) kernels; none is expected here, 0.1% is a
    /// generous margin.
    const MAX_DISAGREE: f64 = 1e-3;

    pub(crate) fn compare(a: &dyn RayCaster, b: &dyn RayCaster) {
        let (p, _) = scene();
        let s = SphereSamples::new(SamplePattern::Stratified, 400, 3, 1);
        let dirs: Vec<[f32; 3]> = s.dirs.iter().map(|d| d.map(|c| c as f32)).collect();
        let (mut n, mut bad_occ, mut bad_hit) = (0usize, 0usize, 0usize);
        let origins: Vec<[f32; 3]> =
            p.iter().map(|v| [v[0] * 0.9 + 0.01, v[1] * 0.9 + 0.37, v[2] * 0.9 - 0.02]).chain([[0.0, 0.5, 0.0]]).collect();
        for o in origins {
            let (mut oa, mut ob) = (vec![false; dirs.len()], vec![false; dirs.len()]);
            a.occluded(o, &dirs, 1e-4, &mut oa);
            b.occluded(o, &dirs, 1e-4, &mut ob);
            let (mut ha, mut hb) = (vec![None; dirs.len()], vec![None; dirs.len()]);
            a.intersect(o, &dirs, 1e-4, &mut ha);
            b.intersect(o, &dirs, 1e-4, &mut hb);
            for i in 0..dirs.len() {
                n += 1;
                bad_occ += (oa[i] != ob[i]) as usize;
                assert_eq!(oa[i], ha[i].is_some(), "{}: occluded and intersect disagree", a.name());
                match (ha[i], hb[i]) {
                    (Some(x), Some(y)) => {
                        let same =
                            x.triangle == y.triangle && (x.t - y.t).abs() < 1e-4 && (x.u - y.u).abs() < 1e-3 && (x.v - y.v).abs() < 1e-3;
                        bad_hit += !same as usize;
                    }
                    (None, None) => {}
                    _ => bad_hit += 1,
                }
            }
        }
        let f = |k: usize| k as f64 / n as f64;
        assert!(f(bad_occ) <= MAX_DISAGREE, "{} vs {}: {bad_occ}/{n} visibility differ", a.name(), b.name());
        assert!(f(bad_hit) <= MAX_DISAGREE, "{} vs {}: {bad_hit}/{n} hits differ", a.name(), b.name());
    }

    #[test]
    fn obvhs_matches_brute_force() {
        let (p, t) = scene();
        compare(&ObvhsCaster::new(&p, &t), &BruteForceCaster::new(&p, &t));
    }

    #[test]
    fn embree_matches_brute_force_and_obvhs() {
        if let Err(e) = EmbreeCaster::available() {
            probelight_testkit::skip("Embree 3", &e.to_string());
            return;
        }
        let (p, t) = scene();
        let e = EmbreeCaster::new(&p, &t).unwrap();
        compare(&e, &BruteForceCaster::new(&p, &t));
        compare(&e, &ObvhsCaster::new(&p, &t));
    }

    #[test]
    fn moller_trumbore_barycentrics() {
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let (t, u, v) = intersect_triangle([0.25, 0.5, 1.0], [0.0, 0.0, -1.0], p, 0.0).unwrap();
        assert!((t - 1.0).abs() < 1e-12 && (u - 0.25).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
        // from below too (two-sided), and not behind the origin
        assert!(intersect_triangle([0.25, 0.5, -1.0], [0.0, 0.0, 1.0], p, 0.0).is_some());
        assert!(intersect_triangle([0.25, 0.5, -1.0], [0.0, 0.0, -1.0], p, 0.0).is_none());
    }
}
