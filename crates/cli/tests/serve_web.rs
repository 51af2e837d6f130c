//! The web client (`web/`) from `cargo test`:
//!
//! * `web_unit_tests`: the Node unit tests of `web/test/*.test.ts` (the
//!   protocol decoder against messages built from `crates/protocol/PROTOCOL.md`'s
//!   table and against the server's test vectors `crates/protocol/tests/vectors/`,
//!   the WebXR layout, the backoff, the RGBE decoding, the PRT formula);
//! * `dist_is_a_fresh_build`: the committed `web/dist/` (what `probelight
//!   serve` embeds) is byte for byte what `npm run build` makes now, and
//!   the sources type-check;
//! * `browser_renders_the_streamed_lighting_and_survives_a_restart`: the real
//!   `probelight serve` on the synthetic sequence, the page in headless
//!   Chromium (SwiftShader WebGL, driven by `web/test/browser.mjs` through
//!   playwright-core): the object is lit, turns warmer when the synthetic
//!   lamp switches on, and the page reconnects and shows fresh frames after
//!   the server is restarted on the same port.
//!
//! Needs `node`, `web/node_modules` (`web/setup.sh`) and, for the browser
//! test, Debian's `/usr/bin/chromium`; each test skips visibly without them
//! (`probelight_testkit::skip`), and fails under `CI=true`.
//!
//! `PROBELIGHT_UPDATE=1` (`probelight_testkit::update_expected`) copies the browser test's screenshot to
//! `docs/serve.png` (the README's).

use std::path::{Path, PathBuf};
use std::process::Command;

use probelight_probe::synth::SynthParams;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("the repository root")
}

fn web() -> PathBuf {
    repo().join("web")
}

/// Whether node and the web client's npm packages are installed (else a visible skip).
fn node_ready() -> bool {
    if Command::new("node").arg("--version").output().map(|o| !o.status.success()).unwrap_or(true) {
        probelight_testkit::skip("node", "install Node.js (>= 20) and run web/setup.sh");
        return false;
    }
    for pkg in ["esbuild", "three", "typescript", "playwright-core"] {
        if !web().join("node_modules").join(pkg).join("package.json").is_file() {
            probelight_testkit::skip("the web client's npm packages", &format!("web/node_modules/{pkg} is missing: run web/setup.sh"));
            return false;
        }
    }
    true
}

/// Runs `node ARGS` in `web/`, returning stdout; panics with both streams on failure.
fn node(args: &[&str], env: &[(&str, &Path)]) -> String {
    let mut c = Command::new("node");
    c.args(args).current_dir(web()).env("PROBELIGHT_REPO", repo());
    for (k, v) in env {
        c.env(k, v);
    }
    let out = c.output().expect("node runs");
    let (so, se) = (String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned());
    assert!(out.status.success(), "node {args:?} failed\n--- stdout\n{so}\n--- stderr\n{se}");
    so
}

#[test]
fn web_unit_tests() {
    if !node_ready() {
        return;
    }
    let vectors = repo().join("crates/protocol/tests/vectors");
    let have_vectors = vectors.join("frame_o3_probelight.bin").is_file();
    if !have_vectors {
        probelight_testkit::skip(
            "the server's protocol test vectors",
            &format!("{} has none (the server crate writes them)", vectors.display()),
        );
    }
    node(&["build.mjs", "--tests"], &[]);
    let mut files: Vec<String> = std::fs::read_dir(web().join(".test-build"))
        .expect("the bundled tests")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|f| f.ends_with(".test.mjs"))
        .map(|f| format!(".test-build/{f}"))
        .collect();
    files.sort();
    assert!(files.len() >= 2, "bundled tests: {files:?}");
    let mut args = vec!["--test".to_string()];
    args.extend(files);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let env: Vec<(&str, &Path)> = if have_vectors { vec![("PROBELIGHT_VECTORS", vectors.as_path())] } else { vec![] };
    let out = node(&args, &env);
    // node's TAP summary: every test ran, none failed, and the vector test ran when there are vectors
    let count = |key: &str| -> usize {
        out.lines().find_map(|l| l.strip_prefix(&format!("# {key} "))).and_then(|n| n.trim().parse().ok()).unwrap_or(usize::MAX)
    };
    assert_eq!(count("fail"), 0, "{out}");
    assert!(count("pass") >= 15 && count("pass") != usize::MAX, "{out}");
    assert_eq!(count("skipped"), if have_vectors { 0 } else { 1 }, "{out}");
}

