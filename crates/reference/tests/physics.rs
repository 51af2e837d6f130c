//! The path tracer against analytic results and against the renderer's
//! own brute-force reference, each with its tolerance stated.
//!
//! Monte Carlo checks are statistical: a pixel's error is compared with
//! its own estimated standard deviation (the variance image), with a
//! margin for what is not noise (named where it applies: a tessellated
//! sphere's normals, a bake's sampling error).

use std::f64::consts::PI;
use std::sync::Arc;

use probelight_probe::mapping::{MappingKind, MappingSpec, ProbeAxes};
use probelight_probe::HdrImage;
use probelight_reference::rng::SampleRng;
use probelight_reference::{
    Environment, EnvironmentConfig, PixelFilter, ProbeGeometry, ReferenceError, ReferenceImage, ReferenceRenderer, ReferenceSettings,
    Tracing,
};
use probelight_render::{Backdrop, CameraSpec, CpuRenderer, RenderSettings};
use probelight_sh::RadianceSh;
use probelight_transfer::procedural::uv_sphere;
use probelight_transfer::{bake, Backend, BakeOptions, GroundPlane, Mesh, Progress, PrtScene, SamplePattern, Scene, TransferKind};

fn unshadowed(scene: &Scene) -> PrtScene {
    let t =
        bake(scene, None, &BakeOptions { kind: TransferKind::Unshadowed, order: 2, ..Default::default() }, &Progress::default()).unwrap();
    PrtScene::new(scene, t, "{}".into())
}

/// A unit sphere at the origin, albedo `rho`, finely tessellated (64 × 128)
/// so that its interpolated normals are within ~0.025 rad of the facets'.
fn sphere(rho: [f32; 3]) -> PrtScene {
    unshadowed(&Scene::build(&[uv_sphere([0.0; 3], 1.0, 64, 128, None)], Some(rho), rho, None))
}

/// A lat-long `w × w/2` of radiance `base`, with the rows `j < cap_rows`
/// (the polar cap `θ < α = π·cap_rows/(w/2)` about +Y, exactly) at `cap`.
fn cap_sky(w: usize, base: f32, cap_rows: usize, cap: f32) -> HdrImage {
    let h = w / 2;
    let mut im = HdrImage::new(w, h);
    for j in 0..h {
        for i in 0..w {
            *im.get_mut(i, j) = [if j < cap_rows { cap } else { base }; 3];
        }
    }
    im
}

fn latlong() -> MappingSpec {
    MappingSpec::new(MappingKind::Equirect)
}

fn render(scene: &PrtScene, settings: ReferenceSettings, probe: HdrImage, camera: &CameraSpec) -> ReferenceImage {
    let mut r = ReferenceRenderer::new(scene, settings).unwrap();
    r.set_probe_frame(Arc::new(probe), &latlong(), &ProbeAxes::Default).unwrap();
    let cam = r.camera(camera);
    r.render(&cam, 0, &|_| {}, None).unwrap()
}

/// The interpolated (shading) normal the mesh has where the ray through
/// pixel centre `(x, y)` hits it (the renderer's brute-force intersection),
/// or `None` for a miss.
fn mesh_normal(scene: &PrtScene, cam: &probelight_render::Camera, x: usize, y: usize, size: (u32, u32)) -> Option<[f64; 3]> {
    let p = probelight_render::PreparedScene::new(scene).unwrap();
    let d = cam.ray_direction(x as f32 + 0.5, y as f32 + 0.5, size.0, size.1);
    let (_, b, tri) = probelight_render::reference::nearest_hit(&p, cam.eye, d)?;
    let n = p.triangles[tri].map(|k| p.normals[k as usize]);
    let v = [0, 1, 2].map(|c| (b[0] * n[0][c] + b[1] * n[1][c] + b[2] * n[2][c]) as f64);
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    Some(v.map(|c| c / l))
}

/// White furnace: a sphere of albedo ρ under a constant environment of
/// radiance 1 reflects exactly ρ (`∫ ρ/π · 1 · cos dω = ρ`), and the
/// backdrop is 1. Every object pixel within 5 of its own σ plus 1e-3·ρ
/// (rays in the sliver between a facet and its interpolated normal's
/// hemisphere are shadowed by the facet: < 1e-3 of the cosine weight at
/// this tessellation); the mean over the object within 5 σ_mean + 1e-3·ρ.
/// Direct light only and with bounces (a convex object sees no other
/// surface: the same result).
#[test]
fn white_furnace() {
    let size = (32u32, 32u32);
    for (rho, bounces) in [(1.0f32, 0u32), (1.0, 3), (0.5, 0)] {
        let scene = sphere([rho; 3]);
        let s = ReferenceSettings { width: size.0, height: size.1, spp: 48, bounces, filter: PixelFilter::Point, ..Default::default() };
        let img = render(
            &scene,
            s,
            cap_sky(64, 1.0, 0, 1.0),
            &CameraSpec::LookAt { eye: [0.0, 0.5, 3.5], target: [0.0; 3], up: [0.0, 1.0, 0.0], fov_y_deg: 40.0 },
        );
        let (mut sum, mut var, mut n) = (0.0f64, 0.0f64, 0usize);
        for (p, v) in img.color.pixels.iter().zip(&img.variance.pixels) {
            if p[3] == 0.0 {
                assert!((0..3).all(|c| (p[c] - 1.0).abs() < 1e-6), "backdrop {p:?}");
                continue;
            }
            for c in 0..3 {
                let sd = (v[c] as f64).sqrt();
                assert!((p[c] as f64 - rho as f64).abs() <= 5.0 * sd + 1e-3 * rho as f64, "ρ {rho} bounces {bounces}: {p:?} ± {sd}");
            }
            sum += p[1] as f64;
            var += v[1] as f64;
            n += 1;
        }
        assert!(n > 200, "the sphere fills the view");
        let (mean, sd) = (sum / n as f64, var.sqrt() / n as f64);
        assert!((mean - rho as f64).abs() <= 5.0 * sd + 1e-3 * rho as f64, "ρ {rho}: mean {mean} ± {sd}");
    }
}

