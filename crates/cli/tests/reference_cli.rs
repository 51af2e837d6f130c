//! `probelight reference` end to end: the real binary on real files (a
//! `.prt` and EXR probes written here).

use std::path::{Path, PathBuf};
use std::process::Command;

use probelight_probe::HdrImage;
use probelight_transfer::procedural::uv_sphere;
use probelight_transfer::{BakeOptions, Progress, PrtScene, Scene, TransferKind};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_probelight"))
}

/// A unit sphere (48 × 96) of albedo `rho`, unshadowed transfer.
fn sphere_prt(dir: &Path, rho: [f32; 3]) -> PathBuf {
    let scene = Scene::build(&[uv_sphere([0.0; 3], 1.0, 48, 96, None)], Some(rho), rho, None);
    let t = probelight_transfer::bake(
        &scene,
        None,
        &BakeOptions { kind: TransferKind::Unshadowed, order: 2, ..Default::default() },
        &Progress::default(),
    )
    .unwrap();
    let path = dir.join("sphere.prt");
    PrtScene::new(&scene, t, "{}".into()).write(&path).unwrap();
    path
}

fn constant_exr(path: &Path, w: usize, h: usize, c: [f32; 3]) -> PathBuf {
    let mut im = HdrImage::new(w, h);
    im.pixels.iter_mut().for_each(|p| *p = c);
    probelight_probe::io::write_image(path, &im).unwrap();
    path.to_path_buf()
}