#[test]
fn dist_is_a_fresh_build() {
    if !node_ready() {
        return;
    }
    node(&["node_modules/typescript/bin/tsc", "--noEmit", "-p", "."], &[]);
    let tmp = tempfile::tempdir().unwrap();
    node(&["build.mjs", "--outdir", tmp.path().to_str().unwrap()], &[]);
    let list = |d: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    };
    let (fresh, committed) = (list(tmp.path()), list(&web().join("dist")));
    assert_eq!(fresh, committed, "web/dist has other files than a fresh build: run `npm run build` in web/ and commit dist/");
    for f in &fresh {
        let (a, b) = (std::fs::read(tmp.path().join(f)).unwrap(), std::fs::read(web().join("dist").join(f)).unwrap());
        assert!(
            a == b,
            "web/dist/{f} differs from a fresh build ({} vs {} bytes): run `npm run build` in web/ and commit dist/",
            b.len(),
            a.len()
        );
    }
}

/// A UV sphere of radius 1 around (0, 1, 0), `n` segments around, `n/2` from pole to pole.
fn sphere_obj(n: usize) -> String {
    let m = n / 2;
    let mut s = String::new();
    for j in 0..=m {
        let phi = std::f64::consts::PI * j as f64 / m as f64;
        for i in 0..n {
            let th = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            s += &format!("v {} {} {}\n", phi.sin() * th.cos(), 1.0 + phi.cos(), -phi.sin() * th.sin());
        }
    }
    for j in 0..m {
        for i in 0..n {
            let (a, b) = (j * n + i + 1, j * n + (i + 1) % n + 1);
            let (c, d) = (a + n, b + n);
            // counter-clockwise seen from outside (normals outwards)
            s += &format!("f {a} {c} {d} {b}\n");
        }
    }
    s
}

/// The numbers of the browser script's `RESULT key v…` lines.
fn results(stdout: &str) -> std::collections::HashMap<String, Vec<f64>> {
    stdout
        .lines()
        .filter_map(|l| l.strip_prefix("RESULT "))
        .map(|l| {
            let mut it = l.split_whitespace();
            let k = it.next().unwrap_or_default().to_string();
            (k, it.map(|x| x.parse().expect("a number")).collect())
        })
        .collect()
}

/// Frames of the synthetic sequence whose lamp state is `on` at them and at
/// the `margin` frames either side (so that the probe image, refreshed at
/// 5 Hz, and the coefficients of a measured frame agree on the lamp).
fn lamp_frames(p: &SynthParams, on: bool, margin: usize) -> Vec<usize> {
    let state = |k: isize| p.lamp_on(k.clamp(0, p.frames as isize - 1) as f64 / p.fps);
    (0..p.frames).filter(|&k| (-(margin as isize)..=margin as isize).all(|d| state(k as isize + d) == on)).collect()
}

fn list(v: &[usize]) -> String {
    v.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(",")
}

/// Whether the binary has the `serve` command (the server crate).
fn serve_available() -> bool {
    let ok = Command::new(env!("CARGO_BIN_EXE_probelight")).args(["serve", "--help"]).output().map(|o| o.status.success()).unwrap_or(false);
    if !ok {
        probelight_testkit::skip("probelight serve", "this build has no `serve` command (crates/server)");
    }
    ok
}