/// Exit radiance of a point of the unit sphere with normal `n` under a
/// constant environment `l_c` plus a polar cap of radiance `l_d` and
/// angular radius `alpha` about +Y (instead of `l_c` there), for a cap
/// wholly above the point's horizon: `ρ/π · (π l_c + (l_d − l_c) π sin²α cos θ)`
/// (the cosine-weighted solid angle of a cap is `π sin²α cos θ` while it
/// is above the horizon).
/// `None` where the horizon cuts the cap.
fn sphere_under_cap(n: [f64; 3], rho: f64, l_c: f64, l_d: f64, alpha: f64) -> Option<f64> {
    let theta = n[1].clamp(-1.0, 1.0).acos();
    let cap = if theta <= PI / 2.0 - alpha {
        PI * alpha.sin().powi(2) * theta.cos()
    } else if theta >= PI / 2.0 + alpha {
        0.0
    } else {
        return None;
    };
    Some(rho / PI * (PI * l_c + (l_d - l_c) * cap))
}

const CAP_CAMERA: CameraSpec = CameraSpec::LookAt { eye: [0.0, 1.2, 3.4], target: [0.0; 3], up: [0.0, 1.0, 0.0], fov_y_deg: 40.0 };

/// A sphere under a constant environment plus a small disc light (a cap
/// of α = 11.25° and 250× the background radiance): every object pixel
/// whose shading normal (the mesh's interpolated normal at the hit) sees
/// the cap wholly or not at all (at least 1° from the boundary) agrees with
/// the analytic value at that normal within 5 σ plus 0.2 % (the facets
/// shadow the sliver below their interpolated normal's horizon: < 1e-3 of
/// the cosine weight); the mean relative error over those pixels is below
/// 5 standard errors of that mean plus 1e-3 (no bias beyond noise and the
/// sliver).
#[test]
fn sphere_under_a_disc_light() {
    let size = (48u32, 48u32);
    let (rho, l_c, l_d, rows) = (0.8, 0.2, 50.0, 8usize);
    let alpha = PI * rows as f64 / 128.0;
    let scene = sphere([rho as f32; 3]);
    let s = ReferenceSettings { width: size.0, height: size.1, spp: 128, filter: PixelFilter::Point, ..Default::default() };
    let img = render(&scene, s, cap_sky(256, l_c as f32, rows, l_d as f32), &CAP_CAMERA);
    let cam = ReferenceRenderer::new(&scene, s).unwrap().camera(&CAP_CAMERA);
    let (mut n, mut rel_sum, mut sd_sum) = (0usize, 0.0f64, 0.0f64);
    for y in 0..size.1 as usize {
        for x in 0..size.0 as usize {
            let p = img.color.get(x, y);
            let Some(nrm) = mesh_normal(&scene, &cam, x, y, size) else { continue };
            if p[3] != 1.0 {
                continue;
            }
            let theta = nrm[1].clamp(-1.0, 1.0).acos();
            if (theta - (PI / 2.0 - alpha)).abs() < 1f64.to_radians() || (theta - (PI / 2.0 + alpha)).abs() < 1f64.to_radians() {
                continue;
            }
            let Some(exact) = sphere_under_cap(nrm, rho, l_c, l_d, alpha) else { continue };
            let sd = (img.variance.get(x, y)[1] as f64).sqrt();
            let err = p[1] as f64 - exact;
            assert!(err.abs() <= 5.0 * sd + 2e-3 * exact, "({x},{y}) θ {:.1}°: {} vs {exact} ± {sd}", theta.to_degrees(), p[1]);
            n += 1;
            rel_sum += err / exact;
            sd_sum += (sd / exact).powi(2);
        }
    }
    assert!(n > 300, "{n} pixels compared");
    let (mean, se) = (rel_sum / n as f64, sd_sum.sqrt() / n as f64);
    assert!(mean.abs() < 5.0 * se + 1e-3, "mean relative error {mean} ± {se}");
}

/// Convergence ∝ 1/√spp: the RMS difference of two renders with different
/// seeds (no bias enters a difference) shrinks by 2 (1.7 … 2.35) for every
/// 4× samples, and the variance images predict it (the mean squared
/// difference equals the mean summed variance within 25 %).
#[test]
fn converges_as_one_over_sqrt_spp() {
    let size = (32u32, 32u32);
    let scene = sphere([0.8; 3]);
    let sky = cap_sky(128, 0.2, 4, 50.0);
    let (mut rms, mut ratios) = (Vec::new(), Vec::new());
    for spp in [16u32, 64, 256] {
        let s = ReferenceSettings { width: size.0, height: size.1, spp, filter: PixelFilter::Point, ..Default::default() };
        let a = render(&scene, s, sky.clone(), &CAP_CAMERA);
        let b = render(&scene, ReferenceSettings { seed: 99, ..s }, sky.clone(), &CAP_CAMERA);
        let (mut d2, mut v, mut n) = (0.0f64, 0.0f64, 0usize);
        for k in 0..a.color.pixels.len() {
            if a.color.pixels[k][3] > 0.0 {
                d2 += (a.color.pixels[k][1] as f64 - b.color.pixels[k][1] as f64).powi(2);
                v += a.variance.pixels[k][1] as f64 + b.variance.pixels[k][1] as f64;
                n += 1;
            }
        }
        let ratio = d2 / v;
        eprintln!("spp {spp}: ratio {ratio} rms {}", (d2 / n as f64).sqrt());
        ratios.push(ratio);
        rms.push((d2 / n as f64).sqrt());
    }
    for w in rms.windows(2) {
        let r = w[0] / w[1];
        assert!((1.7..2.35).contains(&r), "RMS {rms:?}: ratio {r} per 4× samples");
    }
    for r in ratios {
        assert!((0.75..1.25).contains(&r), "squared difference / predicted variance = {r}");
    }
}

/// A quad `[x0, x1] × [z0, z1]` at height `y`, normal +Y.
fn quad(x0: f32, x1: f32, z0: f32, z1: f32, y: f32) -> Mesh {
    Mesh {
        positions: vec![[x0, y, z0], [x0, y, z1], [x1, y, z1], [x1, y, z0]],
        normals: Some(vec![[0.0, 1.0, 0.0]; 4]),
        colors: None,
        triangles: vec![[0, 1, 2], [0, 2, 3]],
    }
}

/// The irradiance at `(x, 0, z)` of a plane under a polar cap (radiance
/// `l_d`, radius `alpha`) with the half-plane `{y = h, x < 0}` above it:
/// `l_d ∫_cap V(ω) cos θ dω`, V = 0 where the ray meets the half-plane
/// (`x + h ω_x/ω_y < 0`) — by a 400 × 1600 midpoint rule in `(θ, φ)`
/// (independent of the path tracer; error ~1e-5 relative).
fn penumbra_irradiance(x: f64, h: f64, l_d: f64, alpha: f64) -> f64 {
    let (nt, np) = (400, 1600);
    let mut e = 0.0;
    for a in 0..nt {
        let t = (a as f64 + 0.5) * alpha / nt as f64;
        let (st, ct) = t.sin_cos();
        for b in 0..np {
            let phi = (b as f64 + 0.5) * 2.0 * PI / np as f64;
            let wx = st * phi.cos();
            if x + h * wx / ct >= 0.0 {
                e += ct * st;
            }
        }
    }
    l_d * e * (alpha / nt as f64) * (2.0 * PI / np as f64)
}

