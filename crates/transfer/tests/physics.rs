//! Physics of the baked transfer against analytic results.
//!
//! Notation: `T_00` of a fully unoccluded vertex is `π·Y_00 = √π/2 ≈ 0.8862`.

use std::f64::consts::PI;

use probelight_transfer::sampling::SphereSamples;
use probelight_transfer::unshadowed::unshadowed_monte_carlo;
use probelight_transfer::{
    bake,
    trace::{BruteForceCaster, Hit, RaySegment},
    Backend, BakeOptions, GroundPlane, Mesh, Progress, RayCaster, SamplePattern, Scene, TransferKind,
};

const T00_OPEN: f64 = 0.886_226_925_452_758; // √π/2

/// Ramamoorthi & Hanrahan 2001, eq 8–9: `A_l` of the clamped cosine,
/// `A_0 = π`, `A_1 = 2π/3`, odd `l > 1`: 0, even `l ≥ 2`:
/// `A_l = 2π (−1)^{l/2−1} / ((l+2)(l−1)) · l! / (2^l ((l/2)!)²)`.
/// Unshadowed transfer at normal `n` is `T_lm = A_l · Y_lm(n)`.
fn a_l(l: usize) -> f64 {
    match l {
        0 => PI,
        1 => 2.0 * PI / 3.0,
        _ if l % 2 == 1 => 0.0,
        _ => {
            let fact = |k: usize| (1..=k).map(|i| i as f64).product::<f64>();
            let sign = if (l / 2 - 1) & 1 == 0 { 1.0 } else { -1.0 };
            2.0 * PI * sign / (((l + 2) * (l - 1)) as f64) * fact(l) / (2f64.powi(l as i32) * fact(l / 2).powi(2))
        }
    }
}

fn opts(kind: TransferKind, order: usize, samples: usize) -> BakeOptions {
    BakeOptions { kind, order, samples, ..BakeOptions::default() }
}

/// A UV sphere of radius `r` centred at `c`, with a pole vertex at the bottom.
fn uv_sphere(c: [f32; 3], r: f32, stacks: u32, slices: u32) -> Mesh {
    let mut p = vec![[c[0], c[1] - r, c[2]]];
    for i in 1..stacks {
        let th = PI as f32 * i as f32 / stacks as f32; // from the bottom
        for j in 0..slices {
            let ph = 2.0 * PI as f32 * j as f32 / slices as f32;
            p.push([c[0] + r * th.sin() * ph.cos(), c[1] - r * th.cos(), c[2] + r * th.sin() * ph.sin()]);
        }
    }
    p.push([c[0], c[1] + r, c[2]]);
    let top = p.len() as u32 - 1;
    let ring = |i: u32, j: u32| 1 + (i - 1) * slices + j % slices;
    let mut t = Vec::new();
    for j in 0..slices {
        t.push([0, ring(1, j + 1), ring(1, j)]);
        t.push([top, ring(stacks - 1, j), ring(stacks - 1, j + 1)]);
    }
    for i in 1..stacks - 1 {
        for j in 0..slices {
            t.push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
            t.push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
        }
    }
    let normals = p.iter().map(|q| [(q[0] - c[0]) / r, (q[1] - c[1]) / r, (q[2] - c[2]) / r]).collect();
    Mesh { positions: p, normals: Some(normals), colors: None, triangles: t }
}

fn run(scene: &Scene, caster: Option<&dyn RayCaster>, o: &BakeOptions) -> probelight_transfer::Transfer {
    bake(scene, caster, o, &Progress::default()).unwrap()
}

/// Every fast backend usable here. Without Embree 3 the calling test
/// still checks obvhs, and reports the Embree half as skipped (a failure
/// under `CI=true`, where `.ci/run` installs it).
fn backends() -> Vec<Backend> {
    let mut b = vec![Backend::Obvhs];
    match Backend::Embree.available() {
        Ok(()) => b.push(Backend::Embree),
        Err(e) => {
            // one SKIPPED line per test, however often it asks
            thread_local!(static REPORTED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) });
            if !REPORTED.with(|r| r.replace(true)) {
                probelight_testkit::skip("Embree 3", &e.to_string());
            }
        }
    }
    b
}

