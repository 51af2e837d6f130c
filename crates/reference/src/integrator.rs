//! One camera sample: the path tracer proper.
//!
//! # What a sample computes
//!
//! The camera ray through `(px, py)` ([`Camera::ray_direction`], the ray
//! the renderers cast through the same point) finds the nearest triangle;
//! then, with the renderer's meaning of each outcome
//! ([`probelight_render`]'s `cpu_shade` docs):
//!
//! ```text
//! object:  C = L_o(x, ω_o),  A = 1           L_o by path tracing (below)
//! ground:  C = backdrop · π L_o¹(x) / E_u(x), A = 0   (shadow catcher; transparent: C = 0, A = 1 − ratio)
//! miss:    C = backdrop (probe along the ray, plate, or 0), A = 0
//! ```
//!
//! where `L_o¹` is the exit radiance of the ground point as a white
//! (albedo 1) Lambertian surface, so `π L_o¹ = E_s`, the irradiance it
//! receives with the object present (shadowed, plus the light the object
//! reflects onto it when `bounces > 0`), and `E_u` the unoccluded
//! irradiance of the environment ([`Environment::irradiance`], exact per
//! ground vertex and interpolated as the renderer interpolates its `E_u`);
//! the ratio goes through the renderer's own [`shadow_ratio`].
//!
//! # Path tracing
//!
//! At each surface vertex (at most `1 + bounces` of them) the material is
//! the renderer's: `LobeSum<Lambert, Mirror>` with the interpolated vertex
//! albedo and `k_s` (objects), Lambert alone (the ground as a reflector).
//! With the scene's materials set ([`FrameContext::materials`]) an object
//! vertex is instead its glTF metallic-roughness material
//! ([`MetallicRoughness`]: base colour, metallic and roughness read as the
//! renderer's glossy path reads them,
//! [`PreparedSurface::sample`]), without `k_s` (as the renderer: the
//! material's own specular replaces it), and its emission is added
//! (`β·L_e`, reached by BSDF sampling only: emitters are not light-sampled);
//! the ground stays the shadow catcher and a Lambertian reflector.
//! Direct light is estimated by both strategies combined with the power
//! heuristic (Veach & Guibas, *Optimally Combining Sampling Techniques for
//! Monte Carlo Rendering*, SIGGRAPH 1995; β = 2):
//!
//! ```text
//! light:  f · L · cos θ · w_l / p_l,   w_l = p_l² / (p_l² + p_b²)   (ω ~ environment, shadow ray)
//! BSDF:   (f cos θ / p_b) · L · w_b,   w_b = p_b² / (p_l² + p_b²)   (ω ~ BSDF, when its ray escapes)
//! ```
//!
//! with `p_l` the environment's (MIS-compensated) density and `p_b` the
//! BSDF's smooth density. A BSDF ray that hits a surface continues the path
//! there (throughput `f cos/p_b`) if bounces remain (at the last vertex
//! the BSDF ray only asks whether it escapes: an occlusion query, which
//! stops at any hit); a surface hit from
//! behind (its interpolated normal facing the ray) sends no light, as in
//! the interreflected bake. Delta (mirror) directions get weight 1 and no
//! light sample.
//!
//! # Conventions shared with the renderer
//!
//! * A surface is shaded on the side its interpolated normal points to,
//!   from whichever side the camera sees it (the transfer integrates that
//!   hemisphere, and the renderer draws it the same from both sides).
//! * The ground is recognised by its first (provoking) vertex.
//! * Camera rays that miss and mirror chains from the camera see the
//!   probe filtered bilinearly ([`ProbeView::lookup`](probelight_render::reference::ProbeView::lookup)); light reached
//!   after a diffuse vertex is the piecewise-constant `L(ω)` that the
//!   environment's density is exact for (see [`crate::environment`]).
//! * Secondary rays start `ε` off the surface along the geometric normal,
//!   on the side they leave towards (`ε = 2·10⁻⁴ ×` the scene's bounding
//!   radius, the bake's `offset · diagonal`).

use probelight_probe::HdrImage;
use probelight_render::scene::{shadow_ratio, PreparedScene};
use probelight_render::{plate_texel, Backdrop, Camera};
use probelight_sh::linalg::f32::{cross, dot, normalize, sub};
use probelight_transfer::trace::{Hit, RayCaster};

use probelight_render::glossy::PreparedSurface;