/// A plane half-shadowed by an occluder under a disc light (the cap of
/// α = 5.6° alone, black elsewhere): along the penumbra the exit radiance
/// `ρ/π · E(x)` matches the quadrature of the visible part of the cap
/// within 5 standard deviations plus 0.2 % of the unshadowed value (the
/// float offset of the rays), in the umbra it is 0, outside it the full
/// `ρ l_d sin²α`; and the penumbra is really sampled (pixels strictly
/// between). The deviation is the estimator's own where the sample
/// variance cannot see it: a point that sees a fraction `f` of the cap
/// gets a light sample through with probability ≈ `f`, so σ ≥
/// `full · √(f(1−f)/spp)` even when no sample got through.
#[test]
fn penumbra_under_a_disc_light() {
    let size = (64u32, 40u32);
    let (rho, h, l_d, rows) = (0.5f64, 1.0f64, 100.0f64, 8usize);
    let alpha = PI * rows as f64 / 256.0;
    let plane = quad(-6.0, 6.0, -6.0, 6.0, 0.0);
    let occluder = quad(-6.0, 0.0, -6.0, 6.0, h as f32);
    let scene = unshadowed(&Scene::build(&[plane, occluder], Some([rho as f32; 3]), [rho as f32; 3], None));
    let camera = CameraSpec::LookAt { eye: [0.0, 0.6, 1.6], target: [0.0, 0.0, 0.0], up: [0.0, 1.0, 0.0], fov_y_deg: 30.0 };
    let s = ReferenceSettings { width: size.0, height: size.1, spp: 96, filter: PixelFilter::Point, ..Default::default() };
    let img = render(&scene, s, cap_sky(512, 0.0, rows, l_d as f32), &camera);
    let cam = ReferenceRenderer::new(&scene, s).unwrap().camera(&camera);
    let full = rho / PI * l_d * PI * alpha.sin().powi(2);
    let mut between = 0;
    for y in 0..size.1 as usize {
        for x in 0..size.0 as usize {
            let d = cam.ray_direction(x as f32 + 0.5, y as f32 + 0.5, size.0, size.1).map(|c| c as f64);
            let e = cam.eye.map(|c| c as f64);
            if d[1] >= 0.0 {
                continue;
            }
            let t = -e[1] / d[1];
            let px = e[0] + t * d[0];
            let pz = e[2] + t * d[2];
            if pz.abs() > 5.0 || px.abs() > 5.0 {
                continue;
            }
            let exact = rho / PI * penumbra_irradiance(px, h, l_d, alpha);
            let p = img.color.get(x, y)[1] as f64;
            let f = (exact / full).clamp(0.0, 1.0);
            let sd = (img.variance.get(x, y)[1] as f64).sqrt().max(full * (f * (1.0 - f) / s.spp as f64).sqrt());
            assert!((p - exact).abs() <= 5.0 * sd + 2e-3 * full, "({x},{y}) x = {px:.4}: {p} vs {exact} ± {sd}");
            if exact > 0.05 * full && exact < 0.95 * full {
                between += 1;
            }
        }
    }
    assert!(between >= 20, "only {between} penumbra pixels");
}

/// The same camera ray hits the same pixel in both renderers: with the
/// point filter, the reference's coverage equals the CPU renderer's
/// (no supersampling) pixel for pixel — same rays, same caster — and the
/// backdrop pixels are the renderer's own values, bit for bit.
#[test]
fn same_rays_as_the_renderer() {
    let meshes = [uv_sphere([0.0, 0.6, 0.0], 0.5, 12, 24, None), uv_sphere([0.55, 0.3, 0.6], 0.3, 8, 16, None)];
    let scene = unshadowed(&Scene::build(&meshes, None, [0.7, 0.55, 0.4], Some(GroundPlane { cells: 8, scale: 4.0 })));
    let (w, h) = (40u32, 30u32);
    let mut sky = cap_sky(64, 0.3, 3, 5.0);
    for (k, p) in sky.pixels.iter_mut().enumerate() {
        p[0] += 0.01 * (k % 13) as f32; // texture, so a wrong lookup would show
    }
    let spec = CameraSpec::Orbit { az_deg: 25.0, el_deg: 10.0, distance: None, fov_y_deg: 40.0 };
    let s = ReferenceSettings { width: w, height: h, spp: 2, filter: PixelFilter::Point, ..Default::default() };
    let refimg = render(&scene, s, sky.clone(), &spec);
    let mut cpu = CpuRenderer::new(&scene, RenderSettings { width: w, height: h, supersample: 1, ..Default::default() }).unwrap();
    cpu.set_probe_frame(&sky, &latlong(), &ProbeAxes::Default).unwrap();
    let cam = cpu.camera(&spec);
    assert_eq!(cam, ReferenceRenderer::new(&scene, s).unwrap().camera(&spec), "the same camera");
    let rt = cpu.render(&cam);
    let (mut objects, mut misses) = (0, 0);
    for (k, (a, b)) in refimg.color.pixels.iter().zip(&rt.pixels).enumerate() {
        assert_eq!(a[3], b[3], "pixel {k}: coverage");
        objects += (a[3] == 1.0) as usize;
        let ray = cam.ray_direction((k % w as usize) as f32 + 0.5, (k / w as usize) as f32 + 0.5, w, h);
        let hit = probelight_render::reference::nearest_hit(cpu.scene(), cam.eye, ray);
        if hit.is_none() {
            assert_eq!(a[..3], b[..3], "pixel {k}: backdrop");
            misses += 1;
        }
    }
    assert!(objects > 100 && misses > 100, "{objects} object and {misses} backdrop pixels");
}

