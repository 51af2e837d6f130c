//! Integration tests of `probelight project` and `probelight probe …`: the
//! real binary on real files.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use probelight_probe::io::raw::{encode, RawFormat};
use probelight_probe::io::{read_image, write_image};
use probelight_probe::HdrImage;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_probelight"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("probelight runs")
}

fn ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(o.status.success(), "probelight {args:?} failed:\n{}", String::from_utf8_lossy(&o.stderr));
    o
}

fn fails(args: &[&str]) -> String {
    let o = run(args);
    assert!(!o.status.success(), "probelight {args:?} should fail");
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// (order, frames[coefficients]) of a coefficient JSON.
fn coeffs(json: &[u8]) -> (usize, Vec<Vec<[f64; 3]>>) {
    let v: serde_json::Value = serde_json::from_slice(json).expect("valid JSON");
    let order = v["order"].as_u64().unwrap() as usize;
    let frames = v["frames"].as_array().unwrap().iter().map(|f| serde_json::from_value(f["coefficients"].clone()).unwrap()).collect();
    (order, frames)
}

fn max_rel_diff(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let l00 = b[0][1].abs();
    a.iter().zip(b).flat_map(|(x, y)| (0..3).map(move |c| (x[c] - y[c]).abs() / l00)).fold(0.0, f64::max)
}

fn synth(dir: &Path, mapping: &str, size: &str, frames: usize) -> PathBuf {
    let pat = dir.join(format!("{mapping}_%03d.exr"));
    ok(&[
        "probe",
        "synth",
        "-q",
        "-o",
        pat.to_str().unwrap(),
        "--mapping",
        mapping,
        "--size",
        size,
        "--frames",
        &frames.to_string(),
        "--reference-order",
        "4",
    ]);
    pat
}

#[test]
fn default_run_projects_the_synthetic_sequence_close_to_its_reference() {
    let o = ok(&["project", "--synth-frames", "4"]);
    let (order, frames) = coeffs(&o.stdout);
    assert_eq!(order, 4);
    assert_eq!(frames.len(), 4);
    assert!(frames.iter().all(|f| f.len() == 16));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("4 frames"), "summary missing: {err}");
    // the summary states the error against the analytic reference; parse it
    let e: f64 = err.split("L00 = ").nth(1).unwrap().trim().parse().unwrap();
    assert!(e < 1e-3, "synthetic projection error {e}");
}

/// The same analytic environment written into all four mappings gives the
/// same coefficients through the whole CLI (EXR write + read + project),
/// within 1e-3 of L00 of the analytic reference.
#[test]
fn all_mappings_agree_with_the_reference_through_exr_files() {
    let dir = tempfile::tempdir().unwrap();
    for (mapping, size) in
        [("equirect", "512x256"), ("mirror-ball", "512x512"), ("angular", "512x512"), ("cube-cross", "512x384"), ("cube-strip", "96x576")]
    {
        let pat = synth(dir.path(), mapping, size, 2);
        let o = ok(&["project", "-q", pat.to_str().unwrap(), "--mapping", mapping]);
        let (_, got) = coeffs(&o.stdout);
        let reference = std::fs::read(dir.path().join("reference.json")).unwrap();
        let (_, want) = coeffs(&reference);
        assert_eq!(got.len(), 2);
        for (g, w) in got.iter().zip(&want) {
            let d = max_rel_diff(g, w);
            assert!(d < 1e-3, "{mapping}: max |ΔL|/L00 = {d}");
        }
    }
}

#[test]
fn raw_stdin_in_both_layouts_matches_the_exr_frames() {
    let dir = tempfile::tempdir().unwrap();
    let pat = synth(dir.path(), "equirect", "128x64", 3);
    let from_files = ok(&["project", "-q", pat.to_str().unwrap()]).stdout;
    let (_, want) = coeffs(&from_files);
    for (fmt, rf) in [("rgbf32le", RawFormat::Rgb32f), ("gbrpf32le", RawFormat::Gbrpf32le)] {
        let mut child = bin()
            .args(["project", "-q", "-", "--raw", "128x64", "--raw-format", fmt])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        {
            let mut stdin = child.stdin.take().unwrap();
            for k in 0..3 {
                let img = read_image(dir.path().join(format!("equirect_{k:03}.exr"))).unwrap();
                stdin.write_all(&encode(&img, rf)).unwrap();
            }
        }
        let o = child.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let (_, got) = coeffs(&o.stdout);
        assert_eq!(got.len(), 3, "{fmt}");
        for (g, w) in got.iter().zip(&want) {
            assert!(max_rel_diff(g, w) < 1e-12, "{fmt}");
        }
    }
}

