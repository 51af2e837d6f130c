//! Numeric hostility and resource limits through the real binary (issue 11):
//! far-away and huge vertices, non-finite colours and `.prt` values, huge
//! pixels, and the bake's size limits. The policies are in RELIABILITY.md,
//! "Numeric policies and limits".

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use probelight_probe::io::write_image;
use probelight_probe::HdrImage;
use probelight_transfer::PrtScene;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_probelight")).args(args).output().expect("probelight runs")
}

fn ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(o.status.success(), "probelight {args:?} failed:\n{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// The error of a run that must fail: one line, no panic, no internals.
fn fails(args: &[&str]) -> String {
    let o = run(args);
    let e = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "probelight {args:?} should fail cleanly:\n{e}");
    assert!(!e.contains("panicked") && !e.contains("Any {") && !e.contains("RUST_BACKTRACE"), "{e}");
    assert_eq!(e.trim_end().lines().count(), 1, "one line:\n{e}");
    e
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// An axis-aligned box of side `size` with its lower corner at the origin
/// (8 vertices, 12 outward triangles), plus `extra` vertices each joined
/// to vertices 0 and 1 by one triangle, as ASCII PLY.
fn box_ply(size: f64, extra: &[[f64; 3]]) -> String {
    let mut v: Vec<[f64; 3]> = (0..8).map(|c| [(c & 1) as f64 * size, ((c >> 1) & 1) as f64 * size, (c >> 2) as f64 * size]).collect();
    let mut f: Vec<[usize; 3]> = vec![
        [0, 2, 3],
        [0, 3, 1],
        [4, 5, 7],
        [4, 7, 6],
        [0, 1, 5],
        [0, 5, 4],
        [2, 6, 7],
        [2, 7, 3],
        [0, 4, 6],
        [0, 6, 2],
        [1, 3, 7],
        [1, 7, 5],
    ];
    for (k, p) in extra.iter().enumerate() {
        v.push(*p);
        f.push([0, 1, 8 + k]);
    }
    let mut o = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        v.len(),
        f.len()
    );
    v.iter().for_each(|p| o += &format!("{:e} {:e} {:e}\n", p[0], p[1], p[2]));
    f.iter().for_each(|t| o += &format!("3 {} {} {}\n", t[0], t[1], t[2]));
    o
}

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// A vertex at 1.6·10¹⁰ on a unit box: the obvhs interreflected bake used
/// to panic (`bake thread panicked: Any { .. }`). Ray casting at that
/// extent cannot resolve the box, so the scene is refused before the BVH is
/// built, naming the files, for every ray-cast kind and backend; the
/// closed-form unshadowed bake casts no rays and still works.
#[test]
fn a_far_away_vertex_is_refused_before_ray_casting() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "far.ply", box_ply(1.0, &[[1.6e10, 0.5, 0.5]]));
    let out = d.path().join("far.prt");
    for backend in ["obvhs", "embree"] {
        for kind in ["shadowed", "interreflected"] {
            let e =
                fails(&["bake", s(&mesh), "--transfer", kind, "--backend", backend, "--samples", "64", "--ground-plane", "-o", s(&out)]);
            if e.contains("Embree") && backend == "embree" && !e.contains("far.ply") {
                continue; // Embree not installed: that error is tested elsewhere
            }
            assert!(e.contains("baking \"") && e.contains("far.ply") && e.contains("median edge is 1e0"), "{e}");
            assert!(e.contains("rounding steps wide (ray casting needs at least 16)"), "{e}");
            assert!(!out.exists());
        }
    }
    ok(&["bake", "-q", s(&mesh), "--transfer", "unshadowed", "-o", s(&out)]);
    assert!(PrtScene::read(&out).unwrap().transfer.data.iter().all(|x| x.is_finite()));
}