/// The diffuse shadowed limit equals the renderer's brute-force reference:
/// under a band-limited sky (an order-3 SH function, which shadowed PRT of
/// order 3 integrates exactly but for the bake's sampling), a sphere over
/// a shadow-catching ground renders the same in both: object and ground
/// pixels each agree on average within 1.5 % and 95 % of them within 8 %
/// (the bake's 1024 Hammersley directions and the per-vertex
/// interpolation of shadows across triangles are the renderer's
/// approximations — largest where the sphere meets its own shadow on the
/// ground; the reference's noise is below 1 % at 256 spp).
#[test]
fn shadowed_limit_equals_the_render_reference() {
    let meshes = [uv_sphere([0.0, 0.6, 0.0], 0.5, 32, 64, None)];
    let scene = Scene::build(&meshes, None, [0.7, 0.55, 0.4], Some(GroundPlane { cells: 40, scale: 3.0 }));
    let caster = Backend::Obvhs.build(&scene.positions, &scene.triangles).unwrap();
    let opts =
        BakeOptions { kind: TransferKind::Shadowed, order: 3, samples: 1024, pattern: SamplePattern::Hammersley, ..Default::default() };
    let t = bake(&scene, Some(caster.as_ref()), &opts, &Progress::default()).unwrap();
    let prt = PrtScene::new(&scene, t, "{}".into());
    // a positive, band-limited sky: brighter above, warmer towards +X
    let c = vec![
        [2.0, 2.0, 2.2],
        [0.6, 0.7, 0.9],
        [0.3, 0.2, 0.1],
        [0.2, 0.1, 0.0],
        [0.1, 0.0, -0.1],
        [0.0, 0.05, 0.1],
        [-0.1, 0.0, 0.1],
        [0.05, 0.05, 0.0],
        [0.1, 0.0, 0.0],
    ];
    let sh = RadianceSh::from_vec(c).unwrap();
    let map = latlong().build(256, 128, &ProbeAxes::Default).unwrap();
    let sky = probelight_probe::analyze::reconstruct(&sh, map.as_ref());
    assert!(sky.pixels.iter().all(|p| p.iter().all(|&v| v > 0.0)), "a positive sky");
    let (w, h) = (48u32, 36u32);
    let spec = CameraSpec::Orbit { az_deg: 20.0, el_deg: 20.0, distance: None, fov_y_deg: 40.0 };
    let s = ReferenceSettings { width: w, height: h, spp: 256, filter: PixelFilter::Point, ..Default::default() };
    let refimg = render(&prt, s, sky.clone(), &spec);
    let prepared = probelight_render::PreparedScene::new(&prt).unwrap();
    let settings = RenderSettings { width: w, height: h, supersample: 1, ..Default::default() };
    let cam = ReferenceRenderer::new(&prt, s).unwrap().camera(&spec);
    let probe = probelight_render::reference::ProbeView { image: &sky, mapping: map.as_ref() };
    let rt = probelight_render::reference::render_reference(&prepared, &sh, &probe, None, &settings, &cam);
    let mut fails = Vec::new();
    for object in [true, false] {
        let mut rel: Vec<f64> = Vec::new();
        let mut mean = 0.0;
        for (k, (a, b)) in refimg.color.pixels.iter().zip(&rt.pixels).enumerate() {
            let ray = cam.ray_direction((k % w as usize) as f32 + 0.5, (k / w as usize) as f32 + 0.5, w, h);
            let Some((_, _, tri)) = probelight_render::reference::nearest_hit(&prepared, cam.eye, ray) else { continue };
            let ground = prepared.is_ground(prepared.triangles[tri][0] as usize);
            if ground == object {
                continue;
            }
            let (x, y) = (a[1] as f64, b[1] as f64);
            rel.push((x - y).abs() / y);
            mean += (x - y) / y;
        }
        let n = rel.len();
        assert!(n > 150, "{n} pixels");
        rel.sort_by(f64::total_cmp);
        let p95 = rel[n * 95 / 100];
        let mean = mean / n as f64;
        eprintln!("object {object}: {n} pixels, mean relative difference {mean}, p95 {p95}");
        if !(mean.abs() < 0.015 && p95 < 0.08) {
            fails.push(format!("object {object}: mean relative difference {mean}, p95 {p95}"));
        }
    }
    assert!(fails.is_empty(), "{fails:?}");
}

/// Determinism: the same seed gives the same bytes on 1 and 3 threads, and
/// another seed gives another image.
#[test]
fn deterministic_per_seed() {
    let scene = sphere([0.8; 3]);
    let s = ReferenceSettings { width: 24, height: 20, spp: 4, bounces: 1, ..Default::default() };
    let one = || {
        rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| render(&scene, s, cap_sky(64, 0.2, 3, 40.0), &CAP_CAMERA))
    };
    let three = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap()
        .install(|| render(&scene, s, cap_sky(64, 0.2, 3, 40.0), &CAP_CAMERA));
    assert_eq!(one(), three);
    let other = render(&scene, ReferenceSettings { seed: 1, ..s }, cap_sky(64, 0.2, 3, 40.0), &CAP_CAMERA);
    assert_ne!(other.color, three.color);
}

/// The wavefront integrator is the scalar one reorganised (same draws,
/// same operations, same order): with the obvhs caster, whose batched
/// answers are its one-ray answers, the images are the same bytes — over
/// objects with a mirror term, the shadow-catching ground, a miss
/// backdrop, 0 and 2 bounces, the environment and the transparent
/// backdrop; 3 samples per pixel, so batches span pixels and the last one
/// of a tile is partial; 24 × 18 pixels, so tiles are partial too.
#[test]
fn wavefront_image_is_the_scalar_image() {
    let meshes = [uv_sphere([0.0, 0.6, 0.0], 0.5, 12, 24, None), uv_sphere([0.55, 0.3, 0.6], 0.3, 8, 16, None)];
    let scene = unshadowed(&Scene::build(&meshes, None, [0.7, 0.55, 0.4], Some(GroundPlane { cells: 8, scale: 4.0 })));
    for (bounces, backdrop) in [(0u32, Backdrop::Environment), (2, Backdrop::Environment), (1, Backdrop::Transparent)] {
        let s = ReferenceSettings { width: 24, height: 18, spp: 3, bounces, specular: 0.3, backdrop, ..Default::default() };
        let mut r = ReferenceRenderer::new(&scene, s).unwrap();
        r.set_probe_frame(Arc::new(cap_sky(64, 0.3, 5, 30.0)), &latlong(), &ProbeAxes::Default).unwrap();
        let cam = r.camera(&CameraSpec::default());
        let wavefront = r.render_with(Tracing::Wavefront, &cam, 3, &|_| {}, None).unwrap();
        let scalar = r.render_with(Tracing::Scalar, &cam, 3, &|_| {}, None).unwrap();
        let covered = scalar.color.pixels.iter().filter(|p| p[3] > 0.0).count();
        assert!(covered > 50, "{covered} covered pixels: the scene is not in view");
        assert!(wavefront == scalar, "bounces {bounces}, {backdrop:?}: the wavefront image differs from the scalar one");
    }
}