/// stdin redirected from a file (`< frames.raw`, mapped rather than read)
/// gives the same coefficients as the same bytes through a pipe, and the
/// same error for a truncated last frame; `PROBELIGHT_NO_MMAP=1` reads it.
#[test]
fn raw_stdin_from_a_file_equals_a_pipe() {
    let dir = tempfile::tempdir().unwrap();
    let pat = synth(dir.path(), "equirect", "128x64", 3);
    let mut bytes = Vec::new();
    for k in 0..3 {
        bytes.extend_from_slice(&encode(&read_image(dir.path().join(format!("equirect_{k:03}.exr"))).unwrap(), RawFormat::Rgb32f));
    }
    let file = dir.path().join("frames.raw");
    std::fs::write(&file, &bytes).unwrap();
    let _ = pat;
    let args = ["project", "-q", "-", "--raw", "128x64"];
    let mut piped = bin().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    piped.stdin.take().unwrap().write_all(&bytes).unwrap();
    let piped = piped.wait_with_output().unwrap();
    assert!(piped.status.success(), "{}", String::from_utf8_lossy(&piped.stderr));
    for no_mmap in ["0", "1"] {
        let o = bin().args(args).env("PROBELIGHT_NO_MMAP", no_mmap).stdin(std::fs::File::open(&file).unwrap()).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(coeffs(&o.stdout).1, coeffs(&piped.stdout).1, "PROBELIGHT_NO_MMAP={no_mmap}");
    }
    // a truncated last frame: the same one-line error as from a pipe, nothing written
    std::fs::write(&file, &bytes[..bytes.len() - 100]).unwrap();
    let out = dir.path().join("c.json");
    let o = bin().args(args).args(["-o", out.to_str().unwrap()]).stdin(std::fs::File::open(&file).unwrap()).output().unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("stdin") && err.contains("truncated") && err.contains("frame 2"), "{err}");
    assert!(!out.exists(), "partial output left behind");
}

#[test]
fn truncated_raw_stream_is_an_error_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c.json");
    let mut child = bin()
        .args(["project", "-q", "-", "--raw", "16x8", "-o", out.to_str().unwrap()])
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(&vec![0u8; 16 * 8 * 12 + 100]).unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("stdin") && err.contains("truncated"), "{err}");
    assert!(!out.exists(), "partial output left behind");
}

#[test]
fn npy_and_csv_outputs_have_the_documented_shapes() {
    let dir = tempfile::tempdir().unwrap();
    let npy = dir.path().join("c.npy");
    let csv = dir.path().join("c.csv");
    ok(&["project", "-q", "--synth-frames", "3", "--synth-size", "64x32", "--order", "3", "-o", npy.to_str().unwrap()]);
    ok(&["project", "-q", "--synth-frames", "3", "--synth-size", "64x32", "--order", "3", "-o", csv.to_str().unwrap()]);
    let b = std::fs::read(&npy).unwrap();
    assert_eq!(&b[..6], b"\x93NUMPY");
    let hl = u16::from_le_bytes([b[8], b[9]]) as usize;
    let header = std::str::from_utf8(&b[10..10 + hl]).unwrap();
    assert!(header.contains("'descr': '<f4'") && header.contains("(3, 9, 3)"), "{header}");
    assert_eq!(b.len() - 10 - hl, 3 * 9 * 3 * 4);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 4);
    assert_eq!(text.lines().next().unwrap().split(',').count(), 3 + 27);
}

