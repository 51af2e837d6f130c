//! GPU renderer tests: white furnace through the EXR file, GPU vs the CPU
//! reference renderer, golden images. Each skips locally without an
//! adapter and fails under CI=true without one.

mod common;

use common::*;
use probelight_probe::mapping::{Frame, MappingKind, MappingSpec};
use probelight_probe::HdrImage;
use probelight_render::output::{read_exr_rgba, write_exr_rgba, RgbaImage};
use probelight_render::reference::{render_reference, ProbeView};
use probelight_render::{Backdrop, CameraSpec, DisplayTransform, RenderSettings, Renderer, ToneCurve};
use probelight_testkit::compare::{check_golden, Tolerance};

/// White furnace: a convex diffuse sphere of albedo ρ with exact unshadowed
/// transfer under constant radiance c renders ρ·c in every pixel it covers
/// (alpha 1) and c in the environment backdrop (alpha 0), read back from
/// the EXR file. With k_s > 0 the reflection adds k_s·c.
///
/// Tolerance 1e-5 relative: the per-vertex sum is 9 f32 products (only
/// L00·T00 is non-zero) and the interpolation of equal vertex values is
/// exact up to rounding of the barycentric weights (~1e-7).
#[test]
fn white_furnace_exr() {
    let Some(ctx) = gpu() else { return };
    let (rho, c) = ([0.8f32, 0.5, 0.25], [1.5f32, 1.0, 0.75]);
    let scene = furnace_sphere(rho, 3);
    let dir = tempfile::tempdir().unwrap();
    for ks in [0.0f32, 0.3] {
        let settings = RenderSettings { width: 48, height: 36, specular: ks, ..Default::default() };
        let mut r = Renderer::new(&ctx, &scene, settings).unwrap();
        r.set_lighting(&constant_sh(3, c));
        r.set_probe_frame(&constant_probe(32, c), &MappingSpec::new(MappingKind::Equirect), &Frame::Default).unwrap();
        let cam = r.camera(&CameraSpec::default());
        let frame = r.render(&cam).unwrap();
        let path = dir.path().join("furnace.exr");
        write_exr_rgba(&path, &frame).unwrap();
        let back = read_exr_rgba(&path).unwrap();
        assert_eq!(back, frame);
        let (mut covered, mut bg) = (0, 0);
        for p in &back.pixels {
            let expect = if p[3] == 1.0 {
                covered += 1;
                [0, 1, 2].map(|k| rho[k] * c[k] + ks * c[k])
            } else {
                assert_eq!(p[3], 0.0, "coverage is binary without supersampling");
                bg += 1;
                c
            };
            for k in 0..3 {
                assert!((p[k] - expect[k]).abs() <= 1e-5 * expect[k], "k_s {ks}: {p:?} vs {expect:?}");
            }
        }
        // the default camera frames the sphere: it covers a good part of the frame, not all
        let frac = covered as f32 / (covered + bg) as f32;
        assert!(frac > 0.25 && frac < 0.6, "sphere covers {frac}");
    }
}

/// Compares a GPU frame with the CPU reference: pixels whose coverage
/// differs (alpha apart by > 0.01: silhouette pixels whose centre lies
/// within rounding of an edge) and pixels whose probe texel differs (a
/// direction within f32 rounding of a texel edge) are counted, not
/// compared; both must stay below `max_mismatch` of the frame. All other
/// pixels agree in R, G, B and A to 2e-4 relative + 1e-5 absolute: f32 sums
/// of ≤ 16 terms and barycentrics computed in a different order
/// (rasteriser vs Möller–Trumbore) differ at ~1e-6.
fn assert_matches_reference(gpu: &RgbaImage, cpu: &RgbaImage, max_mismatch: f32, what: &str) {
    assert_eq!((gpu.width, gpu.height), (cpu.width, cpu.height));
    let (mut coverage, mut off) = (0usize, 0usize);
    let mut worst = 0.0f32;
    for (g, c) in gpu.pixels.iter().zip(&cpu.pixels) {
        if (g[3] - c[3]).abs() > 0.01 {
            coverage += 1;
            continue;
        }
        let err = (0..4).map(|k| (g[k] - c[k]).abs() / (2e-4 * c[k].abs() + 1e-5)).fold(0.0f32, f32::max);
        if err > 1.0 {
            off += 1;
            worst = worst.max(err);
        }
    }
    let n = gpu.pixels.len() as f32;
    assert!(coverage as f32 / n <= max_mismatch, "{what}: {coverage} of {n} pixels differ in coverage");
    assert!(off as f32 / n <= max_mismatch, "{what}: {off} of {n} pixels differ beyond tolerance (worst {worst}× the tolerance)");
    eprintln!("{what}: {coverage} coverage and {off} value mismatches of {n} pixels");
}