/// Bad settings and images are errors with a message, never a panic.
#[test]
fn bad_inputs_are_errors() {
    let scene = sphere([0.5; 3]);
    let ok = ReferenceSettings { width: 8, height: 8, spp: 2, ..Default::default() };
    for (bad, what) in [
        (ReferenceSettings { width: 0, ..ok }, "size"),
        (ReferenceSettings { height: 40000, ..ok }, "size"),
        (ReferenceSettings { spp: 0, ..ok }, "samples"),
        (ReferenceSettings { bounces: 1000, ..ok }, "bounces"),
        (ReferenceSettings { specular: f32::NAN, ..ok }, "specular"),
    ] {
        let e = ReferenceRenderer::new(&scene, bad).err().unwrap_or_else(|| panic!("{bad:?} accepted")).to_string();
        assert!(e.contains(what) && !e.contains('\n'), "{e}");
    }
    let mut r = ReferenceRenderer::new(&scene, ok).unwrap();
    let cam = r.camera(&CameraSpec::default());
    assert!(matches!(r.render(&cam, 0, &|_| {}, None), Err(ReferenceError::NoProbe)));
    // a 2:1 image is no mirror ball
    let e = r.set_probe_frame(Arc::new(HdrImage::new(16, 8)), &MappingSpec::new(MappingKind::MirrorBall), &ProbeAxes::Default);
    assert!(matches!(e, Err(ReferenceError::Mapping(_))), "{e:?}");
    let broken = HdrImage { width: 4, height: 2, pixels: vec![[0.0; 3]; 3].into() };
    assert!(r.set_probe_frame(Arc::new(broken), &latlong(), &ProbeAxes::Default).is_err());
    // cancelled before the first tile: nothing
    r.set_probe_frame(Arc::new(cap_sky(16, 1.0, 0, 1.0)), &latlong(), &ProbeAxes::Default).unwrap();
    let stop = std::sync::atomic::AtomicBool::new(true);
    assert!(matches!(r.render(&cam, 0, &|_| {}, Some(&stop)), Err(ReferenceError::Cancelled)));
}

/// Other mappings light the scene as the same sky in a lat-long does: a
/// sphere under the cap sky resampled into a 256² mirror ball matches the
/// lat-long render on average within 2 % (the resampling moves the cap's
/// edge by up to a pixel) and the progress callback counts every sample.
#[test]
fn mirror_ball_probe() {
    let scene = sphere([0.8; 3]);
    let sky = cap_sky(256, 0.5, 12, 20.0);
    let lat = latlong().build(256, 128, &ProbeAxes::Default).unwrap();
    let n = 256;
    let ballmap = MappingSpec::new(MappingKind::MirrorBall).build(n, n, &ProbeAxes::Default).unwrap();
    let ball = probelight_testkit::fixtures::resample_nearest(&sky, lat.as_ref(), ballmap.as_ref());
    let s = ReferenceSettings { width: 24, height: 24, spp: 64, backdrop: Backdrop::Transparent, ..Default::default() };
    let a = render(&scene, s, sky, &CAP_CAMERA);
    let mut r = ReferenceRenderer::new(&scene, s).unwrap();
    r.set_probe_frame(Arc::new(ball), &MappingSpec::new(MappingKind::MirrorBall), &ProbeAxes::Default).unwrap();
    let counted = std::sync::atomic::AtomicU64::new(0);
    let b = r
        .render(
            &r.camera(&CAP_CAMERA),
            0,
            &|k| {
                counted.fetch_add(k, std::sync::atomic::Ordering::Relaxed);
            },
            None,
        )
        .unwrap();
    assert_eq!(counted.into_inner(), r.samples_per_frame());
    let (sa, sb): (f64, f64) =
        a.color.pixels.iter().zip(&b.color.pixels).map(|(x, y)| (x[1] as f64, y[1] as f64)).fold((0.0, 0.0), |s, v| (s.0 + v.0, s.1 + v.1));
    assert!(sa > 0.0 && (sb / sa - 1.0).abs() < 0.02, "{sb} vs {sa}");
}

/// The environment's batched sampler and lookup (the wavefront's) give
/// `sample`'s and `eval`'s values exactly: for the probe's own lat-long
/// grid and a mirror ball's, with and without compensation, over 1000
/// points / directions (full batches of 64 and a partial one) including
/// the ends of `[0, 1)` and the poles; a black frame samples nothing.
#[test]
fn batched_environment_queries_are_the_single_ones() {
    let mut sky = cap_sky(128, 0.3, 6, 20.0);
    for j in 20..28 {
        for i in 30..40 {
            *sky.get_mut(i, j) = [40.0, 30.0, 20.0];
        }
    }
    let lat = latlong().build(128, 64, &ProbeAxes::Default).unwrap();
    let ballmap = MappingSpec::new(MappingKind::MirrorBall).build(96, 96, &ProbeAxes::Default).unwrap();
    let ball = probelight_testkit::fixtures::resample_nearest(&sky, lat.as_ref(), ballmap.as_ref());
    let mut r = SampleRng::new(5, 0, 0, 0);
    let mut u: Vec<[f64; 2]> = (0..998).map(|_| [r.uniform_f64(), r.uniform_f64()]).collect();
    u.extend([[0.0, 0.0], [1.0 - f64::EPSILON, 1.0 - f64::EPSILON]]);
    let mut dirs: Vec<[f32; 3]> = (0..998)
        .map(|_| {
            let (z, a) = (2.0 * r.uniform() - 1.0, std::f32::consts::TAU * r.uniform());
            let s = (1.0 - z * z).max(0.0).sqrt();
            [s * a.cos(), z, s * a.sin()]
        })
        .collect();
    dirs.extend([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]);
    let env = |image: &HdrImage, kind: MappingKind, compensation: bool| {
        let g = Arc::new(ProbeGeometry::new(&MappingSpec::new(kind), &ProbeAxes::Default, image.width, image.height).unwrap());
        Environment::new(g, Arc::new(image.clone()), EnvironmentConfig { compensation })
    };
    for (image, kind) in [(&sky, MappingKind::Equirect), (&ball, MappingKind::MirrorBall)] {
        for compensation in [false, true] {
            let e = env(image, kind, compensation);
            let (mut samples, mut evals) = (vec![], vec![]);
            e.sample_batch(&u, &mut samples);
            let one: Vec<_> = u.iter().map(|&u| e.sample(u)).collect();
            assert!(one.iter().all(Option::is_some));
            assert_eq!(samples, one, "sample_batch: {kind:?}, compensation {compensation}");
            e.eval_batch(&dirs, &mut evals);
            let one: Vec<_> = dirs.iter().map(|&d| e.eval(d)).collect();
            assert_eq!(evals, one, "eval_batch: {kind:?}, compensation {compensation}");
        }
    }
    let black = env(&HdrImage::new(16, 8), MappingKind::Equirect, true);
    let mut out = vec![];
    black.sample_batch(&u[..3], &mut out);
    assert_eq!(out, vec![None; 3]);
}