#[test]
fn nan_inf_and_negative_pixels_are_counted_and_never_reach_the_coefficients() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.exr");
    let mut img = HdrImage::new(64, 32);
    img.pixels.iter_mut().for_each(|px| *px = [1.0; 3]);
    img.pixels[5] = [f32::NAN, 1.0, 1.0];
    img.pixels[6] = [f32::INFINITY, 1.0, 1.0];
    img.pixels[7] = [-3.0, 1.0, 1.0];
    write_image(&p, &img).unwrap();
    let o = ok(&["project", p.to_str().unwrap(), "--order", "2"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rep = &v["frames"][0]["repaired"];
    assert_eq!((rep["nan"].as_u64(), rep["inf"].as_u64(), rep["negative"].as_u64()), (Some(1), Some(1), Some(1)));
    let (_, frames) = coeffs(&o.stdout);
    assert!(frames[0].iter().flatten().all(|v| v.is_finite()));
    // the green channel was untouched everywhere: L00 = 2√π exactly (to quadrature)
    assert!((frames[0][0][1] - 2.0 * std::f64::consts::PI.sqrt()).abs() < 1e-6);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("1 NaN, 1 Inf, 1 negative"), "{err}");
}

#[test]
fn bad_inputs_give_clear_errors_and_no_output_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.json");
    let o = out.to_str().unwrap();

    // truncated EXR
    let good = dir.path().join("good.exr");
    let mut img = HdrImage::new(64, 32);
    img.pixels.iter_mut().for_each(|px| *px = [0.5; 3]);
    write_image(&good, &img).unwrap();
    let bytes = std::fs::read(&good).unwrap();
    let cut = dir.path().join("cut.exr");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let e = fails(&["project", cut.to_str().unwrap(), "-o", o]);
    assert!(e.contains("cut.exr"), "{e}");
    assert!(!out.exists());

    // missing file
    let e = fails(&["project", dir.path().join("nope.exr").to_str().unwrap(), "-o", o]);
    assert!(e.contains("nope.exr"), "{e}");

    // unknown mapping
    let e = fails(&["project", good.to_str().unwrap(), "--mapping", "fisheye", "-o", o]);
    assert!(e.contains("fisheye"), "{e}");

    // a mapping that does not fit the image
    let e = fails(&["project", good.to_str().unwrap(), "--mapping", "cube-strip", "-o", o]);
    assert!(e.contains("64x32"), "{e}");

    // empty sequence (empty directory)
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let e = fails(&["project", empty.to_str().unwrap(), "-o", o]);
    assert!(e.contains("empty"), "{e}");

    // a frame of another size mid-sequence
    let small = dir.path().join("small.exr");
    write_image(&small, &HdrImage::new(32, 16)).unwrap();
    let e = fails(&["project", good.to_str().unwrap(), small.to_str().unwrap(), "-o", o]);
    assert!(e.contains("small.exr") || e.contains("32x16"), "{e}");

    // unknown output extension
    let e = fails(&["project", good.to_str().unwrap(), "-o", dir.path().join("c.txt").to_str().unwrap()]);
    assert!(e.contains(".json"), "{e}");

    // bad order
    let e = fails(&["project", good.to_str().unwrap(), "--order", "0"]);
    assert!(e.contains("order"), "{e}");
    assert!(!out.exists(), "no partial output may be left");
}

#[test]
fn temporal_filters_and_windows_run_through_the_cli() {
    let base = coeffs(&ok(&["project", "-q", "--synth-frames", "6", "--synth-size", "64x32"]).stdout).1;
    for f in ["linear", "ema:0.1", "one-euro", "gaussian:0.05"] {
        let got = coeffs(&ok(&["project", "-q", "--synth-frames", "6", "--synth-size", "64x32", "--filter", f]).stdout).1;
        assert_eq!(got.len(), 6);
        // filters start from the first frame (no lag on frame 0 for causal filters)
        if f != "gaussian:0.05" {
            assert!(max_rel_diff(&got[0], &base[0]) < 1e-12, "{f}");
        }
        // ... and smooth later frames: not identical to the raw ones
        assert!(max_rel_diff(&got[5], &base[5]) > 1e-6, "{f} did nothing");
    }
    let w = coeffs(&ok(&["project", "-q", "--synth-frames", "1", "--synth-size", "64x32", "--window", "hanning"]).stdout).1;
    // Hanning keeps band 0 and damps band 3
    assert!((w[0][0][0] - base[0][0][0]).abs() < 1e-12);
    assert!(w[0][12][0].abs() < base[0][12][0].abs());
}

