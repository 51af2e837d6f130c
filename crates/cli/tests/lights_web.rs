//! The web client's lights in Chromium: the real `probelight serve --lights 1`
//! on the synthetic sequence, `web/test/shadow.mjs` (playwright-core, Debian's
//! chromium with SwiftShader WebGL) subscribes with `"lights": true`, maps
//! the sun onto a three.js `DirectionalLight` with `castShadow`
//! (`web/src/lights.ts`) and renders a unit cube on a plane from above: the
//! shadow lies opposite the synthetic sun, and it turns with the sun.
//!
//! Needs `node`, `web/node_modules` (`web/setup.sh`) and `/usr/bin/chromium`;
//! skips visibly without them (`probelight_testkit::skip`), fails under `CI=true`.

use std::path::{Path, PathBuf};
use std::process::Command;

use probelight_probe::synth::SynthParams;

fn web() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web").canonicalize().expect("web/")
}

fn ready() -> bool {
    if Command::new("node").arg("--version").output().map(|o| !o.status.success()).unwrap_or(true) {
        probelight_testkit::skip("node", "install Node.js (>= 20) and run web/setup.sh");
        return false;
    }
    for pkg in ["esbuild", "three", "playwright-core"] {
        if !web().join("node_modules").join(pkg).join("package.json").is_file() {
            probelight_testkit::skip("the web client's npm packages", &format!("web/node_modules/{pkg} is missing: run web/setup.sh"));
            return false;
        }
    }
    if !Path::new("/usr/bin/chromium").is_file() {
        probelight_testkit::skip("chromium", "install Debian's chromium (apt-get install chromium)");
        return false;
    }
    true
}

/// A unit cube as OBJ (any small scene: the page draws its own cube).
const CUBE: &str = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv -1 2 -1\nv 1 2 -1\nv 1 2 1\nv -1 2 1\n\
f 1 2 3 4\nf 8 7 6 5\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n";

fn angle_deg(a: [f64; 2], b: [f64; 2]) -> f64 {
    let c = (a[0] * b[0] + a[1] * b[1]) / (a[0].hypot(a[1]) * b[0].hypot(b[1]));
    c.clamp(-1.0, 1.0).acos().to_degrees()
}

/// Signed angle from `a` to `b` in the x–z plane, degrees.
fn turn_deg(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]).to_degrees()
}

#[test]
fn the_cube_casts_its_shadow_opposite_the_sun_and_it_turns_with_the_sun() {
    if !ready() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("cube.obj");
    std::fs::write(&obj, CUBE).unwrap();
    let prt = dir.path().join("cube.prt");
    let bin = env!("CARGO_BIN_EXE_probelight");
    let bake = Command::new(bin)
        .args(["bake", obj.to_str().unwrap(), "-q", "--transfer", "unshadowed", "--order", "3", "-o", prt.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(bake.status.success(), "bake: {}", String::from_utf8_lossy(&bake.stderr));
    // 60 frames at 10 fps: the sun turns 120° of azimuth in 6 s; two lights 15 frames (30°) apart
    let synth = SynthParams { frames: 60, fps: 10.0, ..SynthParams::default() };
    let serve_args = ["--lights", "1", "--fps", "10", "--synth-frames", "60", "--synth-size", "128x64", "--projection", "cpu"];
    let q = |s: &str| format!("{s:?}");
    let cfg = format!(
        "{{\"bin\":{},\"prt\":{},\"serveArgs\":[{}],\"apart\":15,\"userDataDir\":{},\"timeoutMs\":60000}}",
        q(bin),
        q(prt.to_str().unwrap()),
        serve_args.map(q).join(","),
        q(dir.path().join("chromium-profile").to_str().unwrap()),
    );
    let out = Command::new("node").args(["test/shadow.mjs", &cfg]).current_dir(web()).output().expect("node runs");
    let (so, se) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "shadow.mjs failed\n--- stdout\n{so}\n--- stderr\n{se}");
    let line = so.lines().find_map(|l| l.strip_prefix("RESULT ")).unwrap_or_else(|| panic!("no RESULT line:\n{so}\n{se}"));
    let r: serde_json::Value = serde_json::from_str(line).unwrap();
    eprintln!("{line}");
    assert_eq!(r["offered"], 1, "the hello offers one light");

    let mut shadow_dirs = Vec::new();
    let mut sun_dirs = Vec::new();
    for (k, key) in ["first", "later"].iter().enumerate() {
        let index: u64 = r[key][0].as_str().unwrap().parse().unwrap();
        let l = &r[key][1][0]["direction"];
        let d = [0, 1, 2].map(|i| l[i].as_f64().unwrap());
        // the light is the synthetic sun of that frame (128 × 64: 2.8° pixels)
        let p = &synth;
        let sun = p.scene(p.frame_time((index % 60) as usize)).sun.centre;
        let cos: f64 = (0..3).map(|i| d[i] * sun[i]).sum();
        assert!(cos.clamp(-1.0, 1.0).acos().to_degrees() < 3.0, "frame {index}: light {d:?}, sun {sun:?}");
        let s = &r["shadows"][k];
        let (x, z, dark) = (s["x"].as_f64().unwrap(), s["z"].as_f64().unwrap(), s["dark"].as_f64().unwrap());
        assert!(dark > 50.0, "frame {index}: {dark} shadow pixels beside the cube");
        // the shadow points away from the light: its centroid along −(dx, dz) within 6° (the
        // centroid of a short shadow is a few 0.023-unit pixels from the cube's centre)
        let away = [-d[0], -d[2]];
        let a = angle_deg([x, z], away);
        assert!(a < 6.0, "frame {index}: shadow centroid ({x:.2}, {z:.2}) is {a:.1}° off the side opposite the sun {away:?}");
        shadow_dirs.push([x, z]);
        sun_dirs.push(away);
    }
    // and it turns with the sun: the shadow's turn is the sun's azimuth change within the two
    // frames' bounds added (12°): a cube's shadow centroid leans towards the cube's faces by a
    // few degrees that depend on the sun's azimuth against them (+3.1° and −4.0° on frames 19
    // and 34, which the page happened to catch, once: a 7° difference of turns)
    let (shadow_turn, sun_turn) = (turn_deg(shadow_dirs[0], shadow_dirs[1]), turn_deg(sun_dirs[0], sun_dirs[1]));
    assert!(sun_turn.abs() > 15.0, "the sun barely moved ({sun_turn:.1}°)");
    assert!(shadow_turn.signum() == sun_turn.signum(), "the shadow turned {shadow_turn:.1}°, the sun {sun_turn:.1}°");
    assert!((shadow_turn - sun_turn).abs() < 12.0, "the shadow turned {shadow_turn:.1}°, the sun {sun_turn:.1}°");
}
