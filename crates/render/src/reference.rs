//! The CPU reference renderer: the specification of the GPU renderer's
//! output, pixel by pixel.
//!
//! A ray through every pixel centre (the rasteriser's sample point) is
//! intersected with every triangle (Möller & Trumbore 1997; brute force, so
//! keep scenes small); the nearest hit's barycentric coordinates — which
//! are exactly the perspective-correct interpolation weights the GPU uses —
//! interpolate the per-vertex values of [`scene`](crate::scene), and the
//! fragment formulas are evaluated as in `shaders/render.wgsl`:
//!
//! ```text
//! object:  C = Σ b_i B_i + k_s · probe(reflect(−v, normalize(Σ b_i n_i))),  A = 1
//! ground:  C = backdrop · shadow_ratio(Σ b_i E_s,i, Σ b_i E_u,i),             A = 0
//! miss:    C = backdrop (probe along the ray, plate, or 0),                  A = 0
//! ```
//!
//! The probe is filtered bilinearly with the mapping's own edge rules
//! ([`probelight_probe::mapping::sample_bilinear`], the specification of
//! `mapping_bilinear_taps` in the GPU's `mapping.wgsl`). f64 mapping maths
//! against the GPU's f32 moves the sample point by ~1e-6 pixel, which
//! changes a filtered value by that fraction of the local contrast (and a
//! direction within that of a cube seam or the disc's rim can pick other
//! taps): comparisons allow for a small fraction of such pixels.

use probelight_probe::{HdrImage, Mapping};
use probelight_sh::RadianceSh;

use crate::camera::{cross, dot, normalize, sub, Camera};
use crate::output::RgbaImage;
use crate::renderer::{Backdrop, RenderSettings};
use crate::scene::{pack_lighting, shadow_ratio, PreparedScene};

/// The probe as the reference renderer sees it.
pub struct ProbeView<'a> {
    /// The image.
    pub image: &'a HdrImage,
    /// Its mapping (built for the image's size).
    pub mapping: &'a dyn Mapping,
}

impl ProbeView<'_> {
    /// The probe filtered bilinearly in direction `dir` (unit, world).
    pub fn lookup(&self, dir: [f32; 3]) -> [f32; 3] {
        probelight_probe::mapping::sample_bilinear(self.image, self.mapping, [dir[0] as f64, dir[1] as f64, dir[2] as f64])
    }
}

/// Renders `scene` as the GPU renderer would (module docs), at
/// `settings.width·s × settings.height·s`, box-filtered by `s`.
pub fn render_reference(
    scene: &PreparedScene,
    lighting: &RadianceSh,
    probe: &ProbeView<'_>,
    plate: Option<&HdrImage>,
    settings: &RenderSettings,
    camera: &Camera,
) -> RgbaImage {
    use rayon::prelude::*;
    let s = settings.supersample.max(1);
    let (tw, th) = (settings.width * s, settings.height * s);
    let l = pack_lighting(lighting, scene.order);
    let l00 = [l[0], l[1], l[2]];
    let nv = scene.num_vertices();
    let diffuse: Vec<[f32; 3]> = (0..nv).map(|v| if scene.is_ground(v) { [0.0; 3] } else { scene.vertex_diffuse(&l, v) }).collect();
    let ground: Vec<([f32; 3], [f32; 3])> =
        (0..nv).map(|v| if scene.is_ground(v) { scene.ground_irradiance(&l, v) } else { ([0.0; 3], [0.0; 3]) }).collect();
    let backdrop = |px: f32, py: f32, dir: [f32; 3]| -> [f32; 3] {
        match settings.backdrop {
            Backdrop::Environment => probe.lookup(dir),
            Backdrop::Plate => match plate {
                Some(p) => {
                    let i = ((px * p.width as f32 / tw as f32).floor() as usize).min(p.width - 1);
                    let j = ((py * p.height as f32 / th as f32).floor() as usize).min(p.height - 1);
                    p.get(i, j)
                }
                None => [0.0; 3],
            },
            Backdrop::Transparent => [0.0; 3],
        }
    };
    let mut out = RgbaImage::new(tw as usize, th as usize);
    out.pixels.par_chunks_mut(tw as usize).enumerate().for_each(|(y, row)| {
        for (x, o) in row.iter_mut().enumerate() {
            let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
            let dir = camera.ray_direction(px, py, tw, th);
            let Some((t, b, tri)) = nearest_hit(scene, camera.eye, dir) else {
                let c = backdrop(px, py, dir);
                *o = [c[0], c[1], c[2], 0.0];
                continue;
            };
            let vi = scene.triangles[tri].map(|k| k as usize);
            let lerp = |f: &dyn Fn(usize) -> [f32; 3]| {
                let (a, bb, c) = (f(vi[0]), f(vi[1]), f(vi[2]));
                [0, 1, 2].map(|k| b[0] * a[k] + b[1] * bb[k] + b[2] * c[k])
            };
            // flat interpolation: the provoking (first) vertex decides
            if scene.is_ground(vi[0]) {
                let es = lerp(&|v| ground[v].0);
                let eu = lerp(&|v| ground[v].1);
                let ratio = shadow_ratio(es, eu, l00);
                *o = if settings.backdrop == Backdrop::Transparent {
                    [0.0, 0.0, 0.0, 1.0 - ((ratio[0] + ratio[1] + ratio[2]) / 3.0).clamp(0.0, 1.0)]
                } else {
                    let c = backdrop(px, py, dir);
                    [c[0] * ratio[0], c[1] * ratio[1], c[2] * ratio[2], 0.0]
                };
                continue;
            }
            let mut c = lerp(&|v| diffuse[v]);
            if settings.specular != 0.0 {
                let n = normalize(lerp(&|v| scene.normals[v]));
                let hit = [camera.eye[0] + t * dir[0], camera.eye[1] + t * dir[1], camera.eye[2] + t * dir[2]];
                let v = normalize(sub(camera.eye, hit));
                let nv = dot(n, v);
                let r = [2.0 * nv * n[0] - v[0], 2.0 * nv * n[1] - v[1], 2.0 * nv * n[2] - v[2]];
                let spec = probe.lookup(normalize(r));
                (0..3).for_each(|k| c[k] += settings.specular * spec[k]);
            }
            *o = [c[0], c[1], c[2], 1.0];
        }
    });
    out.downsample(s as usize)
}

/// Nearest intersection `(t, barycentrics, triangle)` of the ray
/// `origin + t·dir`, `t > 0`, both faces (no culling, as the GPU draws).
pub fn nearest_hit(scene: &PreparedScene, origin: [f32; 3], dir: [f32; 3]) -> Option<(f32, [f32; 3], usize)> {
    let mut best: Option<(f32, [f32; 3], usize)> = None;
    for (i, tri) in scene.triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|k| scene.positions[k as usize]);
        // Möller–Trumbore
        let e1 = sub(b, a);
        let e2 = sub(c, a);
        let p = cross(dir, e2);
        let det = dot(e1, p);
        if det.abs() < 1e-12 {
            continue;
        }
        let inv = 1.0 / det;
        let s = sub(origin, a);
        let u = dot(s, p) * inv;
        if !(0.0..=1.0).contains(&u) {
            continue;
        }
        let q = cross(s, e1);
        let v = dot(dir, q) * inv;
        if v < 0.0 || u + v > 1.0 {
            continue;
        }
        let t = dot(e2, q) * inv;
        if t > 0.0 && best.is_none_or(|(bt, _, _)| t < bt) {
            best = Some((t, [1.0 - u - v, u, v], i));
        }
    }
    best
}
