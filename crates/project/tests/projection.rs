//! Fast projectors against the reference, on every mapping.

use std::f64::consts::PI;

use probelight_probe::mapping::{rotate_y, Angular, CubeLayout, CubeMap, Equirect, Mapping, MirrorBall, IDENTITY};
use probelight_probe::HdrImage;
use probelight_project::{project_reference, Isa, ProjectError, ProjectionPath, Projector, Threads};
use probelight_sh::linalg::mat_mul;
use probelight_sh::RadianceSh;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// HDR-ish random image: log-uniform over ~3.5 decades per channel.
fn random_image(w: usize, h: usize, seed: u64) -> HdrImage {
    let mut r = Rng(seed);
    let mut img = HdrImage::new(w, h);
    for p in img.pixels.iter_mut() {
        *p = std::array::from_fn(|_| (8.0 * (r.next() - 0.3)).exp() as f32);
    }
    img
}

fn constant_image(w: usize, h: usize, c: f32) -> HdrImage {
    let mut img = HdrImage::new(w, h);
    img.pixels.iter_mut().for_each(|p| *p = [c, 2.0 * c, 0.5 * c]);
    img
}

/// A general rotation (about a tilted axis), row-major.
fn tilted() -> [[f64; 3]; 3] {
    let (a, b) = (0.7f64, -0.4f64);
    let rx = [[1.0, 0.0, 0.0], [0.0, a.cos(), -a.sin()], [0.0, a.sin(), a.cos()]];
    let rz = [[b.cos(), -b.sin(), 0.0], [b.sin(), b.cos(), 0.0], [0.0, 0.0, 1.0]];
    let ry = rotate_y(23.0);
    mat_mul(&ry, &mat_mul(&rz, &rx))
}

fn mappings() -> Vec<(&'static str, Box<dyn Mapping>)> {
    vec![
        ("equirect", Box::new(Equirect::new(96, 48, tilted()).unwrap())),
        ("mirror-ball", Box::new(MirrorBall::new(80, 80, IDENTITY).unwrap())),
        ("angular", Box::new(Angular::new(72, 72, rotate_y(40.0)).unwrap())),
        ("cube-h-cross", Box::new(CubeMap::new(CubeLayout::HorizontalCross, 96, 72, IDENTITY).unwrap())),
        ("cube-v-cross", Box::new(CubeMap::new(CubeLayout::VerticalCross, 60, 80, tilted()).unwrap())),
    ]
}

fn max_diff_rel_l00(a: &RadianceSh, b: &RadianceSh) -> f64 {
    let l00 = b.coeffs()[0].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.coeffs().iter().zip(b.coeffs()).flat_map(|(p, q)| (0..3).map(move |k| (p[k] - q[k]).abs())).fold(0.0, f64::max) / l00
}

#[test]
fn constant_environment_gives_2_sqrt_pi_c_for_every_mapping() {
    // L00 = 2√π c because the exact weights sum to 4π: f32 storage of the
    // weights and the block sums leave ~1e-7 relative; 1e-6 asserted.
    // Higher coefficients are the midpoint rule's quadrature error for the
    // (exactly zero) integral of Y_lm: at these small sizes at most a few
    // 1e-3 of L00 (mirror ball rim, cube face edges); 1e-2 asserted, and the
    // reference projector must agree with the fast one to 1e-5 regardless.
    let c = 0.75f32;
    for (name, m) in mappings() {
        let (w, h) = m.size();
        let img = constant_image(w, h, c);
        let fast = Projector::new(m.as_ref(), 4).unwrap().project(&img).unwrap();
        let reference = project_reference(m.as_ref(), 4, &img).unwrap();
        for (k, s) in [1.0, 2.0, 0.5].into_iter().enumerate() {
            let want = 2.0 * PI.sqrt() * c as f64 * s;
            let got = fast.coeffs()[0][k];
            assert!((got - want).abs() < 1e-6 * want, "{name}: L00 {got} vs {want}");
            assert!((reference.coeffs()[0][k] - want).abs() < 1e-12 * want, "{name}: reference L00");
            for (i, cf) in fast.coeffs().iter().enumerate().skip(1) {
                assert!(cf[k].abs() < 1e-2 * want, "{name}: coefficient {i} = {} for a constant", cf[k]);
            }
        }
        assert!(max_diff_rel_l00(&fast, &reference) < 1e-5, "{name}");
    }
}

#[test]
fn fast_matches_reference_on_random_images_all_mappings_orders_1_to_8() {
    // f32 basis and f32 weights, 8-term f32 lane sums: error bound ~1e-6 of
    // Σ|L Y Ω| (see `general`); 1e-5 of L00 asserted (the HDR image's
    // Σ|L Y Ω| is up to ~3·L00 for high l).
    for (name, m) in mappings() {
        let (w, h) = m.size();
        let img = random_image(w, h, 17);
        for order in 1..=8 {
            let reference = project_reference(m.as_ref(), order, &img).unwrap();
            let mut p = Projector::new(m.as_ref(), order).unwrap();
            assert_eq!(p.path(), ProjectionPath::General);
            let fast = p.project(&img).unwrap();
            let e = max_diff_rel_l00(&fast, &reference);
            assert!(e < 1e-5, "{name} order {order}: rel error {e}");
        }
    }
}

