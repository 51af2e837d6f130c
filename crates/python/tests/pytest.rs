//! Runs the Python package's tests (`python/tests`, pytest) from `cargo
//! test`, against the wheel built from the current sources.
//!
//! * The venv is `python/.venv`, made by `python/setup.sh` (numpy, pytest,
//!   matplotlib, maturin, ray and the wheel). Without it the test skips
//!   visibly; under `CI=true` that is a failure.
//! * Before pytest the wheel is rebuilt and reinstalled when the sources it
//!   is built from changed since the last install (a content fingerprint of
//!   every crate's `src/` and `Cargo.toml`, the workspace manifest and lock
//!   file and `python/`'s package sources, kept in
//!   `python/.venv/probelight-sources.stamp`). The Rust build goes to the
//!   fixed `target/python` with the workspace's `python` profile, so the
//!   rebuild is incremental.
//! * The tests that compare with the CLI get the `probelight` binary that
//!   `cargo test --workspace` built beside this test (built here when it is
//!   missing or older than the sources) through `PROBELIGHT_BIN`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Instant, SystemTime};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("the workspace root")
}

/// Files whose content the wheel depends on, in a fixed order.
fn sources(root: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
        entries.sort();
        for p in entries {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if p.is_dir() {
                if !matches!(name, ".venv" | "__pycache__" | "tests" | ".pytest_cache") {
                    walk(&p, out);
                }
            } else {
                out.push(p);
            }
        }
    }
    let mut out = vec![root.join("Cargo.toml"), root.join("Cargo.lock")];
    let mut crates: Vec<_> = std::fs::read_dir(root.join("crates")).expect("crates/").flatten().map(|e| e.path()).collect();
    crates.sort();
    for c in crates {
        out.push(c.join("Cargo.toml"));
        walk(&c.join("src"), &mut out);
    }
    out.push(root.join("python/pyproject.toml"));
    walk(&root.join("python/probelight"), &mut out);
    out.retain(|p| p.is_file());
    out
}

/// FNV-1a (64 bit) over the files' relative paths and contents.
fn fingerprint(root: &Path, files: &[PathBuf]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for f in files {
        eat(f.strip_prefix(root).unwrap_or(f).to_string_lossy().as_bytes());
        eat(&[0]);
        eat(&std::fs::read(f).unwrap_or_default());
        eat(&[0]);
    }
    format!("{h:016x}")
}

/// A command without the variables `cargo test` sets for this test
/// (a nested cargo must not see another package's `CARGO_PKG_*`).
fn clean(mut c: Command) -> Command {
    for (k, _) in std::env::vars_os() {
        let k = k.to_string_lossy().to_string();
        let keep = matches!(k.as_str(), "CARGO_HOME" | "CARGO_TARGET_DIR") || k.starts_with("CARGO_NET_") || k.starts_with("CARGO_HTTP_");
        if (k.starts_with("CARGO_") && !keep) || k == "OUT_DIR" || k == "RUSTC_WORKSPACE_WRAPPER" {
            c.env_remove(&k);
        }
    }
    c
}

/// The `probelight` binary of this build (beside `deps/`), rebuilt when missing or stale.
fn cli_binary(root: &Path, newest_source: SystemTime) -> PathBuf {
    let exe = std::env::current_exe().expect("the test executable");
    let dir = exe.parent().and_then(Path::parent).expect("target/<profile>/deps/..");
    let bin = dir.join("probelight");
    let fresh = bin.metadata().and_then(|m| m.modified()).is_ok_and(|t| t >= newest_source);
    if !fresh {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let profile = dir.file_name().and_then(|n| n.to_str()).unwrap_or("debug");
        let profile = if profile == "debug" { "test" } else { profile };
        let mut c = clean(Command::new(cargo));
        c.current_dir(root).args(["build", "-q", "--profile", profile, "-p", "probelight-cli", "--bin", "probelight"]);
        let status = c.status().expect("running cargo build");
        assert!(status.success(), "building the probelight CLI for the Python tests failed");
    }
    bin
}

#[test]
fn pytest() {
    let root = root();
    let venv = root.join("python/.venv");
    let python = venv.join("bin/python");
    if !python.is_file() {
        probelight_testkit::skip("the Python venv python/.venv", "run python/setup.sh (creates it and installs the probelight wheel)");
        return;
    }
    let files = sources(&root);
    let newest = files.iter().filter_map(|f| f.metadata().and_then(|m| m.modified()).ok()).max().unwrap_or(SystemTime::UNIX_EPOCH);
    let fp = fingerprint(&root, &files);
    let stamp = venv.join("probelight-sources.stamp");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(fp.as_str()) {
        let t = Instant::now();
        let mut c = clean(Command::new(&python));
        let path = std::env::var_os("PATH").unwrap_or_default();
        let mut paths = vec![venv.join("bin")];
        paths.extend(std::env::split_paths(&path));
        c.current_dir(&root)
            .args(["-m", "pip", "install", "-q", "--no-build-isolation", "--no-deps", "--force-reinstall", "./python"])
            .env("CARGO_TARGET_DIR", root.join("target/python"))
            .env("PATH", std::env::join_paths(paths).expect("PATH"));
        let out = c.output().expect("running pip");
        assert!(
            out.status.success(),
            "rebuilding the probelight wheel failed:\n{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::write(&stamp, &fp).expect("writing the stamp");
        eprintln!("rebuilt and reinstalled the probelight wheel in {:.1} s", t.elapsed().as_secs_f64());
    }
    let bin = cli_binary(&root, newest);
    let t = Instant::now();
    let out = clean(Command::new(&python))
        // from the tests' directory: `python -m` puts the working directory first on
        // sys.path, and python/ itself would shadow the installed package
        .current_dir(root.join("python/tests"))
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider", "."])
        .env("PROBELIGHT_BIN", &bin)
        .output()
        .expect("running pytest");
    let log = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "pytest failed:\n{log}");
    eprintln!("{log}pytest took {:.1} s", t.elapsed().as_secs_f64());
}