/// GPU vs CPU reference on a small scene with everything on: shadowed
/// transfer, the ground plane as shadow catcher, specular reflection, and
/// each backdrop; lat-long and mirror-ball probes.
#[test]
fn gpu_matches_cpu_reference() {
    let Some(ctx) = gpu() else { return };
    let scene = shadow_scene(3, 256, 12);
    let sky = sky_probe(64);
    let eq = MappingSpec::new(MappingKind::Equirect);
    let sky_map = eq.build(sky.width, sky.height, &Frame::Default).unwrap();
    let lighting = probelight_project::project_reference(sky_map.as_ref(), 3, &sky).unwrap();
    // the same sky resampled into a mirror ball, to exercise a second mapping
    let ball_spec = MappingSpec::new(MappingKind::MirrorBall);
    let ball_map = ball_spec.build(48, 48, &Frame::Default).unwrap();
    let mut ball = HdrImage::new(48, 48);
    for j in 0..48 {
        for i in 0..48 {
            if let Some(d) = ball_map.pixel_direction(i, j) {
                let (u, v) = sky_map.pixel(d);
                *ball.get_mut(i, j) = sky.get(u, v);
            }
        }
    }
    let mut plate = HdrImage::new(20, 15);
    for (k, p) in plate.pixels.iter_mut().enumerate() {
        *p = [0.1 * (k % 7) as f32, 0.5, 0.05 * (k % 11) as f32];
    }
    let prepared = probelight_render::PreparedScene::new(&scene).unwrap();
    for (backdrop, probe, spec, map) in [
        (Backdrop::Environment, &sky, eq, sky_map.as_ref()),
        (Backdrop::Plate, &ball, ball_spec, ball_map.as_ref()),
        (Backdrop::Transparent, &sky, eq, sky_map.as_ref()),
    ] {
        let settings = RenderSettings { width: 64, height: 48, specular: 0.25, backdrop, supersample: 1 };
        let mut r = Renderer::new(&ctx, &scene, settings).unwrap();
        r.set_lighting(&lighting);
        r.set_probe_frame(probe, &spec, &Frame::Default).unwrap();
        r.set_plate(&plate).unwrap();
        let cam = r.camera(&"25,20".parse::<CameraSpec>().unwrap());
        let g = r.render(&cam).unwrap();
        let c = render_reference(&prepared, &lighting, &ProbeView { image: probe, mapping: map }, Some(&plate), &settings, &cam);
        assert_matches_reference(&g, &c, 0.01, &format!("{backdrop:?}"));
        // the shadow catcher really darkens: some ground pixels have ratio < 0.8
        if backdrop == Backdrop::Transparent {
            let shadowed = g.pixels.iter().filter(|p| p[3] > 0.2 && p[3] < 1.0).count();
            assert!(shadowed > 20, "only {shadowed} shadow-matte pixels");
        }
    }
}

/// Supersampling: coverage at the silhouette becomes fractional and the
/// resolved frame is the box filter of the full-resolution one.
#[test]
fn supersampling_resolves_coverage() {
    let Some(ctx) = gpu() else { return };
    let scene = furnace_sphere([0.5; 3], 2);
    let mk = |w, s| RenderSettings { width: w, height: w, supersample: s, backdrop: Backdrop::Transparent, ..Default::default() };
    let mut r2 = Renderer::new(&ctx, &scene, mk(32, 2)).unwrap();
    let mut r1 = Renderer::new(&ctx, &scene, mk(64, 1)).unwrap();
    for r in [&mut r1, &mut r2] {
        r.set_lighting(&constant_sh(2, [1.0; 3]));
    }
    let cam = r1.camera(&CameraSpec::default());
    let a = r2.render(&cam).unwrap();
    let b = r1.render(&cam).unwrap().downsample(2);
    assert_eq!(a, b);
    assert!(a.pixels.iter().any(|p| p[3] > 0.0 && p[3] < 1.0));
}

/// Golden image: the shadow scene, lat-long sky, filmic tone mapping,
/// 2× supersampled, compared by ΔE*ab ([`Tolerance::default`]: mean ≤ 0.5,
/// ≤ 1 % of pixels above one JND). Update with PROBELIGHT_UPDATE_GOLDEN=1.
#[test]
fn golden_shadow_scene() {
    let Some(ctx) = gpu() else { return };
    let scene = shadow_scene(3, 256, 12);
    let sky = sky_probe(64);
    let eq = MappingSpec::new(MappingKind::Equirect);
    let lighting = probelight_project::project_reference(eq.build(64, 32, &Frame::Default).unwrap().as_ref(), 3, &sky).unwrap();
    let settings = RenderSettings { width: 96, height: 72, specular: 0.2, backdrop: Backdrop::Environment, supersample: 2 };
    let mut r = Renderer::new(&ctx, &scene, settings).unwrap();
    r.set_lighting(&lighting);
    r.set_probe_frame(&sky, &eq, &Frame::Default).unwrap();
    let frame = r.render(&r.camera(&"20,35,3.2".parse().unwrap())).unwrap();
    let mut px = frame.to_rgba8(&DisplayTransform { exposure: -0.5, curve: ToneCurve::Filmic }, false);
    // an opaque backdrop: store an opaque PNG so the golden reads as the
    // frame in any viewer (the coverage matte is tested above)
    px.chunks_exact_mut(4).for_each(|p| p[3] = 255);
    let golden = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/shadow_scene.png");
    let failures = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("golden-failures");
    if let Err(e) = check_golden(&golden, &px, 96, 72, &Tolerance::default(), &failures) {
        panic!("{e}");
    }
}