use crate::bsdf::{Bsdf, BsdfSample, Lambert, LobeSum, MetallicRoughness, Mirror, ShadingFrame};
use crate::environment::Environment;
use crate::rng::SampleRng;

/// The power heuristic `a² / (a² + b²)` (β = 2), 1 when `b = 0`.
#[inline]
pub fn power_heuristic(a: f32, b: f32) -> f32 {
    let (a2, b2) = (a * a, b * b);
    if b2 == 0.0 {
        1.0
    } else {
        a2 / (a2 + b2)
    }
}

/// The BSDF of one path vertex (module docs).
#[derive(Debug, Clone, Copy)]
pub enum VertexBsdf {
    /// The renderer's diffuse + mirror (no materials, the ground, the catcher).
    Classic(LobeSum<Lambert, Mirror>),
    /// A glTF metallic-roughness material.
    Material(MetallicRoughness),
}

impl Bsdf for VertexBsdf {
    #[inline]
    fn eval(&self, wo: [f32; 3], wi: [f32; 3]) -> [f32; 3] {
        match self {
            Self::Classic(b) => b.eval(wo, wi),
            Self::Material(b) => b.eval(wo, wi),
        }
    }
    #[inline]
    fn pdf(&self, wo: [f32; 3], wi: [f32; 3]) -> f32 {
        match self {
            Self::Classic(b) => b.pdf(wo, wi),
            Self::Material(b) => b.pdf(wo, wi),
        }
    }
    #[inline]
    fn sample(&self, wo: [f32; 3], uc: f32, u: [f32; 2]) -> Option<BsdfSample> {
        match self {
            Self::Classic(b) => b.sample(wo, uc, u),
            Self::Material(b) => b.sample(wo, uc, u),
        }
    }
    #[inline]
    fn has_smooth_part(&self) -> bool {
        match self {
            Self::Classic(b) => b.has_smooth_part(),
            Self::Material(b) => b.has_smooth_part(),
        }
    }
    #[inline]
    fn weight(&self) -> f32 {
        match self {
            Self::Classic(b) => b.weight(),
            Self::Material(b) => b.weight(),
        }
    }
}

/// A point on a triangle, with what shading needs.
#[derive(Debug, Clone, Copy)]
pub struct Surface {
    /// Position.
    pub p: [f32; 3],
    /// Unit geometric normal (of the triangle's winding).
    pub ng: [f32; 3],
    /// Unit interpolated (shading) normal.
    pub ns: [f32; 3],
    /// Barycentric weights.
    pub b: [f32; 3],
    /// Triangle index.
    pub triangle: usize,
    /// Whether it belongs to the ground plane (first vertex).
    pub ground: bool,
}

/// Everything one frame's samples read (made once per frame by the renderer).
pub struct FrameContext<'a> {
    /// The scene.
    pub scene: &'a PreparedScene,
    /// Its ray caster.
    pub caster: &'a dyn RayCaster,
    /// Ray offset (module docs).
    pub epsilon: f32,
    /// The probe frame as a light.
    pub env: &'a Environment,
    /// `E_u` per ground vertex (`index − ground_start`).
    pub ground_eu: &'a [[f32; 3]],
    /// The probe's `L_00` per channel (the ratio's "no light" threshold).
    pub l00: [f32; 3],
    /// The backdrop.
    pub backdrop: Backdrop,
    /// The plate, for [`Backdrop::Plate`].
    pub plate: Option<&'a HdrImage>,
    /// `k_s`.
    pub specular: f32,
    /// The scene's materials, when objects are shaded with them (module docs).
    pub materials: Option<&'a PreparedSurface>,
    /// Indirect bounces after the first vertex.
    pub bounces: u32,
    /// The camera.
    pub camera: &'a Camera,
    /// Image size.
    pub size: (u32, u32),
}

