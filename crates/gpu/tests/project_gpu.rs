//! GPU SH projection against the CPU pipeline, on every available backend
//! ([`probelight_gpu::test_contexts`]: lavapipe through Vulkan and llvmpipe
//! through GL in CI).
//!
//! The reference is what the CLI does on the CPU: black outside a disc
//! mapping, [`probelight_probe::downsample::downsample`] by `K`, the mapping
//! rebuilt at the reduced size, and
//! [`probelight_project::project_reference`] (f64, exact solid angles).
//!
//! Tolerance: every coefficient and channel within `1e-4 · |L00|` (the
//! issue's float32 requirement). The f32 error budget (directions and
//! weights rounded to f32, ~`2l` roundings in the basis, pairwise sums) is
//! ~1e-6 of L00; the measured maxima are printed.
//!
//! Where the adapter stores the downsampled frame as f16 (no f32 storage
//! textures, [`probelight_gpu::Capabilities::storage_target`]) each texel
//! `L_p` is rounded once, by less than `u·|L_p|` with `u = 2⁻¹⁰` (one ulp
//! of 11 significant bits: the GPU may truncate). A coefficient then moves by at most
//! `u · Σ_p |L_p| |Y_lm(ω_p)| Ω_p`. The addition theorem
//! (`Σ_m Y_lm² = (2l+1)/4π`) bounds `|Y_lm| ≤ √(2l+1) · Y_00`, so for
//! `L ≥ 0` the bound is `u · √(2·order − 1) · L00`: the tolerance becomes
//! `1e-4 + 2⁻¹⁰ √(2·order − 1)` of `L00` ([`tolerance`]). An f32 upload on
//! an adapter that can only sample `Rgba16Float` is compared with the
//! f16-rounded image, as the f16 upload is.

mod common;
/// Wavelet shading against the CPU kernel (in this target: one link for the GPU kernels).
mod wavelet;

use common::{random_image, read_rgba_texture};
use probelight_gpu::project::round_to_f16;
use probelight_gpu::{GpuContext, GpuError, GpuProjector, ProjectorConfig, UploadFormat};
use probelight_probe::mapping::{BallCircle, MappingKind, MappingSpec, ProbeAxes};
use probelight_probe::HdrImage;

const TOL: f64 = 1e-4;

/// `image` as the CPU pipeline projects it for `config`: masked,
/// downsampled, rim normalised (`ProjectionStage::prepare`, the CPU path
/// the GPU must equal).
fn cpu_small(config: &ProjectorConfig, image: &HdrImage) -> HdrImage {
    let mut stage = config.cpu_stage().unwrap();
    let prepared = stage.prepare(image).unwrap();
    prepared.image().clone()
}

/// The CPU reference coefficients.
fn reference(config: &ProjectorConfig, image: &HdrImage) -> Vec<[f64; 3]> {
    let small = cpu_small(config, image);
    let (pw, ph) = config.projected_size();
    let m = config.projected_spec().build(pw, ph, &config.projection.frame).unwrap();
    probelight_project::project_reference(m.as_ref(), config.projection.order, &small).unwrap().into_vec()
}

fn max_rel_err(gpu: &[[f64; 3]], cpu: &[[f64; 3]]) -> f64 {
    let l00 = cpu[0].iter().map(|v| v.abs()).fold(0.0, f64::max);
    gpu.iter().zip(cpu).flat_map(|(g, c)| (0..3).map(move |k| (g[k] - c[k]).abs())).fold(0.0, f64::max) / l00
}

/// The tolerance of a projection of `order` by `p` (module docs): [`TOL`],
/// plus the f16 rounding of the downsampled frame where the adapter
/// stores it as f16.
fn tolerance(p: &GpuProjector, order: usize) -> f64 {
    let u = p.downsampled_texture().map_or(0.0, |t| probelight_gpu::caps::unit_roundoff(t.format()) as f64);
    TOL + if u > 1e-6 { u * ((2 * order - 1) as f64).sqrt() } else { 0.0 }
}

/// `image` as the frame slots of `p` hold it: rounded to f16 when they are
/// `Rgba16Float`.
fn as_uploaded(p: &GpuProjector, image: &HdrImage) -> HdrImage {
    if p.frame_format() == wgpu::TextureFormat::Rgba16Float {
        round_to_f16(image)
    } else {
        image.clone()
    }
}