#[test]
fn unshadowed_equals_rotated_clamped_cosine() {
    // one triangle; its three vertices get chosen normals
    let ns: [[f32; 3]; 3] = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.48, -0.6, 0.64]];
    let m = Mesh {
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        normals: Some(ns.to_vec()),
        colors: None,
        triangles: vec![[0, 2, 1]],
    };
    let scene = Scene::build(&[m], None, [0.8; 3], None);
    let order = 6;
    // The bake is the closed form, whatever the sampling options: it must
    // equal A_l · Y_lm(n) (this file's independent A_l) to f32 rounding
    // (|T| < 1, half an ulp < 6e-8; 1e-6 leaves room for the f32 normal),
    // while a convention slip (axis, π, sign, band scale) errs by > 0.2.
    let tol = 1e-6;
    let mut first: Option<Vec<f32>> = None;
    for pattern in [SamplePattern::Stratified, SamplePattern::Hammersley] {
        for (seed, samples) in [(0, 1), (1, 10_000)] {
            let o = BakeOptions { pattern, seed, ..opts(TransferKind::Unshadowed, order, samples) };
            let t = run(&scene, None, &o);
            assert_eq!(t.samples, 0, "closed form: no samples used");
            for (v, n) in ns.iter().enumerate() {
                let mut y = vec![0.0; order * order];
                probelight_sh::eval_basis(order, n.map(|c| c as f64), &mut y);
                for l in 0..order {
                    for m in -(l as i32)..=(l as i32) {
                        let j = probelight_sh::index(l, m);
                        let exact = a_l(l) * y[j];
                        let got = t.vertex(v, 0)[j] as f64;
                        assert!((got - exact).abs() < tol, "{pattern:?} n={n:?} (l,m)=({l},{m}): {got} vs {exact}");
                    }
                }
            }
            assert!((t.vertex(0, 0)[0] as f64 - T00_OPEN).abs() < tol);
            // noise-free: the sampling options change nothing
            match &first {
                None => first = Some(t.data),
                Some(f) => assert_eq!(f, &t.data),
            }
        }
    }
    // zero samples is fine for the closed form (and an error for rays)
    assert!(bake(&scene, None, &opts(TransferKind::Unshadowed, order, 0), &Progress::default()).is_ok());
    // A_l closed form against known values: A_2 = π/4, A_4 = −π/24
    assert!((a_l(2) - PI / 4.0).abs() < 1e-12 && (a_l(4) + PI / 24.0).abs() < 1e-12);
}

/// The bake's Monte Carlo estimate of unoccluded transfer at every vertex
/// (the slow reference of the closed form, same sample set as a bake with
/// options `o`), as f32, with its standard errors.
fn unshadowed_mc(scene: &Scene, o: &BakeOptions) -> (Vec<f32>, Vec<f64>) {
    let samples = SphereSamples::new(o.pattern, o.samples, o.seed, o.order);
    let est: Vec<_> = scene.normals.iter().map(|n| unshadowed_monte_carlo(&samples, n.map(|c| c as f64))).collect();
    (est.iter().flat_map(|e| e.mean.iter().map(|&x| x as f32)).collect(), est.iter().flat_map(|e| e.std_error.clone()).collect())
}