/// A scene of one scale bakes at any accepted size: the box at 10¹² units
/// (largest coordinate 10¹², the readers' limit) with a ground plane built
/// from that extent gives the transfer of the same box at unit size
/// (transfer is scale invariant: the ray offset is relative to the
/// diagonal, and the sample set is the same), within a tolerance for the
/// few rays that pass within rounding of an edge. This used to panic
/// inside the obvhs backend (barycentrics overflowing f32).
#[test]
fn a_huge_but_accepted_extent_with_a_ground_plane_bakes_like_the_unit_scene() {
    let d = tempfile::tempdir().unwrap();
    let unit = write(d.path(), "unit.ply", box_ply(1.0, &[]));
    let huge = write(d.path(), "huge.ply", box_ply(1e12, &[]));
    for backend in ["obvhs", "embree"] {
        let (a, b) = (d.path().join("a.prt"), d.path().join("b.prt"));
        let args = |m: &Path, o: &Path| {
            let v = ["bake", "-q", s(m), "--transfer", "interreflected", "--ground-plane", "--ground-cells", "16", "--samples", "400"];
            let mut v: Vec<String> = v.iter().map(|x| x.to_string()).collect();
            v.extend(["--backend", backend, "-o", s(o)].map(String::from));
            v
        };
        let r = run(&args(&unit, &a).iter().map(String::as_str).collect::<Vec<_>>());
        if !r.status.success() && backend == "embree" {
            probelight_testkit::skip("Embree 3", &String::from_utf8_lossy(&r.stderr));
            continue;
        }
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        ok(&args(&huge, &b).iter().map(String::as_str).collect::<Vec<_>>());
        let (ta, tb) = (PrtScene::read(&a).unwrap().transfer, PrtScene::read(&b).unwrap().transfer);
        assert_eq!(ta.data.len(), tb.data.len());
        let diffs: Vec<f32> = ta.data.iter().zip(&tb.data).map(|(x, y)| (x - y).abs()).collect();
        let mean = diffs.iter().sum::<f32>() / diffs.len() as f32;
        let max = diffs.iter().fold(0.0f32, |m, &x| m.max(x));
        // 1/400 of the sphere is one sample's weight (4π/400 ≈ 0.03 in T00 units)
        assert!(mean < 2e-3 && max < 0.1, "{backend}: mean |ΔT| {mean}, max {max}");
    }
}

/// 10³⁰ coordinates with `--ground-plane` used to overflow obvhs' stack
/// after ~40 s: the reader refuses them at once, naming file and vertex.
#[test]
fn coordinates_of_1e30_are_refused_by_the_reader_at_once() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "e30.ply", box_ply(1.0, &[[1e30, 0.0, 0.0]]));
    let t = Instant::now();
    let e = fails(&["bake", s(&mesh), "--transfer", "interreflected", "--ground-plane", "-o", s(&d.path().join("o.prt"))]);
    assert!(e.contains("e30.ply") && e.contains("vertex 8 has a coordinate beyond ±1e12"), "{e}");
    assert!(t.elapsed() < Duration::from_secs(20), "took {:?}", t.elapsed());
}

/// NaN colours in an OBJ (`v x y z r g b`) are refused at load, naming the
/// file, the vertex and the attribute (PLY and glTF: the reader tests).
#[test]
fn nan_vertex_colours_are_refused_at_load() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "c.obj", "v 0 0 0 1 1 1\nv 1 0 0 0.5 nan 0.5\nv 0 1 0 1 1 1\nf 1 2 3\n");
    let e = fails(&["bake", s(&mesh), "--transfer", "unshadowed", "-o", s(&d.path().join("c.prt"))]);
    assert!(e.contains("c.obj") && e.contains("vertex 1 has a non-finite colour"), "{e}");
}

/// A `.prt` holding a NaN (written by something else: the checksum is
/// right) is refused by every reader command, naming the file and the
/// first bad value.
#[test]
fn a_prt_with_a_nan_is_refused_naming_the_file_and_the_value() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "box.ply", box_ply(1.0, &[]));
    let good = d.path().join("good.prt");
    ok(&["bake", "-q", s(&mesh), "--transfer", "unshadowed", "--order", "2", "-o", s(&good)]);
    let mut scene = PrtScene::read(&good).unwrap();
    scene.transfer.data[4 * 5 + 2] = f32::NAN; // vertex 5, coefficient 2
    let bad = write(d.path(), "bad.prt", scene.to_bytes());
    for args in [vec!["prt", "info", s(&bad)], vec!["export", s(&bad), "-o", s(&d.path().join("x.npy"))]] {
        let e = fails(&args);
        assert!(e.contains("bad.prt") && e.contains("transfer coefficient 2 channel 0 of vertex 5 is NaN"), "{e}");
    }
    assert!(!d.path().join("x.npy").exists());
}