fn check(ctx: &GpuContext, name: &str, config: ProjectorConfig, image: &HdrImage) -> f64 {
    let mut p = GpuProjector::new(ctx, config.clone()).unwrap();
    let sh = p.project(ctx, image).unwrap();
    let cpu = reference(&config, &as_uploaded(&p, image));
    let e = max_rel_err(sh.coeffs(), &cpu);
    let tol = tolerance(&p, config.projection.order);
    assert!(
        e <= tol,
        "{} {name} order {} K={}: max |gpu - cpu| = {e:e} of L00 > {tol:e}",
        ctx.describe(),
        config.projection.order,
        config.projection.downsample
    );
    e
}

fn mappings() -> Vec<(&'static str, MappingSpec, usize, usize, ProbeAxes)> {
    let ball = BallCircle { cx: 44.0, cy: 31.5, radius: 30.0 };
    vec![
        ("equirect", MappingSpec::new(MappingKind::Equirect), 128, 64, ProbeAxes::RotateY(30.0)),
        ("mirror-ball", MappingSpec::new(MappingKind::MirrorBall).with_circle(ball), 96, 64, ProbeAxes::Default),
        ("angular", MappingSpec::new(MappingKind::Angular), 64, 64, ProbeAxes::OpenExr),
        ("cube-cross", MappingSpec::new(MappingKind::CubeCross), 64, 48, ProbeAxes::Default),
        ("cube-strip", MappingSpec::new(MappingKind::CubeStrip), 16, 96, ProbeAxes::PbrtZUp),
    ]
}

fn all_orders(kind: MappingKind) {
    for ctx in probelight_gpu::test_contexts() {
        let (name, spec, w, h, frame) = mappings().into_iter().find(|m| m.1.kind == kind).unwrap();
        let img = random_image(w, h, 7 + w as u64);
        let mut worst = 0.0f64;
        for order in 1..=8 {
            let mut c = ProjectorConfig::new(spec, w, h, order);
            c.projection.frame = frame;
            worst = worst.max(check(&ctx, name, c, &img));
        }
        eprintln!("{:?} {name}: orders 1..=8, max error {worst:.2e} of L00", ctx.backend());
    }
}

#[test]
fn equirect_orders_1_to_8() {
    all_orders(MappingKind::Equirect);
}
#[test]
fn mirror_ball_orders_1_to_8() {
    all_orders(MappingKind::MirrorBall);
}
#[test]
fn angular_orders_1_to_8() {
    all_orders(MappingKind::Angular);
}
#[test]
fn cube_cross_orders_1_to_8() {
    all_orders(MappingKind::CubeCross);
}
#[test]
fn cube_strip_orders_1_to_8() {
    all_orders(MappingKind::CubeStrip);
}

/// Radiance 1 everywhere: `L00 = 2√π` exactly (the weights sum to 4π), in
/// f32 to the rounding of the sums (1e-5 relative is ~100 u), at K = 1, 2
/// and 4 for every mapping: a disc's rim pixels are the mean over their
/// inside input pixels, weighted by their partial exact solid angle.
#[test]
fn white_furnace() {
    for ctx in probelight_gpu::test_contexts() {
        white_furnace_on(&ctx);
    }
}

fn white_furnace_on(ctx: &GpuContext) {
    let expect = 2.0 * std::f64::consts::PI.sqrt();
    for (name, spec, w, h, frame) in mappings() {
        // disc mappings too: the downsampling normalises the rim
        for k in [1, 2, 4] {
            let mut c = ProjectorConfig::new(spec, w, h, 3);
            c.projection.frame = frame;
            c.projection.downsample = k;
            let img = HdrImage { width: w, height: h, pixels: vec![[1.0; 3]; w * h].into() };
            // 1 is exact in f16 and every downsampled texel is 1: no format-dependent term
            let sh = GpuProjector::new(ctx, c).unwrap().project(ctx, &img).unwrap();
            for ch in 0..3 {
                let l00 = sh.coeffs()[0][ch];
                assert!((l00 / expect - 1.0).abs() < 1e-5, "{} {name} K={k}: L00 = {l00}, expected 2√π = {expect}", ctx.describe());
            }
        }
    }
}

/// The GPU downsampling equals the CPU's (the projection stage's masked,
/// downsampled, rim-normalised frame): f32 sums of ≤ (K+1)² weighted texels either way,
/// so 1e-5 relative plus 1e-6 absolute; plus the rounding of the output
/// texel, `u` relative (`2⁻¹⁰` for an f16 storage texture, module docs).
#[test]
fn downsampling_matches_cpu() {
    for ctx in probelight_gpu::test_contexts() {
        downsampling_matches_cpu_on(&ctx);
    }
}