#[test]
fn lone_plane_is_unshadowed_and_closed_box_is_black() {
    let quad = Mesh {
        positions: vec![[-1.0, 0.0, -1.0], [1.0, 0.0, -1.0], [1.0, 0.0, 1.0], [-1.0, 0.0, 1.0]],
        normals: None,
        colors: None,
        triangles: vec![[0, 2, 1], [0, 3, 2]],
    };
    let s = Scene::build(&[quad], None, [0.8; 3], None);
    assert_eq!(s.normals[0], [0.0, 1.0, 0.0]);
    let (un, sigma) = unshadowed_mc(&s, &opts(TransferKind::Shadowed, 4, 400));
    let closed = run(&s, None, &opts(TransferKind::Unshadowed, 4, 400));
    for b in backends() {
        let c = b.build(&s.positions, &s.triangles).unwrap();
        let sh = run(&s, Some(c.as_ref()), &opts(TransferKind::Shadowed, 4, 400));
        // no ray from above the plane can hit it: identical to the V = 1
        // estimator over the same samples, not just close
        assert_eq!(sh.data, un, "{b:?}");
        // and within 5 standard errors (iid σ, an upper bound for the
        // stratified set; ≈ 0.05 at N = 400) of the closed form
        for (j, ((a, e), s)) in sh.data.iter().zip(&closed.data).zip(&sigma).enumerate() {
            assert!(((a - e).abs() as f64) <= 5.0 * s + 1e-6, "{b:?} coefficient {j}: {a} vs closed form {e} ± {s}");
        }
    }

    // a small triangle inside a closed unit cube: every ray hits a wall
    let mut cube = Mesh::default();
    for k in 0..8u32 {
        cube.positions.push([(k & 1) as f32, ((k >> 1) & 1) as f32, (k >> 2) as f32]);
    }
    cube.triangles = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    let inner = Mesh {
        positions: vec![[0.4, 0.5, 0.4], [0.6, 0.5, 0.4], [0.5, 0.5, 0.6]],
        normals: None,
        colors: None,
        triangles: vec![[0, 2, 1]],
    };
    let s = Scene::build(&[cube, inner], None, [0.8; 3], None);
    for b in backends() {
        let c = b.build(&s.positions, &s.triangles).unwrap();
        let sh = run(&s, Some(c.as_ref()), &opts(TransferKind::Shadowed, 4, 900));
        for v in 8..11 {
            assert!(sh.vertex(v, 0).iter().all(|&x| x == 0.0), "{b:?} vertex {v}: {:?}", sh.vertex(v, 0));
        }
        // the black interior stays black with bounces (no light gets in)
        let ir = run(&s, Some(c.as_ref()), &BakeOptions { bounces: 3, ..opts(TransferKind::Interreflected, 2, 400) });
        assert!(ir.vertex(9, 0).iter().all(|&x| x == 0.0));
    }
}

/// Unit sphere resting on a 24×24 plane (its ground plane, 48 cells).
fn sphere_on_plane(cells: u32) -> Scene {
    Scene::build(&[uv_sphere([0.0, 1.0, 0.0], 1.0, 32, 64)], None, [0.8; 3], Some(GroundPlane { cells, scale: 12.0 }))
}

#[test]
fn sphere_on_plane_contact_shadow_matches_analytic() {
    // A sphere of radius r centred at height h = r above a plane hides from
    // a plane point at distance d from its centre a cap of half-angle
    // asin(r/d) whose axis makes cos θc = h/d with the normal; the cap just
    // touches the horizon, and its cosine-weighted solid angle is
    // π (r/d)² (h/d). So T_00 = (√π/2)(1 − r² h / d³).
    let s = sphere_on_plane(48);
    let g = s.ground_start.unwrap() as usize;
    assert_eq!(s.positions[g][1], 0.0);
    let nc = 4;
    let un = unshadowed_mc(&s, &opts(TransferKind::Shadowed, 2, 2500)).0;
    for b in backends() {
        let c = b.build(&s.positions, &s.triangles).unwrap();
        let sh = run(&s, Some(c.as_ref()), &opts(TransferKind::Shadowed, 2, 2500));
        let (mut sq, mut n, mut max) = (0.0, 0, 0.0f64);
        for v in g..s.num_vertices() {
            let p = s.positions[v];
            let dd = (p[0] * p[0] + p[2] * p[2]) as f64; // horizontal distance²
            let d = (dd + 1.0).sqrt();
            let exact = T00_OPEN * (1.0 - 1.0 / (d * d * d));
            let got = sh.vertex(v, 0)[0] as f64;
            if dd.sqrt() >= 0.3 {
                let e = got - exact;
                sq += e * e;
                n += 1;
                max = max.max(e.abs());
            }
            if dd.sqrt() > 8.0 {
                // far: equal to unshadowed (the sphere hides < 0.2%)
                assert!((got - un[v * nc] as f64).abs() < 0.01, "{b:?} far vertex {v}");
            }
            if dd.sqrt() < 0.5 {
                assert!(got < 0.5 * T00_OPEN, "{b:?} near contact vertex {v}: {got}");
            }
        }
        // Tolerances: the shadow boundary makes the integrand discontinuous;
        // with N = 2500 stratified samples about 2·√N cells straddle the cap's
        // edge, each off by at most (4π/N)·Y_00, i.e. an error of order
        // (4π/N)·Y_00·√(2√N) ≈ 0.014 at worst and ~0.005 typically; the
        // 64-gon sphere is 0.1% smaller than the true sphere.
        let rms = (sq / n as f64).sqrt();
        assert!(rms < 0.006 && max < 0.025, "{b:?}: rms {rms}, max {max} over {n} plane vertices");
    }
}