#[test]
fn browser_renders_the_streamed_lighting_and_survives_a_restart() {
    if !node_ready() || !serve_available() {
        return;
    }
    if !Path::new("/usr/bin/chromium").is_file() {
        probelight_testkit::skip("chromium", "install Debian's chromium (apt-get install chromium)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("sphere.obj");
    std::fs::write(&obj, sphere_obj(48)).unwrap();
    let prt = dir.path().join("sphere.prt");
    let bake = Command::new(env!("CARGO_BIN_EXE_probelight"))
        .args([
            "bake",
            obj.to_str().unwrap(),
            "-q",
            "--transfer",
            "unshadowed",
            "--order",
            "3",
            "--albedo",
            "0.8",
            "-o",
            prt.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(bake.status.success(), "bake: {}", String::from_utf8_lossy(&bake.stderr));

    // 80 frames at 4 fps: a 20 s loop; the lamp is on for τ ∈ [0.15, 0.45) ∪ [0.6, 0.85)
    // (probelight_probe::synth), i.e. frames 12–35 and 48–67. The lamp-on and lamp-off frames
    // measured are 2–4 s apart (24–33, then 38–45), so the sun moves little between them.
    let synth = SynthParams { frames: 80, fps: 4.0, ..SynthParams::default() };
    let on: Vec<usize> = lamp_frames(&synth, true, 2).into_iter().filter(|k| (24..36).contains(k)).collect();
    let off: Vec<usize> = lamp_frames(&synth, false, 2).into_iter().filter(|k| (36..48).contains(k)).collect();
    assert!(on.len() >= 8 && off.len() >= 6, "on {on:?} off {off:?}");
    // the same frames as files, for probelight's own renderer (the reference view below)
    let frames = dir.path().join("f_%04d.pfm");
    let synth_cmd = Command::new(env!("CARGO_BIN_EXE_probelight"))
        .args(["probe", "synth", "-q", "-o", frames.to_str().unwrap(), "--size", "128x64", "--frames", "80", "--fps", "4"])
        .output()
        .unwrap();
    assert!(synth_cmd.status.success(), "probe synth: {}", String::from_utf8_lossy(&synth_cmd.stderr));
    let screenshot = dir.path().join("serve.png");
    let user = dir.path().join("chromium-profile");
    let serve_args = ["--fps", "4", "--synth-frames", "80", "--synth-size", "128x64", "--projection", "cpu"];
    let q = |s: &str| format!("{s:?}");
    // the main page at exposure −1 (the object's mean stays on the straight part of the tone
    // curve); the reference view: a fixed camera, no specular, as `probelight render` below
    let (eye, target, fov) = ("0,1.6,4.5", "0,1,0", "40");
    let query = "exposure=-1";
    let reference_query = format!("ks=0&exposure=-1&eye={eye}&target={target}&fov={fov}");
    let cfg = format!(
        "{{\"bin\":{},\"prt\":{},\"serveArgs\":[{}],\"onFrames\":[{}],\"offFrames\":[{}],\"len\":{},\"screenshot\":{},\"userDataDir\":{},\"timeoutMs\":150000,\"query\":{},\"referenceQuery\":{}}}",
        q(env!("CARGO_BIN_EXE_probelight")),
        q(prt.to_str().unwrap()),
        serve_args.map(q).join(","),
        list(&on),
        list(&off),
        synth.frames,
        q(screenshot.to_str().unwrap()),
        q(user.to_str().unwrap()),
        q(query),
        q(&reference_query),
    );
    let out = node(&["test/browser.mjs", &cfg], &[]);
    let r = results(&out);
    let get = |k: &str| r.get(k).unwrap_or_else(|| panic!("no {k} in the script's output:\n{out}")).clone();
    eprintln!("{out}");

    // coverage: the sphere fills a good part of the 480×360 view, as the camera frames its bounds
    for k in ["on_pixels", "off_pixels", "after_pixels"] {
        let p = get(k);
        assert!(p[0] > 0.05 * p[1], "{k}: the object covers {} of {} pixels", p[0], p[1]);
    }
    // lit: sRGB bytes of the object's mean well above black (a 0.8-albedo sphere under a sky of
    // radiance ~1 lands near mid grey), and different from the backdrop
    let (on_obj, on_bg, off_obj) = (get("on_object"), get("on_background"), get("off_object"));
    for (what, o) in [("lamp on", &on_obj), ("lamp off", &off_obj)] {
        assert!(o.iter().sum::<f64>() / 3.0 > 40.0, "{what}: object mean {o:?} is near black");
    }
    let diff: f64 = (0..3).map(|c| (on_obj[c] - on_bg[c]).abs()).sum();
    assert!(diff > 15.0, "object {on_obj:?} indistinguishable from the backdrop {on_bg:?}");
    // the lamp (radiance (20, 9, 2), probelight_probe::synth) warms the object: its red/blue ratio
    // rises by MARGIN at least with the lamp on (the moving white sun changes it far less)
    const MARGIN: f64 = 1.04;
    let ratio = |o: &[f64]| o[0] / o[2].max(1.0);
    assert!(
        ratio(&on_obj) > MARGIN * ratio(&off_obj),
        "lamp on {on_obj:?} (R/B {:.3}) is not warmer than lamp off {off_obj:?} (R/B {:.3}) by {MARGIN}",
        ratio(&on_obj),
        ratio(&off_obj)
    );
    // RFC 6455 closing handshake: the page's close(1000) is answered, so Chromium reports a clean close
    assert_eq!(
        (get("close_was_clean")[0], get("close_code")[0]),
        (1.0, 1000.0),
        "the browser's WebSocket close was not clean (1006 = the server dropped TCP without a close frame)"
    );
    // recovery: reconnected, frames restart from the new server's sequence and advance
    assert!(get("reconnects")[0] >= 1.0);
    let (before, first, later) = (get("frame_before_restart")[0], get("first_frame_after_restart")[0], get("later_frame_after_restart")[0]);
    assert!(first < before && later >= first + 2.0, "frames before {before}, after the restart {first} then {later}");
    let after = get("after_object");
    assert!(after.iter().sum::<f64>() / 3.0 > 40.0, "after the restart the object is {after:?}");

    // the web shader against probelight's renderer: the same frame, camera and display
    // transform through `probelight render` (CPU or GPU); mean sRGB colour over the object's
    // fully covered pixels. Both evaluate albedo/π Σ L·T per vertex from the same projection of
    // the same frame; they differ in rasterisation (edge pixels: three antialiases, the coverage
    // masks differ by about the silhouette's length) and float order: 1.5 levels of 255 bounds
    // that, while a wrong axis, a missing 1/π or a mis-ordered coefficient moves it by tens.
    let frame = get("reference_frame")[0] as usize % synth.frames;
    let reference_png = dir.path().join("reference.png");
    let render = Command::new(env!("CARGO_BIN_EXE_probelight"))
        .args(["render", prt.to_str().unwrap(), "--probe", dir.path().join(format!("f_{frame:04}.pfm")).to_str().unwrap()])
        .args(["--camera", &format!("eye={eye}:target={target}:fov={fov}"), "--size", "480x360", "--specular", "0"])
        .args([
            "--exposure",
            "-1",
            "--tonemap",
            "filmic",
            "--backdrop",
            "none",
            "--projection",
            "cpu",
            "-o",
            reference_png.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(render.status.success(), "render: {}", String::from_utf8_lossy(&render.stderr));
    let (w, h, px) = probelight_testkit::compare::read_png_rgba8(&reference_png).unwrap();
    let covered: Vec<&[u8]> = px.chunks_exact(4).filter(|p| p[3] == 255).collect();
    let want: Vec<f64> = (0..3).map(|c| covered.iter().map(|p| p[c] as f64).sum::<f64>() / covered.len() as f64).collect();
    let (got, pixels) = (get("reference_object"), get("reference_pixels"));
    eprintln!("frame {frame}: web {got:?} over {} pixels, probelight render {want:?} over {} of {}", pixels[0], covered.len(), w * h);
    assert!((0..3).all(|c| (got[c] - want[c]).abs() <= 1.5), "frame {frame}: web client {got:?}, probelight render {want:?}");
    assert!((pixels[0] - covered.len() as f64).abs() <= 0.03 * covered.len() as f64, "coverage {} vs {}", pixels[0], covered.len());

    // the WebXR path: dist/webxr.js subscribed to `webxr` against a plain probelight-radiance
    // subscription of the same frames: 27 floats, C_i = (−1)^m L_i at [3i + c]
    // (probelight_sh::convention `webxr`); both are the server's f32 values, so only a sign
    // flip separates them (1e-6 of L00 allows a conversion through f64)
    assert!(get("webxr_matched_frames")[0] >= 2.0, "WebXR and probelight streams shared {:?} frames", get("webxr_matched_frames"));
    assert_eq!(get("webxr_floats")[0], 27.0);
    assert!(get("webxr_max_error")[0] <= 1e-6, "WebXR coefficients off by {:?} of L00", get("webxr_max_error"));

    let png = std::fs::read(&screenshot).expect("the screenshot");
    assert_eq!(&png[1..4], b"PNG");
    if probelight_testkit::update_expected() {
        std::fs::create_dir_all(repo().join("docs")).unwrap();
        std::fs::write(repo().join("docs/serve.png"), &png).unwrap();
    }
    let committed = repo().join("docs/serve.png");
    if committed.is_file() {
        let n = std::fs::metadata(&committed).unwrap().len();
        assert!(n <= 200_000, "docs/serve.png is {n} bytes (at most 200 KB)");
    }
}

/// The lamp's reflection in probelight's render: the centroid of the covered
/// pixels (alpha 255) whose R − B exceeds half the largest R − B among them
/// (the criterion of `web/test/gloss.mjs`'s `lampSpot`), and their count.
fn lamp_spot(w: usize, px: &[u8]) -> (f64, f64, usize) {
    let score = |p: &[u8]| p[0] as i32 - p[2] as i32;
    let covered = || px.chunks_exact(4).enumerate().filter(|(_, p)| p[3] == 255);
    let best = covered().map(|(_, p)| score(p)).max().unwrap_or(0);
    let (mut n, mut sx, mut sy) = (0usize, 0.0, 0.0);
    for (k, p) in covered() {
        if score(p) as f64 > 0.5 * best as f64 {
            n += 1;
            sx += (k % w) as f64;
            sy += (k / w) as f64;
        }
    }
    (sx / n.max(1) as f64, sy / n.max(1) as f64, n)
}

#[test]
fn browser_chrome_sphere_fps_and_phone() {
    if !node_ready() || !serve_available() {
        return;
    }
    if !Path::new("/usr/bin/chromium").is_file() {
        probelight_testkit::skip("chromium", "install Debian's chromium (apt-get install chromium)");
        return;
    }
    let bin = env!("CARGO_BIN_EXE_probelight");
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("chrome.obj");
    std::fs::write(&obj, sphere_obj(48)).unwrap();
    let prt = dir.path().join("chrome.prt");
    // a chrome sphere: white base colour, metallic, roughness 0 (a mirror), as glTF materials
    let bake = Command::new(bin)
        .args(["bake", obj.to_str().unwrap(), "-q", "--transfer", "unshadowed", "--order", "3"])
        .args(["--base-color", "1", "--metallic", "1", "--roughness", "0", "-o", prt.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(bake.status.success(), "bake: {}", String::from_utf8_lossy(&bake.stderr));
    // the sequence of the other browser test (80 frames at 4 fps, the lamp on at frames 12–35
    // and 48–67); the environment's image is one exact frame, so every lamp-on frame serves
    let synth = SynthParams { frames: 80, fps: 4.0, ..SynthParams::default() };
    let lamp = lamp_frames(&synth, true, 0);
    let (eye, target, fov) = ("0,1.6,4.5", "0,1,0", "40");
    // exposure −5: the lamp (20, 9, 2) lands on the tone curve's shoulder without clipping
    // red to white, the sun (1000, 950, 850) is white, the sky dark blue
    let query = format!("dpr=1&exposure=-5&eye={eye}&target={target}&fov={fov}");
    let q = |s: &str| format!("{s:?}");
    let serve_args = ["--fps", "4", "--synth-frames", "80", "--synth-size", "128x64", "--projection", "cpu"];
    let cfg = format!(
        "{{\"bin\":{},\"prt\":{},\"serveArgs\":[{}],\"lampFrames\":[{}],\"len\":{},\"query\":{},\"timeoutMs\":120000,\"fpsWindowMs\":750,\"trafficWindowMs\":3000}}",
        q(bin),
        q(prt.to_str().unwrap()),
        serve_args.map(q).join(","),
        list(&lamp),
        synth.frames,
        q(&query),
    );
    let out = node(&["test/gloss.mjs", &cfg], &[]);
    eprintln!("{out}");
    let r = results(&out);
    let get = |k: &str| r.get(k).unwrap_or_else(|| panic!("no {k} in the script's output:\n{out}")).clone();

    // 1. the lamp's reflection where probelight's renderer puts it: the same frame (the one the
    // environment was built from), camera and display transform; `probelight render` with
    // k_s = 1 adds the mirror reflection probe(reflect(−v, n)) (render.wgsl), the web page's
    // metal of roughness 0 reads the environment's level 0 along the same reflection. The
    // centroids differ by the filtering (a 64² cube face of 1.4° texels from the 256×128 /probe
    // image, against the 128×64 frame), by the two rasterisations and by the threshold's cut
    // through the lamp's soft edge: a few pixels; a mirrored or rotated environment (a wrong
    // axis, a quarter turn of longitude) moves the spot across the sphere's face, ≥ 30 px here.
    // The same holds for the PRT shader's glossy term (material=prt: the split sum of
    // crates/render/src/glossy.rs over the same environment cube).
    const TOLERANCE_PX: f64 = 6.0;
    let synth_cmd = Command::new(bin)
        .args(["probe", "synth", "-q", "-o", dir.path().join("f_%04d.pfm").to_str().unwrap(), "--size", "128x64"])
        .args(["--frames", "80", "--fps", "4"])
        .output()
        .unwrap();
    assert!(synth_cmd.status.success(), "probe synth: {}", String::from_utf8_lossy(&synth_cmd.stderr));
    for (what, spot, frame) in
        [("MeshStandardMaterial", "web_spot", "environment_frame"), ("the PRT shader's glossy term", "prt_spot", "prt_environment_frame")]
    {
        let frame = get(frame)[0] as usize % synth.frames;
        let probe = dir.path().join(format!("f_{frame:04}.pfm"));
        let reference_png = dir.path().join(format!("chrome_{frame}.png"));
        let render = Command::new(bin)
            .args(["render", prt.to_str().unwrap(), "--probe", probe.to_str().unwrap()])
            .args(["--camera", &format!("eye={eye}:target={target}:fov={fov}"), "--size", "480x360", "--specular", "1"])
            .args([
                "--exposure",
                "-5",
                "--tonemap",
                "filmic",
                "--backdrop",
                "none",
                "--projection",
                "cpu",
                "-o",
                reference_png.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(render.status.success(), "render: {}", String::from_utf8_lossy(&render.stderr));
        let (w, _h, px) = probelight_testkit::compare::read_png_rgba8(&reference_png).unwrap();
        let (nx, ny, nn) = lamp_spot(w, &px);
        let web = get(spot);
        eprintln!(
            "{what}, frame {frame}: lamp reflection, web ({:.1}, {:.1}) over {} px, probelight render ({nx:.1}, {ny:.1}) over {nn} px",
            web[0], web[1], web[2]
        );
        assert!(nn >= 20 && web[2] >= 20.0, "{what}: the lamp's reflection covers {nn} (render) and {} (web) pixels", web[2]);
        let off = (web[0] - nx).hypot(web[1] - ny);
        assert!(
            off <= TOLERANCE_PX,
            "{what}, frame {frame}: the lamp's reflection is {off:.1} px from probelight render's ({:?} vs ({nx:.1}, {ny:.1}))",
            &web[..2]
        );
    }

    // 2. traffic per client at the default probe image (256×128 RGBE) under the default budget
    // (150 000 B/s of images) plus the frame messages: ≤ 200 KB/s
    let t = get("traffic");
    eprintln!("traffic: {:.0} B/s of probe images ({:.2} images/s), {:.0} B/s of frames, over {:.1} s", t[0], t[2], t[1], t[3]);
    assert!(t[0] + t[1] <= 200_000.0, "the page takes {:.0} B/s", t[0] + t[1]);
    assert!(t[2] > 0.0, "no probe image in the traffic window");

    // 3. the #19498 trap: an environment update allocates nothing (three's counts of textures,
    // geometries and programs are the same after the updates of the measured windows), and the
    // page's frame rate with environment updates is ≥ 0.9 of the rate without. On SwiftShader
    // (~5 fps here) the rate of alternating windows swings with the machine's load (0.7–1.1
    // between runs on the shared VM), and no test bounds a time: what is asserted is the cause
    // of the trap (no allocation per update); the rate is made of, measured back to back and
    // finished on the GPU (printed): a compute-bound page renders
    // (1000 − u·t_update)/t_frame frames a second instead of 1000/t_frame, a ratio of
    // 1 − u·t_update/1000 at the u images per second it takes; the windows' ratio is printed.
    let g = get("gpu_objects");
    assert_eq!(g[..3], g[3..], "GPU textures, geometries, programs before and after the updates: {g:?}");
    let f = get("fps");
    let c = get("update_cost");
    let predicted = 1.0 - t[2] * c[0] / 1000.0;
    eprintln!(
        "fps with environment updates {:.1}, without {:.1} ({} updates; ratio {:.2}); an update {:.1} ms, a frame {:.1} ms: at {:.2} images/s, {predicted:.3}",
        f[0],
        f[1],
        f[2],
        f[0] / f[1],
        c[0],
        c[1],
        t[2]
    );
    assert!(f[2] >= 1.0, "no environment update during the measured windows");
    // the share itself is a time: printed above, and a figure of BENCHMARKS.md §14, never a bound
    // here (a timed assertion flakes on a loaded software adapter)

    // 4. the phone (Chromium's Pixel 7: 412×839 CSS px at 2.625): the pixel ratio capped at 2 (then
    // adapted down while the rate is short), the canvas the CSS size times it, the sphere framed
    // across the portrait view (the bounds' corners fitted to the narrow horizontal field:
    // ~75 % of the width for this sphere; the bounding sphere of before gave ~52 %) and centred
    let v = get("phone_view");
    assert!(v[0] <= 2.0 && v[0] < v[1], "pixel ratio {} of the device's {}", v[0], v[1]);
    assert!((v[2] - (v[4] * v[0]).round()).abs() <= 1.0, "canvas {v:?}");
    let b = get("phone_box");
    let (bw, cw) = (b[2] - b[0] + 1.0, b[4]);
    let cx = (b[0] + b[2]) / 2.0;
    assert!(bw >= 0.65 * cw && bw <= 0.95 * cw, "the sphere spans {bw} of {cw} pixels across: {b:?}");
    assert!((cx - cw / 2.0).abs() <= 0.05 * cw, "the sphere is off centre: {b:?}");
    // pinch out (two fingers 60 → 260 px apart) zooms in; one finger across orbits at the same distance
    let p = get("phone_pinch");
    assert!(p[1] < 0.85 * p[0], "the pinch left the camera distance at {} of {}", p[1], p[0]);
    let d = get("phone_drag");
    assert!((d[1] - d[0]).abs() <= 0.02 * d[0], "the drag changed the distance {} → {}", d[0], d[1]);
    assert!((d[3] - d[2]).abs() >= 10.0, "the drag turned the camera {}° → {}°", d[2], d[3]);
}