/// The probe bound straight from a GPU projector's frame slot (no second
/// upload) renders exactly what the renderer's own upload of the same
/// texels does: bit for bit with the f32 upload, and against the
/// f16-rounded image with the f16 upload. The projector's two slots hold
/// two frames at once, and switching between them reuses bind groups.
#[test]
fn projector_frame_is_bound_without_a_second_upload() {
    use probelight_gpu::project::round_to_f16;
    use probelight_gpu::{GpuProjector, ProjectorConfig, UploadFormat};
    let Some(ctx) = gpu() else { return };
    let scene = shadow_scene(3, 128, 8);
    let sky = sky_probe(64);
    let mut dim = sky.clone();
    for p in &mut dim.pixels {
        *p = p.map(|v| 0.25 * v + 0.01);
    }
    let eq = MappingSpec::new(MappingKind::Equirect);
    let lighting = constant_sh(3, [1.0, 0.9, 0.8]);
    let settings = RenderSettings { width: 40, height: 30, specular: 0.5, ..Default::default() };
    let cam = "30,15".parse::<CameraSpec>().unwrap();
    let uploaded = |image: &HdrImage| {
        let mut r = Renderer::new(&ctx, &scene, settings).unwrap();
        r.set_lighting(&lighting);
        r.set_probe_frame(image, &eq, &Frame::Default).unwrap();
        let c = r.camera(&cam);
        r.render(&c).unwrap()
    };
    for format in [UploadFormat::F32, UploadFormat::F16] {
        let mut config = ProjectorConfig::new(eq, sky.width, sky.height, 3);
        config.upload = format;
        config.slots = 2;
        let mut p = GpuProjector::new(&ctx, config).unwrap();
        p.upload(&ctx, 0, &sky).unwrap();
        p.upload(&ctx, 1, &dim).unwrap();
        let mut r = Renderer::new(&ctx, &scene, settings).unwrap();
        r.set_lighting(&lighting);
        let c = r.camera(&cam);
        for (slot, image) in [(0, &sky), (1, &dim), (0, &sky)] {
            r.set_probe_view(p.frame_view(slot), p.mapping_uniform());
            let got = r.render(&c).unwrap();
            let expect = uploaded(&if format == UploadFormat::F16 { round_to_f16(image) } else { image.clone() });
            assert_eq!(got, expect, "{format:?} slot {slot}");
        }
        assert_eq!(r.probe_uploads(), 0);
        // the renderer's own texture and the two slots, each bound once
        assert_eq!(r.cached_probe_views(), 3, "{format:?}");
        r.forget_probe_views();
        assert_eq!(r.cached_probe_views(), 1, "only the renderer's own texture stays cached");
    }
}

/// `set_specular` and `set_backdrop` on a live renderer give the frame a
/// renderer built with those settings gives; bad weights are refused.
#[test]
fn specular_and_backdrop_change_without_a_rebuild() {
    let Some(ctx) = gpu() else { return };
    let scene = shadow_scene(3, 128, 8);
    let sky = sky_probe(32);
    let eq = MappingSpec::new(MappingKind::Equirect);
    let lighting = constant_sh(3, [1.0, 1.0, 1.0]);
    let render = |r: &mut Renderer| {
        r.set_lighting(&lighting);
        r.set_probe_frame(&sky, &eq, &Frame::Default).unwrap();
        let c = r.camera(&CameraSpec::default());
        r.render(&c).unwrap()
    };
    let base = RenderSettings { width: 32, height: 24, ..Default::default() };
    let mut live = Renderer::new(&ctx, &scene, base).unwrap();
    let first = render(&mut live);
    for (ks, backdrop) in [(0.7, Backdrop::Transparent), (0.0, Backdrop::Environment), (2.0, Backdrop::Environment)] {
        live.set_specular(ks).unwrap();
        live.set_backdrop(backdrop);
        let fresh = render(&mut Renderer::new(&ctx, &scene, RenderSettings { specular: ks, backdrop, ..base }).unwrap());
        assert_eq!(render(&mut live), fresh, "k_s {ks}, {backdrop:?}");
        assert_eq!(live.settings().specular, ks);
    }
    assert_ne!(render(&mut live), first, "k_s = 2 changes the frame");
    assert!(live.set_specular(f32::NAN).is_err() && live.set_specular(-1.0).is_err());
}