#[test]
fn interreflection_adds_bounded_energy_and_converges() {
    let s = sphere_on_plane(16);
    let c = Backend::Obvhs.build(&s.positions, &s.triangles).unwrap();
    let o = |b| BakeOptions { bounces: b, ..opts(TransferKind::Interreflected, 3, 900) };
    let sh = run(&s, Some(c.as_ref()), &opts(TransferKind::Shadowed, 3, 900));
    let runs: Vec<_> = (0..=4).map(|b| run(&s, Some(c.as_ref()), &o(b))).collect();
    assert_eq!(runs[0].data, sh.data, "0 bounces is the shadowed transfer");
    assert_eq!(runs[1].channels, 1, "grey albedo needs one channel");
    let mut gained = 0;
    for v in 0..s.num_vertices() {
        let t0 = sh.vertex(v, 0)[0];
        let t = runs[4].vertex(v, 0)[0];
        assert!(t >= t0, "vertex {v}: bounces removed energy");
        gained += (t > t0 + 1e-3) as usize;
        // white furnace bound: exit radiance ≤ albedo·L, i.e. T_00 ≤ √π/2
        // (plus the estimator's error, ≤ 0.01 at N = 900 for this smooth part)
        assert!((t as f64) < T00_OPEN + 0.01, "vertex {v}: T00 {t} above the albedo bound");
    }
    assert!(gained > s.num_vertices() / 10, "only {gained} vertices gained light");
    // Each bounce is a convex combination of the previous one times
    // ρ · (estimated cosine-weighted occluded fraction) ≤ ρ · 1.01, so the
    // increments shrink at least geometrically with ratio ρ = 0.8.
    let inc = |b: usize| runs[b].data.iter().zip(&runs[b - 1].data).map(|(a, p)| (a - p).abs()).fold(0.0f32, f32::max);
    for b in 2..=4 {
        assert!(inc(b) <= 0.8 * 1.01 * inc(b - 1), "bounce {b}: {} vs {}", inc(b), inc(b - 1));
    }
    assert!(inc(1) > 0.01, "the first bounce must add visible light near the contact");

    // coloured albedo: three channels, more light where the albedo is higher
    let mut s2 = s.clone();
    s2.albedo.iter_mut().for_each(|a| *a = [0.9, 0.5, 0.1]);
    let col = run(&s2, Some(c.as_ref()), &o(2));
    assert_eq!(col.channels, 3);
    let g = s.ground_start.unwrap() as usize;
    // the plane vertex 1.5 radii from the contact point
    let v = g + 8 * 17 + 9;
    let (r, gch, bch) = (col.vertex(v, 0)[0], col.vertex(v, 1)[0], col.vertex(v, 2)[0]);
    assert!(r > gch && gch > bch && bch > sh.vertex(v, 0)[0], "near contact: {r} {gch} {bch}");
}

#[test]
fn backends_agree_with_the_brute_force_reference() {
    let s = Scene::build(&[uv_sphere([0.0, 1.0, 0.0], 1.0, 8, 16)], None, [0.8; 3], Some(GroundPlane { cells: 6, scale: 3.0 }));
    let o = opts(TransferKind::Shadowed, 3, 400);
    let reference = run(&s, Some(&BruteForceCaster::new(&s.positions, &s.triangles)), &o);
    for b in backends() {
        let c = b.build(&s.positions, &s.triangles).unwrap();
        let t = run(&s, Some(c.as_ref()), &o);
        // one ray decided differently changes a coefficient by at most
        // (4π/N)·max|Y| ≈ 0.031·0.63; allow two such rays per vertex
        let worst = t.data.iter().zip(&reference.data).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
        assert!(worst < 0.04, "{b:?}: worst coefficient difference {worst}");
        let same = t.data.iter().zip(&reference.data).filter(|(a, b)| (*a - *b).abs() < 1e-5).count();
        assert!(same as f64 > 0.99 * t.data.len() as f64, "{b:?}: only {same}/{} coefficients agree", t.data.len());
    }
}

#[test]
fn same_seed_same_bytes_whatever_the_thread_count() {
    let s = sphere_on_plane(8);
    let c = Backend::Obvhs.build(&s.positions, &s.triangles).unwrap();
    let o = BakeOptions { bounces: 2, ..opts(TransferKind::Interreflected, 4, 256) };
    let bytes = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let t = pool.install(|| run(&s, Some(c.as_ref()), &o));
        probelight_transfer::PrtScene::new(&s, t, String::new()).to_bytes()
    };
    let one = bytes(1);
    assert_eq!(one, bytes(2));
    assert_eq!(one, bytes(3));
    let other_seed = run(&s, Some(c.as_ref()), &BakeOptions { seed: 1, ..o.clone() });
    assert_ne!(probelight_transfer::PrtScene::new(&s, other_seed, String::new()).to_bytes(), one);
}