/// Finite but huge pixels (3.4·10³⁸) are repaired like Infs and counted;
/// the coefficients are those of the image with those pixels at 0 (an
/// independent projection), finite, and `probe reconstruct` reads them. An
/// image at the maximum kept (10³⁰) projects to finite coefficients in
/// every format, `.npy` (f32) included.
#[test]
fn huge_pixels_are_repaired_and_the_coefficients_stay_finite() {
    let d = tempfile::tempdir().unwrap();
    let mut img = HdrImage::new(64, 32);
    img.pixels.iter_mut().for_each(|p| *p = [1.0, 2.0, 0.5]);
    let mut zeroed = img.clone();
    for i in [3, 700, 1500] {
        img.pixels[i][0] = 3.4e38;
        zeroed.pixels[i][0] = 0.0;
    }
    let (hp, zp) = (d.path().join("huge.pfm"), d.path().join("zeroed.pfm"));
    write_image(&hp, &img).unwrap();
    write_image(&zp, &zeroed).unwrap();
    let json = d.path().join("huge.json");
    let o = ok(&["project", s(&hp), "--order", "3", "-o", s(&json)]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("3 Inf"), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&json).unwrap();
    assert!(!text.contains("null"), "{text}");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["frames"][0]["repaired"]["inf"].as_u64(), Some(3));
    let reference: serde_json::Value = serde_json::from_slice(&ok(&["project", "-q", s(&zp), "--order", "3"]).stdout).unwrap();
    assert_eq!(v["frames"][0]["coefficients"], reference["frames"][0]["coefficients"]);
    ok(&["probe", "reconstruct", s(&json), "-o", s(&d.path().join("back.pfm"))]);

    img.pixels.iter_mut().for_each(|p| *p = [1e30; 3]);
    write_image(&hp, &img).unwrap();
    for ext in ["json", "csv", "npy"] {
        let out = d.path().join(format!("max.{ext}"));
        ok(&["project", "-q", s(&hp), "--order", "4", "-o", s(&out)]);
        let f = probelight_coeffs::CoeffsFile::read(&out).unwrap();
        let l00 = f.frames[0].coefficients[0][0];
        // constant radiance c: L00 = 2√π·c (to quadrature, f32 rounding in .npy)
        assert!((l00 / (2.0 * std::f64::consts::PI.sqrt() * 1e30) - 1.0).abs() < 1e-5, "{ext}: {l00}");
        ok(&["probe", "reconstruct", s(&out), "-o", s(&d.path().join("max.pfm"))]);
    }
}

/// Resource limits give one clear line naming the option that raises them,
/// before anything is baked or written.
#[test]
fn resource_limits_are_clear_errors_with_their_flags() {
    let d = tempfile::tempdir().unwrap();
    let mesh = write(d.path(), "box.ply", box_ply(1.0, &[]));
    let out = d.path().join("o.prt");
    let o = s(&out);
    let e = fails(&["bake", s(&mesh), "--max-triangles", "11", "-o", o]);
    assert!(e.contains("box.ply") && e.contains("12 faces exceeds the limit of 11"), "{e}");
    let e = fails(&["bake", s(&mesh), "--max-vertices", "7", "-o", o]);
    assert!(e.contains("8 vertices exceeds the limit of 7"), "{e}");
    let e = fails(&["bake", s(&mesh), "--samples", "256", "--max-sample-vertices", "2000", "-o", o]);
    assert!(e.contains("256 samples × 8 vertices exceeds the limit of 2000 (raise it with --max-sample-vertices)"), "{e}");
    let e = fails(&["bake", s(&mesh), "--samples", "4000000", "-o", o]);
    assert!(e.contains("4000000 samples exceeds the limit of 1048576"), "{e}");
    let e = fails(&["bake", s(&mesh), "--transfer", "unshadowed", "--max-bake-memory", "0", "-o", o]);
    assert!(e.contains("bytes of working memory exceeds the limit of 0 (raise it with --max-bake-memory)"), "{e}");
    assert!(!out.exists());
    // the same bake within raised limits works
    ok(&["bake", "-q", s(&mesh), "--samples", "256", "--max-sample-vertices", "2048", "-o", o]);
}