#[test]
fn separable_latlong_matches_reference_with_rotations_and_reflections() {
    let mirror = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let reflected_tilt: [[f64; 3]; 3] = {
        let t = tilted();
        [t[0], t[1], [-t[2][0], -t[2][1], -t[2][2]]]
    };
    for (fname, frame) in [
        ("identity", IDENTITY),
        ("rotate-y 37", rotate_y(37.0)),
        ("tilted", tilted()),
        ("mirror x", mirror),
        ("reflected tilt", reflected_tilt),
    ] {
        // odd width: unfolded rows; 74 = 2·37: folded halves of 37 columns,
        // two full blocks of 16 and a partial one; every instruction set
        for (w, h) in [(101, 50), (74, 37)] {
            let m = Equirect::new(w, h, frame).unwrap();
            let img = random_image(w, h, 5);
            for order in 1..=8 {
                let reference = project_reference(&m, order, &img).unwrap();
                let mut p = Projector::equirect(&m, order).unwrap();
                assert_eq!(p.path(), ProjectionPath::LatLong);
                for isa in [Isa::Portable, Isa::Avx2, Isa::Avx512] {
                    if p.set_isa(isa).is_ok() {
                        let e = max_diff_rel_l00(&p.project(&img).unwrap(), &reference);
                        assert!(e < 1e-5, "{fname} {w}x{h} order {order} {isa:?}: rel error {e}");
                    }
                }
            }
        }
    }
}

#[test]
fn block_accumulation_error_on_a_2400x1200_frame_is_below_1e_6() {
    // The figure: a float32 running sum loses 0.2–2 % on this size.
    // f32 blocks of 8 products per lane + f64: below 1e-6 of L00 (bound and
    // reasoning in `general`). The naive running sum is checked to be much
    // worse, so this test would catch a lost f64 stage.
    let (w, h) = (2400, 1200);
    let m = Equirect::new(w, h, rotate_y(10.0)).unwrap();
    let img = random_image(w, h, 3);
    let reference = project_reference(&m, 4, &img).unwrap();
    let separable = Projector::equirect(&m, 4).unwrap().project(&img).unwrap();
    let general = Projector::new(&m, 4).unwrap().project(&img).unwrap();
    let (es, eg) = (max_diff_rel_l00(&separable, &reference), max_diff_rel_l00(&general, &reference));
    assert!(es < 1e-6, "separable: {es}");
    assert!(eg < 1e-6, "general: {eg}");
    let mut naive = 0.0f32;
    for j in 0..h {
        let wj = m.solid_angle(0, j) as f32;
        for i in 0..w {
            naive += img.get(i, j)[0] * 0.282_094_8 * wj;
        }
    }
    let rel = (naive as f64 - reference.coeffs()[0][0]).abs() / reference.coeffs()[0][0];
    assert!(rel > 1e-4, "naive f32 running sum unexpectedly accurate: {rel}");
}

#[test]
fn results_do_not_depend_on_threads_and_agree_across_instruction_sets() {
    // Bit-identical across thread counts for a fixed instruction set (fixed
    // tasks summed in a fixed order). Across instruction sets the lane
    // widths (8/16) and FMA vs separate multiply-add change the rounding of
    // each f32 term (~2⁻²⁴ relative) and the order of the f32 sums: the
    // results then agree to a few 1e-7 of L00; 1e-6 asserted.
    // sizes with several tasks (~64 k pixels each)
    let m = MirrorBall::new(400, 400, tilted()).unwrap();
    let e = Equirect::new(512, 256, tilted()).unwrap();
    let img_b = random_image(400, 400, 9);
    let img_e = random_image(512, 256, 9);
    for (mut p, img) in [(Projector::new(&m, 5).unwrap(), &img_b), (Projector::equirect(&e, 5).unwrap(), &img_e)] {
        let best = p.project(img).unwrap();
        for isa in [Isa::Portable, Isa::Avx2, Isa::Avx512] {
            if p.set_isa(isa).is_err() {
                continue;
            }
            p.set_threads(Threads::Global);
            let all = p.project(img).unwrap();
            p.set_threads(Threads::Single);
            assert_eq!(p.project(img).unwrap(), all, "{isa:?}: thread count changed the result");
            let d = max_diff_rel_l00(&all, &best);
            assert!(d < 1e-6, "{isa:?} vs detected: {d}");
        }
    }
}

#[test]
fn high_orders_use_f64_fallback_and_match_reference() {
    let m = Equirect::new(64, 32, tilted()).unwrap();
    let img = random_image(64, 32, 1);
    let mut p = Projector::equirect(&m, 10).unwrap();
    assert_eq!(p.path(), ProjectionPath::GeneralF64);
    let e = max_diff_rel_l00(&p.project(&img).unwrap(), &project_reference(&m, 10, &img).unwrap());
    assert!(e < 1e-12, "{e}");
}

#[test]
fn bad_input_is_an_error() {
    let m = Equirect::new(64, 32, IDENTITY).unwrap();
    let mut p = Projector::equirect(&m, 3).unwrap();
    assert_eq!(p.project(&HdrImage::new(32, 16)).err(), Some(ProjectError::SizeMismatch { expected: (64, 32), got: (32, 16) }));
    let mut wrong = RadianceSh::zeros(2);
    assert!(matches!(p.project_into(&HdrImage::new(64, 32), &mut wrong), Err(ProjectError::OrderMismatch { .. })));
    assert!(Projector::equirect(&m, 0).is_err());
    assert!(Projector::new(&m, 17).is_err());
    assert!(project_reference(&m, 3, &HdrImage::new(3, 3)).is_err());
}
