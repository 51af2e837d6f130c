//! Test helpers shared by the probelight crates.
//!
//! The real data (Debevec light probes, Stanford meshes) is third-party and
//! never copied into the project; it lives in `shared/data` beside the
//! checkout. Tests that read it call [`data_file`]:
//!
//! * `PROBELIGHT_DATA` names the data directory when set; otherwise
//!   `<workspace>/../shared/data` is used.
//! * Locally, a missing file gives `None` and the test skips (printing why).
//! * Under `CI=true` the data must be there: a missing file panics, so CI
//!   can never pass by silently skipping.
//!
//! Image comparison for golden-image and renderer-against-renderer tests
//! lives in [`compare`].

#![deny(rustdoc::broken_intra_doc_links)]

pub mod compare;

use std::path::PathBuf;

/// The shared data directory (may not exist).
pub fn data_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("PROBELIGHT_DATA") {
        return PathBuf::from(d);
    }
    // crates/testkit -> workspace root -> its parent
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data")
}

/// Whether we run under CI (`CI=true` or `CI=1`).
pub fn in_ci() -> bool {
    matches!(std::env::var("CI").as_deref(), Ok("true") | Ok("1"))
}

/// Path of a file of the shared data, e.g.
/// `data_file("probes/probulator_latlong_256x128/grace.hdr")`.
///
/// Returns `None` (after printing a skip note) when the file is absent
/// locally; panics when it is absent under CI.
pub fn data_file(relative: &str) -> Option<PathBuf> {
    let p = data_dir().join(relative);
    if p.is_file() {
        Some(p)
    } else if in_ci() {
        panic!("CI=true but the shared test data file {} is missing", p.display());
    } else {
        skip("shared test data", &format!("{} not present", p.display()));
        None
    }
}

/// Reports that the calling test skipped because `what` is missing
/// (`reason`: why, and what to install), or panics under CI, where every
/// prerequisite is installed by `.ci/run` and a skip would hide a failure.
///
/// The note goes to the terminal directly (not through `eprintln!`, which
/// the test harness captures and hides for passing tests), as one line
/// `SKIPPED <test>: <what> — <reason>` started on a fresh line (the harness
/// may be half-way through its own `test … ok` line), so `cargo test … 2>&1 | grep -c
/// ^SKIPPED` counts the skips of a run.
pub fn skip(what: &str, reason: &str) {
    use std::io::Write;
    let test = std::thread::current().name().unwrap_or("?").to_string();
    if in_ci() {
        panic!("CI=true but {what} is not available: {reason}");
    }
    let _ = writeln!(std::io::stderr().lock(), "\nSKIPPED {test}: {what} — {reason}");
}