fn downsampling_matches_cpu_on(ctx: &GpuContext) {
    let (w, h) = (100, 70); // not divisible by 3, 8 or 13: fractional taps
    let img = random_image(w, h, 99);
    let spec = MappingSpec::new(MappingKind::MirrorBall).with_circle(BallCircle { cx: 50.0, cy: 35.0, radius: 34.0 });
    for k in [2, 3, 8, 13] {
        let mut c = ProjectorConfig::new(spec, w, h, 2);
        c.projection.downsample = k;
        let mut p = GpuProjector::new(ctx, c.clone()).unwrap();
        p.project(ctx, &img).unwrap();
        let tex = p.downsampled_texture().unwrap();
        let u = probelight_gpu::caps::unit_roundoff(tex.format());
        let gpu = read_rgba_texture(ctx, tex);
        let cpu = cpu_small(&c, &as_uploaded(&p, &img));
        assert_eq!((tex.width() as usize, tex.height() as usize), (cpu.width, cpu.height));
        for (g, c) in gpu.iter().zip(&cpu.pixels) {
            for ch in 0..3 {
                assert!((g[ch] - c[ch]).abs() <= (1e-5 + u) * c[ch].abs() + 1e-6, "{:?} K={k}: gpu {g:?} cpu {c:?}", ctx.backend());
            }
        }
    }
}

/// Projection of the downsampled frame for every mapping and several K.
#[test]
fn downsampled_projection_matches_cpu() {
    for ctx in probelight_gpu::test_contexts() {
        downsampled_projection_on(&ctx);
    }
}

fn downsampled_projection_on(ctx: &GpuContext) {
    for (name, spec, w, h, frame) in mappings() {
        let img = random_image(w, h, 3 * h as u64);
        // cube maps: K must divide the face size (16 px); the ball's radius
        // must stay >= 2 px (30 / 8 = 3.75)
        for k in [2, 4, 8] {
            let mut c = ProjectorConfig::new(spec, w, h, 4);
            c.projection.frame = frame;
            c.projection.downsample = k;
            check(ctx, name, c, &img);
        }
    }
}

/// The f16 upload projects the f16-rounded image (to the f32 tolerance).
#[test]
fn f16_upload_projects_rounded_image() {
    for ctx in probelight_gpu::test_contexts() {
        for (name, spec, w, h, frame) in mappings() {
            let mut img = random_image(w, h, 11);
            img.pixels[0] = [1e6, 3.0, 70000.0]; // beyond the f16 range: clamped to 65504
            let mut c = ProjectorConfig::new(spec, w, h, 5);
            c.projection.frame = frame;
            c.upload = UploadFormat::F16;
            let p = GpuProjector::new(&ctx, c.clone()).unwrap();
            assert_eq!(p.frame_format(), wgpu::TextureFormat::Rgba16Float, "{}: f16 images can be sampled everywhere", ctx.describe());
            check(&ctx, name, c, &img);
        }
    }
}

#[test]
fn invalid_configurations_are_errors() {
    for ctx in probelight_gpu::test_contexts() {
        invalid_configurations_on(&ctx);
    }
}

fn invalid_configurations_on(ctx: &GpuContext) {
    let spec = MappingSpec::new(MappingKind::Equirect);
    assert!(matches!(GpuProjector::new(ctx, ProjectorConfig::new(spec, 64, 32, 0)), Err(GpuError::Order(0))));
    assert!(matches!(GpuProjector::new(ctx, ProjectorConfig::new(spec, 64, 32, 9)), Err(GpuError::Order(9))));
    let mut c = ProjectorConfig::new(spec, 64, 32, 2);
    c.projection.downsample = 0;
    assert!(matches!(GpuProjector::new(ctx, c), Err(GpuError::Downsample { .. })));
    assert!(matches!(GpuProjector::new(ctx, ProjectorConfig::new(spec, 64, 30, 2)), Err(GpuError::Mapping(_))));
    // a cube map whose faces would straddle downsampled pixels
    let mut c = ProjectorConfig::new(MappingSpec::new(MappingKind::CubeCross), 64, 48, 2);
    c.projection.downsample = 3;
    assert!(matches!(GpuProjector::new(ctx, c), Err(GpuError::Mapping(_))));
    let mut p = GpuProjector::new(ctx, ProjectorConfig::new(spec, 64, 32, 2)).unwrap();
    assert!(matches!(p.project(ctx, &HdrImage::new(32, 16)), Err(GpuError::SizeMismatch { .. })));
}