// ---------------------------------------------------------------------
// GGX and the glTF metallic-roughness materials
// ---------------------------------------------------------------------

use probelight_reference::bsdf::{Bsdf, Ggx, MetallicRoughness};
use probelight_transfer::{Material, Surface};

/// A unit vector at polar angle `theta` from +Z, azimuth `phi`.
fn dir(theta: f64, phi: f64) -> [f32; 3] {
    [(theta.sin() * phi.cos()) as f32, (theta.sin() * phi.sin()) as f32, theta.cos() as f32]
}

/// The GGX lobe's and the glTF material's sampling against their `pdf`:
/// * `∫ pdf dω ≤ 1` over the hemisphere by the midpoint rule in
///   `(cos θ, φ)` (1024 × 512 cells, refined 8× for `cos θ > 0.99` where a
///   rough α = 0.09 lobe peaks), within 1 %, and equal to the fraction of
///   draws that give a direction (visible normals of `wo` reflect below
///   the horizon with probability `1 − ∫ pdf`: 13 % at α = 0.49, θ_o =
///   1.2; none for a normal `wo` and a smooth lobe, where `∫ pdf = 1`)
///   within 5 binomial σ + 0.5 %;
/// * a histogram of 200 000 samples over 8 × 16 cells in `(cos θ, φ)`
///   against `N ∫_cell pdf` (each cell's integral by 16 × 16 midpoints):
///   every cell within 5 √expected + 1 % of expected (a chi-square-like
///   per-cell bound), so a sampler that draws from another density than
///   `pdf` states fails;
/// * each sample's `weight = f cos θ / pdf` with the lobe's own `eval`/`pdf`.
#[test]
fn ggx_sampling_matches_its_pdf() {
    let wo_of = |theta: f64| dir(theta, 0.4);
    let lobes: Vec<(&str, Box<dyn Bsdf>, f64)> = vec![
        ("ggx r0.3", Box::new(Ggx::new(0.3, [0.9, 0.6, 0.3])), 0.5),
        ("ggx r0.7", Box::new(Ggx::new(0.7, [1.0; 3])), 1.2),
        ("ggx r1", Box::new(Ggx::new(1.0, [0.04; 3])), 0.1),
        ("material", Box::new(MetallicRoughness::new([0.8, 0.5, 0.2], 0.3, 0.5)), 0.9),
    ];
    for (name, lobe, theta_o) in &lobes {
        let wo = wo_of(*theta_o);
        // ∫ pdf dω, ω = (θ, φ), dω = d(cos θ) dφ
        let (nz, nphi) = (1024usize, 512usize);
        let mut total = 0.0f64;
        for i in 0..nz {
            let (z0, z1) = (i as f64 / nz as f64, (i + 1) as f64 / nz as f64);
            let sub = if z1 > 0.99 { 8 } else { 1 };
            for k in 0..sub {
                let z = z0 + (k as f64 + 0.5) * (z1 - z0) / sub as f64;
                for j in 0..nphi {
                    let phi = (j as f64 + 0.5) * 2.0 * PI / nphi as f64;
                    total += lobe.pdf(wo, dir(z.acos(), phi)) as f64 * (z1 - z0) / sub as f64 * 2.0 * PI / nphi as f64;
                }
            }
        }
        assert!(total <= 1.01, "{name}: ∫ pdf = {total}");
        // histogram
        let (bz, bphi, n) = (8usize, 16usize, 200_000u64);
        let mut counts = vec![0u64; bz * bphi];
        for k in 0..n {
            let mut r = SampleRng::new(21, 0, k, 0);
            let uc = r.uniform();
            let Some(s) = lobe.sample(wo, uc, r.uniform2()) else { continue };
            let f = lobe.eval(wo, s.wi);
            for (w, f) in s.weight.iter().zip(f) {
                assert!((w - f * s.wi[2] / s.pdf).abs() <= 1e-4 * (1.0 + w.abs()), "{name}: weight");
            }
            assert!((s.pdf - lobe.pdf(wo, s.wi)).abs() <= 1e-4 * s.pdf, "{name}: pdf");
            let z = (s.wi[2] as f64).clamp(0.0, 1.0 - 1e-12);
            let phi = (s.wi[1] as f64).atan2(s.wi[0] as f64).rem_euclid(2.0 * PI);
            let (i, j) = (((z * bz as f64) as usize).min(bz - 1), ((phi / (2.0 * PI) * bphi as f64) as usize).min(bphi - 1));
            counts[i * bphi + j] += 1;
        }
        let drawn = counts.iter().sum::<u64>() as f64 / n as f64;
        let sd = (drawn * (1.0 - drawn) / n as f64).sqrt();
        assert!((drawn - total).abs() <= 5.0 * sd + 0.005, "{name}: {drawn} of the draws give a direction, ∫ pdf = {total}");
        if *theta_o < 0.6 && !name.contains("r1") {
            assert!((total - 1.0).abs() < 0.01, "{name}: ∫ pdf = {total}");
        }
        for i in 0..bz {
            for j in 0..bphi {
                let m = 16usize;
                let (dz, dphi) = (1.0 / bz as f64, 2.0 * PI / bphi as f64);
                let mut p = 0.0f64;
                for a in 0..m {
                    for b in 0..m {
                        let z = (i as f64 + (a as f64 + 0.5) / m as f64) * dz;
                        let phi = (j as f64 + (b as f64 + 0.5) / m as f64) * dphi;
                        p += lobe.pdf(wo, dir(z.acos(), phi)) as f64 * dz * dphi / (m * m) as f64;
                    }
                }
                let expected = p * n as f64;
                let got = counts[i * bphi + j] as f64;
                assert!(
                    (got - expected).abs() <= 5.0 * expected.sqrt() + 0.01 * expected + 3.0,
                    "{name}: cell ({i}, {j}) has {got} samples, pdf says {expected}"
                );
            }
        }
    }
}