impl FrameContext<'_> {
    /// The surface of `hit` on the ray `origin + t·dir`.
    pub fn surface(&self, hit: &Hit) -> Surface {
        let triangle = hit.triangle as usize;
        let vi = self.scene.triangles[triangle].map(|k| k as usize);
        let b = [1.0 - hit.u - hit.v, hit.u, hit.v];
        let [p0, p1, p2] = vi.map(|k| self.scene.positions[k]);
        let p = [0, 1, 2].map(|c| b[0] * p0[c] + b[1] * p1[c] + b[2] * p2[c]);
        let ng = normalize(cross(sub(p1, p0), sub(p2, p0)));
        let n = vi.map(|k| self.scene.normals[k]);
        let ns = normalize([0, 1, 2].map(|c| b[0] * n[0][c] + b[1] * n[1][c] + b[2] * n[2][c]));
        let ns = if ns.iter().all(|c| c.is_finite()) { ns } else { ng };
        Surface { p, ng, ns, b, triangle, ground: self.scene.is_ground(vi[0]) }
    }

    pub(crate) fn lerp(&self, s: &Surface, f: impl Fn(usize) -> [f32; 3]) -> [f32; 3] {
        let vi = self.scene.triangles[s.triangle].map(|k| k as usize);
        let (x, y, z) = (f(vi[0]), f(vi[1]), f(vi[2]));
        [0, 1, 2].map(|c| s.b[0] * x[c] + s.b[1] * y[c] + s.b[2] * z[c])
    }

    /// The BSDF of vertex `s` and its emission (`None`: none), `catcher`:
    /// it is the shadow catcher's camera vertex, white Lambert (module docs).
    pub(crate) fn vertex_bsdf(&self, s: &Surface, catcher: bool) -> (VertexBsdf, Option<[f32; 3]>) {
        if let Some(m) = self.materials.filter(|_| !s.ground && !catcher) {
            let albedo = self.lerp(s, |v| self.scene.albedo[v]);
            let corners = self.scene.triangles[s.triangle].map(|k| k as usize);
            let (base, metallic, roughness, emissive) = m.sample(corners, s.b, albedo);
            let e = emissive.iter().any(|&x| x > 0.0).then_some(emissive);
            return (VertexBsdf::Material(MetallicRoughness::new(base, metallic, roughness)), e);
        }
        let albedo = if catcher { [1.0; 3] } else { self.lerp(s, |v| self.scene.albedo[v]) };
        let ks = if s.ground || catcher { 0.0 } else { self.specular };
        (VertexBsdf::Classic(LobeSum { a: Lambert { albedo }, b: Mirror { weight: ks } }), None)
    }

    /// The origin of a ray leaving `s` towards `dir` (module docs).
    #[inline]
    pub(crate) fn offset(&self, s: &Surface, dir: [f32; 3]) -> [f32; 3] {
        let e = if dot(s.ng, dir) >= 0.0 { self.epsilon } else { -self.epsilon };
        [s.p[0] + e * s.ng[0], s.p[1] + e * s.ng[1], s.p[2] + e * s.ng[2]]
    }

    fn occluded(&self, s: &Surface, dir: [f32; 3]) -> bool {
        let mut out = [false];
        self.caster.occluded(self.offset(s, dir), &[dir], 0.0, &mut out);
        out[0]
    }

    fn intersect(&self, origin: [f32; 3], dir: [f32; 3]) -> Option<Hit> {
        let mut out = [None];
        self.caster.intersect(origin, &[dir], 0.0, &mut out);
        out[0]
    }

    /// The backdrop at sample point `(px, py)` with camera ray `dir`.
    pub(crate) fn background(&self, px: f32, py: f32, dir: [f32; 3]) -> [f32; 3] {
        match self.backdrop {
            Backdrop::Environment => self.env.probe_view().lookup(dir),
            Backdrop::Plate => self.plate.map_or([0.0; 3], |p| plate_texel(p, self.size, px, py)),
            Backdrop::Transparent => [0.0; 3],
        }
    }

    /// Linear RGB + coverage of one camera sample at `(px, py)` (module docs).
    pub fn sample(&self, px: f32, py: f32, rng: &mut SampleRng) -> [f32; 4] {
        let (w, h) = self.size;
        let dir = self.camera.ray_direction(px, py, w, h);
        let Some(hit) = self.intersect(self.camera.eye, dir) else {
            let c = self.background(px, py, dir);
            return [c[0], c[1], c[2], 0.0];
        };
        let s = self.surface(&hit);
        let wo = [-dir[0], -dir[1], -dir[2]];
        if !s.ground {
            let c = self.radiance(s, wo, rng, false);
            return [c[0], c[1], c[2], 1.0];
        }
        let lo = self.radiance(s, wo, rng, true);
        self.catcher(px, py, dir, &s, lo)
    }

    /// The shadow catcher's sample at `(px, py)` (camera ray `dir`) from
    /// the exit radiance `lo` of its white Lambertian ground point `s`
    /// (module docs).
    pub(crate) fn catcher(&self, px: f32, py: f32, dir: [f32; 3], s: &Surface, lo: [f32; 3]) -> [f32; 4] {
        let start = self.scene.ground_start as usize;
        let eu = self.lerp(s, |v| self.ground_eu[v - start]);
        let es = lo.map(|x| x * std::f32::consts::PI);
        let ratio = shadow_ratio(es, eu, self.l00);
        if self.backdrop == Backdrop::Transparent {
            // unclamped per sample; the pixel's mean is clamped (renderer: per sample)
            [0.0, 0.0, 0.0, 1.0 - (ratio[0] + ratio[1] + ratio[2]) / 3.0]
        } else {
            let c = self.background(px, py, dir);
            [c[0] * ratio[0], c[1] * ratio[1], c[2] * ratio[2], 0.0]
        }
    }

    /// Exit radiance towards `wo` of camera vertex `first` by path tracing
    /// (module docs); `catcher`: the vertex is the shadow catcher, shaded
    /// as white Lambert.
    pub fn radiance(&self, first: Surface, wo: [f32; 3], rng: &mut SampleRng, catcher: bool) -> [f32; 3] {
        let mut l = [0.0f32; 3];
        let mut beta = [1.0f32; 3];
        let (mut s, mut wo, mut camera_chain) = (first, wo, true);
        let env = self.env;
        for depth in 0..=self.bounces {
            let (bsdf, emission) = self.vertex_bsdf(&s, catcher && depth == 0);
            if let Some(e) = emission {
                (0..3).for_each(|c| l[c] += beta[c] * e[c]);
            }
            let frame = ShadingFrame::new(s.ns);
            let mut wo_l = frame.to_local(wo);
            if depth == 0 {
                // seen from behind: shaded on the normal's side (module docs)
                wo_l[2] = wo_l[2].abs();
            }
            // light sampling (a uniform pair always drawn: streams stay aligned)
            let ul = [rng.uniform_f64(), rng.uniform_f64()];
            if bsdf.has_smooth_part() {
                if let Some(ls) = env.sample(ul) {
                    let wi_l = frame.to_local(ls.dir);
                    let f = bsdf.eval(wo_l, wi_l);
                    if wi_l[2] > 0.0 && f.iter().any(|&x| x > 0.0) && !self.occluded(&s, ls.dir) {
                        let w = power_heuristic(ls.pdf, bsdf.pdf(wo_l, wi_l)) * wi_l[2] / ls.pdf;
                        (0..3).for_each(|c| l[c] += beta[c] * f[c] * ls.radiance[c] * w);
                    }
                }
            }
            // BSDF sampling
            let uc = rng.uniform();
            let Some(bs) = bsdf.sample(wo_l, uc, rng.uniform2()) else { break };
            (0..3).for_each(|c| beta[c] *= bs.weight[c]);
            if beta.iter().all(|&x| x <= 0.0) {
                break;
            }
            let wi = normalize(frame.to_world(bs.wi));
            camera_chain &= bs.delta;
            let escaped = |l: &mut [f32; 3]| {
                let (le, w) = if bs.delta {
                    (if camera_chain { env.probe_view().lookup(wi) } else { env.eval(wi).0 }, 1.0)
                } else {
                    let (le, pdf) = env.eval(wi);
                    (le, power_heuristic(bs.pdf, pdf))
                };
                (0..3).for_each(|c| l[c] += beta[c] * le[c] * w);
            };
            if depth == self.bounces {
                // the path ends here: whether the ray escapes is all it needs
                if !self.occluded(&s, wi) {
                    escaped(&mut l);
                }
                break;
            }
            match self.intersect(self.offset(&s, wi), wi) {
                None => {
                    escaped(&mut l);
                    break;
                }
                Some(hit) => {
                    let next = self.surface(&hit);
                    if dot(next.ns, wi) >= 0.0 {
                        break; // its back: no light
                    }
                    s = next;
                    wo = [-wi[0], -wi[1], -wi[2]];
                }
            }
        }
        l
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_heuristic_weights_sum_to_one() {
        for (a, b) in [(1.0f32, 2.0f32), (0.3, 0.0), (5.0, 0.01)] {
            assert!((power_heuristic(a, b) + power_heuristic(b, a) - 1.0).abs() < 1e-6);
        }
        assert_eq!(power_heuristic(2.0, 0.0), 1.0);
    }
}