#[test]
fn reconstruct_round_trips_band_limited_coefficients() {
    let dir = tempfile::tempdir().unwrap();
    let c = dir.path().join("c.json");
    // deringed, so the reconstruction is non-negative and survives the
    // reader's negative-pixel clamp unchanged
    ok(&[
        "project",
        "-q",
        "--synth-frames",
        "1",
        "--synth-size",
        "128x64",
        "--order",
        "3",
        "--window",
        "dering",
        "-o",
        c.to_str().unwrap(),
    ]);
    let env = dir.path().join("env.exr");
    ok(&["probe", "reconstruct", c.to_str().unwrap(), "-o", env.to_str().unwrap(), "--size", "256x128"]);
    // re-projecting the reconstruction gives back the same coefficients
    // (it is band-limited; the pixel quadrature error at 256x128 is < 1e-4)
    let again = ok(&["project", "-q", env.to_str().unwrap(), "--order", "3"]).stdout;
    let (_, a) = coeffs(&again);
    let (_, b) = coeffs(&std::fs::read(&c).unwrap());
    assert!(max_rel_diff(&a[0], &b[0]) < 1e-4, "{}", max_rel_diff(&a[0], &b[0]));
}

#[test]
fn probe_info_reports_size_mapping_and_bad_pixels() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("ball.exr");
    let mut img = HdrImage::new(32, 32);
    img.pixels.iter_mut().enumerate().for_each(|(i, px)| *px = [1.0 + i as f32; 3]);
    img.pixels[3] = [f32::NAN; 3];
    write_image(&p, &img).unwrap();
    let o = ok(&["probe", "info", p.to_str().unwrap()]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("32x32") && s.contains("mirror-ball"), "{s}");
    assert!(s.contains("1 / 0 / 0"), "{s}");
}

/// Real Debevec/ILM probes when the shared data is present (must run in CI).
#[test]
fn real_probes_project_and_agree_across_mappings() {
    let Some(ll) = probelight_testkit::data_file("probes/openexr-images_ilm/KernerEnvLatLong.exr") else { return };
    let Some(cube) = probelight_testkit::data_file("probes/openexr-images_ilm/KernerEnvCube.exr") else { return };
    let a = coeffs(&ok(&["project", "-q", ll.to_str().unwrap(), "--frame", "openexr", "--order", "3"]).stdout).1;
    let b = coeffs(&ok(&["project", "-q", cube.to_str().unwrap(), "--mapping", "cube-strip", "--order", "3"]).stdout).1;
    // the same scene stored as lat-long and as cube strip (both half floats,
    // independently resampled by ILM): low-order lighting agrees to a few %
    let d = max_rel_diff(&a[0], &b[0]);
    assert!(d < 0.05, "lat-long vs cube strip: {d}");
    let Some(grace) = probelight_testkit::data_file("probes/pbrt-v2_debevec_grace/grace_latlong.exr") else { return };
    let o = ok(&["project", grace.to_str().unwrap(), "--frame", "pbrt"]);
    assert!(coeffs(&o.stdout).1[0].iter().flatten().all(|v| v.is_finite()));
}

#[test]
fn downsampled_projection_stays_close_to_full_resolution() {
    let full = coeffs(&ok(&["project", "-q", "--synth-frames", "1", "--synth-size", "512x256"]).stdout).1;
    for mode in ["area", "pyramid"] {
        let got =
            coeffs(&ok(&["project", "-q", "--synth-frames", "1", "--synth-size", "512x256", "-d", "4", "--downsample-mode", mode]).stdout)
                .1;
        // 4x coarser pixels (128x64) still resolve order-4 lighting: the sun's
        // disc (2.5°) is averaged, not lost, so the error is the basis'
        // variation over a 2.8° cell, well under 1 % of L00
        let d = max_rel_diff(&got[0], &full[0]);
        assert!(d < 5e-3 && d > 0.0, "{mode}: {d}");
    }
    let e = fails(&["project", "--synth-frames", "1", "-d", "3", "--downsample-mode", "pyramid"]);
    assert!(e.contains("power-of-two"), "{e}");
}