/// Reciprocity `f(wo, wi) = f(wi, wo)` of the GGX lobe and the glTF
/// material, per channel, relative 1e-5, at scattered direction pairs; and
/// nothing below the horizon.
#[test]
fn ggx_is_reciprocal() {
    let m = MetallicRoughness::new([0.9, 0.4, 0.1], 0.4, 0.35);
    let g = Ggx::new(0.5, [0.95, 0.64, 0.54]);
    for k in 0..200u64 {
        let mut r = SampleRng::new(22, 0, k, 0);
        let (a, b) = (r.uniform2(), r.uniform2());
        let wo = dir((a[0] as f64 * 0.499 * PI).min(1.55), a[1] as f64 * 2.0 * PI);
        let wi = dir((b[0] as f64 * 0.499 * PI).min(1.55), b[1] as f64 * 2.0 * PI);
        for (x, y) in [(m.eval(wo, wi), m.eval(wi, wo)), (g.eval(wo, wi), g.eval(wi, wo))] {
            for c in 0..3 {
                assert!((x[c] - y[c]).abs() <= 1e-5 * x[c].abs().max(1e-6), "{wo:?} {wi:?}: {x:?} vs {y:?}");
                assert!(x[c] >= 0.0);
            }
        }
    }
    assert_eq!(m.eval([0.0, 0.6, 0.8], [0.0, 0.6, -0.8]), [0.0; 3]);
}

/// One material for every vertex of `scene`.
fn uniform_surface(scene: &PrtScene, base: [f32; 3], metallic: f32, roughness: f32) -> Surface {
    let mut m = Material::diffuse("m", base);
    (m.metallic, m.roughness) = (metallic, roughness);
    Surface::uniform(scene.num_vertices(), m)
}

/// `(n, v)` at the hit of the ray through pixel centre `(x, y)`: the
/// interpolated normal and the unit vector to the eye (brute force).
fn normal_and_view(
    scene: &PrtScene,
    cam: &probelight_render::Camera,
    x: usize,
    y: usize,
    size: (u32, u32),
) -> Option<([f64; 3], [f64; 3])> {
    let n = mesh_normal(scene, cam, x, y, size)?;
    let d = cam.ray_direction(x as f32 + 0.5, y as f32 + 0.5, size.0, size.1);
    let v = [0, 1, 2].map(|c| -(d[c] as f64));
    Some((n, v))
}

/// White furnace of GGX: a white metal sphere (base colour 1, metallic 1,
/// so `F = 1`) under a constant environment of radiance 1 returns at each
/// pixel its directional albedo `E(μ) = ∫ D G2 /(4 μ) dω = A + B` of the
/// split sum's DFG table ([`DfgLut::standard`], same height-correlated
/// Smith G2) at the pixel's `μ = n·v` and roughness: within 5 of the
/// pixel's σ + 0.01 (the 128² table's bilinear error and its own
/// integration error, and the tessellated sphere's facets) for `μ > 0.2`;
/// and with 2 bounces the same (a convex sphere sees nothing of itself).
#[test]
fn ggx_white_furnace_is_the_directional_albedo() {
    use probelight_lighting::prefilter::dfg::DfgLut;
    let size = (24u32, 24u32);
    let dfg = DfgLut::standard();
    let scene = sphere([1.0; 3]);
    let camera = CameraSpec::LookAt { eye: [0.0, 0.5, 3.5], target: [0.0; 3], up: [0.0, 1.0, 0.0], fov_y_deg: 40.0 };
    for (roughness, bounces) in [(0.3f32, 0u32), (0.7, 0), (0.7, 2)] {
        let s = ReferenceSettings { width: size.0, height: size.1, spp: 64, bounces, filter: PixelFilter::Point, ..Default::default() };
        let mut r = ReferenceRenderer::new(&scene, s).unwrap();
        r.set_materials(Some(&uniform_surface(&scene, [1.0; 3], 1.0, roughness))).unwrap();
        r.set_probe_frame(Arc::new(cap_sky(64, 1.0, 0, 1.0)), &latlong(), &ProbeAxes::Default).unwrap();
        let cam = r.camera(&camera);
        let img = r.render(&cam, 0, &|_| {}, None).unwrap();
        let mut checked = 0;
        for y in 0..size.1 as usize {
            for x in 0..size.0 as usize {
                let k = y * size.0 as usize + x;
                let (p, v) = (img.color.pixels[k], img.variance.pixels[k]);
                let Some((n, view)) = normal_and_view(&scene, &cam, x, y, size) else { continue };
                let mu = n[0] * view[0] + n[1] * view[1] + n[2] * view[2];
                if mu <= 0.2 {
                    continue;
                }
                let [a, b] = dfg.sample(mu as f32, roughness);
                let e = (a + b) as f64;
                for c in 0..3 {
                    let sd = (v[c] as f64).sqrt();
                    assert!(
                        (p[c] as f64 - e).abs() <= 5.0 * sd + 0.01,
                        "r {roughness} bounces {bounces} μ {mu:.3}: {} vs E {e:.4} ± {sd:.4}",
                        p[c]
                    );
                }
                checked += 1;
            }
        }
        assert!(checked > 150, "{checked} pixels checked");
    }
}