#[test]
fn cancellation_returns_an_error() {
    let s = sphere_on_plane(8);
    let p = Progress::default();
    p.cancel();
    let r = bake(&s, None, &opts(TransferKind::Unshadowed, 2, 64), &p);
    assert!(matches!(r, Err(probelight_transfer::BakeError::Cancelled)));
}

/// Forwards the single-origin queries only: its segment queries are the
/// trait's provided reference (one single-origin call per ray).
struct ProvidedSegments<'a>(&'a dyn RayCaster);

impl RayCaster for ProvidedSegments<'_> {
    fn name(&self) -> &'static str {
        "provided"
    }
    fn occluded(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [bool]) {
        self.0.occluded(origin, dirs, tnear, out)
    }
    fn intersect(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [Option<Hit>]) {
        self.0.intersect(origin, dirs, tnear, out)
    }
}

/// Batches of rays with an origin each answer as one call per ray does:
/// 2000 rays (origins around the sphere on its plane, directions uniform
/// on the sphere from a fixed LCG, `tnear` 0 or 10⁻³) in batches of 37
/// (full 16-wide packets and ragged ones). obvhs and brute force run the
/// same kernel either way: identical answers. Embree's per-lane-origin
/// packets are another traversal than its one-ray packets: hits may
/// differ within float rounding (same triangle, `t` within 10⁻⁴) and at
/// most 0.1 % of the rays may be decided differently (grazing edges).
#[test]
fn segment_batches_answer_as_single_rays() {
    let s = sphere_on_plane(8);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut u = move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    let rays: Vec<RaySegment> = (0..2000)
        .map(|_| {
            let origin = [5.0 * u() - 2.5, 2.5 * u() + 0.05, 5.0 * u() - 2.5];
            let (z, phi) = (2.0 * u() - 1.0, 2.0 * std::f32::consts::PI * u());
            let r = (1.0 - z * z).max(0.0).sqrt();
            RaySegment { origin, dir: [r * phi.cos(), z, r * phi.sin()], tnear: if u() < 0.5 { 0.0 } else { 1e-3 } }
        })
        .collect();
    let brute = BruteForceCaster::new(&s.positions, &s.triangles);
    let mut casters: Vec<(Box<dyn RayCaster>, bool)> = vec![(Box::new(brute), true)];
    for b in backends() {
        casters.push((b.build(&s.positions, &s.triangles).unwrap(), b == Backend::Obvhs));
    }
    for (c, exact) in &casters {
        let reference = ProvidedSegments(c.as_ref());
        let n = rays.len();
        let (mut occ, mut occ_ref) = (vec![false; n], vec![false; n]);
        let (mut hit, mut hit_ref) = (vec![None; n], vec![None; n]);
        for (k, batch) in rays.chunks(37).enumerate() {
            let r = k * 37..k * 37 + batch.len();
            c.occluded_segments(batch, &mut occ[r.clone()]);
            reference.occluded_segments(batch, &mut occ_ref[r.clone()]);
            c.intersect_segments(batch, &mut hit[r.clone()]);
            reference.intersect_segments(batch, &mut hit_ref[r]);
        }
        let hits = hit_ref.iter().filter(|h| h.is_some()).count();
        assert!(hits > n / 5 && hits < n * 9 / 10, "{}: {hits}/{n} rays hit: the scene is not exercised", c.name());
        if *exact {
            assert_eq!(occ, occ_ref, "{}: segment occlusion differs from one call per ray", c.name());
            assert_eq!(hit, hit_ref, "{}: segment hits differ from one call per ray", c.name());
            continue;
        }
        let bad = (0..n)
            .filter(|&i| {
                let same_hit = match (hit[i], hit_ref[i]) {
                    (Some(x), Some(y)) => x.triangle == y.triangle && (x.t - y.t).abs() < 1e-4,
                    (None, None) => true,
                    _ => false,
                };
                occ[i] != occ_ref[i] || !same_hit
            })
            .count();
        assert!(bad * 1000 <= n, "{}: {bad}/{n} segment answers differ from one call per ray", c.name());
    }
}