/// White furnace through the CLI: constant radiance `c`, albedo ρ; covered
/// pixels hold ρ·c within 5 of their σ (from the variance file) plus
/// 1e-3·ρc (the facets' sliver, see the reference crate's tests), the
/// backdrop `c` (to f32 rounding); the variance file is written beside the image.
/// 64 samples per pixel: σ is estimated from the pixel's own samples, so
/// the ratio has Student's t tails (n − 1 degrees of freedom), and at 16
/// samples a 5σ bound over ~1,500 pixel channels is passed by some seeds and
/// not by others (seed 0 gives a 5.06σ pixel under the alias-table sampler).
#[test]
fn reference_white_furnace() {
    let d = tempfile::tempdir().unwrap();
    let (rho, c) = ([0.8f32, 0.5, 0.25], [2.0f32, 1.0, 0.5]);
    let prt = sphere_prt(d.path(), rho);
    let probe = constant_exr(&d.path().join("probe.exr"), 128, 64, c);
    let out = d.path().join("out/ref.exr");
    std::fs::create_dir(d.path().join("out")).unwrap();
    let o = bin()
        .arg("reference")
        .arg(&prt)
        .arg("--probe")
        .arg(&probe)
        .args(["--size", "32x24", "--spp", "64", "--pixel-filter", "point", "-q", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = probelight_render::output::read_exr_rgba(&out).unwrap();
    let var = probelight_render::output::read_exr_rgba(&d.path().join("out/ref.variance.exr")).unwrap();
    assert_eq!((img.width, img.height, var.width), (32, 24, 32));
    let mut covered = 0;
    for (p, v) in img.pixels.iter().zip(&var.pixels) {
        if p[3] == 1.0 {
            covered += 1;
            for k in 0..3 {
                let e = rho[k] * c[k];
                assert!((p[k] - e).abs() <= 5.0 * v[k].sqrt() + 1e-3 * e, "{p:?} ± {v:?}");
            }
        } else {
            // the bilinear weights of a constant probe sum to 1 within f32 rounding
            assert!((0..3).all(|k| (p[k] - c[k]).abs() <= 1e-6 * c[k]), "backdrop {p:?}");
        }
    }
    assert!(covered > 100, "{covered}");
}

/// `--tracing scalar` (one sample at a time) writes the default
/// wavefront's image, bit for bit, with the obvhs caster; without `-q`
/// each frame reports its render time on one line.
#[test]
fn reference_tracing_and_render_time() {
    let d = tempfile::tempdir().unwrap();
    let prt = sphere_prt(d.path(), [0.5; 3]);
    let probe = constant_exr(&d.path().join("probe.exr"), 64, 32, [0.7, 0.5, 0.3]);
    let run = |tracing: &str, out: &str| {
        let o = bin()
            .arg("reference")
            .arg(&prt)
            .arg("--probe")
            .arg(&probe)
            .args(["--size", "16x12", "--spp", "3", "--backend", "obvhs", "--tracing", tracing, "-o"])
            .arg(d.path().join(out))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (probelight_render::output::read_exr_rgba(&d.path().join(out)).unwrap(), String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (wavefront, err) = run("wavefront", "w.exr");
    let (scalar, _) = run("scalar", "s.exr");
    assert!(wavefront.pixels.iter().any(|p| p[3] == 1.0), "the sphere is not in view");
    assert!(wavefront.pixels == scalar.pixels, "--tracing scalar gives another image");
    assert_eq!(err.lines().filter(|l| l.starts_with("frame 0: 576 samples rendered in ")).count(), 1, "{err}");
}

/// A sequence: `--frames 1..3` of a three-frame pattern writes frames 1
/// and 2 (image and variance, numbered as the probe frames) and nothing
/// for frame 0; a PNG output is tone-mapped (exposure −1 halves radiance).
#[test]
fn reference_frames_of_a_sequence() {
    let d = tempfile::tempdir().unwrap();
    let prt = sphere_prt(d.path(), [0.5; 3]);
    for k in 0..3 {
        constant_exr(&d.path().join(format!("p_{k}.exr")), 64, 32, [0.5 * (k + 1) as f32; 3]);
    }
    let o = bin()
        .arg("reference")
        .arg(&prt)
        .arg("--probe")
        .arg(d.path().join("p_%d.exr"))
        .args(["--frames", "1..3", "--size", "16x12", "--spp", "4", "-q", "-o"])
        .arg(d.path().join("r_%02d.exr"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!d.path().join("r_00.exr").exists() && !d.path().join("r_00.variance.exr").exists());
    for k in 1..3 {
        let img = probelight_render::output::read_exr_rgba(&d.path().join(format!("r_{k:02}.exr"))).unwrap();
        // the corner is backdrop: the frame's own radiance
        assert_eq!(img.pixels[0][0], 0.5 * (k + 1) as f32, "frame {k}");
        assert!(d.path().join(format!("r_{k:02}.variance.exr")).is_file());
    }
    let png = d.path().join("one.png");
    let o = bin()
        .arg("reference")
        .arg(&prt)
        .arg("--probe")
        .arg(d.path().join("p_1.exr"))
        .args(["--size", "16x12", "--spp", "2", "--exposure", "-1", "-q", "-o"])
        .arg(&png)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (w, _, px) = probelight_render::output::read_png_rgba8(&png).unwrap();
    assert_eq!(w, 16);
    let enc = (probelight_render::tonemap::srgb_oetf(0.5) * 255.0 + 0.5) as u8;
    assert_eq!(px[0], enc, "backdrop 1.0 at −1 EV");
}

/// Bad input: one line on stderr naming the problem, a non-zero exit, and
/// no output file.
#[test]
fn reference_bad_inputs() {
    let d = tempfile::tempdir().unwrap();
    let prt = sphere_prt(d.path(), [0.5; 3]);
    let probe = constant_exr(&d.path().join("probe.exr"), 64, 32, [1.0; 3]);
    let out = d.path().join("ref.exr");
    let p = |s: &Path| s.to_str().unwrap().to_string();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--spp".into(), "0".into()], "--spp"),
        (vec!["--size".into(), "0x5".into()], "WIDTHxHEIGHT"),
        (vec!["--camera".into(), "0,95".into()], "elevation"),
        (vec!["--frames".into(), "5..2".into()], "no frame"),
        (vec!["--bounces".into(), "1000".into()], "--bounces"),
        (vec!["--mapping".into(), "mirror-ball".into()], "mirror"),
        (vec!["--frames".into(), "3..".into()], "1 frames"),
    ];
    for (extra, needle) in cases {
        let o = bin().arg("reference").arg(&prt).arg("--probe").arg(&probe).args(["-q", "-o"]).arg(&out).args(&extra).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{extra:?} succeeded");
        // clap's own errors (--size, --frames) add a "try --help" line; the command's are one line
        let first = err.lines().next().unwrap_or("");
        assert!(first.starts_with("error:") && first.contains(needle), "{extra:?}: {err}");
        assert!(extra[0] == "--size" || extra[1] == "5..2" || err.trim_end().lines().count() == 1, "{extra:?}: {err}");
        assert!(!out.exists(), "{extra:?} wrote an output");
    }
    // a missing probe, an output that is the probe, a wrong extension, a missing scene
    for (args, needle) in [
        (vec![p(&prt), "--probe".into(), p(&d.path().join("none.exr")), "-o".into(), p(&out)], "none.exr"),
        (vec![p(&prt), "--probe".into(), p(&probe), "-o".into(), p(&probe)], "probe.exr"),
        (vec![p(&prt), "--probe".into(), p(&probe), "-o".into(), p(&d.path().join("x.jpg"))], ".exr"),
        (vec![p(&d.path().join("nope.prt")), "--probe".into(), p(&probe), "-o".into(), p(&out)], "nope.prt"),
    ] {
        let o = bin().arg("reference").args(&args).arg("-q").output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.trim_end().lines().count() == 1 && err.contains(needle), "{args:?}: {err}");
        assert!(!out.exists());
    }
}

/// `--shading`: a white metal sphere (metallic 1, roughness 0.5) is path
/// traced with its material by default (`auto` = `materials`) and differs
/// from `--shading diffuse` (albedo 1: the white Lambertian furnace, every
/// covered pixel `c` within 5σ + 1e-3); under the constant sky `c` the
/// metal reflects `c·E(μ)` with `E` its single-scattering albedo (< 1:
/// the mean over the sphere is within 0.80c .. 0.99c, no pixel above
/// `c` by more than 5σ); a plain diffuse material under `auto` is drawn
/// as `diffuse`, bit for bit.
#[test]
fn reference_shading_materials() {
    use probelight_transfer::{Material, PrtFile, SceneMaterials, Surface};
    let d = tempfile::tempdir().unwrap();
    let bake_with = |name: &str, m: Material| {
        let mesh = uv_sphere([0.0; 3], 1.0, 48, 96, None);
        let n = mesh.positions.len();
        let scene = Scene::build_with_materials(&[(mesh, Surface::uniform(n, m))], &SceneMaterials::default(), None).unwrap();
        let opts = BakeOptions { kind: TransferKind::Unshadowed, order: 2, ..BakeOptions::default() };
        let t = probelight_transfer::bake(&scene, None, &opts, &Progress::default()).unwrap();
        let path = d.path().join(name);
        PrtFile::new(&scene, t, "{}".into()).write(&path).unwrap();
        path
    };
    let metal = bake_with("metal.prt", Material { metallic: 1.0, roughness: 0.5, ..Material::diffuse("m", [1.0; 3]) });
    let plain = bake_with("plain.prt", Material::diffuse("p", [0.6, 0.5, 0.4]));
    let c = 1.5f32;
    let probe = constant_exr(&d.path().join("probe.exr"), 64, 32, [c; 3]);
    let run = |prt: &Path, shading: &str, out: &str| {
        let o = bin()
            .arg("reference")
            .arg(prt)
            .arg("--probe")
            .arg(&probe)
            .args(["--shading", shading, "--size", "20x16", "--spp", "32", "--pixel-filter", "point", "--backend", "obvhs", "-q", "-o"])
            .arg(d.path().join(out))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let var = d.path().join(out.replace(".exr", ".variance.exr"));
        (probelight_render::output::read_exr_rgba(&d.path().join(out)).unwrap(), probelight_render::output::read_exr_rgba(&var).unwrap())
    };
    let (auto, _) = run(&metal, "auto", "a.exr");
    let (materials, var) = run(&metal, "materials", "m.exr");
    let (diffuse, dvar) = run(&metal, "diffuse", "d.exr");
    assert!(auto.pixels == materials.pixels, "auto is materials for a metal");
    let (mut sum, mut n) = (0.0f64, 0);
    for ((p, v), (q, w)) in materials.pixels.iter().zip(&var.pixels).zip(diffuse.pixels.iter().zip(&dvar.pixels)) {
        if p[3] == 1.0 {
            assert!(p[1] <= c + 5.0 * v[1].sqrt() + 1e-3, "{p:?} ± {v:?}");
            assert!((q[1] - c).abs() <= 5.0 * w[1].sqrt() + 1e-3 * c, "diffuse {q:?} ± {w:?}");
            sum += p[1] as f64;
            n += 1;
        }
    }
    assert!(n > 80, "{n} covered pixels");
    let mean = sum / n as f64 / c as f64;
    assert!((0.80..0.99).contains(&mean), "the metal's mean albedo {mean}");
    assert!(run(&plain, "auto", "pa.exr").0.pixels == run(&plain, "diffuse", "pd.exr").0.pixels, "plain diffuse: auto is diffuse");
}