/// The scene of `wavefront_image_is_the_scalar_image` with materials: a
/// gold-ish rough metal sphere, an emissive glossy dielectric one, the
/// ground diffuse: the wavefront image is the scalar one bit for bit,
/// with bounces and without, and differs from the diffuse shading.
#[test]
fn wavefront_image_is_the_scalar_image_with_materials() {
    let meshes = [uv_sphere([0.0, 0.6, 0.0], 0.5, 12, 24, None), uv_sphere([0.55, 0.3, 0.6], 0.3, 8, 16, None)];
    let n0 = meshes[0].positions.len();
    let n1 = meshes[1].positions.len();
    let scene = unshadowed(&Scene::build(&meshes, None, [0.7, 0.55, 0.4], Some(GroundPlane { cells: 8, scale: 4.0 })));
    let mut gold = Material::diffuse("gold", [1.0, 0.8, 0.35]);
    (gold.metallic, gold.roughness) = (1.0, 0.35);
    let mut plastic = Material::diffuse("plastic", [0.2, 0.4, 0.9]);
    (plastic.roughness, plastic.emissive) = (0.15, [0.3, 0.1, 0.0]);
    let vertex_materials = (0..scene.num_vertices())
        .map(|v| {
            if v < n0 {
                0
            } else if v < n0 + n1 {
                1
            } else {
                2
            }
        })
        .collect();
    let surface = Surface {
        uvs: vec![[0.0; 2]; scene.num_vertices()],
        vertex_materials,
        materials: vec![gold, plastic, Material::diffuse("ground", [1.0; 3])],
        textures: Vec::new(),
    };
    for (bounces, backdrop) in [(0u32, Backdrop::Environment), (2, Backdrop::Environment), (1, Backdrop::Transparent)] {
        let s = ReferenceSettings { width: 24, height: 18, spp: 3, bounces, specular: 0.3, backdrop, ..Default::default() };
        let mut r = ReferenceRenderer::new(&scene, s).unwrap();
        r.set_probe_frame(Arc::new(cap_sky(64, 0.3, 5, 30.0)), &latlong(), &ProbeAxes::Default).unwrap();
        let cam = r.camera(&CameraSpec::default());
        let diffuse = r.render_with(Tracing::Scalar, &cam, 3, &|_| {}, None).unwrap();
        r.set_materials(Some(&surface)).unwrap();
        let wavefront = r.render_with(Tracing::Wavefront, &cam, 3, &|_| {}, None).unwrap();
        let scalar = r.render_with(Tracing::Scalar, &cam, 3, &|_| {}, None).unwrap();
        assert!(wavefront == scalar, "bounces {bounces}, {backdrop:?}: the wavefront image differs from the scalar one");
        assert!(scalar != diffuse, "the materials change nothing");
    }
    // a surface that does not fit the scene is an error
    let mut r = ReferenceRenderer::new(&scene, ReferenceSettings { width: 8, height: 8, spp: 1, ..Default::default() }).unwrap();
    assert!(r.set_materials(Some(&Surface::uniform(3, Material::diffuse("x", [1.0; 3])))).is_err());
}

/// A smooth metal sphere (roughness 0.2) under a small bright lamp (a cap
/// of angular radius ≈ 0.1 rad about +Y, 1000× a dim sky of 0.01): the
/// brightest pixel is where the mirror direction `reflect(−v, n)` points
/// at the lamp (within 0.25 rad: the lobe's width and the pixel grid),
/// and pixels whose mirror direction is > 0.8 rad from it are under 2 %
/// of the peak.
#[test]
fn metal_sphere_reflects_a_lamp_at_the_mirror_direction() {
    let size = (40u32, 40u32);
    let scene = sphere([1.0; 3]);
    let s = ReferenceSettings { width: size.0, height: size.1, spp: 16, filter: PixelFilter::Point, ..Default::default() };
    let mut r = ReferenceRenderer::new(&scene, s).unwrap();
    r.set_materials(Some(&uniform_surface(&scene, [0.95, 0.95, 0.95], 1.0, 0.2))).unwrap();
    r.set_probe_frame(Arc::new(cap_sky(128, 0.01, 2, 10.0)), &latlong(), &ProbeAxes::Default).unwrap();
    let cam = r.camera(&CameraSpec::LookAt { eye: [0.0, 0.0, 3.5], target: [0.0; 3], up: [0.0, 1.0, 0.0], fov_y_deg: 40.0 });
    let img = r.render(&cam, 0, &|_| {}, None).unwrap();
    let mut pixels = Vec::new();
    for y in 0..size.1 as usize {
        for x in 0..size.0 as usize {
            let Some((n, v)) = normal_and_view(&scene, &cam, x, y, size) else { continue };
            let nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
            let refl = [0, 1, 2].map(|c| 2.0 * nv * n[c] - v[c]);
            let angle = refl[1].clamp(-1.0, 1.0).acos();
            pixels.push((img.color.pixels[y * size.0 as usize + x][1], angle));
        }
    }
    let &(peak, peak_angle) = pixels.iter().max_by(|a, b| a.0.total_cmp(&b.0)).unwrap();
    assert!(peak_angle < 0.25, "the brightest pixel ({peak}) mirrors {peak_angle} rad away from the lamp");
    for &(c, a) in &pixels {
        if a > 0.8 {
            assert!(c < 0.02 * peak, "{c} at {a} rad from the mirror direction (peak {peak})");
        }
    }
}

/// The base-colour texture reaches the path tracer (sampled as the
/// renderer's glossy path samples it): a white dielectric sphere
/// (metallic 0, roughness 0.6) with a 1 × 1 sRGB texture (255, 0, 0)
/// under a constant sky is red — its diffuse lobe `(1 − F_d)·(1, 0, 0)/π`
/// only in R; G and B keep the specular lobe alone (F0 = 0.04: a few %),
/// so every covered pixel has R > 5 G and G = B within noise.
#[test]
fn base_color_texture_reaches_the_path_tracer() {
    use probelight_transfer::material::{Sampler, Texture};
    let scene = sphere([1.0; 3]);
    let mut surface = uniform_surface(&scene, [1.0; 3], 0.0, 0.6);
    surface.textures.push(Texture {
        name: "red".into(),
        image: probelight_probe::io::texture::Rgba8 { width: 1, height: 1, pixels: vec![255, 0, 0, 255] },
        sampler: Sampler::default(),
    });
    surface.materials[0].base_color_texture = Some(0);
    let s = ReferenceSettings { width: 12, height: 12, spp: 16, filter: PixelFilter::Point, ..Default::default() };
    let mut r = ReferenceRenderer::new(&scene, s).unwrap();
    r.set_materials(Some(&surface)).unwrap();
    r.set_probe_frame(Arc::new(cap_sky(64, 1.0, 0, 1.0)), &latlong(), &ProbeAxes::Default).unwrap();
    let cam = r.camera(&CameraSpec::LookAt { eye: [0.0, 0.0, 3.5], target: [0.0; 3], up: [0.0, 1.0, 0.0], fov_y_deg: 40.0 });
    let img = r.render(&cam, 0, &|_| {}, None).unwrap();
    let covered: Vec<_> = img.color.pixels.iter().zip(&img.variance.pixels).filter(|(p, _)| p[3] == 1.0).collect();
    assert!(covered.len() > 40, "{} covered pixels", covered.len());
    for (p, v) in covered {
        assert!(p[0] > 5.0 * p[1] && p[1] > 0.0, "{p:?}");
        assert!((p[1] - p[2]).abs() <= 5.0 * (v[1] + v[2]).sqrt() + 1e-6, "{p:?} ± {v:?}");
    }
}