/// Two slots used as a pipeline does (upload and submit frame `k + 1`
/// before reading frame `k`) give each frame its own coefficients, equal
/// to a one-slot projection of the same frame; misuse is an error.
#[test]
fn two_slots_pipeline_frames_independently() {
    for ctx in probelight_gpu::test_contexts() {
        two_slots_on(&ctx);
    }
}

fn two_slots_on(ctx: &GpuContext) {
    let spec = MappingSpec::new(MappingKind::MirrorBall).with_circle(BallCircle { cx: 32.0, cy: 32.0, radius: 31.0 });
    let frames: Vec<HdrImage> = (0..4).map(|k| random_image(64, 64, 100 + k)).collect();
    for k in [1, 2] {
        let mut c = ProjectorConfig::new(spec, 64, 64, 3);
        c.projection.downsample = k;
        let mut single = GpuProjector::new(ctx, c.clone()).unwrap();
        let expected: Vec<_> = frames.iter().map(|f| single.project(ctx, f).unwrap()).collect();
        c.slots = 2;
        let mut p = GpuProjector::new(ctx, c).unwrap();
        assert_eq!(p.slots(), 2);
        p.upload(ctx, 0, &frames[0]).unwrap();
        p.submit(ctx, 0).unwrap();
        for (i, want) in expected.iter().enumerate() {
            if let Some(next) = frames.get(i + 1) {
                p.upload(ctx, (i + 1) % 2, next).unwrap();
                p.submit(ctx, (i + 1) % 2).unwrap();
            }
            assert!(p.is_pending(i % 2));
            let got = p.read_coefficients(ctx, i % 2).unwrap();
            assert_eq!(got.coeffs(), want.coeffs(), "frame {i}, K={k}");
        }
        assert!(matches!(p.read_coefficients(ctx, 0), Err(GpuError::Device(_))), "nothing submitted");
        assert!(matches!(p.upload(ctx, 2, &frames[0]), Err(GpuError::Slot { slot: 2, slots: 2 })));
        p.upload(ctx, 1, &frames[0]).unwrap();
        p.submit(ctx, 1).unwrap();
        assert!(p.submit(ctx, 1).is_err(), "a second submit before the read");
    }
}

/// GPU timestamps of the projection: present on an adapter with timestamp
/// queries (lavapipe has them), finite and non-negative, and something was
/// measured over the three frames. Not bounded by the wall clock and not
/// required positive per pass: GL timestamps on llvmpipe read 0 for a short
/// pass now and then (how long passes take is the benchmarks' business).
#[test]
fn projection_passes_are_timed_by_the_gpu() {
    for ctx in probelight_gpu::test_contexts() {
        timed_on(&ctx);
    }
}

fn timed_on(ctx: &GpuContext) {
    let spec = MappingSpec::new(MappingKind::MirrorBall);
    let mut c = ProjectorConfig::new(spec, 256, 256, 4);
    c.projection.downsample = 2;
    let mut p = GpuProjector::new(ctx, c).unwrap();
    if !p.set_timing(ctx, true) {
        assert!(!ctx.has_timestamps());
        eprintln!("{}: no timestamp queries, nothing to time", ctx.describe());
        return;
    }
    assert_eq!(p.gpu_times(ctx).unwrap(), (None, None), "nothing measured yet");
    let img = random_image(256, 256, 5);
    let mut measured = 0.0;
    for _ in 0..3 {
        p.upload(ctx, 0, &img).unwrap();
        p.submit(ctx, 0).unwrap();
        p.read_coefficients(ctx, 0).unwrap();
        let (d, pr) = p.gpu_times(ctx).unwrap();
        let (d, pr) = (d.expect("downsample timed"), pr.expect("projection timed"));
        for (pass, v) in [("downsample", d), ("projection", pr)] {
            assert!(v.is_finite() && v >= 0.0, "GPU {pass} time {v} ms on {}", ctx.describe());
        }
        measured += d + pr;
    }
    assert!(measured > 0.0, "timing on, three frames, and no pass measured anything on {}", ctx.describe());
    assert!(!p.set_timing(ctx, false));
    assert_eq!(p.gpu_times(ctx).unwrap(), (None, None), "timing off");
}
